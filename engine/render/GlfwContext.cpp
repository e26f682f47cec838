// The window context (the editor): a GLFW window with an OpenGL 4.5 core context.
#include <epoxy/gl.h>
// GLFW after epoxy: it must not pull in its own GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>

#include "core/Log.h"
#include "render/GlContext.h"

namespace scree {

namespace {
int gWindows = 0;
std::string gGlfwError;
void onGlfwError(int, const char* what) { gGlfwError = what ? what : "unknown"; }

class GlfwContext final : public GlContext {
public:
    ~GlfwContext() override {
        if (mWindow) glfwDestroyWindow(mWindow);
        if (--gWindows == 0) glfwTerminate();
    }
    void makeCurrent() override { glfwMakeContextCurrent(mWindow); }
    void swapBuffers() override { glfwSwapBuffers(mWindow); }
    glm::ivec2 framebufferSize() const override {
        int w = 0, h = 0;
        glfwGetFramebufferSize(mWindow, &w, &h);
        return {w, h};
    }
    void* nativeWindow() const override { return mWindow; }
    void pollEvents() override { glfwPollEvents(); }
    void waitEvents(double timeout) override { glfwWaitEventsTimeout(timeout); }
    bool shouldClose() const override { return glfwWindowShouldClose(mWindow); }
    void setShouldClose(bool v) override { glfwSetWindowShouldClose(mWindow, v ? GLFW_TRUE : GLFW_FALSE); }
    void setTitle(const std::string& t) override { glfwSetWindowTitle(mWindow, t.c_str()); }
    float contentScale() const override {
        float x = 1.f, y = 1.f;
        glfwGetWindowContentScale(mWindow, &x, &y);
        return std::max(x, y);
    }
    void setSize(int w, int h) override { glfwSetWindowSize(mWindow, w, h); }
    void setInputListener(std::function<void(const WindowEvent&)> f) override {
        mInput = std::move(f);
        glfwSetWindowUserPointer(mWindow, this);
        glfwSetKeyCallback(mWindow, [](GLFWwindow* w, int key, int, int action, int mods) {
            send(w, {.type = WindowEvent::Type::Key, .code = key, .action = action, .mods = mods});
        });
        glfwSetCharCallback(mWindow, [](GLFWwindow* w, unsigned c) { send(w, {.type = WindowEvent::Type::Char, .codepoint = c}); });
        glfwSetMouseButtonCallback(mWindow, [](GLFWwindow* w, int button, int action, int mods) {
            send(w, {.type = WindowEvent::Type::Button, .code = button, .action = action, .mods = mods});
        });
        glfwSetCursorPosCallback(mWindow, [](GLFWwindow* w, double x, double y) { send(w, {.type = WindowEvent::Type::Move, .x = x, .y = y}); });
        glfwSetScrollCallback(mWindow, [](GLFWwindow* w, double x, double y) { send(w, {.type = WindowEvent::Type::Scroll, .x = x, .y = y}); });
        glfwSetCursorEnterCallback(mWindow, [](GLFWwindow* w, int entered) {
            send(w, {.type = entered ? WindowEvent::Type::Enter : WindowEvent::Type::Leave});
        });
        glfwSetWindowFocusCallback(mWindow, [](GLFWwindow* w, int focused) {
            send(w, {.type = focused ? WindowEvent::Type::Focus : WindowEvent::Type::Blur});
        });
    }
    static void send(GLFWwindow* w, WindowEvent e) {
        auto* self = static_cast<GlfwContext*>(glfwGetWindowUserPointer(w));
        e.time = GlContext::seconds();
        if (self && self->mInput) self->mInput(e);
    }
    std::function<void(const WindowEvent&)> mInput;
    GLFWwindow* mWindow = nullptr;
    using GlContext::queryCurrent;
};
}  // namespace

double GlContext::seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Result<std::unique_ptr<GlContext>> GlContext::createWindow(const WindowDesc& d) {
    glfwSetErrorCallback(onGlfwError);
    if (gWindows == 0 && !glfwInit()) return makeError("GLFW: cannot initialise (" + gGlfwError + "); is there a display (DISPLAY, or Xvfb)?");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, d.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_TRUE);
    GLFWwindow* w = glfwCreateWindow(d.width, d.height, d.title.c_str(), nullptr, nullptr);
    if (!w) {
        if (gWindows == 0) glfwTerminate();
        return makeError("GLFW: cannot open a window with an OpenGL 4.5 core context (" + gGlfwError + ")");
    }
    ++gWindows;
    std::unique_ptr<GlfwContext> ctx(new GlfwContext());
    ctx->mWindow = w;
    glfwMakeContextCurrent(w);
    glfwSwapInterval(d.vsync ? 1 : 0);
    if (Status s = ctx->queryCurrent("GLFW", "GLFW"); !s) return s.takeError();
    return std::unique_ptr<GlContext>(std::move(ctx));
}

}  // namespace scree
