// The bundled rock's cage: a cube whose faces are k x k grids, rounded towards a sphere, chipped
// by random planes (flat facets, like split stone) and displaced by noise; one UV chart per cube
// face in a 3 x 2 atlas. Deterministic from the seed.
#pragma once
#include <cstdint>
#include <string>

#include "asset/Mesh.h"

namespace scree {

struct RockCageDesc {
    uint32_t seed = 7;
    int gridPerFace = 6;
};

PolyMesh generateRockCage(const RockCageDesc& desc);
std::string writeObj(const PolyMesh& mesh, const std::string& header);

}  // namespace scree
