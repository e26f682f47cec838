// Culling on the GPU (engine/render/GpuCull.h): the compute pass's lists and indirect draws give
// the CPU path's picture, and its depth pyramid leaves out only what the terrain hides.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "terrain/HeightmapIO.h"

#include "GlTest.h"

namespace scree::test {
namespace {

size_t differing(const Image& a, const Image& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.pixels.size(); i += 4)
        n += a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] || a.pixels[i + 2] != b.pixels[i + 2];
    return n;
}

// The default level through both paths, shaded and as instance ids: the same pixels, the same
// rocks at each LOD; with the pyramid, fewer rocks drawn and still the same pixels.
TEST_F(GL, GpuCullDrawsWhatTheCpuDraws) {
    Uploaded u = prepare(defaultScene());
    const Camera cam = *u.scene().findCamera("");
    for (DebugView view : {DebugView::Shaded, DebugView::InstanceId}) {
        SCOPED_TRACE(view == DebugView::Shaded ? "shaded" : "instance ids");
        RenderOptions o{.width = 320, .height = 180, .samples = view == DebugView::Shaded ? 4 : 1, .view = view};
        o.gpuCull = false;
        Result<Image> cpu = u.render(cam, o);
        ASSERT_TRUE(cpu) << cpu.error();
        const FrameStats cs = u.renderer->lastStats();
        EXPECT_FALSE(cs.gpuCulled);
        o.gpuCull = true;
        o.occlusion = false;
        Result<Image> gpu = u.render(cam, o);
        ASSERT_TRUE(gpu) << gpu.error();
        const FrameStats gs = u.renderer->lastStats();
        EXPECT_TRUE(gs.gpuCulled);
        dumpRender(*cpu, "cull_cpu");
        dumpRender(*gpu, "cull_gpu");
        EXPECT_EQ(differing(*cpu, *gpu), 0u);
        EXPECT_EQ(gs.instances, cs.instances);
        for (int l = 0; l < kMaxRockLods; ++l) EXPECT_EQ(gs.lodInstances[l], cs.lodInstances[l]) << "LOD " << l;
        EXPECT_EQ(gs.impostorInstances, cs.impostorInstances);
        EXPECT_EQ(gs.triangles, cs.triangles);
        o.occlusion = true;
        Result<Image> occ = u.render(cam, o);
        ASSERT_TRUE(occ) << occ.error();
        const FrameStats os = u.renderer->lastStats();
        dumpRender(*occ, "cull_occ");
        EXPECT_EQ(differing(*cpu, *occ), 0u);
        EXPECT_GT(os.occluded, 0u) << "the default view has rocks behind its hills";
        EXPECT_EQ(os.instances + os.occluded, cs.instances);
    }
}

// A ridge 3 m tall across the level at z = 0, a camera 1.5 m up at z = 20 looking over it, and two
// rocks 15 m behind it: one on the ground (the ridge hides it whole) and one held up so that its
// top peeks over the crest. The pyramid leaves out the first and draws the second, and the
// picture is the CPU path's (which draws both and lets the depth test hide the first).
TEST_F(GL, TheDepthPyramidSkipsARockBehindARidgeAndDrawsOnePeekingOverIt) {
    const int res = 129;
    const float size = 64.f, crest = 3.f;
    std::vector<float> posts(size_t(res) * size_t(res));
    for (int j = 0; j < res; ++j)
        for (int i = 0; i < res; ++i) {
            const float z = -0.5f * size + size * float(j) / float(res - 1);
            posts[size_t(j) * size_t(res) + size_t(i)] = crest * std::exp(-(z / 2.f) * (z / 2.f));
        }
    const std::string map = (std::filesystem::temp_directory_path() / "scree_ridge_test.exr").string();
    HeightmapImport range;
    ASSERT_TRUE(saveHeightmap(map, Heightfield::fromPosts(res, size, posts), {}, &range));
    Scene s = defaultScene();
    s.layers.clear();
    s.terrainHeightmap = map;
    s.heightmapImport = range;
    s.terrain.erosion = {};  // the default level erodes what it loads: the ridge stays as drawn
    Result<std::unique_ptr<World>> probe = World::create(s);
    ASSERT_TRUE(probe) << probe.error();
    const float r = (*probe)->rock().radius;
    ASSERT_TRUE((*probe)->terrain());
    ASSERT_NEAR((*probe)->terrain()->height(0.f, 0.f), crest, 0.01f) << "the ridge " << r;
    // The sight line over the crest from (y 1.5, z 20) is at 1.5 + 1.5 * 35 / 20 = 4.125 m at z = -15.
    Instance hidden, peeking;
    hidden.id = 1, peeking.id = 2;
    hidden.position = {-3.f, 0.3f * r, -15.f};  // its top ~1.3 r: well under the line
    peeking.position = {3.f, 4.125f + 0.2f * r, -15.f};  // its upper half above the line
    s.instances = {hidden, peeking};
    Uploaded u = prepare(s);
    const Camera cam{"c", {0.f, 1.5f, 20.f}, {0.f, 1.5f, -20.f}, 40.f, 0.1f, 200.f};
    RenderOptions o{.width = 160, .height = 120, .samples = 1, .view = DebugView::InstanceId};
    o.impostors = false;
    o.gpuCull = false;
    Result<Image> cpu = u.render(cam, o);
    ASSERT_TRUE(cpu) << cpu.error();
    EXPECT_EQ(u.renderer->lastStats().instances, 2u);
    o.gpuCull = true;
    Result<Image> gpu = u.render(cam, o);
    ASSERT_TRUE(gpu) << gpu.error();
    dumpRender(*gpu, "ridge_ids");
    const FrameStats st = u.renderer->lastStats();
    ASSERT_TRUE(st.gpuCulled);
    EXPECT_EQ(st.occluded, 1u) << "the rock behind the ridge is left out";
    EXPECT_EQ(st.instances, 1u) << "the one peeking over it is drawn";
    EXPECT_EQ(differing(*cpu, *gpu), 0u);
    // The peeking rock's pixels are in the picture (its row is 1: rows follow the instances).
    size_t peekPixels = 0, hiddenPixels = 0;
    for (int y = 0; y < gpu->height; ++y)
        for (int x = 0; x < gpu->width; ++x) {
            const long row = decodeInstanceId(gpu->at(x, y));
            peekPixels += row == 1;
            hiddenPixels += row == 0;
        }
    EXPECT_GT(peekPixels, 5u);
    EXPECT_EQ(hiddenPixels, 0u);
    std::filesystem::remove(map);
}

}  // namespace
}  // namespace scree::test
