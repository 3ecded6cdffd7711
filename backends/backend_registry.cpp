// The back-end creator table: one row per back end, in the order `auto` tries them.
#include <iterator>

#include "backends/cpu_readback/cpu_readback_device.hpp"
#include "backends/fbo_mrt/fbo_mrt_device.hpp"
#include "backends/rtt_copy/rtt_copy_device.hpp"
#include "core/rhi/depth_format.hpp"
#include "core/rhi/backend.hpp"

namespace synvis {
namespace {

struct BackendRow {
    BackendInfo info;
    std::string (*missing)(const Caps&);
    Result<std::unique_ptr<rhi::Device>> (*create)(Context&, const Caps&);
    DepthFormat (*scene_depth)(const Caps&);  // what its declaration will say, before a device is made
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
