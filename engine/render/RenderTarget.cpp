#include "render/RenderTarget.h"

#include <algorithm>

#include "render/GlContext.h"
#include "render/RenderTargetImpl.h"

namespace scree {

Status RenderTarget::Impl::ensure(int w, int h, int s) {
    if (w < 1 || h < 1) return makeError("render target: size " + std::to_string(w) + "x" + std::to_string(h) + " is empty");
    GLint maxSamples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    s = std::clamp(s, 1, int(maxSamples));
    if (w == width && h == height && s == samples && resolveFbo) return okStatus();
    width = w;
    height = h;
    samples = s;
    msFbo = {};
    msColor = {};
    displayView = {};
    display = {};
    displayFbo = {};
    resolveFbo = gl::createFramebuffer();
    resolveColor = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(resolveColor.id(), 1, GL_RGBA16F, w, h);
    glTextureParameteri(resolveColor.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(resolveColor.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glNamedFramebufferTexture(resolveFbo.id(), GL_COLOR_ATTACHMENT0, resolveColor.id(), 0);
    if (s > 1) {
        msFbo = gl::createFramebuffer();
        msColor = gl::createRenderbuffer();
        glNamedRenderbufferStorageMultisample(msColor.id(), s, GL_RGBA16F, w, h);
        depth = gl::createTexture(GL_TEXTURE_2D_MULTISAMPLE);
        glTextureStorage2DMultisample(depth.id(), s, GL_DEPTH_COMPONENT24, w, h, GL_TRUE);
        glNamedFramebufferRenderbuffer(msFbo.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msColor.id());
        glNamedFramebufferTexture(msFbo.id(), GL_DEPTH_ATTACHMENT, depth.id(), 0);
    } else {
        depth = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(depth.id(), 1, GL_DEPTH_COMPONENT24, w, h);
        glTextureParameteri(depth.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(depth.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glNamedFramebufferTexture(resolveFbo.id(), GL_DEPTH_ATTACHMENT, depth.id(), 0);
    }
    return okStatus();
}

void RenderTarget::Impl::resolve() const {
    if (samples > 1)
        glBlitNamedFramebuffer(msFbo.id(), resolveFbo.id(), 0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void RenderTarget::Impl::ensureDisplay() {
    if (display) return;
    display = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(display.id(), 1, GL_SRGB8_ALPHA8, width, height);
    glTextureParameteri(display.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(display.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    displayFbo = gl::createFramebuffer();
    glNamedFramebufferTexture(displayFbo.id(), GL_COLOR_ATTACHMENT0, display.id(), 0);
}

RenderTarget::RenderTarget() : mImpl(std::make_unique<Impl>()) {}
RenderTarget::~RenderTarget() = default;

Result<std::unique_ptr<RenderTarget>> RenderTarget::create(int width, int height, int samples) {
    std::unique_ptr<RenderTarget> t(new RenderTarget());
    if (Status s = t->mImpl->ensure(width, height, samples); !s) return s.takeError();
    return t;
}

Result<std::unique_ptr<RenderTarget>> RenderTarget::window(GlContext& context, int samples) {
    std::unique_ptr<RenderTarget> t(new RenderTarget());
    t->mImpl->window = true;
    t->mImpl->context = &context;
    const glm::ivec2 size = context.framebufferSize();
    if (Status s = t->mImpl->ensure(std::max(size.x, 1), std::max(size.y, 1), samples); !s) return s.takeError();
    return t;
}

int RenderTarget::width() const { return mImpl->width; }
int RenderTarget::height() const { return mImpl->height; }
int RenderTarget::samples() const { return mImpl->samples; }
bool RenderTarget::isWindow() const { return mImpl->window; }
Status RenderTarget::resize(int width, int height, int samples) { return mImpl->ensure(width, height, samples); }
unsigned RenderTarget::colorTexture() const { return mImpl->resolveColor.id(); }
unsigned RenderTarget::displayTexture() const { return mImpl->display.id(); }
unsigned RenderTarget::uiTexture() {
    Impl& I = *mImpl;
    I.ensureDisplay();
    if (!I.displayView) {
        GLuint id = 0;
        glGenTextures(1, &id);  // a view needs a name never bound (glTextureView's rule)
        glTextureView(id, GL_TEXTURE_2D, I.display.id(), GL_RGBA8, 0, 1, 0, 1);
        I.displayView = gl::Texture(id);
        glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    return I.displayView.id();
}

}  // namespace scree
