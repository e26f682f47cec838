// [SECTION] index: Surfaces · Level set · Sampling · Bakes
// The only translation unit that includes OpenVDB (its headers take ~12 s to compile here).
#include "bake/Bake.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/MeshToVolume.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "asset/UvRaster.h"
#include "core/FileIO.h"
#include "core/Progress.h"
#include "core/Rng.h"

namespace scree {

// [SECTION] Surfaces
float TriangleSoup::diagonal() const { return glm::length(boundsMax - boundsMin); }

namespace {
void bound(TriangleSoup& s) {
    if (s.points.empty()) return;
    s.boundsMin = s.boundsMax = s.points[0];
    for (const glm::vec3& p : s.points) {
        s.boundsMin = glm::min(s.boundsMin, p);
        s.boundsMax = glm::max(s.boundsMax, p);
    }
}
}  // namespace

TriangleSoup surfaceOf(const TriMesh& m) {
    TriangleSoup s;
    s.points.reserve(m.vertices.size());
    for (const Vertex& v : m.vertices) s.points.push_back(v.position);
    for (size_t i = 0; i + 2 < m.indices.size(); i += 3) s.triangles.emplace_back(m.indices[i], m.indices[i + 1], m.indices[i + 2]);
    bound(s);
    return s;
}

TriangleSoup surfaceOf(const PolyMesh& m) {
    TriangleSoup s;
    s.points = m.positions;
    size_t off = 0;
    for (int n : m.faceSizes) {
        for (int k = 1; k + 1 < n; ++k)
            s.triangles.emplace_back(m.faceIndices[off], m.faceIndices[off + size_t(k)], m.faceIndices[off + size_t(k) + 1]);
        off += size_t(n);
    }
    bound(s);
    return s;
}

// [SECTION] Level set
struct SurfaceField::Impl {
    openvdb::FloatGrid::Ptr grid;
    float voxel = 0.f, diagonal = 0.f;
    float interiorBand = 0.f;  // mesh units: how deep inside distances are true (beyond, -band)
};

float SurfaceField::voxelSize() const { return impl ? impl->voxel : 0.f; }
float SurfaceField::diagonal() const { return impl ? impl->diagonal : 0.f; }
size_t SurfaceField::activeVoxels() const { return impl ? size_t(impl->grid->activeVoxelCount()) : 0; }

Result<SurfaceField> buildSurfaceField(const TriangleSoup& s, const LevelSetDesc& d) {
    if (s.triangles.empty()) return makeError("bake: the surface has no triangles");
    if (d.voxels < 16 || d.voxels > 4096) return makeError("bake: level set resolution " + std::to_string(d.voxels) + " is outside [16, 4096]");
    const glm::vec3 extent = s.boundsMax - s.boundsMin;
    const float longest = std::max({extent.x, extent.y, extent.z});
    if (!(longest > 0.f) || !std::isfinite(longest)) return makeError("bake: the surface is flat or not finite");
    openvdb::initialize();
    const float voxel = longest / float(d.voxels);
    std::vector<openvdb::Vec3s> points;
    points.reserve(s.points.size());
    for (const glm::vec3& p : s.points) points.emplace_back(p.x, p.y, p.z);
    std::vector<openvdb::Vec3I> tris;
    tris.reserve(s.triangles.size());
    for (const glm::uvec3& t : s.triangles) {
        if (t.x >= s.points.size() || t.y >= s.points.size() || t.z >= s.points.size()) return makeError("bake: triangle index out of range");
        tris.emplace_back(t.x, t.y, t.z);
    }
    std::vector<openvdb::Vec4I> quads;
    auto xform = openvdb::math::Transform::createLinearTransform(double(voxel));
    reportProgress(0.f);
    SurfaceField f;
    auto impl = std::make_shared<SurfaceField::Impl>();
    impl->grid = openvdb::tools::meshToSignedDistanceField<openvdb::FloatGrid>(*xform, points, tris, quads, d.exteriorBand, d.interiorBand);
    impl->grid->setName("surface");
    impl->voxel = voxel;
    impl->diagonal = s.diagonal();
    impl->interiorBand = d.interiorBand * voxel;
    if (progressCancelled()) return makeError("bake: cancelled");
    f.impl = impl;
    return f;
}

Status saveSurfaceField(const SurfaceField& f, const std::string& path, const std::string& key) {
    if (!f.impl) return makeError(path + ": no level set to save");
    return writeAtomicWith(path, [&](const std::string& tmp) -> Status {
        try {
            openvdb::FloatGrid::Ptr g = f.impl->grid->deepCopy();
            g->insertMeta("scree_key", openvdb::StringMetadata(key));
            g->insertMeta("scree_diagonal", openvdb::FloatMetadata(f.impl->diagonal));
            g->insertMeta("scree_interior_band", openvdb::FloatMetadata(f.impl->interiorBand));
            openvdb::io::File file(tmp);
            file.write({g});
            file.close();
        } catch (const std::exception& e) {
            return makeError(path + ": cannot write the level set (" + std::string(e.what()) + ")");
        }
        return okStatus();
    });
}

Result<SurfaceField> loadSurfaceField(const std::string& path, const std::string& key) {
    openvdb::initialize();
    try {
        openvdb::io::File file(path);
        file.open();
        openvdb::GridBase::Ptr base = file.readGrid("surface");
        file.close();
        openvdb::FloatGrid::Ptr g = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
        if (!g) return makeError(path + ": not a float level set");
        openvdb::StringMetadata::Ptr k = g->getMetadata<openvdb::StringMetadata>("scree_key");
        openvdb::FloatMetadata::Ptr diag = g->getMetadata<openvdb::FloatMetadata>("scree_diagonal");
        openvdb::FloatMetadata::Ptr band = g->getMetadata<openvdb::FloatMetadata>("scree_interior_band");
        if (!k || k->value() != key) return makeError(path + ": made from other inputs (stale)");
        if (!diag || !band || !g->hasUniformVoxels()) return makeError(path + ": missing its size");
        auto impl = std::make_shared<SurfaceField::Impl>();
        impl->voxel = float(g->voxelSize()[0]);
        impl->diagonal = diag->value();
        impl->interiorBand = band->value();
        g->removeMeta("scree_key");
        g->removeMeta("scree_diagonal");
        g->removeMeta("scree_interior_band");
        impl->grid = g;
        SurfaceField f;
        f.impl = impl;
        return f;
    } catch (const std::exception& e) {
        std::string what = e.what();
        for (char& c : what)
            if (c == '\n' || c == '\r') c = ' ';
        return makeError(path + ": cannot read the level set (" + what.substr(0, 160) + ")");
    }
}

// [SECTION] Sampling
namespace {
using Sampler = openvdb::tools::GridSampler<openvdb::FloatGrid::ConstAccessor, openvdb::tools::BoxSampler>;

struct Probe {
    openvdb::FloatGrid::ConstAccessor acc;
    Sampler sampler;
    float voxel;
    explicit Probe(const SurfaceField::Impl& f) : acc(f.grid->getConstAccessor()), sampler(acc, f.grid->transform()), voxel(f.voxel) {}
    float phi(const glm::vec3& p) { return sampler.wsSample(openvdb::Vec3d(p.x, p.y, p.z)); }
    glm::vec3 gradient(const glm::vec3& p, float h) {
        glm::vec3 g(phi(p + glm::vec3(h, 0, 0)) - phi(p - glm::vec3(h, 0, 0)), phi(p + glm::vec3(0, h, 0)) - phi(p - glm::vec3(0, h, 0)),
                    phi(p + glm::vec3(0, 0, h)) - phi(p - glm::vec3(0, 0, h)));
        float l = glm::length(g);
        return l > 1e-12f ? g / l : glm::vec3(0.f);
    }
    // The high surface along the low normal: the zero crossing nearest to p within +-cage
    // (bisected), else the closest point by Newton steps. False when neither lands on it.
    bool project(const glm::vec3& p, const glm::vec3& n, float cage, glm::vec3& hit) {
        const float step = 0.5f * voxel;
        const int steps = std::max(1, int(cage / step));
        float f0 = phi(p);
        if (f0 == 0.f) {
            hit = p;
            return true;
        }
        for (int i = 1; i <= steps; ++i)
            for (float s : {1.f, -1.f}) {
                const float t0 = s * float(i - 1) * step, t1 = s * float(i) * step;
                const float a = phi(p + t0 * n), b = phi(p + t1 * n);
                if ((a <= 0.f) == (b <= 0.f)) continue;
                float lo = t0, hi = t1, flo = a;
                for (int k = 0; k < 20; ++k) {
                    float mid = 0.5f * (lo + hi), fm = phi(p + mid * n);
                    if ((fm <= 0.f) == (flo <= 0.f)) {
                        lo = mid;
                        flo = fm;
                    } else {
                        hi = mid;
                    }
                }
                hit = p + 0.5f * (lo + hi) * n;
                return true;
            }
        glm::vec3 q = p;
        for (int k = 0; k < 6; ++k) q -= phi(q) * gradient(q, voxel);
        hit = q;
        return std::fabs(phi(q)) < voxel && glm::length(q - p) <= cage;
    }
    // Sphere tracing up to maxDist; true when the ray meets the surface.
    bool occluded(const glm::vec3& o, const glm::vec3& d, float maxDist) {
        float t = 0.f;
        while (t < maxDist) {
            float f = phi(o + t * d);
            if (f < 0.25f * voxel) return true;
            t += std::max(0.9f * f, 0.5f * voxel);
        }
        return false;
    }
};

uint64_t texelSeed(uint32_t seed, size_t texel, uint64_t map) { return splitmix64((uint64_t(seed) << 32) ^ (uint64_t(texel) * 0x9E3779B97F4A7C15ull) ^ map); }
}  // namespace

// [SECTION] Bakes
Result<BakedMaps> bakeMaps(const TriMesh& low, const SurfaceField& high, const BakeDesc& d) {
    if (!high.impl) return makeError("bake: no high-resolution surface");
    if (low.indices.empty()) return makeError("bake: the low mesh has no triangles");
    if (d.width < 8 || d.height < 8 || d.width > 8192 || d.height > 8192) return makeError("bake: map size must be within [8, 8192]");
    if (d.aoRays < 1 || d.aoRays > 4096 || d.cavitySamples < 1 || d.cavitySamples > 4096) return makeError("bake: rays and samples must be within [1, 4096]");
    const SurfaceField::Impl& f = *high.impl;
    const float diag = f.diagonal, voxel = f.voxel;
    const float aoDist = d.aoDistance > 0.f ? d.aoDistance : 0.1f * diag;
    const float radius = d.cavityRadius > 0.f ? d.cavityRadius : 0.08f * diag;
    const float curvRange = d.curvatureRange > 0.f ? d.curvatureRange : 0.05f * diag;
    const float cage = d.cageDistance > 0.f ? d.cageDistance : 0.03f * diag;

    using Clock = std::chrono::steady_clock;
    auto t0 = Clock::now();
    UvRaster r = rasterizeUv(low, d.width, d.height);
    BakedMaps out;
    const size_t n = size_t(d.width) * size_t(d.height);
    // Where each covered texel meets the high surface, and its normal there.
    std::vector<glm::vec3> hitP(n), hitN(n);
    std::vector<uint8_t> hitOk(n, 0);
    Progress* progress = currentProgress();
    std::atomic<size_t> rowsDone{0};
    const int passes = 1 + int(d.cavity) + int(d.ao) + int(d.curvature) + int(d.normal);
    std::atomic<bool> cancelled{false};
    auto rows = [&](auto&& body) {
        tbb::parallel_for(tbb::blocked_range<int>(0, d.height, 1), [&](const tbb::blocked_range<int>& range) {
            ProgressScope scope(progress);  // the worker threads report into the job's progress too
            Probe probe(f);
            for (int y = range.begin(); y != range.end(); ++y) {
                if (cancelled.load(std::memory_order_relaxed) || progressCancelled()) {
                    cancelled = true;
                    return;
                }
                for (int x = 0; x < d.width; ++x) {
                    size_t i = r.index(x, y);
                    if (r.covered[i]) body(probe, i);
                }
                reportProgress(float(++rowsDone) / float(passes * d.height));
            }
        });
    };
    rows([&](Probe& p, size_t i) {
        glm::vec3 h;
        if (p.project(r.position[i], r.normal[i], cage, h)) {
            hitP[i] = h;
            glm::vec3 g = p.gradient(h, voxel);
            hitN[i] = glm::dot(g, g) > 0.f ? g : r.normal[i];
            hitOk[i] = 1;
        } else {
            hitP[i] = r.position[i];
            hitN[i] = r.normal[i];
        }
    });
    for (size_t i = 0; i < n; ++i) {
        out.texels += r.covered[i];
        out.misses += r.covered[i] && !hitOk[i];
    }
    auto done = [&](int slot, Clock::time_point start) { out.seconds[slot] = std::chrono::duration<double>(Clock::now() - start).count(); };

    if (d.cavity) {
        auto start = Clock::now();
        std::vector<glm::vec3> offsets;
        Rng rng(d.seed);
        while (int(offsets.size()) < d.cavitySamples) {
            glm::vec3 o(rng.uniform(-1.f, 1.f), rng.uniform(-1.f, 1.f), rng.uniform(-1.f, 1.f));
            if (glm::dot(o, o) <= 1.f) offsets.push_back(o * radius);
        }
        out.cavity = Image(d.width, d.height, 1);
        // The occupancy's smoothing width: a sixth of the radius, within the band where the
        // level set's distances are true (beyond it, inside reads as -band).
        const float soft = std::clamp(radius / 6.f, voxel, 0.9f * f.interiorBand);
        rows([&](Probe& p, size_t i) {
            float inside = 0.f;
            for (const glm::vec3& o : offsets) inside += std::clamp(0.5f - p.phi(hitP[i] + o) / (2.f * soft), 0.f, 1.f);
            float fr = inside / float(offsets.size());
            out.cavity.pixels[i] = std::clamp(0.5f + (fr - 0.5f) * d.cavityGain, 0.f, 1.f);
        });
        dilate(out.cavity, r.covered, d.padding);
        done(0, start);
    }
    if (d.ao) {
        auto start = Clock::now();
        out.ao = Image(d.width, d.height, 1);
        rows([&](Probe& p, size_t i) {
            const glm::vec3 nn = hitN[i];
            const glm::vec3 ref = std::fabs(nn.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            const glm::vec3 tu = glm::normalize(glm::cross(ref, nn)), tv = glm::cross(nn, tu);
            const glm::vec3 o = hitP[i] + nn * (1.5f * voxel);
            Rng rng(texelSeed(d.seed, i, 1));
            int hits = 0;
            for (int k = 0; k < d.aoRays; ++k) {
                // Cosine-weighted: a uniform disc lifted onto the hemisphere (Malley's method).
                float r1 = rng.uniform(), r2 = rng.uniform();
                float phiA = 6.2831853f * r1, rr = std::sqrt(r2);
                glm::vec3 dir = tu * (rr * std::cos(phiA)) + tv * (rr * std::sin(phiA)) + nn * std::sqrt(std::max(0.f, 1.f - r2));
                hits += p.occluded(o, dir, aoDist);
            }
            out.ao.pixels[i] = 1.f - float(hits) / float(d.aoRays);
        });
        dilate(out.ao, r.covered, d.padding);
        done(1, start);
    }
    if (d.curvature) {
        auto start = Clock::now();
        out.curvature = Image(d.width, d.height, 1);
        const float h = std::min(2.f * voxel, 0.5f * curvRange);
        rows([&](Probe& p, size_t i) {
            const glm::vec3 q = hitP[i];
            const float c = p.phi(q);
            float lap = 0.f;
            for (int a = 0; a < 3; ++a) {
                glm::vec3 e(0.f);
                e[a] = h;
                lap += p.phi(q + e) + p.phi(q - e) - 2.f * c;
            }
            const float meanCurvature = 0.5f * lap / (h * h);  // 1/R on a sphere of radius R
            out.curvature.pixels[i] = std::clamp(0.5f + 0.5f * meanCurvature * curvRange, 0.f, 1.f);
        });
        dilate(out.curvature, r.covered, d.padding);
        done(2, start);
    }
    if (d.normal) {
        auto start = Clock::now();
        out.normal = Image(d.width, d.height, 3);
        for (size_t i = 0; i < n; ++i) {
            out.normal.pixels[3 * i] = 0.5f;
            out.normal.pixels[3 * i + 1] = 0.5f;
            out.normal.pixels[3 * i + 2] = 1.f;
        }
        rows([&](Probe&, size_t i) {
            const glm::vec3 N = r.normal[i];
            glm::vec3 T = glm::vec3(r.tangent[i]);
            T = glm::normalize(T - N * glm::dot(N, T));
            const glm::vec3 B = glm::cross(N, T) * (r.tangent[i].w < 0.f ? -1.f : 1.f);  // as shaders/lighting.glsl
            const glm::vec3 h = hitN[i];
            glm::vec3 t(glm::dot(h, T), glm::dot(h, B), glm::dot(h, N));
            t = glm::dot(t, t) > 0.f ? glm::normalize(t) : glm::vec3(0, 0, 1);
            for (int c = 0; c < 3; ++c) out.normal.pixels[3 * i + size_t(c)] = 0.5f + 0.5f * t[c];
        });
        dilate(out.normal, r.covered, d.padding);
        done(3, start);
    }
    (void)t0;
    if (cancelled) return makeError("bake: cancelled");
    return out;
}

}  // namespace scree
