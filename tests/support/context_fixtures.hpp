// What the context suites (test_contexts.cpp, test_pbuffer_contexts.cpp) share: a context made and
// made current, the GL 1.x entry points they call through the context's own getProcAddress, a
// clear-and-read-back of the default framebuffer, and a probe per context that checks, after every
// makeCurrent, that GL answers with that context's state (and drawable), across every ordered pair.
// Header-only: the build compiles tests/*.cpp and tests/truth/*.cpp only.
#pragma once
#include <GL/gl.h>
#include <doctest/doctest.h>

#include <array>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/rhi/context.hpp"

#ifndef GL_CONTEXT_PROFILE_MASK
#define GL_CONTEXT_PROFILE_MASK 0x9126
#endif
#ifndef GL_CONTEXT_CORE_PROFILE_BIT
#define GL_CONTEXT_CORE_PROFILE_BIT 0x00000001
#endif
#ifndef GL_MAJOR_VERSION
#define GL_MAJOR_VERSION 0x821B
#endif

namespace synvis::testing {

inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

inline bool haveXDisplay() {
    const char* display = std::getenv("DISPLAY");
    return display != nullptr && *display != '\0';
}

// The provider table's order: auto's providers first, then the pbuffer ones (only ever named).
inline void checkProviderTable() {
    const char* const expected[] = {"egl-device", "egl", "osmesa", "glfw", "egl-pbuffer", "glx"};
    const auto& providers = contextProviders();
    REQUIRE(providers.size() == std::size(expected));
    for (std::size_t i = 0; i < providers.size(); ++i) {
        INFO("provider ", i);
        CHECK(std::string(providers[i].name) == expected[i]);
    }
}

// A provider left out of the build refuses and names the CMake option that builds it.
inline void checkNotBuiltIn(const std::string& provider, const std::string& option) {
    auto created = createContext(provider, {});
    REQUIRE(!created.ok());
    CHECK(contains(created.error().message, "not built in (configure with -D" + option + "=ON)"));
}

// Whether egl-device finds a device other than Mesa's software one (auto takes only such a device).
inline bool eglDeviceIsHardware() {
    auto device = createContext("egl-device", {});
    return device.ok() && !contains((*device)->description(), "software device");
}

// Without DISPLAY an X provider refuses, Unavailable, saying how to get one: that refusal's message,
// checked; empty where there is a display.
inline std::string refusalWithoutXDisplay(const std::string& provider) {
    if (haveXDisplay()) return {};
    auto created = createContext(provider, {});
    REQUIRE(!created.ok());
    CHECK(created.error().kind == ErrorKind::Unavailable);
    CHECK(created.error().message == provider + ": no X display (DISPLAY is unset); run under Xvfb or xvfb-run");
    return created.error().message;
}

inline void requireMakeCurrent(Context& context) {
    const Status status = context.makeCurrent();
    INFO(std::string(context.provider()),
         ".makeCurrent(): ", status ? std::string("ok") : status.error().message);
    REQUIRE(status.ok());
}

// The GL 1.x entry points these tests call, from the context's own getProcAddress.
struct DrawableGl {
    void(APIENTRY* viewport)(GLint, GLint, GLsizei, GLsizei) = nullptr;
    void(APIENTRY* clear_color)(GLfloat, GLfloat, GLfloat, GLfloat) = nullptr;
    void(APIENTRY* clear)(GLbitfield) = nullptr;
    void(APIENTRY* enable)(GLenum) = nullptr;
    void(APIENTRY* disable)(GLenum) = nullptr;
    void(APIENTRY* scissor)(GLint, GLint, GLsizei, GLsizei) = nullptr;
    void(APIENTRY* pixel_storei)(GLenum, GLint) = nullptr;
    void(APIENTRY* read_pixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*) = nullptr;
    void(APIENTRY* gen_textures)(GLsizei, GLuint*) = nullptr;
    void(APIENTRY* bind_texture)(GLenum, GLuint) = nullptr;
    void(APIENTRY* delete_textures)(GLsizei, const GLuint*) = nullptr;
    void(APIENTRY* tex_image_2d)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum,
                                 const void*) = nullptr;
    void(APIENTRY* copy_tex_sub_image_2d)(GLenum, GLint, GLint, GLint, GLint, GLint, GLsizei,
                                          GLsizei) = nullptr;
    void(APIENTRY* get_tex_image)(GLenum, GLint, GLenum, GLenum, void*) = nullptr;
    void(APIENTRY* get_floatv)(GLenum, GLfloat*) = nullptr;
    void(APIENTRY* get_integerv)(GLenum, GLint*) = nullptr;
    const GLubyte*(APIENTRY* get_string)(GLenum) = nullptr;
    GLenum(APIENTRY* get_error)() = nullptr;

    template <class Fn>
    static void load(const Context& context, const char* name, Fn* function) {
        INFO(std::string(context.provider()), ": getProcAddress(\"", std::string(name), "\")");
        void* address = context.getProcAddress(name);
        REQUIRE(address != nullptr);
        *function = reinterpret_cast<Fn>(address);
    }

    explicit DrawableGl(const Context& context) {
        load(context, "glViewport", &viewport);
        load(context, "glClearColor", &clear_color);
        load(context, "glClear", &clear);
        load(context, "glEnable", &enable);
        load(context, "glDisable", &disable);
        load(context, "glScissor", &scissor);
        load(context, "glPixelStorei", &pixel_storei);
        load(context, "glReadPixels", &read_pixels);
        load(context, "glGenTextures", &gen_textures);
        load(context, "glBindTexture", &bind_texture);
        load(context, "glDeleteTextures", &delete_textures);
        load(context, "glTexImage2D", &tex_image_2d);
        load(context, "glCopyTexSubImage2D", &copy_tex_sub_image_2d);
        load(context, "glGetTexImage", &get_tex_image);
        load(context, "glGetFloatv", &get_floatv);
        load(context, "glGetIntegerv", &get_integerv);
        load(context, "glGetString", &get_string);
        load(context, "glGetError", &get_error);
    }

    std::string string(GLenum name) const {
        const GLubyte* text = get_string(name);
        return text != nullptr ? reinterpret_cast<const char*>(text) : "";
    }

    int integer(GLenum name) const {
        GLint value = 0;
        get_integerv(name, &value);
        return value;
    }
};

// Creates `provider`, makes it current, checks that GL_VERSION and GL_RENDERER answer, and says
// what the context is.
inline std::unique_ptr<Context> createWorking(const std::string& provider, ContextOptions options = {}) {
    auto created = createContext(provider, options);
    INFO("createContext(\"", provider, "\"): ", created ? std::string("ok") : created.error().message);
    REQUIRE(created.ok());
    std::unique_ptr<Context> context = std::move(*created);
    requireMakeCurrent(*context);
    const DrawableGl gl(*context);
    CHECK(!gl.string(GL_VERSION).empty());
    CHECK(!gl.string(GL_RENDERER).empty());
    MESSAGE(provider, ": ", context->description());
    return context;
}

// A core profile context of `provider`, checked to be one.
inline std::unique_ptr<Context> createWorkingCoreProfile(const std::string& provider) {
    ContextOptions options;
    options.core_profile = true;
    auto context = createWorking(provider, options);
    CHECK(DrawableGl(*context).integer(GL_CONTEXT_PROFILE_MASK) == GL_CONTEXT_CORE_PROFILE_BIT);
    return context;
}

struct Rgba8 {
    unsigned char r, g, b, a;
};

inline Rgba8 toBytes(const float colour[4]) {
    auto byte = [](float v) { return static_cast<unsigned char>(v * 255.0f + 0.5f); };
    return {byte(colour[0]), byte(colour[1]), byte(colour[2]), byte(colour[3])};
}

inline std::vector<unsigned char> readDrawable(const DrawableGl& gl, int width, int height) {
    // Zeros where nothing was read: a drawable smaller than asked shows up as wrong pixels.
    std::vector<unsigned char> pixels(static_cast<std::size_t>(width) * height * 4, 0);
    gl.pixel_storei(GL_PACK_ALIGNMENT, 1);
    gl.read_pixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    return pixels;
}

// Pixels that are not `expected` (within one level per channel: float to 8-bit rounding is the
// implementation's) inside [x0, x1) x [y0, y1) of a width-wide RGBA image.
inline std::size_t wrongPixels(const std::vector<unsigned char>& pixels, int width, int x0, int y0, int x1, int y1,
                               Rgba8 expected) {
    auto off = [](unsigned char got, unsigned char want) { return got > want + 1 || got + 1 < want; };
    std::size_t wrong = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            const unsigned char* p = &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
            if (off(p[0], expected.r) || off(p[1], expected.g) || off(p[2], expected.b) || off(p[3], expected.a))
                ++wrong;
        }
    }
    return wrong;
}

// Clears the whole default framebuffer to `colour` and reads all of it back: every pixel is `colour`.
inline void checkClearAndReadBack(const Context& context, int width, int height, const float colour[4]) {
    const DrawableGl gl(context);
    gl.viewport(0, 0, width, height);
    gl.clear_color(colour[0], colour[1], colour[2], colour[3]);
    gl.clear(GL_COLOR_BUFFER_BIT);
    const std::vector<unsigned char> pixels = readDrawable(gl, width, height);
    CHECK(gl.get_error() == GL_NO_ERROR);
    INFO(std::string(context.provider()), ": the whole ", width, "x", height, " default framebuffer read back");
    CHECK(wrongPixels(pixels, width, 0, 0, width, height, toBytes(colour)) == 0);
}

// Resized to 120x80 while another provider's context is bound: the new drawable is used from the
// next bind, and all of it reads back as `colour`.
inline void checkResizedWhileOtherBound(Context& context, const float colour[4]) {
    {
        auto other = createWorking("egl");
        REQUIRE(context.resizeDefaultFramebuffer(120, 80).ok());
    }
    requireMakeCurrent(context);
    checkClearAndReadBack(context, 120, 80, colour);
}

// One context of a switching test: its own clear colour, and its own drawable where it has one.
struct SwitchProbe {
    Context* context;
    float colour[4];
    bool has_drawable = false;

    void setUp() {
        requireMakeCurrent(*context);
        const DrawableGl gl(*context);
        gl.clear_color(colour[0], colour[1], colour[2], colour[3]);
        has_drawable = context->hasDefaultFramebuffer();
        if (has_drawable) {
            gl.viewport(0, 0, 64, 64);
            gl.clear(GL_COLOR_BUFFER_BIT);
        }
    }

    // Makes the context current; GL must answer with this context's state and drawable.
    void checkCurrent(int round) {
        requireMakeCurrent(*context);
        const DrawableGl gl(*context);
        GLfloat seen[4] = {-1, -1, -1, -1};
        gl.get_floatv(GL_COLOR_CLEAR_VALUE, seen);
        INFO("round ", round, ": after ", std::string(context->provider()),
             ".makeCurrent() GL_COLOR_CLEAR_VALUE is (", seen[0], ", ", seen[1], ", ", seen[2], "), expected (",
             colour[0], ", ", colour[1], ", ", colour[2], ")");
        for (int c = 0; c < 4; ++c) CHECK(seen[c] == doctest::Approx(colour[c]).epsilon(1e-3));
        if (has_drawable) {
            const std::vector<unsigned char> pixels = readDrawable(gl, 64, 64);
            CHECK(wrongPixels(pixels, 64, 0, 0, 64, 64, toBytes(colour)) == 0);
        }
    }
};

// Every ordered pair of `probes`, and each second one twice in a row, for `rounds` rounds: without a
// real bind, a context made current after another provider's would answer with that one's state or
// drawable.
inline void checkSwitchingBetween(std::vector<SwitchProbe>& probes, int rounds = 2) {
    REQUIRE(probes.size() >= 2);
    for (SwitchProbe& probe : probes) probe.setUp();
    for (int round = 0; round < rounds; ++round) {
        for (SwitchProbe& from : probes) {
            for (SwitchProbe& to : probes) {
                from.checkCurrent(round);
                to.checkCurrent(round);
                to.checkCurrent(round);
            }
        }
    }
}

// A working context per (provider, clear colour), switched between in that order by checkSwitchingBetween.
inline void checkSwitchingBetweenProviders(const std::vector<std::pair<std::string, std::array<float, 4>>>& providers,
                                           int rounds) {
    std::vector<std::unique_ptr<Context>> contexts;
    std::vector<SwitchProbe> probes;
    for (const auto& [provider, colour] : providers) {
        contexts.push_back(createWorking(provider));
        probes.push_back({contexts.back().get(), {colour[0], colour[1], colour[2], colour[3]}});
    }
    checkSwitchingBetween(probes, rounds);
}

}  // namespace synvis::testing
