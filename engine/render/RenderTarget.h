// What the renderer draws into: an offscreen target (multisampled linear RGBA16F colour and depth,
// resolved into a texture; files and the editor's viewport), or a window's framebuffer. Needs a
// current GL context; GL names are plain unsigned ints here (render/ keeps the GL headers).
//
//   auto t = RenderTarget::create(960, 540, 1);
//   renderer->render(world, camera, {}, **t);
//   renderer->present(**t, exposure, Tonemap::Aces);   // -> t->displayTexture(), for ImGui::Image
#pragma once
#include <memory>

#include "core/Result.h"

namespace scree {

class GlContext;

class RenderTarget {
public:
    // An offscreen target; samples 1 means no multisampling.
    static Result<std::unique_ptr<RenderTarget>> create(int width, int height, int samples);
    // A window's default framebuffer, at its current size; render() draws an offscreen picture of
    // that size and presents it tone-mapped.
    static Result<std::unique_ptr<RenderTarget>> window(GlContext& context, int samples);
    ~RenderTarget();
    RenderTarget(const RenderTarget&) = delete;
    RenderTarget& operator=(const RenderTarget&) = delete;

    int width() const;
    int height() const;
    int samples() const;
    bool isWindow() const;
    // Changes the size (and samples); the contents are lost.
    Status resize(int width, int height, int samples);
    unsigned colorTexture() const;    // the resolved linear picture (GL texture name)
    unsigned displayTexture() const;  // the tone-mapped sRGB picture after Renderer::present (0 before)
    // The same picture as an 8-bit UNORM view of displayTexture(): sampling it gives the encoded
    // sRGB values, which a UI that writes to a non-sRGB window (Dear ImGui) shows as they are.
    unsigned uiTexture();

    struct Impl;
    Impl& impl() { return *mImpl; }  // for render/*.cpp

private:
    RenderTarget();
    std::unique_ptr<Impl> mImpl;
};

}  // namespace scree
