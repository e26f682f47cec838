// Texture coordinates for the faces of a cage that have none (a mesh exported without UVs, or
// one where only some objects were unwrapped): the faces are grouped into charts by the axis their
// normal faces most (box projection, as Blender's "Cube Projection" and most engines' auto-UV),
// split where a chart would overlap itself, and packed with a margin into the largest empty
// rectangle the faces that do have UVs leave in [0,1]^2. Those faces keep theirs, untouched.
// Every chart has the same texel density (metres per UV unit), so a baked map is even across them.
//
//   PolyMesh cage = ...;                       // faceUvIndices: -1 at the corners of faces without
//   UvFillReport r = fillMissingUvs(cage);     // now every face has UVs; r.charts, r.scale
#pragma once
#include <cstddef>

#include "asset/Mesh.h"

namespace scree {

struct UvFillReport {
    size_t faces = 0;        // faces that got generated UVs
    size_t charts = 0;       // charts they were packed as
    float scale = 0.f;       // UV units per mesh unit
    float regionArea = 0.f;  // area of [0,1]^2 the charts were packed into
    bool nextTile = false;   // no room in [0,1]^2: packed into u 1..2 instead
};

// `faceUvIndices` must be parallel to faceIndices (or empty: no face has UVs); a face has UVs when
// all its corners' indices are >= 0. Faces with only some corners set are treated as having none.
UvFillReport fillMissingUvs(PolyMesh& mesh);

}  // namespace scree
