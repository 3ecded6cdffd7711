// Render targets and programs a query needs, created on first use and kept for the next frame:
// nothing is allocated in the per-frame path once sizes settle.
#pragma once
#include <map>
#include <string>

#include "core/rhi.hpp"

namespace synvis {

class FrameResources {
public:
    explicit FrameResources(rhi::Device& device) : device_(device) {}
    ~FrameResources();
    FrameResources(const FrameResources&) = delete;
    FrameResources& operator=(const FrameResources&) = delete;

    // The target with exactly this description (label, size, attachments, depth).
    Result<rhi::RenderTargetId> target(const rhi::RenderTargetDesc& desc);
    // The full-screen program built from shaders/<name>.glsl.
    Result<rhi::ProgramId> program(const std::string& name);

private:
    rhi::Device& device_;
    std::map<std::string, rhi::RenderTargetId> targets_;
    std::map<std::string, rhi::ProgramId> programs_;
};

}  // namespace synvis
