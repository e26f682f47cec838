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
    // What the driver reports for the current context (GL_MAJOR_VERSION, GL_MINOR_VERSION, and the
    // core bit of GL_CONTEXT_PROFILE_MASK): creation fails unless it is 4.5 or newer, core.
    int majorVersion() const { return mMajor; }
    int minorVersion() const { return mMinor; }
    bool coreProfile() const { return mCore; }

private:
    GlContext() = default;
    void* mDisplay = nullptr;
    void* mContext = nullptr;
    void* mSurface = nullptr;
    std::string mRenderer, mVersion, mPlatform;
    int mMajor = 0, mMinor = 0;
    bool mCore = false;
};

}  // namespace scree
