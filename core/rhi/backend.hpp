// The back-end creator table (implemented in backends/backend_registry.cpp).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/rhi/caps.hpp"
#include "core/rhi/context.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis {

struct BackendInfo {
    const char* name;
    const char* summary;
    const char* needs;  // human-readable requirements
};
const std::vector<BackendInfo>& backends();  // in the order `auto` tries them

// Reads the context's capabilities once, then removes those named in `mask` (see caps.hpp).
Result<Caps> queryCaps(Context& context, const std::string& mask);

// Empty when `backend` can run with these caps; otherwise what it lacks.
std::string whyBackendCannotRun(const std::string& backend, const Caps& caps);

// How `backend`'s scene passes hold depth with these caps, as its creator-table row declares:
// "32-bit float, reversed" (fbo-mrt where clip_control and depth_buffer_float are) or "24-bit fixed".
std::string sceneDepthText(const std::string& backend, const Caps& caps);

struct CreatedDevice {
    std::unique_ptr<rhi::Device> device;
    std::string reason;  // "auto: fbo-mrt (GL 3.3 core features present)"
};

// `backend` is a name from backends() or "auto" (the first whose probe passes).
Result<CreatedDevice> createDevice(const std::string& backend, Context& context, const Caps& caps);

}  // namespace synvis
