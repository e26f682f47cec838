#include "render/GlContext.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <cstring>

#include "core/Log.h"

namespace scree {
namespace {

void APIENTRY debugCallback(GLenum, GLenum type, GLuint, GLenum severity, GLsizei, const GLchar* message, const void*) {
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
    if (type == GL_DEBUG_TYPE_ERROR) SCREE_LOG_ERROR("GL: %s", message);
    else SCREE_LOG_WARN("GL: %s", message);
}

bool wantDebug() {
#ifndef NDEBUG
    return true;
#else
    const char* e = std::getenv("SCREE_GL_DEBUG");
    return e && *e && std::strcmp(e, "0") != 0;
#endif
}

struct Attempt {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE;
    std::string why;
};

Attempt tryDisplay(EGLDisplay dpy, bool debug) {
    Attempt a;
    a.display = dpy;
    if (dpy == EGL_NO_DISPLAY) {
        a.why = "no display";
        return a;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(dpy, &major, &minor)) {
        a.why = "eglInitialize failed";
        a.display = EGL_NO_DISPLAY;
        return a;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        a.why = "desktop OpenGL API not available";
        eglTerminate(dpy);
        a.display = EGL_NO_DISPLAY;
        return a;
    }
    const bool surfaceless = epoxy_has_egl_extension(dpy, "EGL_KHR_surfaceless_context");
    const EGLint cfgAttrs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, surfaceless ? 0 : EGL_PBUFFER_BIT,
                               EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig cfg = nullptr;
    EGLint n = 0;
    if (!eglChooseConfig(dpy, cfgAttrs, &cfg, 1, &n) || n < 1) {
        // Some drivers only offer configs without colour buffers to surfaceless contexts.
        const EGLint any[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        if (!eglChooseConfig(dpy, any, &cfg, 1, &n) || n < 1) {
            a.why = "no OpenGL-capable EGL config";
            eglTerminate(dpy);
            a.display = EGL_NO_DISPLAY;
            return a;
        }
    }
    const EGLint ctxAttrs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_CONTEXT_OPENGL_DEBUG, debug ? EGL_TRUE : EGL_FALSE, EGL_NONE};
    a.context = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, ctxAttrs);
    if (a.context == EGL_NO_CONTEXT) {
        a.why = "the driver cannot create an OpenGL 4.5 core context";
        eglTerminate(dpy);
        a.display = EGL_NO_DISPLAY;
        return a;
    }
    if (!surfaceless) {
        const EGLint pb[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
        a.surface = eglCreatePbufferSurface(dpy, cfg, pb);
    }
    if (!eglMakeCurrent(dpy, a.surface, a.surface, a.context)) {
        a.why = "eglMakeCurrent failed";
        eglDestroyContext(dpy, a.context);
        eglTerminate(dpy);
        a.display = EGL_NO_DISPLAY;
        a.context = EGL_NO_CONTEXT;
    }
    return a;
}

class EglContext final : public GlContext {
public:
    ~EglContext() override {
        EGLDisplay dpy = static_cast<EGLDisplay>(mDisplay);
        if (dpy != EGL_NO_DISPLAY) {
            eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (mSurface) eglDestroySurface(dpy, static_cast<EGLSurface>(mSurface));
            if (mContext) eglDestroyContext(dpy, static_cast<EGLContext>(mContext));
            eglTerminate(dpy);
        }
    }
    void makeCurrent() override {
        eglMakeCurrent(static_cast<EGLDisplay>(mDisplay), static_cast<EGLSurface>(mSurface), static_cast<EGLSurface>(mSurface),
                       static_cast<EGLContext>(mContext));
    }
    void* mDisplay = nullptr;
    void* mContext = nullptr;
    void* mSurface = nullptr;
    using GlContext::queryCurrent;
};

}  // namespace

GlContext::~GlContext() = default;

Status GlContext::queryCurrent(const std::string& platform, const char* what) {
    mPlatform = platform;
    // The driver may hand back another version than asked for: check what the context reports.
    GLint major = 0, minor = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    mMajor = major;
    mMinor = minor;
    mCore = (profile & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
    if (major * 10 + minor < 45 || !mCore)
        return makeError(std::string(what) + ": the context is OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
                         (mCore ? " core" : " (not a core profile)") + "; 4.5 core is needed");
    mRenderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    mVersion = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    if (wantDebug() && epoxy_has_gl_extension("GL_KHR_debug")) {
        glEnable(GL_DEBUG_OUTPUT);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        glDebugMessageCallback(debugCallback, nullptr);
    }
    SCREE_LOG_INFO("GL: %s, %s (%s)", mRenderer.c_str(), mVersion.c_str(), platform.c_str());
    return okStatus();
}

Result<std::unique_ptr<GlContext>> GlContext::createHeadless() {
    const bool debug = wantDebug();
    std::string reasons;
    Attempt got;
    std::string platform;
    if (!epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_base"))
        return makeError("EGL: the EGL library lacks EGL_EXT_platform_base (install libegl-mesa0)");

    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_device_enumeration") &&
        epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_device")) {
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (eglQueryDevicesEXT(16, devices, &count)) {
            // Hardware devices first (they come first in Mesa's list); the software device last.
            for (EGLint i = 0; i < count && got.context == EGL_NO_CONTEXT; ++i) {
                EGLDisplay dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                got = tryDisplay(dpy, debug);
                if (got.context == EGL_NO_CONTEXT) reasons += " device " + std::to_string(i) + ": " + got.why + ";";
                else platform = "EGL device";
            }
        }
    }
    if (got.context == EGL_NO_CONTEXT && epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        got = tryDisplay(dpy, debug);
        if (got.context == EGL_NO_CONTEXT) reasons += " surfaceless: " + got.why + ";";
        else platform = "EGL surfaceless";
    }
    if (got.context == EGL_NO_CONTEXT)
        return makeError("EGL: no headless OpenGL 4.5 core context available (" +
                         (reasons.empty() ? std::string(" no EGL device or surfaceless platform;") : reasons) +
                         " install Mesa: libegl-mesa0 libgl1-mesa-dri)");

    std::unique_ptr<EglContext> ctx(new EglContext());
    ctx->mDisplay = got.display;
    ctx->mContext = got.context;
    ctx->mSurface = got.surface;
    if (Status s = ctx->queryCurrent(platform, "EGL"); !s) return s.takeError();
    return std::unique_ptr<GlContext>(std::move(ctx));
}

}  // namespace scree
