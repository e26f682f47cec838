// Golden images: the default level against its reviewed snapshot, encoded through saveRender (the
// tools' PNG path) and read back from the file; and a check that the tolerance can fail: one rock
// painted black or magenta in a copy of the render fails the comparison, rounding noise passes.
#include <algorithm>
#include <map>

#include <cstring>

#include "GlTest.h"
#include "GoldenImage.h"
#include "core/Rng.h"

using namespace scree;
using namespace scree::test;

namespace {
Image renderDefault(Uploaded& u, DebugView view, int samples) {
    RenderOptions o{.width = 256, .height = 256, .samples = samples, .view = view};
    Result<Image> img = u.render(*u.scene().findCamera("main"), o);
    EXPECT_TRUE(img) << img.error();
    return img ? *img : Image();
}
}  // namespace

TEST_F(GL, DefaultSceneMatchesGolden) {
    Uploaded u = prepare(defaultScene());
    Image linear = renderDefault(u, DebugView::Shaded, 0);
    Result<Image> png = encodeAsPng(linear, u.scene().render.exposure, u.scene().render.tonemap);
    ASSERT_TRUE(png) << png.error();
    std::string why = compareWithGolden(*png, "default_256");
    EXPECT_TRUE(why.empty()) << why;
}

// The bundled level is animated (snow settling); at the end of its timeline, where the file's
// playhead is, every track holds its last key and the picture is the still level's, float for
// float — so the golden above stands for both.
TEST_F(GL, TheAnimatedDefaultAtItsEndIsTheStillPicture) {
    Result<Scene> animated = loadScene(kDefaultScene);
    ASSERT_TRUE(animated) << animated.error();
    ASSERT_FALSE(animated->timeline.empty());
    ASSERT_EQ(animated->timeline.time, animated->timeline.duration);
    Uploaded a = prepare(*animated);
    Uploaded still = prepare(defaultScene());
    EXPECT_TRUE(a.world->table() == still.world->table()) << "every track ends on the still level's value";
    const Image x = renderDefault(a, DebugView::Shaded, 1), y = renderDefault(still, DebugView::Shaded, 1);
    ASSERT_EQ(x.pixels.size(), y.pixels.size());
    EXPECT_EQ(std::memcmp(x.pixels.data(), y.pixels.data(), x.pixels.size() * sizeof(float)), 0);
    // And earlier it is not: at 2 s the snow is still settling.
    a.world->evaluate(2.f);
    const Image z = renderDefault(a, DebugView::Shaded, 1);
    EXPECT_NE(std::memcmp(z.pixels.data(), y.pixels.data(), z.pixels.size() * sizeof(float)), 0);
}

// Coarse rocks read their parameters per pixel, fine ones per vertex (a speed trade): the same
// bits reach the shader either way, so a render with every LOD per pixel and one with none are
// identical, float for float, shaded and in the mask view, with rocks at every LOD.
TEST_F(GL, ParametersPerPixelOrPerVertexGiveTheSamePicture) {
    Uploaded u = prepare(defaultScene());
    size_t atLod[kMaxRockLods] = {};
    for (float lodScale : {1.f, 60.f})
        for (DebugView view : {DebugView::Shaded, DebugView::Masks}) {
            RenderOptions o{.width = 256, .height = 256, .samples = 1, .view = view, .lodScale = lodScale};
            o.impostors = false;  // (an impostor reads them per pixel, always)
            o.pixelParamsFromLod = 0;
            Result<Image> perPixel = u.render(*u.scene().findCamera("main"), o);
            ASSERT_TRUE(perPixel) << perPixel.error();
            for (int l = 0; l < kMaxRockLods; ++l) atLod[l] += u.renderer->lastStats().lodInstances[l];
            EXPECT_NE(u.renderer->lastStats().variant.find("per pixel"), std::string::npos) << u.renderer->lastStats().variant;
            o.pixelParamsFromLod = kMaxRockLods;
            Result<Image> perVertex = u.render(*u.scene().findCamera("main"), o);
            ASSERT_TRUE(perVertex) << perVertex.error();
            EXPECT_EQ(u.renderer->lastStats().variant.find("per pixel"), std::string::npos) << u.renderer->lastStats().variant;
            ASSERT_EQ(perPixel->pixels.size(), perVertex->pixels.size());
            size_t differ = 0;
            for (size_t i = 0; i < perPixel->pixels.size(); ++i) differ += perPixel->pixels[i] != perVertex->pixels[i];
            EXPECT_EQ(differ, 0u) << "LOD scale " << lodScale << ", view " << int(view);
        }
    // Rocks on both sides of the default switch (LOD 2), and at a simplified level.
    EXPECT_GT(atLod[0] + atLod[1], 0u);
    EXPECT_GT(atLod[2] + atLod[3] + atLod[4], 0u);
    EXPECT_GT(atLod[kMaxRockLods - 1] + atLod[5] + atLod[4], 0u);
}

TEST_F(GL, GoldenToleranceSeesOneWrongRockAndPassesRoundingNoise) {
    Uploaded u = prepare(defaultScene());
    Result<Image> png = encodeAsPng(renderDefault(u, DebugView::Shaded, 0), u.scene().render.exposure, u.scene().render.tonemap);
    ASSERT_TRUE(png) << png.error();
    const Image& ref = *png;
    // Which pixels each rock covers, from the id view (one sample: ids do not blend).
    Image ids = renderDefault(u, DebugView::InstanceId, 1);
    const int terrain = int(u.renderer->instanceCount());
    std::map<int, std::vector<int>> footprint;  // instance -> pixel indices
    for (int y = 0; y < ids.height; ++y)
        for (int x = 0; x < ids.width; ++x) {
            int id = decodeInstanceId(ids.at(x, y));
            ASSERT_LE(id, terrain);
            if (id >= 0 && id < terrain) footprint[id].push_back(y * ids.width + x);
        }
    ASSERT_GT(footprint.size(), 100u) << "the default view shows many rocks";
    // Rocks by size: the smallest (one pixel), a median one and the largest.
    std::vector<std::pair<size_t, int>> bySize;
    for (const auto& [id, px] : footprint) bySize.push_back({px.size(), id});
    std::sort(bySize.begin(), bySize.end());
    const int picks[] = {bySize.front().second, bySize[bySize.size() / 2].second, bySize.back().second};
    const GoldenTolerance tol;
    for (int id : picks) {
        for (glm::vec3 colour : {glm::vec3(0.f), glm::vec3(1.f, 0.f, 1.f)}) {
            Image patched = ref;
            for (int p : footprint[id])
                for (int c = 0; c < 3; ++c) patched.pixels[size_t(p) * 3 + size_t(c)] = colour[c];
            Comparison cmp = compareImages(patched, ref, tol);
            EXPECT_FALSE(cmp.passed) << "rock " << id << " (" << footprint[id].size() << " px) painted (" << colour.r << ","
                                     << colour.g << "," << colour.b << ") passes: " << cmp.summary;
        }
    }
    // 8-bit rounding noise: a third of all channels one step up or down still passes.
    Image noisy = ref;
    Rng rng(5);
    for (float& v : noisy.pixels)
        if (rng.below(3) == 0) v = std::clamp(v + (rng.below(2) ? 1.f : -1.f) / 255.f, 0.f, 1.f);
    Comparison n = compareImages(noisy, ref, tol);
    EXPECT_TRUE(n.passed) << n.summary;
    // And a second render of the same scene is identical.
    Result<Image> again = encodeAsPng(renderDefault(u, DebugView::Shaded, 0), u.scene().render.exposure, u.scene().render.tonemap);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->pixels, ref.pixels);
}
