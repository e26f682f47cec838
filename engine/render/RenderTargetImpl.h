// Internal to render/: the GL objects of a RenderTarget.
#pragma once
#include "render/GlObjects.h"
#include "render/RenderTarget.h"

namespace scree {

struct RenderTarget::Impl {
    int width = 0, height = 0, samples = 1;
    bool window = false;
    GlContext* context = nullptr;
    gl::Framebuffer msFbo, resolveFbo, displayFbo;
    gl::Renderbuffer msColor;
    gl::Texture depth;  // a texture (multisampled with the target), so the depth pyramid can read it
    gl::Texture resolveColor, display, displayView;  // displayView: RGBA8 view of display (RenderTarget::uiTexture)

    Status ensure(int w, int h, int s);
    GLuint drawFbo() const { return samples > 1 ? msFbo.id() : resolveFbo.id(); }
    void resolve() const;
    void ensureDisplay();
};

}  // namespace scree
