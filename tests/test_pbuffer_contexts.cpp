// The pbuffer providers for the rtt-copy back end (egl-pbuffer, glx): each draws into its own
// drawable with no framebuffer object, resizes it, copies it into a texture with
// glCopyTexSubImage2D, and keeps its state when made current among other providers' contexts.
#include <GL/gl.h>
#include <GL/glext.h>
#include <doctest/doctest.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/rhi/context.hpp"

namespace {

using synvis::Context;
using synvis::ContextOptions;
using synvis::ErrorKind;
using synvis::Status;

#ifndef GL_CONTEXT_PROFILE_MASK
#define GL_CONTEXT_PROFILE_MASK 0x9126
#endif
#ifndef GL_CONTEXT_CORE_PROFILE_BIT
#define GL_CONTEXT_CORE_PROFILE_BIT 0x00000001
#endif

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
        load(context, "glGetError", &get_error);
    }
};

struct Rgba8 {
    unsigned char r, g, b, a;
};

// Exactly representable in 8 bits, so the read-back is exact on any implementation.
Rgba8 toBytes(const float colour[4]) {
    auto byte = [](float v) { return static_cast<unsigned char>(v * 255.0f + 0.5f); };
    return {byte(colour[0]), byte(colour[1]), byte(colour[2]), byte(colour[3])};
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

[[maybe_unused]] bool haveXDisplay() {
    const char* display = std::getenv("DISPLAY");
    return display != nullptr && *display != '\0';
}

void requireMakeCurrent(Context& context) {
    const Status status = context.makeCurrent();
    INFO(std::string(context.provider()),
         ".makeCurrent(): ", status ? std::string("ok") : status.error().message);
    REQUIRE(status.ok());
}

std::unique_ptr<Context> createWorking(const std::string& provider, ContextOptions options = {}) {
    auto created = synvis::createContext(provider, options);
    INFO("createContext(\"", provider, "\"): ", created ? std::string("ok") : created.error().message);
    REQUIRE(created.ok());
    std::unique_ptr<Context> context = std::move(*created);
    requireMakeCurrent(*context);
    MESSAGE(provider, ": ", context->description());
    return context;
}

std::vector<unsigned char> readDrawable(const DrawableGl& gl, int width, int height) {
    // Zeros where nothing was read: a drawable smaller than asked shows up as wrong pixels.
    std::vector<unsigned char> pixels(static_cast<std::size_t>(width) * height * 4, 0);
    gl.pixel_storei(GL_PACK_ALIGNMENT, 1);
    gl.read_pixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    return pixels;
}

// Pixels that are not `expected` inside [x0, x1) x [y0, y1) of a width-wide RGBA image.
std::size_t wrongPixels(const std::vector<unsigned char>& pixels, int width, int x0, int y0, int x1, int y1,
                        Rgba8 expected) {
    std::size_t wrong = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            const unsigned char* p = &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
            if (p[0] != expected.r || p[1] != expected.g || p[2] != expected.b || p[3] != expected.a) ++wrong;
        }
    }
    return wrong;
}

// Clears the whole drawable to `colour` and reads all of it back.
void checkClearAndReadBack(const Context& context, int width, int height, const float colour[4]) {
    DrawableGl gl(context);
    gl.viewport(0, 0, width, height);
    gl.clear_color(colour[0], colour[1], colour[2], colour[3]);
    gl.clear(GL_COLOR_BUFFER_BIT);
    const std::vector<unsigned char> pixels = readDrawable(gl, width, height);
    CHECK(gl.get_error() == GL_NO_ERROR);
    INFO(std::string(context.provider()), ": the whole ", width, "x", height, " drawable read back");
    CHECK(wrongPixels(pixels, width, 0, 0, width, height, toBytes(colour)) == 0);
}

// Draws a background and a scissored rectangle into the drawable, copies all of it into a texture
// with glCopyTexSubImage2D and reads the texture back: the same bytes, the same way up.
void checkCopyIntoTexture(const Context& context, int width, int height) {
    DrawableGl gl(context);
    const float background[4] = {0.2f, 0.4f, 0.6f, 1.0f};
    const float rectangle[4] = {1.0f, 0.8f, 0.0f, 1.0f};
    const int rx = width / 4, ry = height / 8, rw = width / 3, rh = height / 2;
    gl.viewport(0, 0, width, height);
    gl.clear_color(background[0], background[1], background[2], background[3]);
    gl.clear(GL_COLOR_BUFFER_BIT);
    gl.enable(GL_SCISSOR_TEST);
    gl.scissor(rx, ry, rw, rh);
    gl.clear_color(rectangle[0], rectangle[1], rectangle[2], rectangle[3]);
    gl.clear(GL_COLOR_BUFFER_BIT);
    gl.disable(GL_SCISSOR_TEST);

    const std::vector<unsigned char> drawn = readDrawable(gl, width, height);
    CHECK(wrongPixels(drawn, width, rx, ry, rx + rw, ry + rh, toBytes(rectangle)) == 0);
    CHECK(wrongPixels(drawn, width, 0, 0, width, ry, toBytes(background)) == 0);  // below it

    GLuint texture = 0;
    gl.gen_textures(1, &texture);
    gl.bind_texture(GL_TEXTURE_2D, texture);
    gl.tex_image_2d(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    gl.copy_tex_sub_image_2d(GL_TEXTURE_2D, 0, 0, 0, 0, 0, width, height);
    std::vector<unsigned char> copied(drawn.size(), 0);
    gl.get_tex_image(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, copied.data());
    CHECK(gl.get_error() == GL_NO_ERROR);
    gl.bind_texture(GL_TEXTURE_2D, 0);
    gl.delete_textures(1, &texture);
    INFO(std::string(context.provider()), ": glCopyTexSubImage2D of the ", width, "x", height, " drawable");
    CHECK(copied == drawn);
}

// What every pbuffer provider must do for rtt-copy: draw into the drawable, resize it, copy it.
void checkPbufferDrawable(const std::string& provider, bool core_profile = false) {
    ContextOptions options;
    options.width = 300;
    options.height = 200;
    options.core_profile = core_profile;
    auto context = createWorking(provider, options);
    CHECK(std::string(context->provider()) == provider);
    CHECK(context->hasDefaultFramebuffer());
    if (core_profile) {
        GLint mask = 0;
        DrawableGl(*context).get_integerv(GL_CONTEXT_PROFILE_MASK, &mask);
        CHECK(mask == GL_CONTEXT_CORE_PROFILE_BIT);
    }

    const float grey[4] = {0.4f, 0.4f, 0.4f, 1.0f};
    checkClearAndReadBack(*context, 300, 200, grey);

    const Status resized = context->resizeDefaultFramebuffer(640, 480);
    INFO("resizeDefaultFramebuffer(640, 480): ", resized ? std::string("ok") : resized.error().message);
    REQUIRE(resized.ok());
    const float red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
    checkClearAndReadBack(*context, 640, 480, red);
    checkCopyIntoTexture(*context, 640, 480);

    // Resized while another provider is bound: the new pbuffer is used from the next bind.
    {
        auto other = createWorking("egl");
        REQUIRE(context->resizeDefaultFramebuffer(120, 80).ok());
    }
    requireMakeCurrent(*context);
    const float green[4] = {0.0f, 1.0f, 0.0f, 1.0f};
    checkClearAndReadBack(*context, 120, 80, green);

    const Status empty = context->resizeDefaultFramebuffer(0, 80);
    REQUIRE(!empty.ok());
    CHECK(empty.error().kind == ErrorKind::BadInput);
    const Status huge = context->resizeDefaultFramebuffer(1 << 20, 80);
    REQUIRE(!huge.ok());
    CHECK(huge.error().kind == ErrorKind::BadInput);
    CHECK(contains(huge.error().message, "MAX_PBUFFER"));
    checkClearAndReadBack(*context, 120, 80, green);  // a refused resize keeps the pbuffer it had
}

// One context of an alternation test: its own clear colour, and its own drawable where it has one.
struct Probe {
    Context* context;
    float colour[4];
    bool has_drawable = false;

    void setUp() {
        requireMakeCurrent(*context);
        DrawableGl gl(*context);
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
        DrawableGl gl(*context);
        GLfloat seen[4] = {-1, -1, -1, -1};
        gl.get_floatv(GL_COLOR_CLEAR_VALUE, seen);
        INFO("round ", round, ": after ", std::string(context->provider()),
             ".makeCurrent() GL_COLOR_CLEAR_VALUE is (", seen[0], ", ", seen[1], ", ", seen[2], ")");
        for (int c = 0; c < 4; ++c) CHECK(seen[c] == doctest::Approx(colour[c]).epsilon(1e-3));
        if (has_drawable) {
            const std::vector<unsigned char> pixels = readDrawable(gl, 64, 64);
            CHECK(wrongPixels(pixels, 64, 0, 0, 64, 64, toBytes(colour)) == 0);
        }
    }
};

}  // namespace

TEST_SUITE("contexts") {
    TEST_CASE("egl-pbuffer and glx are listed after auto's providers, and only by name") {
        const auto& providers = synvis::contextProviders();
        std::vector<std::string> names;
        for (const auto& provider : providers) names.emplace_back(provider.name);
        REQUIRE(names.size() >= 6);
        CHECK(names[0] == "egl-device");
        CHECK(names[1] == "egl");
        CHECK(names[2] == "osmesa");
        CHECK(names[3] == "glfw");
        CHECK(names[4] == "egl-pbuffer");
        CHECK(names[5] == "glx");
        auto unknown = synvis::createContext("pbuffer", {});
        REQUIRE(!unknown.ok());
        CHECK(contains(unknown.error().message, "auto, egl-device, egl, osmesa, glfw, egl-pbuffer, glx"));
    }

    TEST_CASE("auto still picks egl here: the pbuffer providers are not in its order") {
        bool hardware_device = false;
        {
            auto device = synvis::createContext("egl-device", {});
            hardware_device = device.ok() && !contains((*device)->description(), "software device");
        }
        auto context = createWorking("auto");
        CHECK(std::string(context->provider()) == (hardware_device ? "egl-device" : "egl"));
        CHECK(!contains(context->description(), "egl-pbuffer"));
        CHECK(!contains(context->description(), "glx"));
    }

    TEST_CASE("egl-pbuffer: draws into its pbuffer, resizes it, copies it into a texture") {
        checkPbufferDrawable("egl-pbuffer");
    }

    TEST_CASE("egl-pbuffer: a core profile context draws into its pbuffer too") {
        checkPbufferDrawable("egl-pbuffer", /*core_profile=*/true);
    }

    TEST_CASE("egl-pbuffer: bind-to-texture is tried, and said as it is") {
        auto context = createWorking("egl-pbuffer");
        const std::string description = context->description();
        CHECK(contains(description, "pbuffer"));
        REQUIRE(contains(description, "bind-to-texture: "));
        if (context->drawableBindsToTexture()) {
            CHECK(contains(description, "bind-to-texture: yes ("));
        } else {
            CHECK(contains(description, "bind-to-texture: no ("));
        }
        MESSAGE("egl-pbuffer binds its drawable to a texture: ",
                std::string(context->drawableBindsToTexture() ? "yes" : "no"));
    }

    TEST_CASE("egl-pbuffer shares egl's display: destroying one leaves the other working") {
        auto pbuffer = createWorking("egl-pbuffer");
        {
            auto egl = createWorking("egl");
        }  // the last egl context goes; the display must stay for the pbuffer
        requireMakeCurrent(*pbuffer);
        const float blue[4] = {0.0f, 0.0f, 1.0f, 1.0f};
        checkClearAndReadBack(*pbuffer, 512, 512, blue);
    }

    TEST_CASE("glx: draws into its pbuffer, resizes it, copies it into a texture") {
#ifdef SYNVIS_WITH_GLX
        if (!haveXDisplay()) {
            auto created = synvis::createContext("glx", {});
            REQUIRE(!created.ok());
            CHECK(created.error().kind == ErrorKind::Unavailable);
            CHECK(created.error().message ==
                  "glx: no X display (DISPLAY is unset); run under Xvfb or xvfb-run");
            MESSAGE("glx not tested here: ", created.error().message);
            return;
        }
        checkPbufferDrawable("glx");
        auto context = createWorking("glx");
        CHECK(contains(context->description(), "pbuffer 512x512 on "));
        CHECK(!context->drawableBindsToTexture());
#else
        auto created = synvis::createContext("glx", {});
        REQUIRE(!created.ok());
        CHECK(contains(created.error().message, "not built in (configure with -DSYNVIS_WITH_GLX=ON)"));
        MESSAGE("glx not tested here: ", created.error().message);
#endif
    }

#ifdef SYNVIS_WITH_GLX
    TEST_CASE("glx: a core profile context draws into its pbuffer too") {
        if (!haveXDisplay()) {
            MESSAGE("glx core profile not tested here: DISPLAY is unset; run the tests under xvfb-run -a");
            return;
        }
        checkPbufferDrawable("glx", /*core_profile=*/true);
    }
#endif

    TEST_CASE("makeCurrent really switches between egl-pbuffer, osmesa, egl and glx") {
        std::vector<std::unique_ptr<Context>> contexts;
        std::vector<Probe> probes;
        auto add = [&](const std::string& provider, Probe probe) {
            contexts.push_back(createWorking(provider));
            probe.context = contexts.back().get();
            probes.push_back(probe);
        };
        add("egl-pbuffer", {nullptr, {1.0f, 0.0f, 0.0f, 1.0f}});
#ifdef SYNVIS_WITH_OSMESA
        add("osmesa", {nullptr, {0.0f, 1.0f, 0.0f, 1.0f}});
#else
        MESSAGE("osmesa left out of the switching: not built in (configure with -DSYNVIS_WITH_OSMESA=ON)");
#endif
        add("egl", {nullptr, {0.0f, 0.0f, 1.0f, 1.0f}});
#ifdef SYNVIS_WITH_GLX
        if (haveXDisplay()) {
            add("glx", {nullptr, {1.0f, 1.0f, 0.0f, 1.0f}});
        } else {
            MESSAGE("glx left out of the switching: DISPLAY is unset; run the tests under xvfb-run -a");
        }
#else
        MESSAGE("glx left out of the switching: not built in (configure with -DSYNVIS_WITH_GLX=ON)");
#endif
        add("egl-pbuffer", {nullptr, {0.0f, 1.0f, 1.0f, 1.0f}});  // two of the same provider
        for (auto& probe : probes) probe.setUp();
        // Every ordered pair, and each one twice in a row: without a real bind, a context made
        // current after another provider's would answer with that one's state or drawable.
        const int count = static_cast<int>(probes.size());
        for (int round = 0; round < 2; ++round) {
            for (int from = 0; from < count; ++from) {
                for (int to = 0; to < count; ++to) {
                    probes[from].checkCurrent(round);
                    probes[to].checkCurrent(round);
                    probes[to].checkCurrent(round);
                }
            }
        }
    }

#ifdef SYNVIS_WITH_GLX
    TEST_CASE("destroying a glx context leaves an egl-pbuffer context usable, and back") {
        if (!haveXDisplay()) {
            MESSAGE("glx/egl-pbuffer destruction not tested here: DISPLAY is unset; run under xvfb-run -a");
            return;
        }
        auto pbuffer = createWorking("egl-pbuffer");
        Probe pbuffer_probe{pbuffer.get(), {0.2f, 0.4f, 0.6f, 1.0f}};
        pbuffer_probe.setUp();
        {
            auto glx = createWorking("glx");
            requireMakeCurrent(*pbuffer);
        }  // glx destroyed while egl-pbuffer is bound
        pbuffer_probe.checkCurrent(0);
        auto glx = createWorking("glx");
        Probe glx_probe{glx.get(), {0.6f, 0.4f, 0.2f, 1.0f}};
        glx_probe.setUp();
        { auto more = createWorking("egl-pbuffer"); }  // destroyed while bound
        glx_probe.checkCurrent(1);
        pbuffer_probe.checkCurrent(1);
    }
#endif
}
