// Catmull-Clark smoothing of a cage with OpenSubdiv (Far): the cage is refined adaptively into
// limit patches (Gregory end caps around extraordinary vertices), and each ptex face is
// tessellated into a grid evaluated *on the limit surface*: positions, normals from the cross of
// the limit derivatives, UVs from the face-varying limit, and tangents dP/du solved from the
// position and UV derivatives (docs/ARCHITECTURE.md, "Conventions"). Level L gives the same quad count as L uniform
// refinement steps (a cube at level 2: 96 quads).
//
//   Result<TriMesh> rock = subdivide(cage, {.level = 3}, "rock.obj");
#pragma once
#include <string>

#include "asset/Mesh.h"
#include "core/Result.h"

namespace scree {

constexpr int kMaxSubdivisionLevel = 6;
constexpr size_t kMaxSubdividedQuads = 4u << 20;
// Cage positions and texture coordinates beyond this are refused (the OBJ reader's limit too):
// the limit derivatives and their products stay well inside float range.
constexpr float kMaxCageCoordinate = 1e6f;

struct SubdivisionDesc {
    int level = 2;
};

// Every attribute of every vertex it returns is finite, normals and tangents of unit length; a cage on
// which that cannot be had (non-finite or out-of-range coordinates, or a limit surface that
// evaluates to no number) is an error naming `name`.
Result<TriMesh> subdivide(const PolyMesh& cage, const SubdivisionDesc& desc, const std::string& name);

// The number of faces after `level` uniform Catmull-Clark steps, from Far's uniform refiner.
Result<int> uniformRefinedFaceCount(const PolyMesh& cage, int level, const std::string& name);

}  // namespace scree
