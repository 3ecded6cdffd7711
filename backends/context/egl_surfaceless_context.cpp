// "egl": EGL_MESA_platform_surfaceless, the headless default. Mesa renders with llvmpipe (or a
// GPU driver it finds) and needs neither an X server nor a device node.
#include "backends/context/egl_common.hpp"

namespace synvis::context_detail {

Result<std::unique_ptr<Context>> createEglSurfacelessContext(const ContextOptions& options) {
    if (!egl::hasClientExtension("EGL_MESA_platform_surfaceless")) {
        return unavailable(
            "egl: EGL lacks EGL_MESA_platform_surfaceless (is Mesa's libEGL installed? Debian: "
            "libegl-mesa0); try egl-device, osmesa or glfw");
    }
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;
    SYNVIS_TRY(egl::loadGetPlatformDisplay("egl", &get_platform_display));
    EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) {
        return unavailable("egl: eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA) failed: " +
                           egl::lastError());
    }
    auto initialized = egl::acquireDisplay(display, "egl");
    if (!initialized) return initialized.error();
    return egl::createSurfacelessContext("egl", *initialized, options, "surfaceless platform");
}

}  // namespace synvis::context_detail
