// What the GL tests share: a fixture that *fails* (never skips) when no OpenGL 4.5 core context
// can be created, and small scenes built from the bundled default (a lone rock, flat ground).
#pragma once
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "render/GlContext.h"
#include "render/Output.h"
#include "render/Renderer.h"
#include "scene/Edit.h"
#include "scene/Scene.h"
#include "world/World.h"

namespace scree::test {

inline const std::string kDefaultScene = std::string(SCREE_CONTENT_DIR) + "/scenes/default.json";

// One headless context per process, created by the first test that needs it. Every test checks
// it in SetUp(): without a context the test fails with the reason (gtest would report a failing
// SetUpTestSuite as skipped tests, and CI would go green with no GL coverage).
class GL : public ::testing::Test {
protected:
    void SetUp() override {
        static std::unique_ptr<GlContext> ctx;
        static std::string why;
        if (!ctx && why.empty()) {
            auto c = GlContext::createHeadless();
            if (c) ctx = std::move(*c);
            else why = c.error();
        }
        ASSERT_TRUE(ctx) << "no OpenGL 4.5 core context: " << why;
        mCtx = ctx.get();
    }
    GlContext* mCtx = nullptr;
};

// A scene's world and a fresh renderer.
struct Uploaded {
    std::unique_ptr<World> world;
    std::unique_ptr<Renderer> renderer;
    const Scene& scene() const { return world->scene(); }
    Result<Image> render(const Camera& cam, const RenderOptions& o) { return renderer->renderImage(*world, cam, o); }
    // An edit through the world, as the editor makes them.
    void set(const std::string& address, PropValue v) {
        Result<Address> a = world->resolve(address);
        ASSERT_TRUE(a) << a.error();
        Result<Edit> r = world->apply(setProperty(*a, std::move(v)));
        ASSERT_TRUE(r) << r.error();
    }
};

inline Uploaded prepare(Scene scene) {
    Uploaded u;
    Result<std::unique_ptr<World>> w = World::create(std::move(scene));
    EXPECT_TRUE(w) << w.error();
    if (!w) return u;
    u.world = std::move(*w);
    auto r = Renderer::create();
    EXPECT_TRUE(r) << r.error();
    if (!r) return u;
    u.renderer = std::move(*r);
    Status s = u.renderer->sync(*u.world);
    EXPECT_TRUE(s) << s.error();
    return u;
}

// The default level, still: without its timeline, so that what a test sets by hand stays set
// (a track would win over it). At the timeline's end (the file's "time") the animated level is
// this picture exactly; the golden and the CLI tests render the animated file.
inline Scene defaultScene() {
    Result<Scene> s = loadScene(kDefaultScene);
    EXPECT_TRUE(s) << s.error();
    if (!s) return Scene{};
    s->timeline = {};
    return *s;
}

// One rock on its own (no terrain), at the origin, with the given rotation and deposit; cameras
// "above" and "below" look at it from 3.5 m up and down.
inline Scene singleRock(glm::vec3 rotation, float coverage, float transition) {
    Scene scene = defaultScene();
    scene.hasTerrain = false;
    scene.layers.clear();
    Instance inst;
    inst.id = 1;
    inst.rotation = rotation;
    inst.deposit.set("coverage", coverage);
    inst.deposit.set("transition", transition);
    scene.instances = {inst};
    scene.cameras = {Camera{"above", {0.f, 3.5f, 3.0f}, {0.f, 0.f, 0.f}, 40.f},
                     Camera{"below", {0.f, -3.5f, 3.0f}, {0.f, 0.f, 0.f}, 40.f}};
    return scene;
}

// Rock pixels are where a debug view wrote alpha 1 (its clear colour has alpha 0).
inline bool isGeometry(const Image& img, int x, int y) { return img.at(x, y)[3] > 0.5f; }

// With SCREE_TEST_DUMP_DIR set, writes a render there as NAME.png (to look at what a test sees).
inline void dumpRender(const Image& linear, const std::string& name) {
    const char* dir = std::getenv("SCREE_TEST_DUMP_DIR");
    if (dir && *dir) (void)saveRender(std::string(dir) + "/" + name + ".png", linear, 1.f);
}

// Mean absolute difference over the RGB channels of two same-sized renders.
inline double meanDifference(const Image& a, const Image& b) {
    double d = 0;
    size_t n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c, ++n) d += std::fabs(a.at(x, y)[c] - b.at(x, y)[c]);
    return n ? d / double(n) : 0.0;
}

}  // namespace scree::test
