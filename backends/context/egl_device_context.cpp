// "egl-device": EGL_EXT_device_enumeration + EGL_EXT_platform_device, headless on a real GPU
// (NVIDIA's EGL, Mesa on a DRM device) without an X server. Mesa also lists a software device
// (EGL_MESA_device_software): explicitly asked for, it is used and the description says so.
#include <string>
#include <vector>

#include "backends/context/egl_common.hpp"

namespace synvis::context_detail {

namespace {

constexpr const char* kProvider = "egl-device";

struct DeviceCandidate {
    EGLDeviceEXT device;
    int index;
    std::string label;  // "software device (EGL_MESA_device_software)", "/dev/dri/card1, NVIDIA H100"
};

std::string describeDevice(EGLDeviceEXT device, PFNEGLQUERYDEVICESTRINGEXTPROC query_device_string,
                           bool software) {
    if (software) return "software device (EGL_MESA_device_software)";
    const char* extensions = query_device_string(device, EGL_EXTENSIONS);
    std::string label;
    auto add = [&](const char* part) {
        if (part == nullptr || *part == '\0') return;
        label += (label.empty() ? "" : ", ") + std::string(part);
    };
    if (egl::hasExtension(extensions, "EGL_EXT_device_drm")) {
        add(query_device_string(device, EGL_DRM_DEVICE_FILE_EXT));
    }
    if (egl::hasExtension(extensions, "EGL_EXT_device_query_name")) {
        add(query_device_string(device, EGL_RENDERER_EXT));
    }
    if (label.empty() && egl::hasExtension(extensions, "EGL_NV_device_cuda")) add("NVIDIA CUDA device");
    eglGetError();  // a string the device lacks is not an error worth keeping
    return label.empty() ? std::string("hardware device") : label;
}

// "egl-device: eglInitialize failed: X" -> "eglInitialize failed: X", for nesting in one line.
std::string withoutProviderPrefix(const std::string& message) {
    const std::string prefix = std::string(kProvider) + ": ";
    return message.compare(0, prefix.size(), prefix) == 0 ? message.substr(prefix.size()) : message;
}

}  // namespace

Result<std::unique_ptr<Context>> createEglDeviceContext(const ContextOptions& options,
                                                        bool require_hardware) {
    const bool has_enumeration = egl::hasClientExtension("EGL_EXT_device_enumeration") ||
                                 egl::hasClientExtension("EGL_EXT_device_base");
    if (!has_enumeration || !egl::hasClientExtension("EGL_EXT_platform_device")) {
        return unavailable(
            std::string(kProvider) +
            ": EGL lacks EGL_EXT_device_enumeration or EGL_EXT_platform_device; use egl instead");
    }
    auto query_devices = egl::loadFunction<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    auto query_device_string = egl::loadFunction<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    if (query_devices == nullptr || query_device_string == nullptr) {
        return unavailable(
            std::string(kProvider) +
            ": eglGetProcAddress returned null for eglQueryDevicesEXT/eglQueryDeviceStringEXT");
    }
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;
    SYNVIS_TRY(egl::loadGetPlatformDisplay(kProvider, &get_platform_display));

    EGLint count = 0;
    if (!query_devices(0, nullptr, &count)) {
        return unavailable(std::string(kProvider) + ": eglQueryDevicesEXT failed: " + egl::lastError());
    }
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    if (count > 0 && !query_devices(count, devices.data(), &count)) {
        return unavailable(std::string(kProvider) + ": eglQueryDevicesEXT failed: " + egl::lastError());
    }
    devices.resize(static_cast<std::size_t>(count));
    if (devices.empty()) {
        return unavailable(std::string(kProvider) + ": eglQueryDevicesEXT found no EGL devices");
    }

    // Real hardware first, in EGL's order; Mesa's software device last.
    std::vector<DeviceCandidate> hardware, software;
    for (int i = 0; i < count; ++i) {
        EGLDeviceEXT device = devices[static_cast<std::size_t>(i)];
        const bool is_software =
            egl::hasExtension(query_device_string(device, EGL_EXTENSIONS), "EGL_MESA_device_software");
        (is_software ? software : hardware)
            .push_back({device, i, describeDevice(device, query_device_string, is_software)});
    }
    if (require_hardware && hardware.empty()) {
        return unavailable(std::string(kProvider) + ": no EGL device other than Mesa's software renderer");
    }
    std::vector<DeviceCandidate> candidates = hardware;
    if (!require_hardware) candidates.insert(candidates.end(), software.begin(), software.end());

    std::string failures;
    for (const DeviceCandidate& candidate : candidates) {
        const std::string where = "device " + std::to_string(candidate.index) + " of " +
                                  std::to_string(count) + ": " + candidate.label + ", surfaceless";
        auto context = [&]() -> Result<std::unique_ptr<Context>> {
            EGLDisplay display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, candidate.device, nullptr);
            if (display == EGL_NO_DISPLAY) {
                return unavailable("eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT) failed: " +
                                   egl::lastError());
            }
            auto initialized = egl::acquireDisplay(display, kProvider);
            if (!initialized) return initialized.error();
            return egl::createSurfacelessContext(kProvider, *initialized, options, where);
        }();
        if (context) return context;
        failures += (failures.empty() ? "" : "; ") + std::string("device ") +
                    std::to_string(candidate.index) + " (" + candidate.label +
                    "): " + withoutProviderPrefix(context.error().message);
    }
    std::string message = std::string(kProvider) + ": no EGL device gave a context (" + failures + ")";
    if (require_hardware && !software.empty()) {
        message += "; Mesa's software device was left to the egl provider";
    }
    return unavailable(message);
}

}  // namespace synvis::context_detail
