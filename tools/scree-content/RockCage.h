// The bundled stones: a boulder and a flat slab. Each is a cage (a cube whose faces are k x k
// grids, stretched to the stone's proportions, rounded towards an ellipsoid, chipped by random
// planes: the flat facets of split stone; one UV chart per cube face in a 3 x 2 atlas) and a
// high-resolution version (the cage's limit surface at a high level, displaced at several scales:
// cracks, bedding planes, pits and grain, with the fracture planes applied again so facets stay
// flat and their edges crisp). The bakes carry the high version's detail onto the cage's UVs.
// Deterministic from the seed.
#pragma once
#include <cstdint>
#include <glm/vec3.hpp>
#include <string>

#include "asset/Mesh.h"

namespace scree {

struct StoneDesc {
    uint32_t seed = 7;
    int gridPerFace = 6;
    glm::vec3 axes{1.15f, 0.72f, 0.95f};  // half-extents before the cuts
    float rounding = 0.5f;                // 0: the box, 1: the ellipsoid
    int cuts = 9;                         // fracture planes
    float cutMin = 0.55f, cutMax = 0.75f; // their distance from the centre (in units of the axes)
    float cutUpMin = -0.6f;               // lowest z of their normals' directions (1: only the top)
    float bump = 0.12f;                   // large-scale noise on the cage
    // The high-resolution detail (metres, along the normal).
    float crackDepth = 0.035f, crackScale = 3.2f;  // ridged cracks (the crevices deposits gather in)
    float strataDepth = 0.f, strataPerMetre = 0.f; // bedding planes: horizontal grooves
    float pitDepth = 0.012f, pitScale = 9.f;       // weathering pits
    float grainDepth = 0.003f, grainScale = 40.f;  // grain
};
StoneDesc boulderStone(uint32_t seed);
StoneDesc slabStone(uint32_t seed);

PolyMesh generateStoneCage(const StoneDesc& desc);
// Displaces the vertices of a subdivided cage (its limit surface at a high level) by the stone's
// detail; the fracture planes cut again afterwards, so facets stay flat (with their grain).
void detailStone(TriMesh& high, const StoneDesc& desc);
std::string writeObj(const PolyMesh& mesh, const std::string& header);

}  // namespace scree
