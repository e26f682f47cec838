// The window context (GLFW; run under Xvfb by ctest): a 4.5 core context in a window, the world
// rendered into the window's target and presented.
#include <gtest/gtest.h>

#include "GlTest.h"
#include "RandomEdits.h"

using namespace scree;
using namespace scree::test;

TEST(Window, AWindowContextRendersTheWorldAndPresentsIt) {
    Result<std::unique_ptr<GlContext>> ctx = GlContext::createWindow({.width = 320, .height = 200, .title = "scree test", .visible = false});
    ASSERT_TRUE(ctx) << ctx.error();
    EXPECT_EQ((*ctx)->platform(), "GLFW");
    EXPECT_GE((*ctx)->majorVersion() * 10 + (*ctx)->minorVersion(), 45);
    EXPECT_TRUE((*ctx)->coreProfile());
    EXPECT_NE((*ctx)->nativeWindow(), nullptr);
    Result<std::unique_ptr<World>> w = World::create(quickLevel(defaultScene()));
    ASSERT_TRUE(w) << w.error();
    auto r = Renderer::create();
    ASSERT_TRUE(r) << r.error();
    Result<std::unique_ptr<RenderTarget>> target = RenderTarget::window(**ctx, 1);
    ASSERT_TRUE(target) << target.error();
    EXPECT_EQ((*target)->width(), (*ctx)->framebufferSize().x);
    ASSERT_TRUE((*r)->render(**w, *(*w)->scene().findCamera(""), {}, **target));
    (*ctx)->swapBuffers();
    // What went to the window is the world seen from the camera: the same picture offscreen.
    Image shown = *(*r)->readPixels(**target);
    Image offscreen = *(*r)->renderImage(**w, *(*w)->scene().findCamera(""), {.width = shown.width, .height = shown.height, .samples = 1});
    EXPECT_EQ(shown.pixels, offscreen.pixels);
}
