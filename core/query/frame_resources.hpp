// Render targets and programs a query needs, created on first use and kept for the next frame:
// nothing is allocated in the per-frame path once sizes settle.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/rhi/rhi.hpp"

namespace synvis {

class FrameResources {
public:
    explicit FrameResources(rhi::Device& device) : device_(device) {}
    ~FrameResources();
    FrameResources(const FrameResources&) = delete;
    FrameResources& operator=(const FrameResources&) = delete;

    // The target with exactly this description (label, size, attachments, depth).
    Result<rhi::RenderTargetId> target(const rhi::RenderTargetDesc& desc);
    // A page of a batched frame: a target with desc's attachments, named desc.label, at least
    // desc.width x desc.height. Sizes are rounded up to kPageGranule and a page only grows, so a
    // frame whose rectangles change size every frame reuses the same few targets; `actual` gets
    // the size made.
    static constexpr int kPageGranule = 16;
    Result<rhi::RenderTargetId> page(const rhi::RenderTargetDesc& desc, int max_width, int max_height,
                                     rhi::RenderTargetDesc* actual);
    // The full-screen program whose fragment shader is shaders/<file>.glsl for each file, in
    // order (e.g. a count encoding, then the compare that calls it).
    Result<rhi::ProgramId> program(const std::vector<std::string>& files, const std::vector<rhi::ShaderOutput>& outputs);

    // The compute program made of shaders/<file>.glsl for each file, in order, after `prefix`.
    Result<rhi::ProgramId> computeProgram(const std::vector<std::string>& files, const std::string& prefix = {});
    // A storage buffer named `label` of at least `bytes` (grown, never shrunk).
    Result<rhi::BufferId> storageBuffer(const std::string& label, std::size_t bytes);
    // The remembered outcome of a once-per-device check (a self-test), or null before it ran.
    const Status* check(const std::string& name) const;
    void rememberCheck(const std::string& name, Status outcome);

private:
    rhi::Device& device_;
    std::map<std::string, std::pair<rhi::BufferId, std::size_t>> buffers_;
    std::map<std::string, Status> checks_;
    std::map<std::string, rhi::RenderTargetId> targets_;
    std::map<std::string, std::pair<rhi::RenderTargetId, rhi::RenderTargetDesc>> pages_;
    std::map<std::string, rhi::ProgramId> programs_;
};

}  // namespace synvis
