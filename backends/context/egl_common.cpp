#include "backends/context/gl_version_requests.hpp"
#include "backends/context/egl_common.hpp"

#include <dlfcn.h>

#include <cstdio>
#include <cstring>
#include <iterator>
#include <map>
#include <mutex>
#include <utility>
#include <vector>

namespace synvis::egl {

const char* errorName(EGLint error) {
    struct Named {
        EGLint code;
        const char* name;
    };
    static const Named kNames[] = {
        {EGL_SUCCESS, "EGL_SUCCESS"},
        {EGL_NOT_INITIALIZED, "EGL_NOT_INITIALIZED"},
        {EGL_BAD_ACCESS, "EGL_BAD_ACCESS"},
        {EGL_BAD_ALLOC, "EGL_BAD_ALLOC"},
        {EGL_BAD_ATTRIBUTE, "EGL_BAD_ATTRIBUTE"},
        {EGL_BAD_CONFIG, "EGL_BAD_CONFIG"},
        {EGL_BAD_CONTEXT, "EGL_BAD_CONTEXT"},
        {EGL_BAD_CURRENT_SURFACE, "EGL_BAD_CURRENT_SURFACE"},
        {EGL_BAD_DISPLAY, "EGL_BAD_DISPLAY"},
        {EGL_BAD_MATCH, "EGL_BAD_MATCH"},
        {EGL_BAD_NATIVE_PIXMAP, "EGL_BAD_NATIVE_PIXMAP"},
        {EGL_BAD_NATIVE_WINDOW, "EGL_BAD_NATIVE_WINDOW"},
        {EGL_BAD_PARAMETER, "EGL_BAD_PARAMETER"},
        {EGL_BAD_SURFACE, "EGL_BAD_SURFACE"},
        {EGL_CONTEXT_LOST, "EGL_CONTEXT_LOST"},
        {EGL_BAD_DEVICE_EXT, "EGL_BAD_DEVICE_EXT"},
    };
    for (const Named& named : kNames) {
        if (named.code == error) return named.name;
    }
    // One buffer per thread: the name is used straight away in a message.
    thread_local char unknown[32];
    std::snprintf(unknown, sizeof unknown, "EGL error 0x%04x", static_cast<unsigned>(error));
    return unknown;
}

std::string lastError() { return errorName(eglGetError()); }

bool hasExtension(const char* extensions, const char* name) {
    if (extensions == nullptr || name == nullptr || *name == '\0') return false;
    const std::size_t length = std::strlen(name);
    for (const char* p = extensions; (p = std::strstr(p, name)) != nullptr; p += length) {
        const bool starts_word = p == extensions || p[-1] == ' ';
        const bool ends_word = p[length] == ' ' || p[length] == '\0';
        if (starts_word && ends_word) return true;
    }
    return false;
}

bool hasClientExtension(const char* name) {
    // Null (with EGL_BAD_DISPLAY) where EGL_EXT_client_extensions is missing: then there are none.
    const char* extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (extensions == nullptr) eglGetError();  // clear the error so it does not show up later
    return hasExtension(extensions, name);
}

Status loadGetPlatformDisplay(const char* provider, PFNEGLGETPLATFORMDISPLAYEXTPROC* function) {
    *function = nullptr;
    if (!hasClientExtension("EGL_EXT_platform_base")) {
        return unavailable(std::string(provider) +
                           ": EGL lacks EGL_EXT_platform_base (no platform displays); update libEGL/Mesa");
    }
    *function = loadFunction<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (*function == nullptr) {
        return unavailable(std::string(provider) +
                           ": eglGetProcAddress(\"eglGetPlatformDisplayEXT\") returned null");
    }
    return {};
}

namespace {

std::mutex& displayMutex() {
    static std::mutex mutex;
    return mutex;
}

std::map<EGLDisplay, int>& displayReferences() {
    static std::map<EGLDisplay, int> references;
    return references;
}

}  // namespace

Result<InitializedDisplay> acquireDisplay(EGLDisplay display, const char* provider) {
    std::lock_guard<std::mutex> lock(displayMutex());
    InitializedDisplay initialized;
    initialized.display = display;
    // eglInitialize on an initialised display just reports the version again.
    if (!eglInitialize(display, &initialized.major, &initialized.minor)) {
        return unavailable(std::string(provider) + ": eglInitialize failed: " + lastError());
    }
    ++displayReferences()[display];
    return initialized;
}

void releaseDisplay(EGLDisplay display) {
    std::lock_guard<std::mutex> lock(displayMutex());
    auto& references = displayReferences();
    auto found = references.find(display);
    if (found == references.end()) return;
    if (--found->second > 0) return;
    references.erase(found);
    eglTerminate(display);
}

void releaseCurrentContext() {
    eglBindAPI(EGL_OPENGL_API);  // "current" is per client API: ask about OpenGL's
    if (eglGetCurrentContext() != EGL_NO_CONTEXT) {
        eglMakeCurrent(eglGetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
}

namespace {

// A config able to render desktop OpenGL. Surfaceless contexts never draw to the config's
// buffers, so any such config does; EGL_KHR_no_config_context lets us go without one.
Result<EGLConfig> chooseConfig(EGLDisplay display, const char* provider) {
    // clang-format off
    const EGLint with_pbuffer[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                   EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                   EGL_NONE};
    // clang-format on
    const EGLint any_surface[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_DONT_CARE,
                                  EGL_NONE};
    std::string last_error = "no matching config";
    for (const EGLint* attributes : {with_pbuffer, any_surface}) {
        EGLConfig config = nullptr;
        EGLint count = 0;
        if (eglChooseConfig(display, attributes, &config, 1, &count) && count > 0) return config;
        const EGLint error = eglGetError();
        if (error != EGL_SUCCESS) last_error = errorName(error);
    }
    if (hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context")) {
        return EGL_NO_CONFIG_KHR;
    }
    return unavailable(std::string(provider) + ": eglChooseConfig found no config with EGL_OPENGL_BIT (" +
                       last_error + "); this EGL cannot render desktop OpenGL");
}

using context_versions::kCompatibilityVersions;
using context_versions::kCoreVersions;
using context_versions::versionName;

}  // namespace

Result<EGLContext> createGlContext(const InitializedDisplay& display, EGLConfig config, bool core_profile,
                                   const char* provider) {
    const bool versioned_contexts =
        display.major > 1 || display.minor >= 5 ||
        hasExtension(eglQueryString(display.display, EGL_EXTENSIONS), "EGL_KHR_create_context");
    const auto* begin = core_profile ? std::begin(kCoreVersions) : std::begin(kCompatibilityVersions);
    const auto* end = core_profile ? std::end(kCoreVersions) : std::end(kCompatibilityVersions);
    const char* profile_name = core_profile ? "core" : "compatibility";
    std::string tried;  // what was asked for and what EGL said, for the message
    if (versioned_contexts) {
        const EGLint profile =
            core_profile ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT;
        for (const auto* version = begin; version != end; ++version) {
            std::vector<EGLint> attributes = {EGL_CONTEXT_MAJOR_VERSION, version->major,
                                              EGL_CONTEXT_MINOR_VERSION, version->minor};
            // Profiles exist from 3.2; below that the version alone says it (no profile attribute).
            if (version->major * 10 + version->minor >= 32) {
                attributes.insert(attributes.end(), {EGL_CONTEXT_OPENGL_PROFILE_MASK, profile});
            }
            attributes.push_back(EGL_NONE);
            EGLContext context = eglCreateContext(display.display, config, EGL_NO_CONTEXT, attributes.data());
            if (context != EGL_NO_CONTEXT) return context;
            const std::string error = lastError();
            if (version + 1 == end) {
                tried = "OpenGL " + versionName(*begin) + ".." + versionName(*version) + " " + profile_name +
                        ": " + error;
            }
        }
    } else {
        tried = "versioned contexts: no EGL 1.5 or EGL_KHR_create_context";
    }
    if (core_profile) {
        return unavailable(std::string(provider) +
                           ": eglCreateContext gave no OpenGL 3.3+ core profile context (" + tried +
                           "); ask for the compatibility profile instead");
    }
    // An unversioned context: whatever the implementation gives by default (old EGLs).
    EGLContext context = eglCreateContext(display.display, config, EGL_NO_CONTEXT, nullptr);
    if (context != EGL_NO_CONTEXT) return context;
    return unavailable(std::string(provider) + ": eglCreateContext failed (" + tried +
                       "; unversioned: " + lastError() + ")");
}

ProcAddresses::~ProcAddresses() {
    if (gl_library_ != nullptr) dlclose(gl_library_);
}

void* ProcAddresses::get(const char* name) const {
    if (!all_proc_addresses_) {
        if (gl_library_ == nullptr && !gl_library_tried_) {
            gl_library_tried_ = true;
            for (const char* library : {"libOpenGL.so.0", "libGL.so.1"}) {
                gl_library_ = dlopen(library, RTLD_LAZY | RTLD_LOCAL);
                if (gl_library_ != nullptr) break;
            }
        }
        if (gl_library_ != nullptr) {
            if (void* symbol = dlsym(gl_library_, name)) return symbol;
        }
    }
    return reinterpret_cast<void*>(eglGetProcAddress(name));
}

namespace {

class SurfacelessContext final : public Context {
public:
    SurfacelessContext(const char* provider, EGLDisplay display, EGLContext context, std::string description,
                       bool all_proc_addresses)
        : provider_(provider),
          display_(display),
          context_(context),
          description_(std::move(description)),
          proc_addresses_(all_proc_addresses) {}

    ~SurfacelessContext() override {
        eglBindAPI(EGL_OPENGL_API);
        if (eglGetCurrentContext() == context_) {
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        }
        eglDestroyContext(display_, context_);
        releaseDisplay(display_);
    }

    SurfacelessContext(const SurfacelessContext&) = delete;
    SurfacelessContext& operator=(const SurfacelessContext&) = delete;

    const char* provider() const override { return provider_; }
    std::string description() const override { return description_; }

    void* getProcAddress(const char* name) const override { return proc_addresses_.get(name); }

    Status makeCurrent() override {
        eglBindAPI(EGL_OPENGL_API);
        // Mesa's eglMakeCurrent returns early when this context is already EGL's current one, but
        // the GL dispatch it would set is shared (libglapi) with OSMesa and GLX and may have been
        // taken over since. Releasing first forces a real bind.
        if (eglGetCurrentContext() == context_) {
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        }
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
            return unavailable(std::string(provider_) +
                               ": eglMakeCurrent (surfaceless) failed: " + lastError());
        }
        return {};
    }

    bool hasDefaultFramebuffer() const override { return false; }

    Status resizeDefaultFramebuffer(int, int) override {
        return unavailable(std::string(provider_) +
                           ": a surfaceless context has no default framebuffer to resize; draw into "
                           "framebuffer objects, or use the osmesa or glfw provider");
    }

private:
    const char* provider_;
    EGLDisplay display_;
    EGLContext context_;
    std::string description_;
    ProcAddresses proc_addresses_;
};

}  // namespace

Result<std::unique_ptr<Context>> createSurfacelessContext(const char* provider,
                                                          const InitializedDisplay& display,
                                                          const ContextOptions& options,
                                                          const std::string& where) {
    // Until the context owns it, failures give the display reference back here.
    struct DisplayGuard {
        EGLDisplay display;
        ~DisplayGuard() {
            if (display != EGL_NO_DISPLAY) releaseDisplay(display);
        }
    } guard{display.display};

    const char* extensions = eglQueryString(display.display, EGL_EXTENSIONS);
    if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
        return unavailable(std::string(provider) + ": display (" + where +
                           ") lacks EGL_KHR_surfaceless_context, needed to render without a surface");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        return unavailable(std::string(provider) + ": eglBindAPI(EGL_OPENGL_API) failed: " + lastError() +
                           "; this EGL has no desktop OpenGL");
    }
    auto config = chooseConfig(display.display, provider);
    if (!config) return config.error();
    auto context = createGlContext(display, *config, options.core_profile, provider);
    if (!context) return context.error();

    const char* vendor = eglQueryString(display.display, EGL_VENDOR);
    std::string description = "EGL " + std::to_string(display.major) + "." + std::to_string(display.minor) +
                              " (" + (vendor != nullptr ? vendor : "unknown vendor") + "), " + where;
    const bool all_proc_addresses = hasExtension(extensions, "EGL_KHR_get_all_proc_addresses") ||
                                    hasClientExtension("EGL_KHR_client_get_all_proc_addresses");
    std::unique_ptr<Context> result = std::make_unique<SurfacelessContext>(
        provider, display.display, *context, std::move(description), all_proc_addresses);
    guard.display = EGL_NO_DISPLAY;  // the context releases it now
    SYNVIS_TRY(result->makeCurrent());
    return result;
}

}  // namespace synvis::egl
