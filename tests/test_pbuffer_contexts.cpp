// The pbuffer providers for the rtt-copy back end (egl-pbuffer, glx): each draws into its own
// drawable with no framebuffer object, resizes it, copies it into a texture with
// glCopyTexSubImage2D, and keeps its state when made current among other providers' contexts.
#include <GL/gl.h>
#include <GL/glext.h>
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/rhi/context.hpp"
#include "tests/support/context_fixtures.hpp"
#include "tests/support/gl_skips.hpp"

namespace {

using namespace synvis;
using namespace synvis::testing;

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
    if (core_profile) CHECK(DrawableGl(*context).integer(GL_CONTEXT_PROFILE_MASK) == GL_CONTEXT_CORE_PROFILE_BIT);

    const float grey[4] = {0.4f, 0.4f, 0.4f, 1.0f};
    checkClearAndReadBack(*context, 300, 200, grey);

    const Status resized = context->resizeDefaultFramebuffer(640, 480);
    INFO("resizeDefaultFramebuffer(640, 480): ", resized ? std::string("ok") : resized.error().message);
    REQUIRE(resized.ok());
    const float red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
    checkClearAndReadBack(*context, 640, 480, red);
    checkCopyIntoTexture(*context, 640, 480);

    const float green[4] = {0.0f, 1.0f, 0.0f, 1.0f};
    checkResizedWhileOtherBound(*context, green);

    const Status empty = context->resizeDefaultFramebuffer(0, 80);
    REQUIRE(!empty.ok());
    CHECK(empty.error().kind == ErrorKind::BadInput);
    const Status huge = context->resizeDefaultFramebuffer(1 << 20, 80);
    REQUIRE(!huge.ok());
    CHECK(huge.error().kind == ErrorKind::BadInput);
    CHECK(contains(huge.error().message, "MAX_PBUFFER"));
    checkClearAndReadBack(*context, 120, 80, green);  // a refused resize keeps the pbuffer it had
}

}  // namespace

TEST_SUITE("contexts") {
    TEST_CASE("egl-pbuffer and glx are listed after auto's providers, and only by name") {
        checkProviderTable();
        auto unknown = synvis::createContext("pbuffer", {});
        REQUIRE(!unknown.ok());
        CHECK(contains(unknown.error().message, "auto, egl-device, egl, osmesa, glfw, egl-pbuffer, glx"));
    }

#ifndef SYNVIS_WITH_GLX
    TEST_CASE("glx: not built in, and says how to build it") { checkNotBuiltIn("glx", "SYNVIS_WITH_GLX"); }
#endif
}

TEST_SUITE("contexts-gl") {
    TEST_CASE("auto still picks egl here: the pbuffer providers are not in its order") {
        SKIP_WITHOUT_GL();
        const bool hardware_device = eglDeviceIsHardware();
        auto context = createWorking("auto");
        CHECK(std::string(context->provider()) == (hardware_device ? "egl-device" : "egl"));
        CHECK(!contains(context->description(), "egl-pbuffer"));
        CHECK(!contains(context->description(), "glx"));
    }

    TEST_CASE("egl-pbuffer: draws into its pbuffer, resizes it, copies it into a texture") {
        SKIP_WITHOUT_GL();
        checkPbufferDrawable("egl-pbuffer");
    }

    TEST_CASE("egl-pbuffer: a core profile context draws into its pbuffer too") {
        SKIP_WITHOUT_GL();
        checkPbufferDrawable("egl-pbuffer", /*core_profile=*/true);
    }

    TEST_CASE("egl-pbuffer: bind-to-texture is tried, and said as it is") {
        SKIP_WITHOUT_GL();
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
        SKIP_WITHOUT_GL();
        auto pbuffer = createWorking("egl-pbuffer");
        {
            auto egl = createWorking("egl");
        }  // the last egl context goes; the display must stay for the pbuffer
        requireMakeCurrent(*pbuffer);
        const float blue[4] = {0.0f, 0.0f, 1.0f, 1.0f};
        checkClearAndReadBack(*pbuffer, 512, 512, blue);
    }

#ifdef SYNVIS_WITH_GLX
    TEST_CASE("glx: draws into its pbuffer, resizes it, copies it into a texture") {
        if (const std::string refused = refusalWithoutXDisplay("glx"); !refused.empty())
            SYNVIS_SKIP("glx needs an X display: " + refused);
        SKIP_WITHOUT_CONTEXT("glx");
        checkPbufferDrawable("glx");
        auto context = createWorking("glx");
        CHECK(contains(context->description(), "pbuffer 512x512 on "));
        CHECK(!context->drawableBindsToTexture());
    }

    TEST_CASE("glx: a core profile context draws into its pbuffer too") {
        SKIP_WITHOUT_CONTEXT("glx");
        checkPbufferDrawable("glx", /*core_profile=*/true);
    }
#endif

    TEST_CASE("makeCurrent really switches between egl-pbuffer, osmesa, egl and glx") {
        SKIP_WITHOUT_GL();
        std::vector<std::pair<std::string, std::array<float, 4>>> providers;
        providers.push_back({"egl-pbuffer", {1.0f, 0.0f, 0.0f, 1.0f}});
#ifdef SYNVIS_WITH_OSMESA
        providers.push_back({"osmesa", {0.0f, 1.0f, 0.0f, 1.0f}});
#else
        MESSAGE("osmesa left out of the switching: not built in (configure with -DSYNVIS_WITH_OSMESA=ON)");
#endif
        providers.push_back({"egl", {0.0f, 0.0f, 1.0f, 1.0f}});
#ifdef SYNVIS_WITH_GLX
        if (synvis::testing::probeContext("glx").works)
            providers.push_back({"glx", {1.0f, 1.0f, 0.0f, 1.0f}});
        else
            MESSAGE("glx left out of the switching: ", synvis::testing::probeContext("glx").message);
#else
        MESSAGE("glx left out of the switching: not built in (configure with -DSYNVIS_WITH_GLX=ON)");
#endif
        providers.push_back({"egl-pbuffer", {0.0f, 1.0f, 1.0f, 1.0f}});  // two of the same provider
        checkSwitchingBetweenProviders(providers, 2);
    }

#ifdef SYNVIS_WITH_GLX
    TEST_CASE("destroying a glx context leaves an egl-pbuffer context usable, and back") {
        SKIP_WITHOUT_CONTEXT("glx");
        auto pbuffer = createWorking("egl-pbuffer");
        SwitchProbe pbuffer_probe{pbuffer.get(), {0.2f, 0.4f, 0.6f, 1.0f}};
        pbuffer_probe.setUp();
        {
            auto glx = createWorking("glx");
            requireMakeCurrent(*pbuffer);
        }  // glx destroyed while egl-pbuffer is bound
        pbuffer_probe.checkCurrent(0);
        auto glx = createWorking("glx");
        SwitchProbe glx_probe{glx.get(), {0.6f, 0.4f, 0.2f, 1.0f}};
        glx_probe.setUp();
        { auto more = createWorking("egl-pbuffer"); }  // destroyed while bound
        glx_probe.checkCurrent(1);
        pbuffer_probe.checkCurrent(1);
    }
#endif
}
