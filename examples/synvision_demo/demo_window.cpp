#include "demo_window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <EGL/egl.h>

#include "gl_api.hpp"

namespace synvis_demo {

namespace {

std::string lastGlfwError() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description != nullptr ? description : "no GLFW error reported";
}

}  // namespace

DemoWindow::~DemoWindow() {
    if (window_ != nullptr) glfwDestroyWindow(window_);
    // glfwTerminate is left to the library's GLFW provider when it was used, else to process exit:
    // terminating here would destroy a "glfw" session context still alive elsewhere.
}

std::string DemoWindow::open(int width, int height, bool force_gl21) {
    if (!glfwInit()) return "glfwInit failed: " + lastGlfwError();
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 0);  // the tiles show ID colours: an averaged ID is a wrong ID
    if (!force_gl21) {
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        window_ = glfwCreateWindow(width, height, "SynVision demo", nullptr, nullptr);
        core_ = window_ != nullptr;
    }
    std::string why_not_core = force_gl21 ? "asked for GL 2.1" : lastGlfwError();
    if (window_ == nullptr) {
        glfwDefaultWindowHints();
        glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
        glfwWindowHint(GLFW_SAMPLES, 0);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
        window_ = glfwCreateWindow(width, height, "SynVision demo (GL 2.1)", nullptr, nullptr);
    }
    if (window_ == nullptr)
        return "no GL 3.3 core window (" + why_not_core + ") nor a GL 2.1 one: " + lastGlfwError();
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, onKey);
    glfwSetCursorPosCallback(window_, onCursor);
    glfwSetMouseButtonCallback(window_, onButton);
    glfwSetWindowSizeLimits(window_, 320, 240, GLFW_DONT_CARE, GLFW_DONT_CARE);
    makeCurrent();
    glfwSwapInterval(1);
    const std::string missing = gl::load();
    if (!missing.empty()) return "the window's GL context lacks " + missing;
    if (core_ && gl::GenVertexArrays == nullptr) return "a GL 3.3 core context without glGenVertexArrays";
    const auto* version = reinterpret_cast<const char*>(gl::GetString(GL_VERSION));
    gl_version_ = version != nullptr ? version : "?";
    return {};
}

void DemoWindow::makeCurrent() {
    if (eglGetCurrentContext() != EGL_NO_CONTEXT)
        eglMakeCurrent(eglGetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    glfwMakeContextCurrent(nullptr);
    glfwMakeContextCurrent(window_);
}

void DemoWindow::releaseCurrent() { glfwMakeContextCurrent(nullptr); }

void DemoWindow::swapBuffers() { glfwSwapBuffers(window_); }

bool DemoWindow::shouldClose() const { return glfwWindowShouldClose(window_) != 0; }

void DemoWindow::framebufferSize(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

WindowInput DemoWindow::takeInput() {
    glfwPollEvents();
    WindowInput taken = std::move(pending_);
    pending_ = {};
    return taken;
}

void DemoWindow::onKey(GLFWwindow* window, int key, int, int action, int) {
    if (action == GLFW_RELEASE) return;
    static_cast<DemoWindow*>(glfwGetWindowUserPointer(window))->pending_.keys.push_back(key);
}

void DemoWindow::onCursor(GLFWwindow* window, double x, double y) {
    auto* self = static_cast<DemoWindow*>(glfwGetWindowUserPointer(window));
    if (self->dragging_) {
        self->pending_.drag_x += x - self->last_x_;
        self->pending_.drag_y += y - self->last_y_;
    }
    self->last_x_ = x;
    self->last_y_ = y;
}

void DemoWindow::onButton(GLFWwindow* window, int button, int action, int) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    auto* self = static_cast<DemoWindow*>(glfwGetWindowUserPointer(window));
    self->dragging_ = action == GLFW_PRESS;
    glfwGetCursorPos(window, &self->last_x_, &self->last_y_);
}

}  // namespace synvis_demo
