// Texture bakes from the geometry, for any asset, with OpenVDB (docs/ARCHITECTURE.md, "Bakes").
// The high-resolution surface (the OpenSubdiv limit surface at a high level, or a user's own
// high-poly mesh) becomes a narrow-band level set (a SurfaceField, kept as .vdb for reuse); then,
// for every texel of the low mesh's UV layout, the high surface is found along the low normal
// (within the cage distance, as a baker's cage) and measured:
//   cavity     solid fraction of a small sphere about the point: 0.5 on a flat face, white deep in
//              a crevice, dark on a ridge (the article's CavityMap: "white means deep in a cranny")
//   ao         cosine-weighted rays over the hemisphere, up to a maximum distance (Substance's and
//              Marmoset's defaults: 0.1 of the bounding-box diagonal); white is open sky
//   curvature  mean curvature of the level set: 0.5 flat, white convex, black concave
//   normal     the high surface's normal in the low mesh's tangent frame (OpenGL, +Y green up)
// Then every map is padded across UV seams (dilation into the texels no chart covers).
// Deterministic: each texel's random numbers come from the seed and the texel's index alone, so
// any thread count gives the same bytes.
//
//   Result<SurfaceField> high = buildSurfaceField(surfaceOf(highMesh), {});
//   Result<BakedMaps> maps = bakeMaps(lowMesh, *high, {.width = 1024, .height = 1024});
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "asset/Image.h"
#include "asset/Mesh.h"
#include "core/Result.h"

namespace scree {

// Triangles only, for the level set.
struct TriangleSoup {
    std::vector<glm::vec3> points;
    std::vector<glm::uvec3> triangles;
    glm::vec3 boundsMin{0.f}, boundsMax{0.f};
    float diagonal() const;
};
TriangleSoup surfaceOf(const TriMesh& mesh);
TriangleSoup surfaceOf(const PolyMesh& mesh);  // faces fanned (convex after prepareCage)

struct LevelSetDesc {
    int voxels = 384;          // voxels along the bounding box's longest side
    float exteriorBand = 8.f;  // narrow band outside, in voxels (the rays' longest step)
    float interiorBand = 8.f;  // inside (the cavity's smoothing width stays within it)
};

class SurfaceField {
public:
    float voxelSize() const;
    size_t activeVoxels() const;
    float diagonal() const;  // of the surface it was built from
    struct Impl;
    std::shared_ptr<const Impl> impl;
};

// Reports progress and stops when cancelled (core/Progress.h).
Result<SurfaceField> buildSurfaceField(const TriangleSoup& surface, const LevelSetDesc& desc);
// .vdb with the key in its metadata; load checks it (a stale or corrupt file is an error, which
// callers answer by rebuilding).
Status saveSurfaceField(const SurfaceField& field, const std::string& path, const std::string& key);
Result<SurfaceField> loadSurfaceField(const std::string& path, const std::string& key);

struct BakeDesc {
    int width = 1024, height = 1024;
    bool cavity = true, ao = true, curvature = true, normal = true;
    int aoRays = 128;
    float aoDistance = 0.f;      // mesh units; 0: 0.1 x the bounding-box diagonal
    float cavityRadius = 0.f;    // 0: 0.08 x the diagonal
    int cavitySamples = 64;
    float cavityGain = 2.5f;     // contrast about the flat value
    float curvatureRange = 0.f;  // radius of curvature that maps to full white/black; 0: 0.05 x the diagonal
    float cageDistance = 0.f;    // how far from the low surface the high one is searched; 0: 0.03 x the diagonal
    int padding = 16;            // texels of dilation across UV seams
    uint32_t seed = 1;
};

struct BakedMaps {
    Image cavity, ao, curvature, normal;  // the ones asked for; grey maps one channel, normal RGB
    size_t texels = 0;                    // texels the UV layout covers
    size_t misses = 0;                    // covered texels where no high surface lay within the cage
    double seconds[4] = {0, 0, 0, 0};     // cavity, ao, curvature, normal
};

// Reports progress and stops when cancelled (then the error says "cancelled").
Result<BakedMaps> bakeMaps(const TriMesh& low, const SurfaceField& high, const BakeDesc& desc);

}  // namespace scree
