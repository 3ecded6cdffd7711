// Context providers: each one gives a context whose GL answers through its own getProcAddress,
// `auto` picks and explains, and makeCurrent really switches between providers in one process.
#include <doctest/doctest.h>

#include <GL/gl.h>

#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/rhi/context.hpp"
#include "tests/support/context_fixtures.hpp"
#include "tests/support/gl_skips.hpp"

namespace synvis::context_detail {
// Internal to backends/context/context_registry.cpp; tested directly because no machine can be
// made to fail every provider on demand.
std::string describeAllProvidersFailed(const std::vector<std::pair<std::string, std::string>>& failures);
}  // namespace synvis::context_detail

namespace {

using namespace synvis;
using namespace synvis::testing;

int profileMask(const Context& context) { return DrawableGl(context).integer(GL_CONTEXT_PROFILE_MASK); }

int majorVersion(const Context& context) { return DrawableGl(context).integer(GL_MAJOR_VERSION); }

}  // namespace

// No GL needed: the provider table, bad input, and the all-failed message.
TEST_SUITE("contexts") {
    TEST_CASE("the provider table lists egl-device, egl, osmesa, glfw in auto order, then the pbuffer ones") {
        checkProviderTable();
        for (const auto& provider : synvis::contextProviders()) CHECK(std::string(provider.summary).size() > 10);
    }

    TEST_CASE("an unknown provider name is bad input that lists the valid names") {
        auto created = synvis::createContext("vulkan", {});
        REQUIRE(!created.ok());
        CHECK(created.error().kind == ErrorKind::BadInput);
        CHECK(contains(created.error().message, "'vulkan'"));
        CHECK(contains(created.error().message, "auto, egl-device, egl, osmesa, glfw"));
    }

    TEST_CASE("a size that is not positive is bad input") {
        ContextOptions options;
        options.width = 0;
        auto created = synvis::createContext("auto", options);
        REQUIRE(!created.ok());
        CHECK(created.error().kind == ErrorKind::BadInput);
    }

    TEST_CASE("auto's all-failed message has one line per provider") {
        const std::vector<std::pair<std::string, std::string>> failures = {
            {"egl-device", "egl-device: no EGL device other than Mesa's software renderer"},
            {"egl", "egl: eglInitialize failed: EGL_NOT_INITIALIZED"},
            {"osmesa", "not built in (configure with -DSYNVIS_WITH_OSMESA=ON)"},
            {"glfw", "glfw: no X display (DISPLAY is unset)\nrun under Xvfb or xvfb-run"},
        };
        const std::string message = synvis::context_detail::describeAllProvidersFailed(failures);
        std::vector<std::string> lines;
        std::istringstream stream(message);
        for (std::string line; std::getline(stream, line);) lines.push_back(line);
        REQUIRE(lines.size() == failures.size());
        CHECK(lines[0] == "egl-device: no EGL device other than Mesa's software renderer");
        CHECK(lines[1] == "egl: eglInitialize failed: EGL_NOT_INITIALIZED");
        CHECK(lines[2] == "osmesa: not built in (configure with -DSYNVIS_WITH_OSMESA=ON)");
        CHECK(lines[3] == "glfw: no X display (DISPLAY is unset); run under Xvfb or xvfb-run");
    }

#ifndef SYNVIS_WITH_OSMESA
    TEST_CASE("osmesa: not built in, and says how to build it") { checkNotBuiltIn("osmesa", "SYNVIS_WITH_OSMESA"); }
#endif

#ifndef SYNVIS_WITH_GLFW
    TEST_CASE("glfw: not built in, and says how to build it") { checkNotBuiltIn("glfw", "SYNVIS_WITH_GLFW"); }
#endif
}

// Each provider's contexts, where GL can be had at all.
TEST_SUITE("contexts-gl") {
    TEST_CASE("egl: a surfaceless context without a default framebuffer") {
        SKIP_WITHOUT_GL();
        auto context = createWorking("egl");
        CHECK(std::string(context->provider()) == "egl");
        CHECK(contains(context->description(), "surfaceless"));
        CHECK(majorVersion(*context) >= 3);
        CHECK(profileMask(*context) != GL_CONTEXT_CORE_PROFILE_BIT);  // compatibility by default
        CHECK(context->getProcAddress("glClear") != nullptr);
        CHECK(context->getProcAddress("glReadPixels") != nullptr);
        CHECK(!context->hasDefaultFramebuffer());
        Status resized = context->resizeDefaultFramebuffer(300, 200);
        REQUIRE(!resized.ok());
        CHECK(resized.error().kind == ErrorKind::Unavailable);
        CHECK(contains(resized.error().message, "no default framebuffer"));
    }

    TEST_CASE("egl: a core profile context when asked") {
        SKIP_WITHOUT_GL();
        auto context = createWorkingCoreProfile("egl");
        CHECK(majorVersion(*context) >= 3);
    }

    TEST_CASE("egl-device: a device display, Mesa's software device said to be one") {
        SKIP_WITHOUT_GL();
        auto context = createWorking("egl-device");
        CHECK(std::string(context->provider()) == "egl-device");
        CHECK(contains(context->description(), "device "));
        CHECK(!context->hasDefaultFramebuffer());
        if (contains(context->description(), "software device")) {
            MESSAGE("egl-device: only Mesa's software device here");
        }
    }

    TEST_CASE("auto takes egl-device only for real hardware, else egl, and says why") {
        SKIP_WITHOUT_GL();
        const bool hardware_device = eglDeviceIsHardware();
        auto context = createWorking("auto");
        if (hardware_device) {
            CHECK(std::string(context->provider()) == "egl-device");
        } else {
            CHECK(std::string(context->provider()) == "egl");
            CHECK(contains(
                context->description(),
                "chosen by auto after egl-device: no EGL device other than Mesa's software renderer"));
        }
    }

    TEST_CASE("egl contexts share a display: destroying one leaves the other working") {
        SKIP_WITHOUT_GL();
        auto first = createWorking("egl");
        {
            auto second = createWorking("egl");
            auto third = createWorking("egl");
        }
        requireMakeCurrent(*first);
        CHECK(!DrawableGl(*first).string(GL_VERSION).empty());
        first.reset();
        auto again = createWorking("egl");  // the display was terminated and comes back
    }

#ifdef SYNVIS_WITH_OSMESA
    TEST_CASE("osmesa: a context with a buffer as its default framebuffer") {
        SKIP_WITHOUT_GL();
        auto context = createWorking("osmesa");
        CHECK(std::string(context->provider()) == "osmesa");
        CHECK(context->hasDefaultFramebuffer());
        CHECK(majorVersion(*context) >= 3);
        CHECK(profileMask(*context) != GL_CONTEXT_CORE_PROFILE_BIT);
        // GL 1.0/1.1 entry points come from OSMesaGetProcAddress too, and work.
        const float grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
        checkClearAndReadBack(*context, 512, 512, grey);
    }

    TEST_CASE("osmesa: a core profile context when asked") {
        SKIP_WITHOUT_GL();
        createWorkingCoreProfile("osmesa");
    }

    TEST_CASE("osmesa: resizeDefaultFramebuffer gives a buffer of the new size") {
        SKIP_WITHOUT_GL();
        auto context = createWorking("osmesa");
        REQUIRE(context->resizeDefaultFramebuffer(300, 200).ok());
        const float colour[4] = {0.25f, 0.5f, 0.75f, 1.0f};
        checkClearAndReadBack(*context, 300, 200, colour);

        const float red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
        checkResizedWhileOtherBound(*context, red);

        const Status bad = context->resizeDefaultFramebuffer(0, 80);
        REQUIRE(!bad.ok());
        CHECK(bad.error().kind == ErrorKind::BadInput);
    }

    TEST_CASE("makeCurrent really switches between egl, egl-device and osmesa, back and forth") {
        SKIP_WITHOUT_GL();
        // Without a real bind, egl after osmesa would still answer with osmesa's state.
        checkSwitchingBetweenProviders({{"egl", {1.0f, 0.0f, 0.0f, 1.0f}},
                                        {"osmesa", {0.0f, 1.0f, 0.0f, 1.0f}},
                                        {"egl-device", {0.0f, 0.0f, 1.0f, 1.0f}}},
                                       3);
    }

    TEST_CASE("destroying a context of one provider leaves another provider's context usable") {
        SKIP_WITHOUT_GL();
        auto egl = createWorking("egl");
        SwitchProbe probe{egl.get(), {0.2f, 0.4f, 0.6f, 1.0f}};
        probe.setUp();
        {
            auto osmesa = createWorking("osmesa");
            requireMakeCurrent(*egl);
        }  // osmesa destroyed while egl is bound
        probe.checkCurrent(0);
        {
            auto osmesa = createWorking("osmesa");
            auto more_egl = createWorking("egl");
        }  // destroyed while one of them is bound
        probe.checkCurrent(1);
    }
#endif

#ifdef SYNVIS_WITH_GLFW
    TEST_CASE("glfw: a hidden window under an X server") {
        if (const std::string refused = refusalWithoutXDisplay("glfw"); !refused.empty())
            SYNVIS_SKIP("glfw needs an X display: " + refused);
        SKIP_WITHOUT_CONTEXT("glfw");
        auto context = createWorking("glfw");
        CHECK(std::string(context->provider()) == "glfw");
        CHECK(context->hasDefaultFramebuffer());
        CHECK(majorVersion(*context) >= 3);
        const float colour[4] = {0.25f, 0.5f, 0.75f, 1.0f};
        checkClearAndReadBack(*context, 512, 512, colour);
        REQUIRE(context->resizeDefaultFramebuffer(300, 200).ok());
        const float red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
        checkClearAndReadBack(*context, 300, 200, red);
    }

    TEST_CASE("glfw: a window made larger draws and reads back all of its new size") {
        SKIP_WITHOUT_CONTEXT("glfw");
        ContextOptions options;
        options.width = 160;
        options.height = 120;
        auto context = createWorking("glfw", options);
        const float grey[4] = {0.4f, 0.4f, 0.4f, 1.0f};
        checkClearAndReadBack(*context, 160, 120, grey);
        REQUIRE(context->resizeDefaultFramebuffer(512, 512).ok());
        const float green[4] = {0.0f, 1.0f, 0.0f, 1.0f};
        checkClearAndReadBack(*context, 512, 512, green);
    }
#endif

#if defined(SYNVIS_WITH_GLFW) && defined(SYNVIS_WITH_OSMESA)
    TEST_CASE("makeCurrent really switches between glfw, egl and osmesa") {
        SKIP_WITHOUT_CONTEXT("glfw");
        checkSwitchingBetweenProviders({{"glfw", {1.0f, 1.0f, 0.0f, 1.0f}},
                                        {"egl", {0.0f, 1.0f, 1.0f, 1.0f}},
                                        {"osmesa", {1.0f, 0.0f, 1.0f, 1.0f}}},
                                       3);
    }
#endif
}
