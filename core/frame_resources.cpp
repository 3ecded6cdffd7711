#include "core/frame_resources.hpp"

#include "core/shader_sources.hpp"

namespace synvis {

FrameResources::~FrameResources() {
    for (const auto& [key, id] : targets_) device_.destroyRenderTarget(id);
}

Result<rhi::RenderTargetId> FrameResources::target(const rhi::RenderTargetDesc& desc) {
    std::string key = desc.label + "/" + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                      (desc.depth ? "/d" : "");
    for (const rhi::AttachmentDesc& a : desc.colors) key += "/" + std::to_string(int(a.format)) + std::to_string(int(a.role));
    if (auto it = targets_.find(key); it != targets_.end()) return it->second;
    auto id = device_.createRenderTarget(desc);
    if (!id) return id.error();
    targets_.emplace(key, *id);
    return *id;
}

Result<rhi::ProgramId> FrameResources::program(const std::string& name) {
    if (auto it = programs_.find(name); it != programs_.end()) return it->second;
    const char* source = shaderSource(name.c_str());
    if (!source) return internalError("no shader named '" + name + "' was embedded at build time");
    auto id = device_.createProgram({name, source});
    if (!id) return id.error();
    programs_.emplace(name, *id);
    return *id;
}

}  // namespace synvis
