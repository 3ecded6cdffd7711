#include "core/counting/reduction_support.hpp"

#include <string>
#include <vector>

namespace synvis {
namespace {

using Kind = Reduction::Kind;
using rhi::DeviceDeclaration;

// The order in which the reductions that do run are offered instead.
constexpr Kind kOffered[] = {Kind::PingPong, Kind::CopyReduce, Kind::Occlusion, Kind::Compute, Kind::Mipmap, Kind::Cpu};

const char* offeredName(Kind kind) {
    switch (kind) {
        case Kind::PingPong: return "pingpong:K";
        case Kind::CopyReduce: return "copy-reduce:K";
        case Kind::Occlusion: return "occlusion";
        case Kind::Compute: return "compute";
        case Kind::Mipmap: return "mipmap";
        case Kind::Cpu: return "cpu";
        case Kind::Auto: return "auto";
    }
    return "?";
}

std::string howItRenders(rhi::TargetStorage targets) {
    switch (targets) {
        case rhi::TargetStorage::FramebufferObjects: return "renders into textures through framebuffer objects";
        case rhi::TargetStorage::DrawableCopies:
            return "draws into its drawable and copies into textures, with no framebuffer objects";
        case rhi::TargetStorage::CpuMemory: return "keeps its render targets in CPU memory";
    }
    return "";
}

// Why a reduction the device does not declare cannot run on it.
std::string notOnThisDevice(Kind kind, const DeviceDeclaration& device) {
    const std::string how = howItRenders(device.targets);
    switch (kind) {
        case Kind::PingPong: return "renders its steps into framebuffer objects, and this back end " + how;
        case Kind::CopyReduce: return "copies its steps from the drawable, and this back end " + how;
        case Kind::Occlusion: return "needs occlusion queries around its compare passes, which this back end does not issue";
        case Kind::Compute: return "needs compute shaders, and this back end runs no compute shaders";
        case Kind::Mipmap:
            return "needs framebuffer objects to average an RGBA32F class texture, and this back end " + how;
        case Kind::Cpu:
        case Kind::Auto: break;
    }
    return "does not run on this back end";
}

// What the context lacks for a reduction the device declares; empty when nothing.
std::string missingFromCaps(Kind kind, const Caps& caps) {
    switch (kind) {
        case Kind::Occlusion:
            if (!caps.occlusion_query) return "needs occlusion queries (GL 1.5 / ARB_occlusion_query)";
            return {};
        case Kind::Compute: {
            // Compute shaders, SSBOs and atomics are GL 4.3 / GLSL 4.30 together.
            const bool glsl_430 = caps.glsl_major > 4 || (caps.glsl_major == 4 && caps.glsl_minor >= 30);
            if (caps.compute_shader && glsl_430) return {};
            return std::string("needs compute shaders (GL 4.3 / ARB_compute_shader, GLSL 4.30)") +
                   (caps.compute_shader ? "" : ", which this context lacks or the capability mask removed") +
                   "; this context has " + caps.versionLine();
        }
        case Kind::Mipmap:
            // Averaging needs float render targets; the exactness self-test runs when first used.
            if (caps.texture_float) return {};
            return "needs float textures (GL 3.0 / ARB_texture_float) to average an RGBA32F class texture; "
                   "this context has " +
                   caps.versionLine() + (caps.disabled.empty() ? "" : " (capability mask applied)");
        default: return {};
    }
}

// Empty when `kind` runs here; else why not, without the list of what does.
std::string whyNot(Kind kind, const Caps& caps, const DeviceDeclaration& device) {
    if (kind == Kind::Auto || kind == Kind::Cpu) return {};
    if (device.compares_on_cpu) return "needs shaders; this back end compares and counts on the CPU";
    if (!device.runs(kind)) return notOnThisDevice(kind, device);
    return missingFromCaps(kind, caps);
}

// "use reduction pingpong:K, occlusion or cpu instead": what runs here but `refused`.
std::string whatRunsInstead(Kind refused, const Caps& caps, const DeviceDeclaration& device) {
    std::vector<std::string> names;
    for (Kind kind : kOffered)
        if (kind != refused && whyNot(kind, caps, device).empty()) names.push_back(offeredName(kind));
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i)
        list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    return "use reduction " + list + " instead";
}

}  // namespace

Result<Reduction> resolveReduction(const Reduction& asked, const Caps& caps, const DeviceDeclaration& device) {
    if (asked.kind == Kind::Auto) {
        // The classic: the device's own GPU steps all the way down, as the 2004 thesis did.
        if (device.compares_on_cpu) return Reduction{Kind::Cpu, 1};
        for (Kind steps : {Kind::PingPong, Kind::CopyReduce})
            if (device.runs(steps)) return Reduction{steps, 1};
        return Reduction{Kind::Cpu, 1};
    }
    const std::string why = whyNot(asked.kind, caps, device);
    if (why.empty()) return asked;
    return unavailable("reduction " + asked.name() + " " + why + "; " + whatRunsInstead(asked.kind, caps, device));
}

}  // namespace synvis
