// The only translation unit that includes OpenVDB (its headers take ~12 s to compile here).
#include "bake/CavityBake.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/MeshToVolume.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <thread>

#include "core/Rng.h"

namespace scree {

Result<Image> bakeCavity(const TriMesh& mesh, const UvRaster& raster, const CavityBakeDesc& d) {
    if (mesh.indices.empty()) return makeError("cavity bake: empty mesh");
    openvdb::initialize();
    glm::vec3 extent = mesh.boundsMax - mesh.boundsMin;
    const float radius = d.radius > 0.f ? d.radius : 0.08f * glm::length(extent);
    const float voxel = d.voxelSize > 0.f ? d.voxelSize : radius / 6.f;
    const int samples = d.samples > 0 ? d.samples : 64;
    const float gain = d.gain > 0.f ? d.gain : 2.5f;
    if (!(radius > 0.f) || glm::length(extent) / voxel > 2048.f) return makeError("cavity bake: mesh size or voxel size out of range");

    std::vector<openvdb::Vec3s> points;
    points.reserve(mesh.vertices.size());
    for (const Vertex& v : mesh.vertices) points.emplace_back(v.position.x, v.position.y, v.position.z);
    std::vector<openvdb::Vec3I> tris;
    tris.reserve(mesh.indices.size() / 3);
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        tris.emplace_back(mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]);
    std::vector<openvdb::Vec4I> quads;
    auto xform = openvdb::math::Transform::createLinearTransform(double(voxel));
    // The band covers the whole sampling sphere so every sample reads a real distance.
    const float band = radius / voxel + 2.f;
    openvdb::FloatGrid::Ptr sdf =
        openvdb::tools::meshToSignedDistanceField<openvdb::FloatGrid>(*xform, points, tris, quads, band, band);

    // Sample offsets: uniform in the unit ball, fixed by the seed (deterministic on any platform).
    std::vector<glm::vec3> offsets;
    Rng rng(d.seed);
    while (int(offsets.size()) < samples) {
        glm::vec3 o(rng.uniform(-1.f, 1.f), rng.uniform(-1.f, 1.f), rng.uniform(-1.f, 1.f));
        if (glm::dot(o, o) <= 1.f) offsets.push_back(o * radius);
    }

    Image out(raster.width, raster.height, 1);
    const int threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
        pool.emplace_back([&, t] {
            openvdb::FloatGrid::ConstAccessor acc = sdf->getConstAccessor();
            openvdb::tools::GridSampler<openvdb::FloatGrid::ConstAccessor, openvdb::tools::BoxSampler> sampler(acc, sdf->transform());
            for (int y = t; y < raster.height; y += threads)
                for (int x = 0; x < raster.width; ++x) {
                    size_t i = raster.index(x, y);
                    if (!raster.covered[i]) continue;
                    const glm::vec3 p = raster.position[i];
                    float inside = 0.f;
                    for (const glm::vec3& o : offsets) {
                        glm::vec3 q = p + o;
                        float sd = sampler.wsSample(openvdb::Vec3d(q.x, q.y, q.z));
                        inside += std::clamp(0.5f - sd / (2.f * voxel), 0.f, 1.f);  // smooth occupancy
                    }
                    float f = inside / float(offsets.size());
                    out.at(x, y)[0] = std::clamp(0.5f + (f - 0.5f) * gain, 0.f, 1.f);
                }
        });
    }
    for (auto& th : pool) th.join();
    dilate(out, raster.covered, 16);
    return out;
}

}  // namespace scree
