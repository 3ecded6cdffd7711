// Context providers: each one gives a context whose GL answers through its own getProcAddress,
// `auto` picks and explains, and makeCurrent really switches between providers in one process.
#include <doctest/doctest.h>

#include <GL/gl.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/rhi/context.hpp"

namespace synvis::context_detail {
// Internal to backends/context/context_registry.cpp; tested directly because no machine can be
// made to fail every provider on demand.
std::string describeAllProvidersFailed(const std::vector<std::pair<std::string, std::string>>& failures);
}  // namespace synvis::context_detail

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
#ifndef GL_MAJOR_VERSION
#define GL_MAJOR_VERSION 0x821B
#endif

using GetStringFn = const GLubyte*(APIENTRY*)(GLenum);
using GetIntegervFn = void(APIENTRY*)(GLenum, GLint*);
using GetFloatvFn = void(APIENTRY*)(GLenum, GLfloat*);
using ClearColorFn = void(APIENTRY*)(GLfloat, GLfloat, GLfloat, GLfloat);
using ClearFn = void(APIENTRY*)(GLbitfield);
using ViewportFn = void(APIENTRY*)(GLint, GLint, GLsizei, GLsizei);
using ReadPixelsFn = void(APIENTRY*)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*);
using GetErrorFn = GLenum(APIENTRY*)();

template <class Fn>
Fn resolve(const Context& context, const char* name) {
    INFO(std::string(context.provider()), ": getProcAddress(\"", std::string(name), "\")");
    void* address = context.getProcAddress(name);
    REQUIRE(address != nullptr);
    return reinterpret_cast<Fn>(address);
}

std::string glString(const Context& context, GLenum name) {
    const GLubyte* text = resolve<GetStringFn>(context, "glGetString")(name);
    return text != nullptr ? reinterpret_cast<const char*>(text) : "";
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

// Creates `provider` (already current), checks GL_VERSION and GL_RENDERER answer, and reports them.
std::unique_ptr<Context> createWorking(const std::string& provider, ContextOptions options = {}) {
    auto created = synvis::createContext(provider, options);
    INFO("createContext(\"", provider, "\"): ", created ? std::string("ok") : created.error().message);
    REQUIRE(created.ok());
    std::unique_ptr<Context> context = std::move(*created);
    requireMakeCurrent(*context);
    const std::string version = glString(*context, GL_VERSION);
    const std::string renderer = glString(*context, GL_RENDERER);
    CHECK(!version.empty());
    CHECK(!renderer.empty());
    MESSAGE(provider, ": ", context->description());
    return context;
}

// A provider that cannot run here says what is missing; never a silent pass.
void warnUnavailable(const std::string& provider, const std::string& why) {
    WARN_MESSAGE(false, provider, " not tested here: ", why);
}

int profileMask(const Context& context) {
    GLint mask = 0;
    resolve<GetIntegervFn>(context, "glGetIntegerv")(GL_CONTEXT_PROFILE_MASK, &mask);
    return mask;
}

int majorVersion(const Context& context) {
    GLint major = 0;
    resolve<GetIntegervFn>(context, "glGetIntegerv")(GL_MAJOR_VERSION, &major);
    return major;
}

// Clears the default framebuffer to `rgb` and reads all of it back: every pixel must be `rgb`.
[[maybe_unused]] void checkClearAndReadBack(const Context& context, int width, int height,
                                            const float rgb[3]) {
    resolve<ViewportFn>(context, "glViewport")(0, 0, width, height);
    resolve<ClearColorFn>(context, "glClearColor")(rgb[0], rgb[1], rgb[2], 1.0f);
    resolve<ClearFn>(context, "glClear")(GL_COLOR_BUFFER_BIT);
    std::vector<unsigned char> pixels(static_cast<std::size_t>(width) * height * 4, 0);
    resolve<ReadPixelsFn>(context, "glReadPixels")(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE,
                                                   pixels.data());
    CHECK(resolve<GetErrorFn>(context, "glGetError")() == GL_NO_ERROR);
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < pixels.size(); i += 4) {
        for (int c = 0; c < 3; ++c) {
            if (std::abs(pixels[i + c] - std::lround(rgb[c] * 255.0f)) > 1) {
                ++wrong;
                break;
            }
        }
    }
    INFO(std::string(context.provider()), ": ", width, "x", height, " read back");
    CHECK(wrong == 0);
}

// One context of an alternation test: its own entry points and its own clear colour.
struct ClearColorProbe {
    Context* context;
    float colour[4];
    ClearColorFn clear_color = nullptr;
    GetFloatvFn get_floatv = nullptr;

    void setUp() {
        requireMakeCurrent(*context);
        clear_color = resolve<ClearColorFn>(*context, "glClearColor");
        get_floatv = resolve<GetFloatvFn>(*context, "glGetFloatv");
        clear_color(colour[0], colour[1], colour[2], colour[3]);
    }

    // Makes the context current and checks that GL answers with this context's state.
    void checkCurrent(int round) {
        requireMakeCurrent(*context);
        GLfloat seen[4] = {-1, -1, -1, -1};
        get_floatv(GL_COLOR_CLEAR_VALUE, seen);
        INFO("round ", round, ": after ", std::string(context->provider()),
             ".makeCurrent() GL_COLOR_CLEAR_VALUE is (", seen[0], ", ", seen[1], ", ", seen[2],
             "), expected (", colour[0], ", ", colour[1], ", ", colour[2], ")");
        for (int c = 0; c < 4; ++c) CHECK(std::abs(seen[c] - colour[c]) < 1e-3f);
    }
};

}  // namespace

TEST_SUITE("contexts") {
    TEST_CASE("the provider table lists egl-device, egl, osmesa, glfw in auto order, then the pbuffer ones") {
        const auto& providers = synvis::contextProviders();
        REQUIRE(providers.size() == 6);
        CHECK(std::string(providers[0].name) == "egl-device");
        CHECK(std::string(providers[1].name) == "egl");
        CHECK(std::string(providers[2].name) == "osmesa");
        CHECK(std::string(providers[3].name) == "glfw");
        CHECK(std::string(providers[4].name) == "egl-pbuffer");
        CHECK(std::string(providers[5].name) == "glx");
        for (const auto& provider : providers) CHECK(std::string(provider.summary).size() > 10);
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

    TEST_CASE("egl: a surfaceless context without a default framebuffer") {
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
        ContextOptions options;
        options.core_profile = true;
        auto context = createWorking("egl", options);
        CHECK(profileMask(*context) == GL_CONTEXT_CORE_PROFILE_BIT);
        CHECK(majorVersion(*context) >= 3);
    }

    TEST_CASE("egl-device: a device display, Mesa's software device said to be one") {
        auto context = createWorking("egl-device");
        CHECK(std::string(context->provider()) == "egl-device");
        CHECK(contains(context->description(), "device "));
        CHECK(!context->hasDefaultFramebuffer());
        if (contains(context->description(), "software device")) {
            MESSAGE("egl-device: only Mesa's software device here");
        }
    }

    TEST_CASE("auto takes egl-device only for real hardware, else egl, and says why") {
        bool hardware_device = false;
        {
            auto device = synvis::createContext("egl-device", {});
            hardware_device = device.ok() && !contains((*device)->description(), "software device");
        }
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

    TEST_CASE("egl contexts share a display: destroying one leaves the other working") {
        auto first = createWorking("egl");
        {
            auto second = createWorking("egl");
            auto third = createWorking("egl");
        }
        requireMakeCurrent(*first);
        CHECK(!glString(*first, GL_VERSION).empty());
        first.reset();
        auto again = createWorking("egl");  // the display was terminated and comes back
    }

    TEST_CASE("osmesa: a context with a buffer as its default framebuffer") {
#ifdef SYNVIS_WITH_OSMESA
        auto context = createWorking("osmesa");
        CHECK(std::string(context->provider()) == "osmesa");
        CHECK(context->hasDefaultFramebuffer());
        CHECK(majorVersion(*context) >= 3);
        CHECK(profileMask(*context) != GL_CONTEXT_CORE_PROFILE_BIT);
        // GL 1.0/1.1 entry points come from OSMesaGetProcAddress too, and work.
        const float grey[3] = {0.5f, 0.5f, 0.5f};
        checkClearAndReadBack(*context, 512, 512, grey);
#else
        auto created = synvis::createContext("osmesa", {});
        REQUIRE(!created.ok());
        CHECK(contains(created.error().message, "not built in (configure with -DSYNVIS_WITH_OSMESA=ON)"));
        warnUnavailable("osmesa", created.error().message);
#endif
    }

#ifdef SYNVIS_WITH_OSMESA
    TEST_CASE("osmesa: a core profile context when asked") {
        ContextOptions options;
        options.core_profile = true;
        auto context = createWorking("osmesa", options);
        CHECK(profileMask(*context) == GL_CONTEXT_CORE_PROFILE_BIT);
    }

    TEST_CASE("osmesa: resizeDefaultFramebuffer gives a buffer of the new size") {
        auto context = createWorking("osmesa");
        REQUIRE(context->resizeDefaultFramebuffer(300, 200).ok());
        const float colour[3] = {0.25f, 0.5f, 0.75f};
        checkClearAndReadBack(*context, 300, 200, colour);

        // Resized while another provider is bound: the new buffer is used from the next bind.
        auto other = createWorking("egl");
        REQUIRE(context->resizeDefaultFramebuffer(120, 80).ok());
        requireMakeCurrent(*context);
        const float red[3] = {1.0f, 0.0f, 0.0f};
        checkClearAndReadBack(*context, 120, 80, red);

        const Status bad = context->resizeDefaultFramebuffer(0, 80);
        REQUIRE(!bad.ok());
        CHECK(bad.error().kind == ErrorKind::BadInput);
    }

    TEST_CASE("makeCurrent really switches between egl, egl-device and osmesa, back and forth") {
        auto egl = createWorking("egl");
        auto device = createWorking("egl-device");
        auto osmesa = createWorking("osmesa");
        ClearColorProbe probes[] = {{egl.get(), {1.0f, 0.0f, 0.0f, 1.0f}},
                                    {osmesa.get(), {0.0f, 1.0f, 0.0f, 1.0f}},
                                    {device.get(), {0.0f, 0.0f, 1.0f, 1.0f}}};
        for (auto& probe : probes) probe.setUp();
        // Without a real bind, egl after osmesa would still answer with osmesa's state.
        const int order[] = {0, 1, 0, 0, 1, 1, 2, 1, 0, 2, 0, 1, 2, 2, 0};
        for (int round = 0; round < 3; ++round) {
            for (int which : order) probes[which].checkCurrent(round);
        }
    }

    TEST_CASE("destroying a context of one provider leaves another provider's context usable") {
        auto egl = createWorking("egl");
        ClearColorProbe probe{egl.get(), {0.2f, 0.4f, 0.6f, 1.0f}};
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

    TEST_CASE("glfw: a hidden window under an X server") {
#ifdef SYNVIS_WITH_GLFW
        if (!haveXDisplay()) {
            auto created = synvis::createContext("glfw", {});
            REQUIRE(!created.ok());
            CHECK(created.error().message ==
                  "glfw: no X display (DISPLAY is unset); run under Xvfb or xvfb-run");
            warnUnavailable("glfw", created.error().message);
            return;
        }
        auto context = createWorking("glfw");
        CHECK(std::string(context->provider()) == "glfw");
        CHECK(context->hasDefaultFramebuffer());
        CHECK(majorVersion(*context) >= 3);
        const float colour[3] = {0.25f, 0.5f, 0.75f};
        checkClearAndReadBack(*context, 512, 512, colour);
        REQUIRE(context->resizeDefaultFramebuffer(300, 200).ok());
        const float red[3] = {1.0f, 0.0f, 0.0f};
        checkClearAndReadBack(*context, 300, 200, red);
#else
        auto created = synvis::createContext("glfw", {});
        REQUIRE(!created.ok());
        CHECK(contains(created.error().message, "not built in (configure with -DSYNVIS_WITH_GLFW=ON)"));
        warnUnavailable("glfw", created.error().message);
#endif
    }

#if defined(SYNVIS_WITH_GLFW) && defined(SYNVIS_WITH_OSMESA)
    TEST_CASE("makeCurrent really switches between glfw, egl and osmesa") {
        if (!haveXDisplay()) {
            warnUnavailable("glfw/egl/osmesa switching", "DISPLAY is unset; run the tests under xvfb-run -a");
            return;
        }
        auto glfw = createWorking("glfw");
        auto egl = createWorking("egl");
        auto osmesa = createWorking("osmesa");
        ClearColorProbe probes[] = {{glfw.get(), {1.0f, 1.0f, 0.0f, 1.0f}},
                                    {egl.get(), {0.0f, 1.0f, 1.0f, 1.0f}},
                                    {osmesa.get(), {1.0f, 0.0f, 1.0f, 1.0f}}};
        for (auto& probe : probes) probe.setUp();
        const int order[] = {0, 1, 0, 0, 2, 0, 1, 2, 1, 1, 2, 2, 0};
        for (int round = 0; round < 3; ++round) {
            for (int which : order) probes[which].checkCurrent(round);
        }
    }
#endif
}
