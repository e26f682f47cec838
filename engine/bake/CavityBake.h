// Cavity maps baked from the mesh's actual shape with OpenVDB: the mesh becomes a narrow-band
// signed distance field, and each texel's cavity is how much of a small sphere around its
// surface point lies inside the solid. A flat surface fills half the sphere; a crevice more
// (bright, "deep in a cranny" as the article puts it); a ridge or corner less (dark).
//
//   UvRaster r = rasterizeUv(rock, 512, 512);
//   Result<Image> cavity = bakeCavity(rock, r, {.radius = 0.12f});
#pragma once
#include <cstdint>

#include "asset/Image.h"
#include "asset/Mesh.h"
#include "asset/UvRaster.h"
#include "core/Result.h"

namespace scree {

struct CavityBakeDesc {
    float radius = 0.f;     // sphere radius in mesh units; 0 -> 8% of the bounding box diagonal
    int samples = 0;        // points per texel; 0 -> 64
    float voxelSize = 0.f;  // 0 -> radius / 6
    float gain = 0.f;       // contrast around the flat value; 0 -> 2.5
    uint32_t seed = 1;
};

// One grey channel; texels not covered by the UV layout are dilated from their neighbours.
Result<Image> bakeCavity(const TriMesh& mesh, const UvRaster& raster, const CavityBakeDesc& desc);

}  // namespace scree
