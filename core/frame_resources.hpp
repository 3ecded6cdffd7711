// Render targets and programs a query needs, created on first use and kept for the next frame:
// nothing is allocated in the per-frame path once sizes settle.
#pragma once
#include <map>
#include <string>
#include <vector>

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
    // The full-screen program whose fragment shader is shaders/<file>.glsl for each file, in
    // order (e.g. a count encoding, then the compare that calls it).
    Result<rhi::ProgramId> program(const std::vector<std::string>& files, const std::vector<rhi::ShaderOutput>& outputs);

private:
    rhi::Device& device_;
    std::map<std::string, rhi::RenderTargetId> targets_;
    std::map<std::string, rhi::ProgramId> programs_;
};

}  // namespace synvis
