// What the EGL context providers share: error names, extension checks, entry-point loading, the
// per-process display reference counts, and the surfaceless GL context both providers hand out.
#pragma once
// No X11 types through eglplatform.h: Xlib's `#define Status int` would break synvis::Status.
#define EGL_NO_X11
#define MESA_EGL_NO_X11_HEADERS
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <memory>
#include <string>

#include "core/rhi/context.hpp"

namespace synvis::egl {

// "EGL_BAD_MATCH" for EGL_BAD_MATCH; "EGL error 0x1234" for codes EGL does not name.
const char* errorName(EGLint error);
// errorName(eglGetError()): call straight after the failing EGL call.
std::string lastError();

// Whole-word match in a space-separated extension list (nullptr is an empty list).
bool hasExtension(const char* extensions, const char* name);
// Client extensions (eglQueryString(EGL_NO_DISPLAY, ...)): platforms, device enumeration.
bool hasClientExtension(const char* name);

// An EGL extension entry point, or nullptr. Fn is the eglext.h PFN...PROC type.
template <class Fn>
Fn loadFunction(const char* name) {
    return reinterpret_cast<Fn>(eglGetProcAddress(name));
}

// eglGetPlatformDisplayEXT into *function, or a message saying why there is none ("egl: ..." with
// `provider`). (Not a Result: GCC's -Wshadow flags Result<T>(T value) for function-pointer T.)
Status loadGetPlatformDisplay(const char* provider, PFNEGLGETPLATFORMDISPLAYEXTPROC* function);

// EGL displays are shared per native display and eglInitialize is not counted, so one
// eglTerminate would pull the display from under every other context on it. Every user of a
// display (these providers, and any other EGL code in synvis) acquires and releases it here;
// the last release terminates it.
struct InitializedDisplay {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLint major = 0;
    EGLint minor = 0;
};
Result<InitializedDisplay> acquireDisplay(EGLDisplay display, const char* provider);
void releaseDisplay(EGLDisplay display);

// Creates an OpenGL context on an acquired display, makes it current without a surface
// (EGL_KHR_surfaceless_context) and takes over the display reference, also on failure.
// `where` completes the description: "surfaceless platform", "device 0 of 2 (/dev/dri/card1)".
Result<std::unique_ptr<Context>> createSurfacelessContext(const char* provider,
                                                          const InitializedDisplay& display,
                                                          const ContextOptions& options,
                                                          const std::string& where);

// An OpenGL context on an acquired display (not made current): the highest version EGL gives, asked
// for from 4.6 down (to 3.3 for the core profile, 3.0 for compatibility), then, for the compatibility
// profile only, an unversioned one. Errors are Unavailable, "`provider`: ..." naming what was tried.
Result<EGLContext> createGlContext(const InitializedDisplay& display, EGLConfig config, bool core_profile,
                                   const char* provider);

// A context's getProcAddress. Without EGL_KHR_get_all_proc_addresses, eglGetProcAddress may return
// null (or a useless stub) for core functions such as glClear: those come from libOpenGL/libGL.
class ProcAddresses {
public:
    explicit ProcAddresses(bool all_proc_addresses) : all_proc_addresses_(all_proc_addresses) {}
    ~ProcAddresses();
    ProcAddresses(const ProcAddresses&) = delete;
    ProcAddresses& operator=(const ProcAddresses&) = delete;

    void* get(const char* name) const;

private:
    bool all_proc_addresses_;
    mutable void* gl_library_ = nullptr;  // opened on first use, only without get_all_proc_addresses
    mutable bool gl_library_tried_ = false;
};

// Releases whatever OpenGL context EGL has current on this thread (no-op when none).
void releaseCurrentContext();

}  // namespace synvis::egl

namespace synvis::context_detail {

// "egl": the EGL_MESA_platform_surfaceless display (egl_surfaceless_context.cpp).
Result<std::unique_ptr<Context>> createEglSurfacelessContext(const ContextOptions& options);
// "egl-device": an EGL_EXT_platform_device display (egl_device_context.cpp). With
// require_hardware, Mesa's software device (EGL_MESA_device_software) is refused: `auto` wants
// that to fall through to "egl", which gives the same renderer.
Result<std::unique_ptr<Context>> createEglDeviceContext(const ContextOptions& options, bool require_hardware);

}  // namespace synvis::context_detail
