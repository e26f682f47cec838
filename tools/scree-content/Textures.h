// Procedural texture sets for the bundled content, all deterministic from a seed.
#pragma once
#include <cstdint>

#include "asset/Image.h"
#include "asset/Mesh.h"
#include "asset/UvRaster.h"

namespace scree {

struct RockMaps { Image diffuse, specular, normal; };
// Rock maps evaluated on the mesh's surface through its UV raster (3D noise at the surface
// point: no seams), using the baked cavity to darken crevices.
RockMaps makeRockMaps(const UvRaster& raster, const Image& cavity, uint32_t seed);

struct TileMaps { Image diffuse, specular, normal, cavity; };
// Tiling maps (exactly periodic).
Image makeDetailDiffuse(int size, uint32_t seed);
Image makeDetailNormal(int size, uint32_t seed);
TileMaps makeSnow(int size, uint32_t seed);
TileMaps makeMoss(int size, uint32_t seed);
TileMaps makeSand(int size, uint32_t seed);
TileMaps makeDust(int size, uint32_t seed);
TileMaps makeGround(int size, uint32_t seed);
TileMaps makeStone(int size, uint32_t seed);  // generic stone for imported meshes (their own bakes give the crevices)
// A grey density mask for scatter layers (not periodic).
Image makeClusterMask(int size, uint32_t seed);

}  // namespace scree
