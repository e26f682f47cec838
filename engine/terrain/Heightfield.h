// A square heightfield centred on the origin, in metres (Y up), generated from layered noise and
// optionally eroded (terrain/Erosion.h), or built from posts (e.g. an imported heightmap,
// terrain/HeightmapIO.h). Post (i, j) sits at x = -size/2 + i * spacing, z = -size/2 + j * spacing.
// Sampling is bilinear between grid posts; normals and slope come from central differences.
//
//   Heightfield h = Heightfield::generate({.size = 64, .resolution = 129, .height = 6, .seed = 3,
//                                          .erosion = {.droplets = 20000, .thermalIterations = 10}});
//   float y = h.height(x, z);   glm::vec3 n = h.normal(x, z);
#pragma once
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "asset/Mesh.h"
#include "core/Property.h"
#include "terrain/Erosion.h"

namespace scree {

constexpr int kMaxTerrainResolution = 4097;  // ~1.2 GB of mesh at most until terrain LOD

struct TerrainDesc {
    float size = 64.f;        // metres along X and Z
    int resolution = 129;     // grid posts along each side
    float height = 6.f;       // metres from the lowest to the highest possible point
    uint32_t seed = 1;
    int octaves = 5;
    float frequency = 0.025f; // base noise frequency, cycles per metre
    float ridged = 0.3f;      // blend from fBm (0) to ridged multifractal (1)
    float warp = 4.f;         // domain warp amplitude in metres
    float textureTiling = 0.25f;  // base texture repeats per metre
    ErosionDesc erosion = {};     // applied after the noise: hydraulic, then thermal; off by default.
                                  // Its seed is mixed with `seed`, so a new terrain seed re-rains too.
    bool operator==(const TerrainDesc&) const = default;
};

// The noise settings of TerrainDesc (addresses terrain/<name>); erosion has its own table.
const PropertyTable& terrainProperties();

class Heightfield {
public:
    static Heightfield generate(const TerrainDesc& desc);
    // `heights` holds res × res posts, row j (along Z) major. Misuse (res < 2 or above
    // kMaxTerrainResolution, wrong count, size <= 0, NaN/Inf) is logged and gives a flat 2×2 field.
    static Heightfield fromPosts(int res, float size, std::vector<float> heights);

    float height(float x, float z) const;     // bilinear, clamped to the edges
    glm::vec3 normal(float x, float z) const;
    float slopeDegrees(float x, float z) const;

    int resolution() const { return mRes; }
    float size() const { return mSize; }
    float spacing() const { return mSize / float(mRes - 1); }
    float post(int i, int j) const { return mHeights[size_t(j) * size_t(mRes) + size_t(i)]; }
    const std::vector<float>& posts() const { return mHeights; }
    float minHeight() const { return mMin; }  // over all posts
    float maxHeight() const { return mMax; }

    // A triangle mesh of the whole field with normals and tangents (+X), UV = world XZ * tiling.
    TriMesh buildMesh(float textureTiling) const;

private:
    int mRes = 0;
    float mSize = 0.f;
    std::vector<float> mHeights;
    float mMin = 0.f, mMax = 0.f;
    void updateRange();
};

}  // namespace scree
