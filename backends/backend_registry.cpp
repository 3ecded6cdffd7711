// The back-end creator table: one row per back end, in the order `auto` tries them.
#include <cstdlib>
#include <cstring>
#include <iterator>

#include "backends/backend_registry.hpp"
#include "backends/cpu_readback/cpu_readback_device.hpp"
#include "backends/fbo_mrt/fbo_mrt_device.hpp"
#include "backends/rtt_copy/rtt_copy_device.hpp"
#if SYNVIS_WITH_EMBREE
#include "backends/raycast/raycast_device.hpp"
#endif
#include "core/rhi/depth_format.hpp"
#include "core/rhi/backend.hpp"

namespace synvis {
namespace {

struct BackendRow {
    BackendInfo info;
    std::string (*missing)(const Caps&);
    Result<std::unique_ptr<rhi::Device>> (*create)(Context&, const Caps&);
    DepthFormat (*scene_depth)(const Caps&);  // what its declaration will say, before a device is made
    Caps (*caps_without_context)() = nullptr;  // set for a back end that draws with no GL context
};

DepthFormat fixed24(const Caps&) { return DepthFormat::Fixed24; }

const BackendRow kBackendRows[] = {
    {{"fbo-mrt", "framebuffer objects with multiple render targets; GPU compare and ping-pong reduction",
      "GL 3.3 core features: GLSL 3.30, FBOs, integer textures, 2 draw buffers"},
     &FboMrtDevice::missing, &gl::DeviceBase::create<FboMrtDevice>, &FboMrtDevice::sceneDepth},
    {{"rtt-copy", "GL 2.1 render-to-texture: draw into the drawable, glCopyTexSubImage2D into textures, "
                  "copy-back reductions",
      "GLSL 1.10, ARB_depth_texture and a drawable (pbuffer, OSMesa buffer or window); no FBO"},
     &RttCopyDevice::missing, &gl::DeviceBase::create<RttCopyDevice>, &fixed24},
    {{"cpu-readback", "fixed-function passes read back with glReadPixels; compare and count on the CPU",
      "GL 1.1 fixed function (compatibility context), and FBOs or a drawable"},
     &CpuReadbackDevice::missing, &gl::DeviceBase::create<CpuReadbackDevice>, &fixed24},
#if SYNVIS_WITH_EMBREE
    // Last: `auto` reaches it on a GL context only when no GL back end runs there (or by the rule of
    // autoPrefersBackendWithoutGpu, before any GL context is kept).
    {{"raycast", "Embree rays through every pixel centre; no GL context; compare and count on the CPU",
      "Embree 3 (a build with SYNVIS_WITH_EMBREE); no GL at all"},
     &RaycastDevice::missing, &RaycastDevice::create, &fixed24, &raycastCaps},
#endif
};

const BackendRow* findRow(const std::string& name) {
    for (const BackendRow& row : kBackendRows)
        if (name == row.info.name) return &row;
    return nullptr;
}

std::string knownNames() {
    std::string names = "auto";
    for (const BackendRow& row : kBackendRows) names += std::string(", ") + row.info.name;
    return names;
}

}  // namespace

bool backendNeedsNoContext(const std::string& backend) {
    const BackendRow* row = findRow(backend);
    return row && row->caps_without_context;
}

Result<Caps> capsWithoutContext(const std::string& backend, const std::string& mask) {
    const BackendRow* row = findRow(backend);
    if (!row || !row->caps_without_context)
        return internalError("back end '" + backend + "' needs a GL context for its capabilities");
    Caps caps = row->caps_without_context();
    if (std::string problem = applyCapabilityMask(caps, mask); !problem.empty()) return badInput(problem);
    return caps;
}

bool isSoftwareRenderer(const Caps& caps) {
    for (const char* name : {"llvmpipe", "softpipe", "swrast", "OSMesa", "osmesa", "Software Rasterizer"})
        if (caps.renderer.find(name) != std::string::npos) return true;
    return false;
}

std::string autoBackendWithoutGpu() {
    for (const BackendRow& row : kBackendRows)
        if (row.caps_without_context) return row.info.name;
    return {};
}

bool autoPrefersBackendWithoutGpu() {
    const char* on = std::getenv("SYNVIS_AUTO_RAYCAST");
    return on && std::strcmp(on, "1") == 0 && !autoBackendWithoutGpu().empty();
}

const std::vector<BackendInfo>& backends() {
    static const std::vector<BackendInfo> infos = [] {
        std::vector<BackendInfo> v;
        for (const BackendRow& row : kBackendRows) v.push_back(row.info);
        return v;
    }();
    return infos;
}

std::string sceneDepthText(const std::string& backend, const Caps& caps) {
    const BackendRow* row = findRow(backend);
    return row ? depthFormatText(row->scene_depth(caps)) : "unknown back end '" + backend + "'";
}

std::string whyBackendCannotRun(const std::string& backend, const Caps& caps) {
    const BackendRow* row = findRow(backend);
    if (!row) return "unknown back end '" + backend + "' (known: " + knownNames() + ")";
    return row->missing(caps);
}

Result<CreatedDevice> createDevice(const std::string& backend, Context& context, const Caps& caps) {
    if (backend != "auto") {
        const BackendRow* row = findRow(backend);
        if (!row) return badInput("unknown back end '" + backend + "' (known: " + knownNames() + ")");
        auto device = row->create(context, caps);
        if (!device) return device.error();
        return CreatedDevice{std::move(*device), "asked for"};
    }
    std::string tried;
    for (const BackendRow& row : kBackendRows) {
        // A back end that needs no GL is auto's only where the session makes no GL context for it.
        if (row.caps_without_context) continue;
        std::string why = row.missing(caps);
        if (why.empty()) {
            auto device = row.create(context, caps);
            if (device) {
                std::string reason = "auto: first that runs here";
                if (!tried.empty()) reason += " (" + tried + ")";
                return CreatedDevice{std::move(*device), reason};
            }
            why = device.error().message;
        }
        tried += std::string(tried.empty() ? "" : "; ") + row.info.name + " skipped: " + why;
    }
    return unavailable("no back end can run on this context: " + tried);
}

}  // namespace synvis
