// An OpenGL 4.5 core context, from one of two places:
//  - createHeadless(): no X server needed. It opens the EGL device platform (a GPU, or Mesa's
//    software device) and falls back to Mesa's surfaceless platform.
//  - createWindow(): a GLFW window (needs a display: X11, or Xvfb in tests), for the editor.
// libepoxy loads the GL entry points on either. The context is current on the creating thread.
// Creation checks what the driver gives (GL_MAJOR_VERSION, GL_MINOR_VERSION and the core bit of
// GL_CONTEXT_PROFILE_MASK) and fails unless it is 4.5 or newer, core.
//
//   auto ctx = GlContext::createHeadless();
//   if (!ctx) { fprintf(stderr, "error: %s\n", ctx.error().c_str()); return 1; }
//   printf("%s\n", (*ctx)->renderer().c_str());
#pragma once
#include <glm/vec2.hpp>
#include <functional>
#include <memory>
#include <string>

#include "core/Result.h"
#include "core/WindowEvent.h"

namespace scree {

struct WindowDesc {
    int width = 1280, height = 800;
    std::string title = "Scree";
    bool visible = true;
    bool vsync = true;
};

class GlContext {
public:
    static Result<std::unique_ptr<GlContext>> createHeadless();
    static Result<std::unique_ptr<GlContext>> createWindow(const WindowDesc& desc);
    virtual ~GlContext();
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    virtual void makeCurrent() = 0;
    virtual void swapBuffers() {}
    virtual glm::ivec2 framebufferSize() const { return {1, 1}; }
    // The GLFWwindow* of a window context (for input and the UI), nullptr when headless.
    virtual void* nativeWindow() const { return nullptr; }
    // A window's events and state (the editor's loop; GLFW stays inside render/). Headless: no-ops.
    virtual void pollEvents() {}
    virtual void waitEvents(double /*timeoutSeconds*/) {}
    virtual bool shouldClose() const { return false; }
    virtual void setShouldClose(bool) {}
    virtual void setTitle(const std::string&) {}
    virtual float contentScale() const { return 1.f; }  // the monitor's DPI scale (1 on a 96-dpi screen)
    virtual void setSize(int, int) {}
    // Every input event of the window as it happens, with its time (core/WindowEvent.h): key
    // presses and releases, characters, buttons, moves, the wheel, the pointer entering and
    // leaving, focus. The listener gets them all; the UI is fed from it (nothing else is
    // installed on the window), so a press and its release within one frame are both seen.
    virtual void setInputListener(std::function<void(const WindowEvent&)>) {}
    static double seconds();  // a monotonic clock

    const std::string& renderer() const { return mRenderer; }  // GL_RENDERER
    const std::string& version() const { return mVersion; }    // GL_VERSION
    const std::string& platform() const { return mPlatform; }  // "EGL device", "EGL surfaceless", "GLFW"
    int majorVersion() const { return mMajor; }
    int minorVersion() const { return mMinor; }
    bool coreProfile() const { return mCore; }

protected:
    GlContext() = default;
    // Reads the version, renderer and profile of the current context; fails unless 4.5 core.
    // Turns on KHR_debug output in debug builds (or with SCREE_GL_DEBUG=1).
    Status queryCurrent(const std::string& platform, const char* what);

    std::string mRenderer, mVersion, mPlatform;
    int mMajor = 0, mMinor = 0;
    bool mCore = false;
};

}  // namespace scree
