// The OpenVDB bakes on shapes whose answer is known: a dent gathers cavity, the inside of an L
// is occluded, a mesh baked onto itself has a flat normal map, any thread count gives the same
// bytes; and the bake job's cache: a second run does nothing, a changed input or a corrupt file
// bakes again.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>

#include "asset/MeshImport.h"
#include "asset/ObjImport.h"
#include "asset/Subdivision.h"
#include "asset/UvRaster.h"
#include "bake/Bake.h"
#include "bake/BakeJob.h"

using namespace scree;
namespace fs = std::filesystem;

namespace {
// A latitude-longitude sphere cage (quads, triangles at the poles) with a seam in its UVs;
// `radius(dir)` shapes it.
PolyMesh sphereCage(int nu, int nv, const std::function<float(glm::vec3)>& radius) {
    PolyMesh m;
    auto dir = [&](int i, int j) {
        float lon = 6.2831853f * float(i) / float(nu), lat = 3.14159265f * float(j) / float(nv);
        return glm::vec3(std::sin(lat) * std::cos(lon), std::cos(lat), std::sin(lat) * std::sin(lon));
    };
    m.positions.push_back(radius({0, 1, 0}) * glm::vec3(0, 1, 0));
    for (int j = 1; j < nv; ++j)
        for (int i = 0; i < nu; ++i) m.positions.push_back(radius(dir(i, j)) * dir(i, j));
    m.positions.push_back(radius({0, -1, 0}) * glm::vec3(0, -1, 0));
    const int south = int(m.positions.size()) - 1;
    auto vid = [&](int i, int j) { return j == 0 ? 0 : j == nv ? south : 1 + (j - 1) * nu + (i % nu); };
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i) m.uvs.emplace_back(float(i) / float(nu), 1.f - float(j) / float(nv));
    auto uid = [&](int i, int j) { return j * (nu + 1) + i; };
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            // Counter-clockwise from outside: along the longitude first, then down towards the south.
            int c[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
            std::vector<int> v, t;
            for (auto& k : c) {
                int id = vid(k[0], k[1]);
                if (std::find(v.begin(), v.end(), id) != v.end()) continue;
                v.push_back(id);
                t.push_back(uid(k[0], k[1]));
            }
            m.faceSizes.push_back(int(v.size()));
            m.faceIndices.insert(m.faceIndices.end(), v.begin(), v.end());
            m.faceUvIndices.insert(m.faceUvIndices.end(), t.begin(), t.end());
        }
    return m;
}

// Flat-shaded triangles of a prepared cage (fans of its convex faces), tangents from the UVs.
TriMesh flatMesh(const PolyMesh& c) {
    TriMesh t;
    size_t off = 0;
    for (int n : c.faceSizes) {
        for (int k = 1; k + 1 < n; ++k) {
            const size_t idx[3] = {off, off + size_t(k), off + size_t(k) + 1};
            glm::vec3 p[3];
            glm::vec2 uv[3];
            for (int j = 0; j < 3; ++j) {
                p[j] = c.positions[size_t(c.faceIndices[idx[j]])];
                uv[j] = c.uvs[size_t(c.faceUvIndices[idx[j]])];
            }
            const glm::vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
            const glm::vec3 nrm = glm::normalize(glm::cross(e1, e2));
            const glm::vec2 d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
            const float det = d1.x * d2.y - d2.x * d1.y;
            glm::vec3 tan = glm::normalize((e1 * d2.y - e2 * d1.y) / det);
            glm::vec3 bit = (e2 * d1.x - e1 * d2.x) / det;
            const float w = glm::dot(glm::cross(nrm, tan), bit) < 0.f ? -1.f : 1.f;
            for (int j = 0; j < 3; ++j) {
                t.indices.push_back(uint32_t(t.vertices.size()));
                t.vertices.push_back({p[j], nrm, glm::vec4(tan, w), uv[j]});
            }
        }
        off += size_t(n);
    }
    t.computeBounds();
    return t;
}

const glm::vec3 kDent = glm::normalize(glm::vec3(1, 0.3f, 0.2f));
float dented(glm::vec3 d) {
    float c = glm::dot(d, kDent);
    return c > 0.9f ? 1.f - 0.35f * (c - 0.9f) / 0.1f : 1.f;
}

BakeDesc small(bool cavity, bool ao, bool curvature, bool normal) {
    BakeDesc d;
    d.width = d.height = 96;
    d.cavity = cavity;
    d.ao = ao;
    d.curvature = curvature;
    d.normal = normal;
    d.aoRays = 48;
    d.cavitySamples = 48;
    d.padding = 4;
    return d;
}

struct Baked {
    TriMesh low;
    UvRaster raster;
    BakedMaps maps;
};
Baked bake(const PolyMesh& cage, const BakeDesc& d, int level = 2, int voxels = 128) {
    Baked b;
    Result<TriMesh> low = subdivide(cage, {.level = level}, "test");
    EXPECT_TRUE(low) << low.error();
    b.low = std::move(*low);
    b.low.computeBounds();
    Result<SurfaceField> f = buildSurfaceField(surfaceOf(b.low), {.voxels = voxels});
    EXPECT_TRUE(f) << f.error();
    Result<BakedMaps> m = bakeMaps(b.low, *f, d);
    EXPECT_TRUE(m) << m.error();
    b.maps = std::move(*m);
    b.raster = rasterizeUv(b.low, d.width, d.height);
    return b;
}

// The mean of `img` over covered texels whose position passes `where`.
float meanWhere(const Baked& b, const Image& img, const std::function<bool(glm::vec3, glm::vec3)>& where, size_t* count = nullptr) {
    double sum = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < b.raster.covered.size(); ++i)
        if (b.raster.covered[i] && where(b.raster.position[i], b.raster.normal[i])) {
            sum += img.pixels[i * size_t(img.channels)];
            ++n;
        }
    if (count) *count = n;
    return n ? float(sum / double(n)) : -1.f;
}
}  // namespace

TEST(Bake, CavityIsHighInADentAndLowOnTheConvexPart) {
    Baked b = bake(sphereCage(32, 16, dented), small(true, false, true, false));
    size_t inDent = 0, convex = 0;
    float dent = meanWhere(b, b.maps.cavity, [](glm::vec3 p, glm::vec3) { return glm::dot(glm::normalize(p), kDent) > 0.97f; }, &inDent);
    float away = meanWhere(b, b.maps.cavity, [](glm::vec3 p, glm::vec3) { return glm::dot(glm::normalize(p), kDent) < 0.3f; }, &convex);
    ASSERT_GT(inDent, 10u);
    ASSERT_GT(convex, 100u);
    EXPECT_GT(dent, 0.6f) << "the dent is a crevice: above the flat 0.5";
    EXPECT_LT(away, 0.5f) << "a sphere's convex side is below the flat 0.5";
    EXPECT_GT(dent - away, 0.2f);
    // Curvature agrees: the dent's floor is concave (below 0.5), the rest convex (above).
    float dentCurv = meanWhere(b, b.maps.curvature, [](glm::vec3 p, glm::vec3) { return glm::dot(glm::normalize(p), kDent) > 0.985f; });
    float awayCurv = meanWhere(b, b.maps.curvature, [](glm::vec3 p, glm::vec3) { return glm::dot(glm::normalize(p), kDent) < 0.3f; });
    EXPECT_LT(dentCurv, awayCurv);
    EXPECT_GT(awayCurv, 0.5f);
}

TEST(Bake, AoIsDarkerInTheInnerEdgeOfAnLThanOnItsOpenFaces) {
    // An L-shaped prism: the L in XY (arms 3 long, 1 thick), 1 deep in Z; cage faces have no UVs
    // (generated), the concave L caps are triangulated.
    Result<PolyMesh> cage = parseObj(
        "v 0 0 0\nv 3 0 0\nv 3 1 0\nv 1 1 0\nv 1 3 0\nv 0 3 0\n"
        "v 0 0 1\nv 3 0 1\nv 3 1 1\nv 1 1 1\nv 1 3 1\nv 0 3 1\n"
        "f 6 5 4 3 2 1\nf 7 8 9 10 11 12\n"
        "f 1 2 8 7\nf 2 3 9 8\nf 3 4 10 9\nf 4 5 11 10\nf 5 6 12 11\nf 6 1 7 12\n",
        "L.obj");
    ASSERT_TRUE(cage) << cage.error();
    ImportReport rep;
    ASSERT_TRUE(prepareCage(*cage, {}, rep, "L.obj"));
    // Flat-shaded, as cut: Catmull-Clark would round the inner corner away.
    BakeDesc d = small(false, true, false, false);
    d.width = d.height = 128;
    d.aoDistance = 1.5f;
    Baked b;
    b.low = flatMesh(*cage);
    Result<SurfaceField> f = buildSurfaceField(surfaceOf(b.low), {.voxels = 128});
    ASSERT_TRUE(f) << f.error();
    Result<BakedMaps> m = bakeMaps(b.low, *f, d);
    ASSERT_TRUE(m) << m.error();
    b.maps = std::move(*m);
    b.raster = rasterizeUv(b.low, d.width, d.height);
    // The inner faces (x = 1 facing +X, y = 1 facing +Y) within 0.3 of the edge they meet at, and
    // the open outer faces (facing -X or -Y), all away from the caps.
    size_t inner = 0, open = 0;
    float aoInner = meanWhere(b, b.maps.ao, [](glm::vec3 p, glm::vec3 n) {
        return ((n.x > 0.9f && p.x < 1.01f && p.y < 1.3f) || (n.y > 0.9f && p.y < 1.01f && p.x < 1.3f)) && p.z > 0.3f && p.z < 0.7f; }, &inner);
    float aoOpen = meanWhere(b, b.maps.ao, [](glm::vec3 p, glm::vec3 n) { return (n.x < -0.9f || n.y < -0.9f) && p.z > 0.3f && p.z < 0.7f; }, &open);
    ASSERT_GT(inner, 20u);
    ASSERT_GT(open, 20u);
    EXPECT_LT(aoInner, aoOpen - 0.15f) << "inner " << aoInner << " open " << aoOpen;
    EXPECT_GT(aoOpen, 0.85f);
}

TEST(Bake, ANormalBakeOfAMeshOntoItselfIsFlat) {
    Baked b = bake(sphereCage(24, 12, [](glm::vec3 d) { return 1.f + 0.15f * d.x * d.y; }), small(false, false, false, true), 2, 192);
    double worst = 0.0, sum = 0.0;
    size_t n = 0, over5 = 0;
    for (size_t i = 0; i < b.raster.covered.size(); ++i) {
        if (!b.raster.covered[i]) continue;
        const float* p = &b.maps.normal.pixels[3 * i];
        glm::vec3 t(2.f * p[0] - 1.f, 2.f * p[1] - 1.f, 2.f * p[2] - 1.f);
        double deg = std::acos(std::clamp(double(glm::normalize(t).z), -1.0, 1.0)) * 57.29578;
        worst = std::max(worst, deg);
        sum += deg;
        over5 += deg > 5.0;
        ++n;
    }
    ASSERT_GT(n, 1000u);
    EXPECT_LT(sum / double(n), 1.5) << "mean deviation from (0, 0, 1) in degrees";
    EXPECT_LT(double(over5) / double(n), 0.01) << "texels more than 5 degrees off; worst " << worst;
    EXPECT_EQ(b.maps.misses, 0u);
}

TEST(Bake, AnyThreadCountGivesTheSameBytes) {
    PolyMesh cage = sphereCage(24, 12, dented);
    BakeDesc d = small(true, true, true, true);
    d.width = d.height = 64;
    Baked one, many;
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
        one = bake(cage, d);
    }
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 4);
        many = bake(cage, d);
    }
    EXPECT_EQ(one.maps.cavity.pixels, many.maps.cavity.pixels);
    EXPECT_EQ(one.maps.ao.pixels, many.maps.ao.pixels);
    EXPECT_EQ(one.maps.curvature.pixels, many.maps.curvature.pixels);
    EXPECT_EQ(one.maps.normal.pixels, many.maps.normal.pixels);
}

TEST(BakeJob, TheCacheSkipsAnUnchangedBakeAndRebuildsACorruptOne) {
    const fs::path dir = fs::temp_directory_path() / ("scree_bakejob_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path mesh = dir / "rock.obj";
    fs::copy_file(std::string(SCREE_CONTENT_DIR) + "/meshes/rock.obj", mesh);
    AssetBakeRequest q;
    q.mesh = mesh.string();
    q.level = 1;
    q.highLevel = 2;
    q.levelSet.voxels = 64;
    q.bake = small(true, false, false, true);
    q.outDir = (dir / "out").string();
    q.stem = "rock";
    Result<AssetBakeResult> first = runAssetBake(q);
    ASSERT_TRUE(first) << first.error();
    EXPECT_FALSE(first->upToDate);
    EXPECT_TRUE(fs::exists(dir / "out" / "rock_cavity.png"));
    EXPECT_TRUE(fs::exists(dir / "out" / "rock_high.vdb"));

    Result<AssetBakeResult> second = runAssetBake(q);
    ASSERT_TRUE(second) << second.error();
    EXPECT_TRUE(second->upToDate);

    // A map damaged on disk: baked again, with the level set reused (it is intact).
    { std::ofstream(dir / "out" / "rock_cavity.png", std::ios::binary | std::ios::trunc) << "garbage"; }
    Result<AssetBakeResult> third = runAssetBake(q);
    ASSERT_TRUE(third) << third.error();
    EXPECT_FALSE(third->upToDate);
    EXPECT_TRUE(third->levelSetReused);
    Result<Image> cav = loadImage((dir / "out" / "rock_cavity.png").string());
    ASSERT_TRUE(cav) << cav.error();
    EXPECT_EQ(cav->width, 96);

    // A corrupt level set: rebuilt, not read.
    {
        std::fstream f(dir / "out" / "rock_high.vdb", std::ios::binary | std::ios::in | std::ios::out);
        f.seekp(200);
        f << "corrupt corrupt corrupt";
    }
    q.bake.seed = 2;  // and a changed setting: not up to date
    Result<AssetBakeResult> fourth = runAssetBake(q);
    ASSERT_TRUE(fourth) << fourth.error();
    EXPECT_FALSE(fourth->upToDate);
    EXPECT_FALSE(fourth->levelSetReused);

    // The same .vdb read with another surface's key is refused as stale.
    Result<SurfaceField> stale = loadSurfaceField((dir / "out" / "rock_high.vdb").string(), "not-the-key");
    ASSERT_FALSE(stale);
    EXPECT_NE(stale.error().find("stale"), std::string::npos) << stale.error();
    fs::remove_all(dir);
}
