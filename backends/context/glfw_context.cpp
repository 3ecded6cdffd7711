// "glfw": a hidden GLFW window (X11, GLX underneath) whose window is the default framebuffer.
// Needs an X server; under a headless machine run inside Xvfb (xvfb-run -a ...). GLFW wants all
// of this on the main thread.
#include <GLFW/glfw3.h>

#include <dlfcn.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "core/rhi/context.hpp"

namespace synvis::context_detail {

namespace {

// GLFW reports errors through a callback only; keep the last one for messages.
struct GlfwErrors {
    std::string last = "no GLFW error reported";
    unsigned count = 0;
};

GlfwErrors& glfwErrors() {
    static GlfwErrors errors;
    return errors;
}

void storeGlfwError(int code, const char* description) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%05x", static_cast<unsigned>(code));
    glfwErrors().last =
        std::string(description != nullptr ? description : "(no description)") + " (GLFW error " + hex + ")";
    ++glfwErrors().count;
}

// glfwInit once per process; glfwTerminate at exit (it also destroys any window still open).
struct GlfwLibrary {
    bool initialized = false;
    ~GlfwLibrary() {
        if (initialized) glfwTerminate();
    }
};

GlfwLibrary& glfwLibrary() {
    static GlfwLibrary library;
    return library;
}

Status initializeGlfw() {
    GlfwLibrary& library = glfwLibrary();
    if (library.initialized) return {};
    glfwSetErrorCallback(storeGlfwError);
    if (glfwInit() != GLFW_TRUE) {
        return unavailable("glfw: glfwInit failed: " + glfwErrors().last);
    }
    library.initialized = true;
    return {};
}

std::string sizeText(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

class GlfwContext final : public Context {
public:
    GlfwContext(GLFWwindow* window, int width, int height)
        : window_(window), width_(width), height_(height) {}

    ~GlfwContext() override {
        if (glfwGetCurrentContext() == window_) glfwMakeContextCurrent(nullptr);
        glfwDestroyWindow(window_);
    }

    GlfwContext(const GlfwContext&) = delete;
    GlfwContext& operator=(const GlfwContext&) = delete;

    const char* provider() const override { return "glfw"; }

    std::string description() const override {
        int major = 0, minor = 0, revision = 0;
        glfwGetVersion(&major, &minor, &revision);
        return "GLFW " + std::to_string(major) + "." + std::to_string(minor) + "." +
               std::to_string(revision) + " (X11, GLX), hidden " + sizeText(width_, height_) + " window";
    }

    void* getProcAddress(const char* name) const override {
        if (glfwGetCurrentContext() != nullptr) return reinterpret_cast<void*>(glfwGetProcAddress(name));
        // glfwGetProcAddress refuses without a current GLFW context; glXGetProcAddressARB (from
        // the libGL GLFW loaded) does not, and gives the same context-independent entry points.
        using GlxGetProcAddressFn = void (*(*)(const unsigned char*))();
        for (const char* library : {"libGLX.so.0", "libGL.so.1", "libGL.so"}) {
            void* handle = dlopen(library, RTLD_LAZY | RTLD_NOLOAD);
            if (handle == nullptr) continue;
            auto glx_get_proc_address =
                reinterpret_cast<GlxGetProcAddressFn>(dlsym(handle, "glXGetProcAddressARB"));
            void* function = glx_get_proc_address != nullptr
                                 ? reinterpret_cast<void*>(
                                       glx_get_proc_address(reinterpret_cast<const unsigned char*>(name)))
                                 : nullptr;
            dlclose(handle);  // only drops the reference RTLD_NOLOAD added
            if (function != nullptr) return function;
        }
        return nullptr;
    }

    Status makeCurrent() override {
        // GLX (libglvnd's and Mesa's) returns early when this context and window are already
        // current, though the GL dispatch it set is shared with EGL and OSMesa and may have been
        // taken over since. Releasing first forces a real bind.
        if (glfwGetCurrentContext() == window_) glfwMakeContextCurrent(nullptr);
        const unsigned errors_before = glfwErrors().count;
        glfwMakeContextCurrent(window_);
        if (glfwErrors().count != errors_before || glfwGetCurrentContext() != window_) {
            return unavailable("glfw: glfwMakeContextCurrent failed: " + glfwErrors().last);
        }
        return {};
    }

    bool hasDefaultFramebuffer() const override { return true; }

    Status resizeDefaultFramebuffer(int width, int height) override {
        if (width <= 0 || height <= 0) {
            return badInput("glfw: cannot resize the window to " + sizeText(width, height) +
                            "; width and height must be positive");
        }
        glfwSetWindowSize(window_, width, height);
        // The X server (or a window manager) applies the size asynchronously: wait for it.
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
        int got_width = 0, got_height = 0;
        for (;;) {
            glfwPollEvents();
            glfwGetFramebufferSize(window_, &got_width, &got_height);
            const bool arrived = got_width == width && got_height == height;
            if (arrived || std::chrono::steady_clock::now() > deadline) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        if (got_width != width || got_height != height) {
            return unavailable("glfw: asked for a " + sizeText(width, height) +
                               " window, the X server gave " + sizeText(got_width, got_height) +
                               " (a window manager or screen limit?)");
        }
        width_ = width;
        height_ = height;
        // Mesa's software GLX keeps the old buffer size until the drawable is swapped: a rebind alone
        // leaves it, and everything drawn beyond the old size is lost (a 1024-texel shadow map drawn
        // into a window that was 512 wide). A swap makes it re-read the window's geometry.
        GLFWwindow* const previous = glfwGetCurrentContext();
        glfwMakeContextCurrent(window_);
        glfwSwapBuffers(window_);
        glfwMakeContextCurrent(nullptr);
        if (previous == window_) return makeCurrent();
        if (previous != nullptr) glfwMakeContextCurrent(previous);
        return {};
    }

private:
    GLFWwindow* window_;
    int width_;
    int height_;
};

}  // namespace

// Leaves the GLFW context current on this thread, if any, so another provider can bind.
void releaseCurrentGlfwContext() {
    if (glfwLibrary().initialized && glfwGetCurrentContext() != nullptr) glfwMakeContextCurrent(nullptr);
}

Result<std::unique_ptr<Context>> createGlfwContext(const ContextOptions& options) {
    const char* display = std::getenv("DISPLAY");
    if (display == nullptr || *display == '\0') {
        return unavailable("glfw: no X display (DISPLAY is unset); run under Xvfb or xvfb-run");
    }
    if (options.width <= 0 || options.height <= 0) {
        return badInput("glfw: window size " + sizeText(options.width, options.height) +
                        " is invalid; width and height must be positive");
    }
    SYNVIS_TRY(initializeGlfw());

    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_FOCUSED, GLFW_FALSE);
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
    if (options.core_profile) {
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    }
    // Compatibility: GLFW's default asks for 1.0, and GLX then gives the highest version that is
    // backward compatible (Mesa and NVIDIA: their highest compatibility profile).
    GLFWwindow* window = glfwCreateWindow(options.width, options.height, "synvis", nullptr, nullptr);
    if (window == nullptr) {
        return unavailable(std::string("glfw: glfwCreateWindow failed for a hidden ") +
                           sizeText(options.width, options.height) + " window with an OpenGL " +
                           (options.core_profile ? "3.3+ core profile" : "compatibility") +
                           " context: " + glfwErrors().last);
    }
    auto context = std::make_unique<GlfwContext>(window, options.width, options.height);
    SYNVIS_TRY(context->makeCurrent());
    return std::unique_ptr<Context>(std::move(context));
}

}  // namespace synvis::context_detail
