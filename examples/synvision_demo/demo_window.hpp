// The demo's own window (GLFW): a GL 3.3 core context, or 2.1 where that is all there is, and the
// input the demo reacts to, queued by GLFW's callbacks and taken once a frame.
#pragma once
#include <string>
#include <vector>

struct GLFWwindow;

namespace synvis_demo {

struct WindowInput {
    std::vector<int> keys;          // GLFW key codes pressed (or repeated) since the last frame
    double drag_x = 0, drag_y = 0;  // mouse movement with the left button held, in pixels
};

class DemoWindow {
public:
    DemoWindow() = default;
    ~DemoWindow();
    DemoWindow(const DemoWindow&) = delete;
    DemoWindow& operator=(const DemoWindow&) = delete;

    // Empty on success, else why not. force_gl21 skips the 3.3 core attempt (to try the fallback).
    std::string open(int width, int height, bool force_gl21);
    bool coreProfile() const { return core_; }
    std::string glVersion() const { return gl_version_; }

    // The window's context, made current for real. The synvis library made its own context current
    // during evaluate() and leaves it so: libglvnd refuses a GLX context (BadAccess on
    // X_GLXMakeCurrent) on a thread where an EGL one is current, so any EGL context is released
    // first; and a GLX rebind to an already-current context returns early, so that is released too.
    void makeCurrent();
    // No window context current on this thread: libglvnd's EGL likewise refuses (EGL_BAD_ACCESS) to
    // make the library's context current while the window's GLX one is.
    void releaseCurrent();
    void swapBuffers();
    bool shouldClose() const;
    void framebufferSize(int& width, int& height) const;
    WindowInput takeInput();

private:
    static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void onCursor(GLFWwindow* window, double x, double y);
    static void onButton(GLFWwindow* window, int button, int action, int mods);

    GLFWwindow* window_ = nullptr;
    bool core_ = false, dragging_ = false;
    double last_x_ = 0, last_y_ = 0;
    std::string gl_version_;
    WindowInput pending_;
};

}  // namespace synvis_demo
