// "egl-pbuffer": an EGL pbuffer surface as the default framebuffer, for the rtt-copy back end that
// draws every pass into the drawable (no framebuffer objects) and copies it into textures. The
// display is Mesa's surfaceless platform where EGL has it (no X server, no device node), else the
// default display (NVIDIA's EGL gives a headless one).
#include <GL/gl.h>  // for the bind-to-texture probe; entry points come from eglGetProcAddress

#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "backends/context/egl_common.hpp"
#include "legacy/pbuffer_sizes.hpp"

namespace synvis::context_detail {

namespace {

constexpr const char* kProvider = "egl-pbuffer";

struct OpenedDisplay {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string where;  // "surfaceless platform", "default display"
};

Result<OpenedDisplay> openDisplay() {
    if (egl::hasClientExtension("EGL_MESA_platform_surfaceless")) {
        PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;
        SYNVIS_TRY(egl::loadGetPlatformDisplay(kProvider, &get_platform_display));
        EGLDisplay display =
            get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display == EGL_NO_DISPLAY) {
            return unavailable(
                std::string(kProvider) +
                ": eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA) failed: " + egl::lastError());
        }
        return OpenedDisplay{display, "surfaceless platform"};
    }
    // Not Mesa: the default display is headless where the vendor's EGL supports that (NVIDIA).
    EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display == EGL_NO_DISPLAY) {
        return unavailable(
            std::string(kProvider) +
            ": EGL has no EGL_MESA_platform_surfaceless and eglGetDisplay(EGL_DEFAULT_DISPLAY) "
            "failed: " +
            egl::lastError() + "; try osmesa, or glx under Xvfb");
    }
    return OpenedDisplay{display, "default display"};
}

EGLint configAttribute(EGLDisplay display, EGLConfig config, EGLint attribute) {
    EGLint value = 0;
    if (!eglGetConfigAttrib(display, config, attribute, &value)) return 0;
    return value;
}

struct PbufferConfig {
    EGLConfig config = nullptr;
    EGLint id = 0;
    EGLint depth = 0;
    EGLint stencil = 0;
    EGLint max_width = 0;
    EGLint max_height = 0;
    bool binds_rgba = false;  // EGL_BIND_TO_TEXTURE_RGBA: what the config claims, not yet tried
};

PbufferConfig describeConfig(EGLDisplay display, EGLConfig config) {
    PbufferConfig described;
    described.config = config;
    described.id = configAttribute(display, config, EGL_CONFIG_ID);
    described.depth = configAttribute(display, config, EGL_DEPTH_SIZE);
    described.stencil = configAttribute(display, config, EGL_STENCIL_SIZE);
    described.max_width = configAttribute(display, config, EGL_MAX_PBUFFER_WIDTH);
    described.max_height = configAttribute(display, config, EGL_MAX_PBUFFER_HEIGHT);
    described.binds_rgba = configAttribute(display, config, EGL_BIND_TO_TEXTURE_RGBA) == EGL_TRUE;
    return described;
}

// Exactly RGBA8 (ID colours and digit encodings are read back byte for byte), depth 24, single
// sample (an averaged ID is a wrong ID); stencil 8 and EGL_BIND_TO_TEXTURE_RGBA where some config
// has them. eglChooseConfig sorts deeper colour and more samples no later than what was asked, so
// its list is filtered rather than trusted.
Result<PbufferConfig> choosePbufferConfig(EGLDisplay display) {
    std::string last_error = "no config matched";
    for (const EGLint stencil : {8, 0}) {
        // clang-format off
        const EGLint attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                     EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                     EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, stencil, EGL_SAMPLE_BUFFERS, 0,
                                     EGL_NONE};
        // clang-format on
        EGLint count = 0;
        if (!eglChooseConfig(display, attributes, nullptr, 0, &count) || count <= 0) {
            const EGLint error = eglGetError();
            if (error != EGL_SUCCESS) last_error = egl::errorName(error);
            continue;
        }
        std::vector<EGLConfig> configs(static_cast<std::size_t>(count));
        if (!eglChooseConfig(display, attributes, configs.data(), count, &count)) {
            last_error = egl::lastError();
            continue;
        }
        configs.resize(static_cast<std::size_t>(count));
        const PbufferConfig* best = nullptr;
        std::vector<PbufferConfig> usable;
        for (EGLConfig config : configs) {
            const bool exact_rgba8 = configAttribute(display, config, EGL_RED_SIZE) == 8 &&
                                     configAttribute(display, config, EGL_GREEN_SIZE) == 8 &&
                                     configAttribute(display, config, EGL_BLUE_SIZE) == 8 &&
                                     configAttribute(display, config, EGL_ALPHA_SIZE) == 8;
            if (exact_rgba8 && configAttribute(display, config, EGL_SAMPLES) <= 1) {
                usable.push_back(describeConfig(display, config));
            }
        }
        for (const PbufferConfig& candidate : usable) {
            const bool better =
                best == nullptr || (candidate.binds_rgba && !best->binds_rgba) ||
                (candidate.binds_rgba == best->binds_rgba && candidate.depth == 24 && best->depth != 24);
            if (better) best = &candidate;
        }
        if (best != nullptr) return *best;
        last_error = "configs matched, none exactly RGBA8 single-sampled";
    }
    return unavailable(std::string(kProvider) +
                       ": eglChooseConfig found no OpenGL pbuffer config with RGBA8 and depth 24 (" +
                       last_error + "); use osmesa, or egl with framebuffer objects");
}

// A pbuffer of exactly width x height; with `texture`, one that eglBindTexImage may bind as a
// GL_TEXTURE_2D RGBA image.
EGLSurface createPbuffer(EGLDisplay display, EGLConfig config, int width, int height, bool texture) {
    std::vector<EGLint> attributes = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_LARGEST_PBUFFER, EGL_FALSE};
    if (texture) {
        attributes.insert(attributes.end(),
                          {EGL_TEXTURE_FORMAT, EGL_TEXTURE_RGBA, EGL_TEXTURE_TARGET, EGL_TEXTURE_2D});
    }
    attributes.push_back(EGL_NONE);
    return eglCreatePbufferSurface(display, config, attributes.data());
}

// The GL entry points the bind-to-texture probe calls.
struct ProbeGl {
    void(APIENTRY* clear_color)(GLfloat, GLfloat, GLfloat, GLfloat) = nullptr;
    void(APIENTRY* clear)(GLbitfield) = nullptr;
    void(APIENTRY* finish)() = nullptr;
    void(APIENTRY* get_floatv)(GLenum, GLfloat*) = nullptr;
    void(APIENTRY* get_integerv)(GLenum, GLint*) = nullptr;
    void(APIENTRY* gen_textures)(GLsizei, GLuint*) = nullptr;
    void(APIENTRY* bind_texture)(GLenum, GLuint) = nullptr;
    void(APIENTRY* delete_textures)(GLsizei, const GLuint*) = nullptr;
    void(APIENTRY* get_tex_image)(GLenum, GLint, GLenum, GLenum, void*) = nullptr;
    GLenum(APIENTRY* get_error)() = nullptr;

    template <class Fn>
    static bool load(const Context& context, const char* name, Fn* function) {
        *function = reinterpret_cast<Fn>(context.getProcAddress(name));
        return *function != nullptr;
    }

    bool load(const Context& context) {
        return load(context, "glClearColor", &clear_color) && load(context, "glClear", &clear) &&
               load(context, "glFinish", &finish) && load(context, "glGetFloatv", &get_floatv) &&
               load(context, "glGetIntegerv", &get_integerv) &&
               load(context, "glGenTextures", &gen_textures) &&
               load(context, "glBindTexture", &bind_texture) &&
               load(context, "glDeleteTextures", &delete_textures) &&
               load(context, "glGetTexImage", &get_tex_image) && load(context, "glGetError", &get_error);
    }
};

struct BindToTexture {
    bool works = false;
    std::string why;  // for the description: "yes (...)" / "no (...)"
};

class EglPbufferContext final : public Context {
public:
    EglPbufferContext(const egl::InitializedDisplay& display, const PbufferConfig& config, EGLContext context,
                      int width, int height, std::string where, bool all_proc_addresses)
        : display_(display.display),
          egl_major_(display.major),
          egl_minor_(display.minor),
          config_(config),
          context_(context),
          width_(width),
          height_(height),
          where_(std::move(where)),
          proc_addresses_(all_proc_addresses) {}

    ~EglPbufferContext() override {
        eglBindAPI(EGL_OPENGL_API);
        if (eglGetCurrentContext() == context_) {
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        }
        if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
        eglDestroyContext(display_, context_);
        egl::releaseDisplay(display_);
    }

    EglPbufferContext(const EglPbufferContext&) = delete;
    EglPbufferContext& operator=(const EglPbufferContext&) = delete;

    const char* provider() const override { return kProvider; }

    std::string description() const override {
        const char* vendor = eglQueryString(display_, EGL_VENDOR);
        std::string text = "EGL " + std::to_string(egl_major_) + "." + std::to_string(egl_minor_) + " (" +
                           (vendor != nullptr ? vendor : "unknown vendor") + "), " + where_ + ", " +
                           sizeText(width_, height_) + " pbuffer (config " + std::to_string(config_.id) +
                           ": RGBA8, depth " + std::to_string(config_.depth);
        if (config_.stencil > 0) text += ", stencil " + std::to_string(config_.stencil);
        text += "); bind-to-texture: " + bind_to_texture_.why;
        return text;
    }

    void* getProcAddress(const char* name) const override { return proc_addresses_.get(name); }

    Status makeCurrent() override { return bind(surface_, width_, height_); }

    bool hasDefaultFramebuffer() const override { return true; }

    // A new pbuffer of exactly the new size (not grow-only: glReadPixels of "the whole drawable"
    // must mean width x height). The viewport is left alone, as for any rebind: callers set it.
    Status resizeDefaultFramebuffer(int width, int height) override {
        if (Status checked = checkPbufferResize(kProvider, "EGL", width, height, config_.max_width, config_.max_height);
            !checked)
            return checked;
        if (width == width_ && height == height_) return {};
        EGLSurface resized = createPbuffer(display_, config_.config, width, height, texture_pbuffer_);
        if (resized == EGL_NO_SURFACE) {
            return unavailable(std::string(kProvider) + ": eglCreatePbufferSurface(" +
                               sizeText(width, height) + ") failed: " + egl::lastError() + "; the old " +
                               sizeText(width_, height_) + " pbuffer is kept");
        }
        eglBindAPI(EGL_OPENGL_API);
        if (eglGetCurrentContext() == context_) {
            // Bound: finish with the old drawable, bind the new one, and only then let the old go.
            Status status = bind(resized, width, height);
            if (!status) {
                eglDestroySurface(display_, resized);
                makeCurrent().ok();  // back to the old pbuffer, which worked
                return status;
            }
        }
        eglDestroySurface(display_, std::exchange(surface_, resized));
        width_ = width;
        height_ = height;
        return {};
    }

    bool drawableBindsToTexture() const override { return bind_to_texture_.works; }

    // The drawable; with a texture format where the config allows it, so that bind-to-texture is
    // a property of the drawable handed out, not only of a probe surface.
    Status createDrawable() {
        if (config_.binds_rgba) {
            surface_ = createPbuffer(display_, config_.config, width_, height_, /*texture=*/true);
            if (surface_ != EGL_NO_SURFACE) {
                texture_pbuffer_ = true;
            } else {
                texture_pbuffer_error_ = egl::lastError();
            }
        }
        if (surface_ == EGL_NO_SURFACE) {
            surface_ = createPbuffer(display_, config_.config, width_, height_, /*texture=*/false);
        }
        if (surface_ == EGL_NO_SURFACE) {
            return unavailable(std::string(kProvider) + ": eglCreatePbufferSurface(" +
                               sizeText(width_, height_) + ") failed: " + egl::lastError());
        }
        return {};
    }

    // Tried, not taken from the config: a config may claim EGL_BIND_TO_TEXTURE_RGBA and
    // eglBindTexImage succeed while the texture does not hold what was drawn. Needs the context
    // current on its drawable; leaves it so, with the GL state it found.
    void probeBindToTexture() {
        bind_to_texture_ = tryBindToTexture();
        if (!bind_to_texture_.works) bind_to_texture_.why += "; passes copy with glCopyTexSubImage2D";
    }

private:
    Status bind(EGLSurface surface, int width, int height) {
        eglBindAPI(EGL_OPENGL_API);
        // Mesa's eglMakeCurrent returns early when this context and surface are already EGL's
        // current ones, but the GL dispatch it would set is shared (libglapi) with OSMesa and GLX
        // and may have been taken over since. Releasing first forces a real bind.
        if (eglGetCurrentContext() == context_) {
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        }
        if (!eglMakeCurrent(display_, surface, surface, context_)) {
            return unavailable(std::string(kProvider) + ": eglMakeCurrent with a " + sizeText(width, height) +
                               " pbuffer failed: " + egl::lastError());
        }
        return {};
    }

    BindToTexture tryBindToTexture() {
        if (!config_.binds_rgba) {
            return {false, "no (no usable pbuffer config has EGL_BIND_TO_TEXTURE_RGBA)"};
        }
        if (!texture_pbuffer_) {
            return {false,
                    "no (EGL_BIND_TO_TEXTURE_RGBA is EGL_TRUE, but eglCreatePbufferSurface with "
                    "EGL_TEXTURE_RGBA/EGL_TEXTURE_2D failed: " +
                        texture_pbuffer_error_ + ")"};
        }
        ProbeGl gl;
        if (!gl.load(*this)) return {false, "no (a GL entry point for the probe is missing)"};

        constexpr int kSide = 4;
        EGLSurface probe = createPbuffer(display_, config_.config, kSide, kSide, /*texture=*/true);
        if (probe == EGL_NO_SURFACE) {
            return {false,
                    "no (a 4x4 EGL_TEXTURE_RGBA pbuffer could not be created: " + egl::lastError() + ")"};
        }
        GLfloat saved_clear[4] = {0, 0, 0, 0};
        GLint saved_texture = 0;
        gl.get_floatv(GL_COLOR_CLEAR_VALUE, saved_clear);
        gl.get_integerv(GL_TEXTURE_BINDING_2D, &saved_texture);

        const unsigned char expected[4] = {51, 102, 153, 255};  // 0.2, 0.4, 0.6, 1.0
        BindToTexture result{false, ""};
        const Status drawn = bind(probe, kSide, kSide);
        if (drawn) {
            gl.clear_color(0.2f, 0.4f, 0.6f, 1.0f);
            gl.clear(GL_COLOR_BUFFER_BIT);
            gl.finish();
        }
        const Status back = makeCurrent();
        GLuint texture = 0;
        gl.gen_textures(1, &texture);
        gl.bind_texture(GL_TEXTURE_2D, texture);
        if (!drawn) {
            result.why = "no (could not draw into a texture pbuffer: " + drawn.error().message + ")";
        } else if (!back) {
            result.why = "no (could not rebind the drawable after the probe: " + back.error().message + ")";
        } else if (!eglBindTexImage(display_, probe, EGL_BACK_BUFFER)) {
            result.why =
                "no (EGL_BIND_TO_TEXTURE_RGBA is EGL_TRUE, but eglBindTexImage failed: " + egl::lastError() +
                ")";
        } else {
            std::vector<unsigned char> pixels(kSide * kSide * 4, 7);
            gl.get_tex_image(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
            eglReleaseTexImage(display_, probe, EGL_BACK_BUFFER);
            bool same = true;
            for (std::size_t i = 0; i < pixels.size(); ++i) {
                if (std::abs(pixels[i] - expected[i % 4]) > 1) same = false;
            }
            if (same) {
                result = {true, "yes (EGL_BIND_TO_TEXTURE_RGBA, eglBindTexImage gives the drawn pixels)"};
            } else {
                result.why =
                    "no (EGL_BIND_TO_TEXTURE_RGBA is EGL_TRUE and eglBindTexImage succeeds, but the "
                    "bound texture reads back (" +
                    std::to_string(pixels[0]) + ", " + std::to_string(pixels[1]) + ", " +
                    std::to_string(pixels[2]) + ", " + std::to_string(pixels[3]) +
                    ") where (51, 102, 153, 255) was drawn)";
            }
        }
        gl.bind_texture(GL_TEXTURE_2D, static_cast<GLuint>(saved_texture));
        gl.delete_textures(1, &texture);
        gl.clear_color(saved_clear[0], saved_clear[1], saved_clear[2], saved_clear[3]);
        while (gl.get_error() != GL_NO_ERROR) {
        }  // the probe's GL errors are its answer, not the caller's
        eglDestroySurface(display_, probe);
        return result;
    }

    EGLDisplay display_;
    EGLint egl_major_;
    EGLint egl_minor_;
    PbufferConfig config_;
    EGLContext context_;
    EGLSurface surface_ = EGL_NO_SURFACE;
    int width_;
    int height_;
    std::string where_;
    bool texture_pbuffer_ = false;  // surface_ was created with EGL_TEXTURE_RGBA / EGL_TEXTURE_2D
    std::string texture_pbuffer_error_;
    BindToTexture bind_to_texture_;
    egl::ProcAddresses proc_addresses_;
};

}  // namespace

Result<std::unique_ptr<Context>> createEglPbufferContext(const ContextOptions& options) {
    if (Status checked = checkRequestedPbufferSize(kProvider, options.width, options.height); !checked)
        return checked.error();
    auto opened = openDisplay();
    if (!opened) return opened.error();
    auto initialized = egl::acquireDisplay(opened->display, kProvider);
    if (!initialized) return initialized.error();
    // Until the context owns it, failures give the display reference back here.
    struct DisplayGuard {
        EGLDisplay display;
        ~DisplayGuard() {
            if (display != EGL_NO_DISPLAY) egl::releaseDisplay(display);
        }
    } guard{initialized->display};

    if (!eglBindAPI(EGL_OPENGL_API)) {
        return unavailable(std::string(kProvider) + ": eglBindAPI(EGL_OPENGL_API) failed: " +
                           egl::lastError() + "; this EGL has no desktop OpenGL");
    }
    auto config = choosePbufferConfig(initialized->display);
    if (!config) return config.error();
    if (Status checked = checkPbufferMaximum(kProvider, "EGL", options.width, options.height, config->max_width,
                                             config->max_height);
        !checked)
        return checked.error();
    auto gl_context = egl::createGlContext(*initialized, config->config, options.core_profile, kProvider);
    if (!gl_context) return gl_context.error();

    const char* extensions = eglQueryString(initialized->display, EGL_EXTENSIONS);
    const bool all_proc_addresses = egl::hasExtension(extensions, "EGL_KHR_get_all_proc_addresses") ||
                                    egl::hasClientExtension("EGL_KHR_client_get_all_proc_addresses");
    auto context = std::make_unique<EglPbufferContext>(*initialized, *config, *gl_context, options.width,
                                                       options.height, opened->where, all_proc_addresses);
    guard.display = EGL_NO_DISPLAY;  // the context releases it now
    SYNVIS_TRY(context->createDrawable());
    // Bound first to its own drawable: the first bind sets the viewport to the drawable's size.
    SYNVIS_TRY(context->makeCurrent());
    context->probeBindToTexture();
    return std::unique_ptr<Context>(std::move(context));
}

}  // namespace synvis::context_detail
