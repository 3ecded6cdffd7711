// "glx": a GLX 1.3 pbuffer as the default framebuffer, under an X server (Xvfb on a headless
// machine), for the rtt-copy back end that draws into the drawable and copies into textures.
// X reports errors asynchronously to a process-wide handler whose default exits the process, so
// every request that can fail runs inside an XErrorTrap and its error becomes a returned Error.
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "backends/context/gl_version_requests.hpp"
#include "core/rhi/context.hpp"
#include "legacy/pbuffer_sizes.hpp"

// Xlib last, and its `#define Status int` undone: it would turn synvis::Status into int.
#include <GL/glx.h>
#include <X11/Xlib.h>
#undef Status

namespace synvis::context_detail {

namespace {

constexpr const char* kProvider = "glx";

// Catches the X errors of one display while it lives, instead of Xlib's default handler (which
// prints and exits). Process-wide handler, so one trap at a time; errors of other displays go
// to the handler that was there before (GLFW's, or Xlib's).
class XErrorTrap {
public:
    explicit XErrorTrap(Display* display) : lock_(trapMutex()), display_(display) {
        active_ = this;
        previous_ = XSetErrorHandler(&XErrorTrap::record);
    }

    ~XErrorTrap() {
        XSync(display_, False);  // errors still in flight belong to this trap, not to the next handler
        XSetErrorHandler(previous_);
        active_ = nullptr;
    }

    XErrorTrap(const XErrorTrap&) = delete;
    XErrorTrap& operator=(const XErrorTrap&) = delete;

    // Waits for the server to answer what was sent, then the first error since the last call
    // ("BadMatch (invalid parameter attributes), request 152.27"), or "" when there was none.
    std::string takeError() {
        XSync(display_, False);
        return std::exchange(first_error_, std::string());
    }

private:
    static std::mutex& trapMutex() {
        static std::mutex mutex;
        return mutex;
    }

    static int record(Display* display, XErrorEvent* event) {
        XErrorTrap* trap = active_;
        if (trap == nullptr || display != trap->display_) {
            return trap != nullptr && trap->previous_ != nullptr ? trap->previous_(display, event) : 0;
        }
        if (trap->first_error_.empty()) {
            char text[256] = "unknown X error";
            XGetErrorText(display, event->error_code, text, sizeof text);
            trap->first_error_ = std::string(text) + ", request " + std::to_string(event->request_code) +
                                 "." + std::to_string(event->minor_code);
        }
        return 0;
    }

    static inline XErrorTrap* active_ = nullptr;
    std::unique_lock<std::mutex> lock_;
    Display* display_;
    int (*previous_)(Display*, XErrorEvent*) = nullptr;
    std::string first_error_;
};

// What this file bound on each thread, for releasing it without asking GLX (GLFW's contexts go
// through GLX too and are released by their own row).
thread_local Display* t_bound_display = nullptr;
thread_local GLXContext t_bound_context = nullptr;

int fbConfigAttribute(Display* display, GLXFBConfig config, int attribute) {
    int value = 0;
    if (glXGetFBConfigAttrib(display, config, attribute, &value) != Success) return 0;
    return value;
}

struct PbufferConfig {
    GLXFBConfig config = nullptr;
    int id = 0;
    int depth = 0;
    int stencil = 0;
    int max_width = 0;
    int max_height = 0;
};

// Exactly RGBA8, depth 24 (32 where that is all there is), one sample; stencil 8 where some config
// has it. Double-buffered first: with Mesa's software GLX (Xvfb) a single-buffered pbuffer's front
// buffer is pushed to the server with MIT-SHM ShmPutImage when another drawable is bound, which
// fails with BadMatch; a back buffer stays on the client side. Passes draw into and read from the
// back buffer (GL's defaults for a double-buffered drawable) and nothing swaps.
Result<PbufferConfig> choosePbufferConfig(Display* display, int screen) {
    for (const int stencil : {8, 0}) {
        for (const int double_buffer : {static_cast<int>(True), static_cast<int>(GLX_DONT_CARE)}) {
            // clang-format off
            const int attributes[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT,
                                      GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_ALPHA_SIZE, 8,
                                      GLX_DEPTH_SIZE, 24, GLX_STENCIL_SIZE, stencil,
                                      GLX_DOUBLEBUFFER, double_buffer, None};
            // clang-format on
            int count = 0;
            GLXFBConfig* configs = glXChooseFBConfig(display, screen, attributes, &count);
            PbufferConfig best;
            for (int i = 0; i < count && best.config == nullptr; ++i) {
                const bool exact_rgba8 = fbConfigAttribute(display, configs[i], GLX_RED_SIZE) == 8 &&
                                         fbConfigAttribute(display, configs[i], GLX_GREEN_SIZE) == 8 &&
                                         fbConfigAttribute(display, configs[i], GLX_BLUE_SIZE) == 8 &&
                                         fbConfigAttribute(display, configs[i], GLX_ALPHA_SIZE) == 8;
                if (!exact_rgba8 || fbConfigAttribute(display, configs[i], GLX_SAMPLE_BUFFERS) != 0) continue;
                best.config = configs[i];
                best.id = fbConfigAttribute(display, configs[i], GLX_FBCONFIG_ID);
                best.depth = fbConfigAttribute(display, configs[i], GLX_DEPTH_SIZE);
                best.stencil = fbConfigAttribute(display, configs[i], GLX_STENCIL_SIZE);
                best.max_width = fbConfigAttribute(display, configs[i], GLX_MAX_PBUFFER_WIDTH);
                best.max_height = fbConfigAttribute(display, configs[i], GLX_MAX_PBUFFER_HEIGHT);
            }
            if (configs != nullptr) XFree(configs);
            if (best.config != nullptr) return best;
        }
    }
    return unavailable(std::string(kProvider) +
                       ": glXChooseFBConfig found no GLX_PBUFFER_BIT, GLX_RGBA_BIT config "
                       "with exactly RGBA8, depth 24 and one sample on screen " +
                       std::to_string(screen) + " of " + DisplayString(display) +
                       "; run Xvfb with a 24-bit screen (-screen 0 1280x1024x24)");
}

using context_versions::kCompatibilityVersions;
using context_versions::kCoreVersions;
using context_versions::versionName;

bool hasExtension(const char* extensions, const std::string& name) {
    if (extensions == nullptr) return false;
    const std::string list = std::string(" ") + extensions + " ";
    return list.find(" " + name + " ") != std::string::npos;
}

Result<GLXContext> createGlContext(Display* display, int screen, GLXFBConfig config, bool core_profile,
                                   XErrorTrap& trap) {
    const char* extensions = glXQueryExtensionsString(display, screen);
    const bool has_profiles = hasExtension(extensions, "GLX_ARB_create_context") &&
                              hasExtension(extensions, "GLX_ARB_create_context_profile");
    auto create_context_attribs = reinterpret_cast<PFNGLXCREATECONTEXTATTRIBSARBPROC>(
        glXGetProcAddressARB(reinterpret_cast<const GLubyte*>("glXCreateContextAttribsARB")));
    std::string tried = "no GLX_ARB_create_context_profile";
    if (has_profiles && create_context_attribs != nullptr) {
        const auto* begin = core_profile ? std::begin(kCoreVersions) : std::begin(kCompatibilityVersions);
        const auto* end = core_profile ? std::end(kCoreVersions) : std::end(kCompatibilityVersions);
        const int profile =
            core_profile ? GLX_CONTEXT_CORE_PROFILE_BIT_ARB : GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB;
        for (const auto* version = begin; version != end; ++version) {
            std::vector<int> attributes = {GLX_CONTEXT_MAJOR_VERSION_ARB, version->major,
                                           GLX_CONTEXT_MINOR_VERSION_ARB, version->minor};
            // Profiles exist from 3.2; below that the version alone says it.
            if (version->major * 10 + version->minor >= 32) {
                attributes.insert(attributes.end(), {GLX_CONTEXT_PROFILE_MASK_ARB, profile});
            }
            attributes.push_back(None);
            GLXContext context = create_context_attribs(display, config, nullptr, True, attributes.data());
            const std::string error = trap.takeError();
            if (context != nullptr && error.empty()) return context;
            if (context != nullptr) glXDestroyContext(display, context);
            tried = "OpenGL " + versionName(*begin) + ".." + versionName(*version) + " " +
                    (core_profile ? "core" : "compatibility") + ": " +
                    (error.empty() ? std::string("no context, no X error") : error);
        }
    }
    if (core_profile) {
        return unavailable(std::string(kProvider) +
                           ": glXCreateContextAttribsARB gave no OpenGL 3.3+ core profile context (" + tried +
                           "); ask for the compatibility profile instead");
    }
    // GLX 1.3's own: Mesa and NVIDIA answer with their highest compatibility-profile version.
    GLXContext context = glXCreateNewContext(display, config, GLX_RGBA_TYPE, nullptr, True);
    const std::string error = trap.takeError();
    if (context != nullptr && error.empty()) return context;
    if (context != nullptr) glXDestroyContext(display, context);
    return unavailable(std::string(kProvider) + ": no GL context (" + tried + "; glXCreateNewContext: " +
                       (error.empty() ? std::string("returned null") : error) + ")");
}

// A pbuffer of exactly width x height, or the X error that refused it.
Result<GLXPbuffer> createPbuffer(Display* display, GLXFBConfig config, int width, int height) {
    XErrorTrap trap(display);
    const int attributes[] = {GLX_PBUFFER_WIDTH,
                              width,
                              GLX_PBUFFER_HEIGHT,
                              height,
                              GLX_PRESERVED_CONTENTS,
                              True,
                              GLX_LARGEST_PBUFFER,
                              False,
                              None};
    const GLXPbuffer pbuffer = glXCreatePbuffer(display, config, attributes);
    const std::string error = trap.takeError();
    if (pbuffer != 0 && error.empty()) return pbuffer;
    if (pbuffer != 0) glXDestroyPbuffer(display, pbuffer);
    return unavailable(std::string(kProvider) + ": glXCreatePbuffer(" + sizeText(width, height) +
                       ") failed: " + (error.empty() ? std::string("returned None") : error));
}

// An X connection that closes itself, until a context takes it over.
using DisplayConnection = std::unique_ptr<Display, int (*)(Display*)>;

// Owns its X connection (one per context: one context's X errors never land on another's).
class GlxPbufferContext final : public Context {
public:
    GlxPbufferContext(DisplayConnection display, const PbufferConfig& config, int width, int height)
        : display_(display.release()), config_(config), width_(width), height_(height) {}

    ~GlxPbufferContext() override {
        {
            XErrorTrap trap(display_);
            if (context_ != nullptr && (t_bound_context == context_ || glXGetCurrentContext() == context_)) {
                glXMakeContextCurrent(display_, None, None, nullptr);
                t_bound_display = nullptr;
                t_bound_context = nullptr;
            }
            if (pbuffer_ != 0) glXDestroyPbuffer(display_, pbuffer_);
            if (context_ != nullptr) glXDestroyContext(display_, context_);
            trap.takeError();  // nothing to report to from a destructor
        }
        XCloseDisplay(display_);
    }

    GlxPbufferContext(const GlxPbufferContext&) = delete;
    GlxPbufferContext& operator=(const GlxPbufferContext&) = delete;

    const char* provider() const override { return kProvider; }

    std::string description() const override {
        int major = 0, minor = 0;
        glXQueryVersion(display_, &major, &minor);
        const char* vendor = glXGetClientString(display_, GLX_VENDOR);
        std::string text = "GLX " + std::to_string(major) + "." + std::to_string(minor) + " pbuffer " +
                           sizeText(width_, height_) + " on " + DisplayString(display_) + " (vendor " +
                           (vendor != nullptr ? vendor : "unknown") + ", fbconfig " +
                           std::to_string(config_.id) + ": RGBA8, depth " + std::to_string(config_.depth);
        if (config_.stencil > 0) text += ", stencil " + std::to_string(config_.stencil);
        text += direct_ ? ")" : ", indirect rendering: GL is limited to what the X server implements)";
        return text;
    }

    // libglvnd's glXGetProcAddressARB answers for every GL entry point, GL 1.0 included, and
    // needs no current context.
    void* getProcAddress(const char* name) const override {
        return reinterpret_cast<void*>(glXGetProcAddressARB(reinterpret_cast<const GLubyte*>(name)));
    }

    Status makeCurrent() override { return bind(pbuffer_, width_, height_); }

    bool hasDefaultFramebuffer() const override { return true; }

    // A new pbuffer of exactly the new size (not grow-only: glReadPixels of "the whole drawable"
    // must mean width x height). The viewport is left alone, as for any rebind: callers set it.
    Status resizeDefaultFramebuffer(int width, int height) override {
        if (Status checked = checkPbufferResize(kProvider, "GLX", width, height, config_.max_width, config_.max_height);
            !checked)
            return checked;
        if (width == width_ && height == height_) return {};
        auto resized = createPbuffer(display_, config_.config, width, height);
        if (!resized) return resized.error();
        if (t_bound_context == context_) {
            // Bound: finish with the old drawable, bind the new one, and only then let the old go.
            Status status = bind(*resized, width, height);
            if (!status) {
                destroyPbuffer(*resized);
                makeCurrent().ok();  // back to the old pbuffer, which worked
                return status;
            }
        }
        destroyPbuffer(std::exchange(pbuffer_, *resized));
        width_ = width;
        height_ = height;
        return {};
    }

    // GLX has no binding of a pbuffer as a texture (GLX_EXT_texture_from_pixmap is for pixmaps).
    bool drawableBindsToTexture() const override { return false; }

    Status createContextAndDrawable(int screen, bool core_profile) {
        {
            XErrorTrap trap(display_);
            auto context = createGlContext(display_, screen, config_.config, core_profile, trap);
            if (!context) return context.error();
            context_ = *context;
            direct_ = glXIsDirect(display_, context_) == True;
        }
        auto pbuffer = createPbuffer(display_, config_.config, width_, height_);
        if (!pbuffer) return pbuffer.error();
        pbuffer_ = *pbuffer;
        return {};
    }

private:
    Status bind(GLXDrawable drawable, int width, int height) {
        XErrorTrap trap(display_);
        // libglvnd and Mesa return early when this context and drawable are already current, but
        // the GL dispatch they set is shared with EGL and OSMesa and may have been taken over
        // since. Releasing first forces a real bind.
        if (glXGetCurrentContext() == context_) glXMakeContextCurrent(display_, None, None, nullptr);
        const bool bound = glXMakeContextCurrent(display_, drawable, drawable, context_) == True;
        const std::string error = trap.takeError();
        if (!bound || !error.empty()) {
            glXMakeContextCurrent(display_, None, None, nullptr);
            trap.takeError();
            t_bound_display = nullptr;
            t_bound_context = nullptr;
            return unavailable(std::string(kProvider) + ": glXMakeContextCurrent with a " +
                               sizeText(width, height) +
                               " pbuffer failed: " + (error.empty() ? std::string("returned False") : error));
        }
        t_bound_display = display_;
        t_bound_context = context_;
        return {};
    }

    void destroyPbuffer(GLXPbuffer pbuffer) {
        XErrorTrap trap(display_);
        glXDestroyPbuffer(display_, pbuffer);
        trap.takeError();  // a pbuffer the server already dropped is gone either way
    }

    Display* display_;
    PbufferConfig config_;
    GLXContext context_ = nullptr;
    GLXPbuffer pbuffer_ = 0;
    int width_;
    int height_;
    bool direct_ = true;
};

}  // namespace

// Leaves the context this provider has bound on this thread, if any, so another can bind.
void releaseCurrentGlxPbufferContext() {
    if (t_bound_display == nullptr) return;
    XErrorTrap trap(t_bound_display);
    glXMakeContextCurrent(t_bound_display, None, None, nullptr);
    trap.takeError();
    t_bound_display = nullptr;
    t_bound_context = nullptr;
}

Result<std::unique_ptr<Context>> createGlxPbufferContext(const ContextOptions& options) {
    const char* display_name = std::getenv("DISPLAY");
    if (display_name == nullptr || *display_name == '\0') {
        return unavailable("glx: no X display (DISPLAY is unset); run under Xvfb or xvfb-run");
    }
    if (Status checked = checkRequestedPbufferSize(kProvider, options.width, options.height); !checked)
        return checked.error();
    DisplayConnection connection(XOpenDisplay(nullptr), XCloseDisplay);
    Display* display = connection.get();
    if (display == nullptr) {
        return unavailable(std::string(kProvider) + ": XOpenDisplay(\"" + display_name +
                           "\") failed: no X server there (or no access); start Xvfb or use xvfb-run");
    }
    const int screen = DefaultScreen(display);

    int major = 0, minor = 0;
    if (!glXQueryVersion(display, &major, &minor)) {
        return unavailable(std::string(kProvider) + ": the X server on " + display_name +
                           " has no GLX extension; start Xvfb with GLX (the default), or use egl-pbuffer");
    }
    if (major < 1 || (major == 1 && minor < 3)) {
        return unavailable(std::string(kProvider) + ": GLX " + std::to_string(major) + "." +
                           std::to_string(minor) + " on " + display_name +
                           "; pbuffers need GLX 1.3; use egl-pbuffer or osmesa");
    }
    auto config = choosePbufferConfig(display, screen);
    if (!config) return config.error();
    if (Status checked = checkPbufferMaximum(kProvider, "GLX", options.width, options.height, config->max_width,
                                             config->max_height);
        !checked)
        return checked.error();
    auto context =
        std::make_unique<GlxPbufferContext>(std::move(connection), *config, options.width, options.height);
    SYNVIS_TRY(context->createContextAndDrawable(screen, options.core_profile));
    SYNVIS_TRY(context->makeCurrent());
    return std::unique_ptr<Context>(std::move(context));
}

}  // namespace synvis::context_detail
