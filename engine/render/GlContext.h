// An OpenGL 4.5 core context. createHeadless() needs no X server: it opens the EGL device platform
// (a GPU, or Mesa's software device) and falls back to Mesa's surfaceless platform; libepoxy
// loads the GL entry points on either. The context is current on the creating thread.
//
//   auto ctx = GlContext::createHeadless();
//   if (!ctx) { fprintf(stderr, "error: %s\n", ctx.error().c_str()); return 1; }
//   printf("%s\n", (*ctx)->renderer().c_str());
#pragma once
#include <memory>
#include <string>

#include "core/Result.h"

namespace scree {

class GlContext {
public:
    static Result<std::unique_ptr<GlContext>> createHeadless();
    ~GlContext();
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    void makeCurrent();
    const std::string& renderer() const { return mRenderer; }  // GL_RENDERER
    const std::string& version() const { return mVersion; }    // GL_VERSION
    const std::string& platform() const { return mPlatform; }  // "EGL device" or "EGL surfaceless"

private:
    GlContext() = default;
    void* mDisplay = nullptr;
    void* mContext = nullptr;
    void* mSurface = nullptr;
    std::string mRenderer, mVersion, mPlatform;
};

}  // namespace scree
