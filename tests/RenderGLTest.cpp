// GL tests: headless EGL renders on llvmpipe (or whatever EGL gives), pixels read back from the
// GPU. The deposit masks are checked through the renderer's debug views (R = Mask), the base
// normals through the normal view, and the final look against a golden image.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "GlTest.h"
#include "GoldenImage.h"
#include "render/GlContext.h"
#include "render/Renderer.h"
#include "render/ShaderLibrary.h"
#include "scene/Scene.h"

using namespace scree;
namespace fs = std::filesystem;

using namespace scree::test;

namespace {
const std::string kDefault = kDefaultScene;

struct Views {
    Image masks, normals, shaded;
};

Views renderViews(const Scene& scene, const std::string& camera, int size = 128) {
    Uploaded u = prepare(scene);
    const Camera* cam = u.scene().findCamera(camera);
    // The mask formula alone: shelter (tested on its own) would take deposit from overhangs.
    RenderOptions o{.width = size, .height = size, .samples = 1, .shelter = false};
    Views v;
    o.view = DebugView::Masks;
    v.masks = *u.render(*cam, o);
    o.view = DebugView::BaseNormal;
    v.normals = *u.render(*cam, o);
    o.view = DebugView::Shaded;
    v.shaded = *u.render(*cam, o);
    return v;
}

// Rock pixels are where the debug views wrote alpha 1 (the clear colour has alpha 0).
bool isRock(const Image& img, int x, int y) { return isGeometry(img, x, y); }
float worldUp(const Image& normals, int x, int y) { return normals.at(x, y)[1] * 2.f - 1.f; }

struct Counts {
    int rock = 0, up = 0, upCovered = 0, down = 0, downCovered = 0, anyDeposit = 0;
};
Counts count(const Views& v, float coveredAbove) {
    Counts c;
    for (int y = 0; y < v.masks.height; ++y)
        for (int x = 0; x < v.masks.width; ++x) {
            if (!isRock(v.masks, x, y)) continue;
            c.rock++;
            float mask = v.masks.at(x, y)[0];
            float ny = worldUp(v.normals, x, y);
            if (mask > 0.f) c.anyDeposit++;
            if (ny > 0.5f) {
                c.up++;
                c.upCovered += mask >= coveredAbove;
            }
            if (ny < -0.05f) {
                c.down++;
                c.downCovered += mask > 0.f;
            }
        }
    return c;
}
Uploaded uploadDefault() {
    Result<Scene> s = loadScene(kDefault);
    EXPECT_TRUE(s) << s.error();
    return prepare(*s);
}
}  // namespace

TEST_F(GL, ContextIsOpenGL45Core) {
    EXPECT_FALSE(mCtx->renderer().empty());
    // What the driver reports (GL_MAJOR_VERSION, GL_MINOR_VERSION, GL_CONTEXT_PROFILE_MASK).
    EXPECT_GE(mCtx->majorVersion() * 10 + mCtx->minorVersion(), 45) << mCtx->version();
    EXPECT_TRUE(mCtx->coreProfile()) << mCtx->version();
}

TEST_F(GL, CoverageZeroGivesNoDepositPixel) {
    Scene s = singleRock({0, 0, 0}, 0.f, 50.f);
    Views v = renderViews(s, "above");
    Counts c = count(v, 1.f);
    ASSERT_GT(c.rock, 2000);  // the rock fills a good part of the frame
    EXPECT_EQ(c.anyDeposit, 0);
}

TEST_F(GL, CoverageOneWithSteepTransitionCoversEveryUpwardPixel) {
    Scene s = singleRock({0, 0, 0}, 1.f, 50.f);
    Views v = renderViews(s, "above");
    Counts c = count(v, 1.f);
    ASSERT_GT(c.up, 500);
    EXPECT_EQ(c.upCovered, c.up);
    // Every pixel with a non-negative facing is covered too, not only the steep-up ones.
    int notCovered = 0;
    for (int y = 0; y < v.masks.height; ++y)
        for (int x = 0; x < v.masks.width; ++x)
            if (isRock(v.masks, x, y) && worldUp(v.normals, x, y) >= 0.01f && v.masks.at(x, y)[0] < 1.f) ++notCovered;
    EXPECT_EQ(notCovered, 0);
}

TEST_F(GL, CoverageChangesTheShadedImage) {
    Views none = renderViews(singleRock({0, 0, 0}, 0.f, 50.f), "above");
    Views full = renderViews(singleRock({0, 0, 0}, 1.f, 50.f), "above");
    // Mean linear brightness over the rock's pixels only (the sky would dilute the difference).
    auto rockMean = [](const Views& v) {
        double sum = 0;
        int n = 0;
        for (int y = 0; y < v.masks.height; ++y)
            for (int x = 0; x < v.masks.width; ++x)
                if (isRock(v.masks, x, y)) {
                    const float* p = v.shaded.at(x, y);
                    sum += p[0] + p[1] + p[2];
                    ++n;
                }
        return n ? sum / n : 0.0;
    };
    double a = rockMean(none), b = rockMean(full);
    EXPECT_GT(b, a * 2.0) << "snow-covered rock must be much brighter than bare rock";
}

TEST_F(GL, UpsideDownRockKeepsDepositOnItsWorldUpSide) {
    for (glm::vec3 rot : {glm::vec3(0, 0, 0), glm::vec3(180, 0, 0), glm::vec3(0, 0, 90)}) {
        SCOPED_TRACE("rotation " + std::to_string(rot.x) + "," + std::to_string(rot.z));
        Scene s = singleRock(rot, 0.5f, 4.f);
        Views above = renderViews(s, "above");
        Views below = renderViews(s, "below");
        Counts a = count(above, 0.75f), b = count(below, 0.75f);
        ASSERT_GT(a.up, 300);
        ASSERT_GT(b.down, 300);
        // Upward surfaces are covered (their facing is >= 0.5, the cavity term keeps >= 0.4 of it).
        EXPECT_GE(a.upCovered, int(0.97 * a.up)) << a.upCovered << " of " << a.up;
        // Surfaces facing down carry none at all, seen from above or below.
        EXPECT_EQ(a.downCovered, 0);
        EXPECT_EQ(b.downCovered, 0);
        // The FAQ's smoothstep profile: the same orientation rule, a softer slope falloff.
        s.instances[0].deposit.set("profile", 1.f);
        Views aboveS = renderViews(s, "above"), belowS = renderViews(s, "below");
        Counts as = count(aboveS, 0.5f);
        EXPECT_GE(as.upCovered, int(0.9 * as.up)) << as.upCovered << " of " << as.up;
        // Its falloff reaches a little past the horizon (|n - dir| < 1.5: about 97 degrees),
        // nothing beyond.
        for (const Views* v : {&aboveS, &belowS}) {
            int under = 0;
            for (int y = 0; y < v->masks.height; ++y)
                for (int x = 0; x < v->masks.width; ++x)
                    under += isRock(v->masks, x, y) && worldUp(v->normals, x, y) < -0.15f && v->masks.at(x, y)[0] > 0.f;
            EXPECT_EQ(under, 0);
        }
        double diff = 0;  // and it is a different mask (over the pixels in the slope band: the faceted
                          // boulder has fewer of them than a rounded stone, ~30 mask units)
        for (size_t i = 0; i < above.masks.pixels.size(); i += 4) diff += std::fabs(above.masks.pixels[i] - aboveS.masks.pixels[i]);
        EXPECT_GT(diff, 20.0);
    }
}

TEST_F(GL, RenderIsDeterministic) {
    Uploaded u = uploadDefault();
    RenderOptions o{.width = 96, .height = 64};
    Image x = *u.render(*u.scene().findCamera(""), o);
    Image y = *u.render(*u.scene().findCamera(""), o);
    EXPECT_EQ(x.pixels, y.pixels);
}

namespace {
// A quick level: a small hilly terrain without erosion and one layer of `count` rocks.
Scene scatteredScene(int count, float scaleMax = 0.6f) {
    Result<Scene> s = loadScene(kDefault);
    EXPECT_TRUE(s) << s.error();
    Scene scene = *s;
    scene.timeline = {};  // still: the tests set what they look at
    scene.terrain.resolution = 129;
    scene.terrain.erosion = {};
    scene.instances.clear();
    ScatterLayer L;
    L.name = "rocks";
    L.seed = 4;
    L.count = count;
    L.spacing = 0.45f;
    L.scale = {0.2f, scaleMax};
    L.rotation = RotationMode::Random;
    L.avoidOverlap = false;
    scene.layers = {L};
    scene.cameras = {Camera{"view", {-30.f, 12.f, 30.f}, {0.f, 0.f, 0.f}, 50.f}};
    return scene;
}

}  // namespace

TEST_F(GL, DrawCallsStayConstantAsInstancesGrow) {
    int draws = -1;
    for (int n : {1000, 10000, 40000}) {
        SCOPED_TRACE("instances " + std::to_string(n));
        Scene s = scatteredScene(n);
        // One hand-placed rock right in front of the low camera below: LOD 0 is always in use.
        Heightfield field = Heightfield::generate(s.terrain);
        Instance near;
        near.id = 1;
        near.position = {-20.f, field.height(-20.f, 20.f) + 0.5f, 20.f};
        near.scale = glm::vec3(0.5f);
        s.instances = {near};
        Uploaded p = prepare(s);
        ASSERT_EQ(p.world->scatter().instances.size(), size_t(n));
        // Low over the ground; lodScale 10: LOD 0 reaches ten times further, so that a small
        // frame uses every LOD.
        Camera low{"low", {-25.f, p.world->terrain()->height(-25.f, 25.f) + 2.f, 25.f}, {0.f, 0.f, 0.f}, 50.f};
        RenderOptions meshes{.width = 96, .height = 96, .samples = 1, .lodScale = 10.f};
        meshes.impostors = false;  // the mesh LODs; impostors below
        ASSERT_TRUE(p.render(low, meshes));
        const FrameStats& st = p.renderer->lastStats();
        int used = 0;
        for (size_t lod : st.lodInstances) used += lod > 0;
        EXPECT_GE(used, 3) << "LODs in use";
        EXPECT_GT(st.culled, 0u);
        // In view (drawn, or behind the terrain from this low camera: the GPU cull's pyramid).
        EXPECT_GT(st.instances + st.occluded, size_t(n) / 10);
        EXPECT_LE(st.drawCalls, 2 * (kTerrainLodCount + kMaxRockLods));
        if (draws < 0) draws = st.drawCalls;
        EXPECT_EQ(st.drawCalls, draws);
        // With impostors (the far rocks): one more draw per asset at most.
        ASSERT_TRUE(p.render(low, {.width = 96, .height = 96, .samples = 1, .lodScale = 10.f}));
        EXPECT_GT(p.renderer->lastStats().impostorInstances, size_t(n) / 20);
        EXPECT_LE(p.renderer->lastStats().drawCalls, 2 * (kTerrainLodCount + kMaxRockLods + 1));
    }
}

TEST_F(GL, FrustumCullingNeverRemovesAVisibleRock) {
    Uploaded p = prepare(scatteredScene(400, 1.2f));
    const Camera& cam = p.scene().cameras[0];
    // Finest LOD everywhere, so only culling differs between the two renders.
    RenderOptions o{.width = 96, .height = 96, .samples = 1, .lodScale = 1e6f};
    Image culled = *p.render(cam, o);
    size_t drawn = p.renderer->lastStats().instances;
    EXPECT_GT(p.renderer->lastStats().culled, 0u);
    o.cull = false;
    Image all = *p.render(cam, o);
    EXPECT_EQ(p.renderer->lastStats().instances, 400u);
    EXPECT_LT(drawn, 400u);
    EXPECT_EQ(culled.pixels, all.pixels);
    // Looking away from the terrain: nothing drawn.
    Camera away{"away", {0.f, 50.f, 0.f}, {0.f, 100.f, 1.f}, 40.f};
    ASSERT_TRUE(p.render(away, {.width = 32, .height = 32, .samples = 1}));
    EXPECT_EQ(p.renderer->lastStats().instances, 0u);
    EXPECT_EQ(p.renderer->lastStats().terrainChunks, 0u);
}

TEST_F(GL, LodFollowsProjectedError) {
    Scene s = scatteredScene(10);
    s.layers.clear();
    for (float z : {1.f, -60.f}) {  // one rock near the camera, one far away
        Instance i;
        i.id = uint32_t(s.instances.size() + 1);
        i.position = {0.f, 0.f, z};
        s.instances.push_back(i);
    }
    s.hasTerrain = false;
    Uploaded p = prepare(s);
    Camera cam{"c", {0.f, 1.f, 4.f}, {0.f, 0.f, -10.f}, 50.f};
    RenderOptions meshes{.width = 256, .height = 256, .samples = 1};
    meshes.impostors = false;
    ASSERT_TRUE(p.render(cam, meshes));
    const FrameStats& st = p.renderer->lastStats();
    // Impostors off: the near rock (about 200 px across) at a subdivision level, the far one (a
    // few pixels) at one of the simplified levels; a budget 100 times smaller takes the near one
    // to the finest. With impostors, the far one is an impostor and the near one the same mesh.
    int nearLod = -1, farLod = -1;
    for (int l = 0; l < kMaxRockLods; ++l)
        if (st.lodInstances[l]) (nearLod < 0 ? nearLod : farLod) = l;
    EXPECT_GE(nearLod, 0);
    EXPECT_LT(nearLod, p.world->rock().subdivisionLods - 1);
    EXPECT_GE(farLod, p.world->rock().subdivisionLods);
    EXPECT_EQ(st.instances, 2u);
    const int nearMeshLod = nearLod;
    ASSERT_TRUE(p.render(cam, {.width = 256, .height = 256, .samples = 1}));
    EXPECT_EQ(p.renderer->lastStats().impostorInstances, 1u);
    EXPECT_EQ(p.renderer->lastStats().lodInstances[nearMeshLod], 1u);
    RenderOptions strict{.width = 256, .height = 256, .samples = 1};
    strict.rockErrorPixels = 0.01f;
    ASSERT_TRUE(p.render(cam, strict));
    EXPECT_GE(p.renderer->lastStats().lodInstances[0], 1u);
}

TEST_F(GL, SunShadowDarkensTheGroundBehindARock) {
    Scene s = scatteredScene(10);
    s.layers.clear();
    s.terrain.height = 0.f;  // flat ground at y = 0
    s.terrainDeposit.set("coverage", 0.f);
    Instance rock;
    rock.id = 1;
    rock.position = {0.f, 1.f, 0.f};
    rock.scale = glm::vec3(1.f);
    s.instances = {rock};
    s.sun.direction = glm::normalize(glm::vec3(1.f, 1.f, 0.f));  // sun low in +X: shadow towards -X
    Uploaded p = prepare(s);
    Camera top{"top", {0.f, 14.f, 0.01f}, {0.f, 0.f, 0.f}, 40.f};
    RenderOptions o{.width = 128, .height = 128, .samples = 1};
    Image lit = *p.render(top, (o.shadows = false, o));
    o.shadows = true;
    Image shadowed = *p.render(top, o);
    EXPECT_GT(p.renderer->lastStats().shadowDrawCalls, 0);
    // Ground 1.5 m on the -X side (in the shadow) and on the +X side (in the sun) of the rock.
    auto mean = [&](const Image& img, float wx) {
        // 40° fov from 14 m: the frame spans 2 * 14 * tan(20°) = 10.19 m.
        int cx = int((wx / 10.19f + 0.5f) * 128.f), cy = 64;
        double sum = 0;
        for (int y = cy - 3; y <= cy + 3; ++y)
            for (int x = cx - 3; x <= cx + 3; ++x) sum += img.at(x, y)[0] + img.at(x, y)[1] + img.at(x, y)[2];
        return sum;
    };
    EXPECT_LT(mean(shadowed, -1.5f), 0.5 * mean(lit, -1.5f));
    EXPECT_NEAR(mean(shadowed, 2.6f), mean(lit, 2.6f), 0.02 * mean(lit, 2.6f));
}

TEST_F(GL, LargeTerrainRendersInChunks) {
    Scene s = scatteredScene(10);
    s.layers.clear();
    s.terrain.resolution = 1025;
    s.terrain.size = 512.f;
    s.terrain.height = 60.f;
    Uploaded p = prepare(s);
    Camera cam{"c", {-200.f, 80.f, 200.f}, {0.f, 0.f, 0.f}, 50.f};
    Result<Image> img = p.render(cam, {.width = 128, .height = 96, .samples = 1});
    ASSERT_TRUE(img) << img.error();
    const FrameStats& st = p.renderer->lastStats();
    EXPECT_GT(st.terrainChunks, 50u);
    EXPECT_LE(st.terrainChunks, 256u);
    // Coarser LODs far away: fewer triangles than the full 1024² grid (2 M).
    EXPECT_LT(st.triangles, size_t(1024) * 1024);
    // The terrain fills the lower part of the frame.
    int sky = 0;
    for (int x = 0; x < 128; ++x) {
        const float* p = img->at(x, 90);
        sky += std::fabs(p[0] - s.sky.background.x) < 1e-3f && std::fabs(p[1] - s.sky.background.y) < 1e-3f &&
               std::fabs(p[2] - s.sky.background.z) < 1e-3f;
    }
    EXPECT_EQ(sky, 0);
}

TEST_F(GL, ShaderCompileErrorNamesFileAndLine) {
    fs::path dir = fs::temp_directory_path() / ("scree_shaders_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    for (auto& e : fs::directory_iterator(SCREE_SHADER_SOURCE_DIR)) fs::copy_file(e.path(), dir / e.path().filename());
    // Break line 3 of lighting.glsl (an included file) with a syntax error.
    std::ifstream in(dir / "lighting.glsl");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    size_t third = text.find('\n', text.find('\n') + 1) + 1;
    text.insert(third, "this is not glsl;\n");
    std::ofstream(dir / "lighting.glsl") << text;
    auto r = Renderer::create(dir.string());
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().find("lighting.glsl:3:"), std::string::npos) << r.error();
    EXPECT_EQ(r.error().find('\n'), std::string::npos) << r.error();
    fs::remove_all(dir);
}

// Flat ground (y = 0) under a top-down camera 20 m up: the frame spans 2 * 20 * tan(20°) = 14.56 m.
Scene flatGround() {
    Scene s = scatteredScene(10);
    s.layers.clear();
    s.terrain.height = 0.f;
    s.terrain.size = 32.f;
    s.sun.direction = {0.f, 1.f, 0.f};
    s.cameras = {Camera{"top", {0.f, 20.f, 0.01f}, {0.f, 0.f, 0.f}, 40.f}};
    return s;
}
constexpr float kTopSpan = 14.56f;  // metres across the 128 px frame of flatGround()'s camera

TEST_F(GL, ShelterLeavesBareGroundUnderASlabThatFollowsTheDirection) {
    Scene s = flatGround();
    s.terrainDeposit.set("coverage", 0.9f);
    s.terrainDeposit.set("transition", 20.f);
    Instance slab;  // the rock squashed into a slab 2.5 m up
    slab.id = 1;
    slab.position = {0.f, 2.5f, 0.f};
    slab.scale = {1.6f, 0.15f, 1.6f};
    s.instances = {slab};
    Uploaded p = prepare(s);
    const Camera& top = p.scene().cameras[0];
    RenderOptions o{.width = 128, .height = 128, .samples = 1, .view = DebugView::Masks, .shadows = false};
    // Ground pixels without deposit: their count and mean x (in metres, +X right).
    struct Bare { int count = 0; float x = 0.f; };
    auto bare = [&](const Image& m) {
        Bare b;
        for (int y = 0; y < 128; ++y)
            for (int x = 0; x < 128; ++x)
                if (m.at(x, y)[0] < 0.1f) {
                    ++b.count;
                    b.x += ((x + 0.5f) / 128.f - 0.5f) * kTopSpan;
                }
        if (b.count) b.x /= float(b.count);
        return b;
    };
    auto withDirection = [&](glm::vec3 d, bool shelter) {
        p.set("deposit/direction", d);
        o.shelter = shelter;
        Result<Image> img = p.render(top, o);
        EXPECT_TRUE(img) << img.error();
        return bare(*img);
    };
    // Without shelter, deposit everywhere: nothing is bare but a few slab rim pixels that face sideways.
    EXPECT_LE(withDirection({0.6f, 1.f, 0.f}, false).count, 12);
    // Deposit from above, tilted towards +X: the bare patch falls 2.5 * 0.6 = 1.5 m to the -X side
    // of the slab (the rest of it is hidden under the slab).
    Bare east = withDirection({0.6f, 1.f, 0.f}, true);
    EXPECT_EQ(p.renderer->lastStats().shelterMaps, 1);
    EXPECT_EQ(p.renderer->lastStats().shelterRefreshed, 1);
    EXPECT_GT(east.count, 150);
    EXPECT_LT(east.x, -0.8f);
    // Tilted the other way, it moves to the +X side: the map follows the direction.
    Bare west = withDirection({-0.6f, 1.f, 0.f}, true);
    EXPECT_EQ(p.renderer->lastStats().shelterRefreshed, 1);
    EXPECT_GT(west.count, 150);
    EXPECT_GT(west.x, 0.8f);
    EXPECT_NEAR(west.x - east.x, 2.f * 1.5f + 2.f * 0.5f, 1.5f);  // centroids of the visible crescents
    // Straight down, the patch lies under the slab: (almost) nothing visible is bare.
    EXPECT_LT(withDirection({0.f, 1.f, 0.f}, true).count, east.count / 4);
    // Nothing changed: the cached map is reused.
    ASSERT_TRUE(p.render(top, o));
    EXPECT_EQ(p.renderer->lastStats().shelterRefreshed, 0);
    // The edge is soft: mask values strictly between 0 and 1 around the patch.
    p.set("deposit/direction", glm::vec3(0.6f, 1.f, 0.f));
    Image m = *p.render(top, o);
    int soft = 0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 64; ++x) soft += m.at(x, y)[0] > 0.1f && m.at(x, y)[0] < 0.8f;
    EXPECT_GT(soft, 10);  // ~15 pixels of the 128 x 64 half at the patch's rim
}

TEST_F(GL, EveryShaderVariantCompilesAndLinks) {
    auto r = Renderer::create();
    ASSERT_TRUE(r) << r.error();
    std::vector<ShaderVariant> all = allShaderVariants();
    // (mesh per vertex, mesh per pixel, impostor, terrain) x sun shadows x (BasicPhong + 24 deposit forms)
    EXPECT_EQ(all.size(), size_t(4 * 2 * (1 + 2 * 2 * 3 * 2)));
    std::set<std::vector<std::string>> distinct;
    for (const ShaderVariant& v : all) {
        Status st = (*r)->compileVariant(v);
        EXPECT_TRUE(st) << v.name() << (v.terrain ? " (terrain)" : "") << ": " << st.error();
        std::vector<std::string> key = v.defines();
        key.push_back(v.terrain ? "terrain" : "mesh");
        key.push_back(v.model == ShadingModel::BasicPhong ? "phong" : "deposit");
        distinct.insert(key);
    }
    EXPECT_EQ(distinct.size(), all.size());
}

TEST_F(GL, FourPresetsInOneDrawPerLod) {
    Scene s = flatGround();
    s.hasTerrain = false;
    s.deposit.set("coverage", 1.f);
    s.deposit.set("transition", 50.f);
    const char* names[] = {"snow", "moss", "sand", "dust"};
    s.instances.clear();
    for (int i = 0; i < 4; ++i) {
        Instance r;
        r.id = uint32_t(i + 1);
        r.position = {-4.8f + 3.2f * float(i), 0.f, 0.f};
        s.instances.push_back(r);
    }
    // Shelter off: its passes (one per distinct direction, and moss has its own) would add draws.
    RenderOptions o{.width = 128, .height = 128, .samples = 1, .shelter = false, .shadows = false};
    Uploaded same = prepare(s);
    Image allSnow = *same.render(same.scene().cameras[0], o);
    const int snowDraws = same.renderer->lastStats().drawCalls;
    for (int i = 0; i < 4; ++i) s.instances[size_t(i)].deposit.preset = names[i];
    Uploaded mixed = prepare(s);
    Image img = *mixed.render(mixed.scene().cameras[0], o);
    EXPECT_EQ(mixed.renderer->lastStats().drawCalls, snowDraws);
    EXPECT_EQ(mixed.renderer->lastStats().drawCalls, 1);  // one LOD in use: one draw for four presets
    EXPECT_NE(mixed.renderer->lastStats().variant.find("per instance"), std::string::npos);  // UV and triplanar presets
    // Each rock shows its own preset's colour (the mean over its centre).
    auto colour = [&](const Image& im, int i) {
        int cx = int(((-4.8f + 3.2f * float(i)) / kTopSpan + 0.5f) * 128.f);
        glm::dvec3 c(0.0);
        for (int y = 60; y <= 68; ++y)
            for (int x = cx - 4; x <= cx + 4; ++x) c += glm::dvec3(im.at(x, y)[0], im.at(x, y)[1], im.at(x, y)[2]);
        return c / 81.0;
    };
    glm::dvec3 snow = colour(img, 0), moss = colour(img, 1), sand = colour(img, 2), dust = colour(img, 3);
    EXPECT_NEAR(glm::length(snow - colour(allSnow, 0)), 0.0, 1e-3);
    EXPECT_GT(moss.g, 1.3 * moss.b);       // green
    EXPECT_LT(moss.g, 0.5 * snow.g);       // and dark
    EXPECT_GT(sand.r, 1.25 * sand.b);      // warm
    EXPECT_GT(snow.b, 0.95 * snow.r);      // snow is white to bluish
    EXPECT_LT(dust.r, 0.8 * snow.r);       // dust is greyer than snow
    for (int i = 1; i < 4; ++i) EXPECT_GT(glm::length(colour(img, i) - colour(allSnow, i)), 0.05) << names[i];
}

TEST_F(GL, TriplanarDepositRunsOnFromRockToGroundAtOneTexelSize) {
    // A big slab lying on flat ground, fully covered: with world-space mapping its top shows the
    // same deposit texels as the ground around it would; with UV mapping it does not.
    auto render = [&](const char* preset, bool withSlab) {
        Scene s = flatGround();
        s.deposit.preset = preset;
        s.deposit.set("coverage", 1.f);
        s.deposit.set("transition", 50.f);
        s.deposit.set("thickness", 1.f);  // the deposit's own normal everywhere
        s.deposit.set("deposit_tiling", 0.7f);
        s.deposit.set("shelter", 0.f);
        s.deposit.set("texture_rotation", 0.f);
        s.terrainDeposit = {};
        s.instances.clear();
        if (withSlab) {
            Instance slab;
            slab.id = 1;
            slab.position = {0.f, 0.02f, 0.f};
            slab.scale = {3.5f, 0.02f, 3.5f};  // a huge flat rock, 3.5x the asset
            s.instances = {slab};
        }
        Uploaded p = prepare(s);
        return *p.render(p.scene().cameras[0], {.width = 128, .height = 128, .samples = 1, .shadows = false});
    };
    auto meanDiff = [](const Image& a, const Image& b) {  // over the slab's middle
        double d = 0, n = 0;
        for (int y = 52; y < 76; ++y)
            for (int x = 52; x < 76; ++x)
                for (int c = 0; c < 3; ++c, ++n) d += std::fabs(a.at(x, y)[c] - b.at(x, y)[c]) / std::max(1e-3f, b.at(x, y)[c]);
        return d / n;
    };
    double triplanar = meanDiff(render("sand", true), render("sand", false));
    double uv = meanDiff(render("snow", true), render("snow", false));
    std::printf("relative difference slab vs ground: triplanar %.4f, UV %.4f\n", triplanar, uv);
    EXPECT_LT(triplanar, 0.05) << "triplanar: relative difference slab vs ground";
    EXPECT_GT(uv, 2.0 * triplanar) << "UV mapping should not line up (uv " << uv << ", triplanar " << triplanar << ")";
}
