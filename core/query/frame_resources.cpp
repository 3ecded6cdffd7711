#include "core/query/frame_resources.hpp"

#include <algorithm>

#include "core/rhi/shader_sources.hpp"

namespace synvis {

namespace {

// Appends the embedded shaders `files` to `source`, each ended by a newline, and their names,
// joined by '+', to `name`.
Status appendShaders(const std::vector<std::string>& files, std::string& name, std::string& source) {
    for (const std::string& file : files) {
        const char* text = shaderSource(file.c_str());
        if (!text) return internalError("no shader named '" + file + "' was embedded at build time");
        name += (name.empty() ? "" : "+") + file;
        source += text;
        source += "\n";
    }
    return {};
}

}  // namespace

FrameResources::~FrameResources() {
    for (const auto& [key, id] : targets_) device_.destroyRenderTarget(id);
    for (const auto& [key, page] : pages_) device_.destroyRenderTarget(page.first);
    for (const auto& [key, buffer] : buffers_) device_.destroyStorageBuffer(buffer.first);
}

Result<rhi::RenderTargetId> FrameResources::target(const rhi::RenderTargetDesc& desc) {
    std::string key = desc.label + "/" + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                      (desc.depth ? "/d" : "") + (desc.depth_texture ? "t" : "") + "/ms" +
                      std::to_string(desc.multisample.columns) + "x" + std::to_string(desc.multisample.rows);
    for (const rhi::AttachmentDesc& a : desc.colors) key += "/" + std::to_string(int(a.format)) + std::to_string(int(a.role));
    if (auto it = targets_.find(key); it != targets_.end()) return it->second;
    auto id = device_.createRenderTarget(desc);
    if (!id) return id.error();
    targets_.emplace(key, *id);
    return *id;
}

namespace {

bool sameAttachments(const rhi::RenderTargetDesc& a, const rhi::RenderTargetDesc& b) {
    if (a.depth != b.depth || a.depth_texture != b.depth_texture || a.colors.size() != b.colors.size() ||
        a.multisample != b.multisample)
        return false;
    for (std::size_t i = 0; i < a.colors.size(); ++i)
        if (a.colors[i].format != b.colors[i].format || a.colors[i].role != b.colors[i].role) return false;
    return true;
}

int roundedUp(int size, int granule, int limit) { return std::min(limit, (size + granule - 1) / granule * granule); }

}  // namespace

Result<rhi::RenderTargetId> FrameResources::page(const rhi::RenderTargetDesc& desc, int max_width, int max_height,
                                                 rhi::RenderTargetDesc* actual) {
    auto it = pages_.find(desc.label);
    if (it != pages_.end()) {
        const rhi::RenderTargetDesc& kept = it->second.second;
        if (sameAttachments(kept, desc) && kept.width >= desc.width && kept.height >= desc.height) {
            if (actual) *actual = kept;
            return it->second.first;
        }
    }
    rhi::RenderTargetDesc made = desc;
    made.width = roundedUp(desc.width, kPageGranule, max_width);
    made.height = roundedUp(desc.height, kPageGranule, max_height);
    if (it != pages_.end()) {
        // Grown, never shrunk: the larger of the old and the asked size in each direction.
        if (sameAttachments(it->second.second, desc)) {
            made.width = std::max(made.width, it->second.second.width);
            made.height = std::max(made.height, it->second.second.height);
        }
        device_.destroyRenderTarget(it->second.first);
        pages_.erase(it);
    }
    auto id = device_.createRenderTarget(made);
    if (!id) return id.error();
    pages_.emplace(desc.label, std::make_pair(*id, made));
    if (actual) *actual = made;
    return *id;
}

Result<rhi::ProgramId> FrameResources::program(const std::vector<std::string>& files,
                                               const std::vector<rhi::ShaderOutput>& outputs) {
    std::string key, source;
    if (Status joined = appendShaders(files, key, source); !joined) return joined.error();
    if (auto it = programs_.find(key); it != programs_.end()) return it->second;
    auto id = device_.createProgram({key, source, outputs});
    if (!id) return id.error();
    programs_.emplace(key, *id);
    return *id;
}

Result<rhi::ProgramId> FrameResources::computeProgram(const std::vector<std::string>& files, const std::string& prefix) {
    std::string name, source = prefix;
    if (Status joined = appendShaders(files, name, source); !joined) return joined.error();
    const std::string key = "compute:" + prefix + ":" + name;
    if (auto it = programs_.find(key); it != programs_.end()) return it->second;
    auto id = device_.createComputeProgram({name, source});
    if (!id) return id.error();
    programs_.emplace(key, *id);
    return *id;
}

Result<rhi::BufferId> FrameResources::storageBuffer(const std::string& label, std::size_t bytes) {
    if (auto it = buffers_.find(label); it != buffers_.end()) {
        if (it->second.second >= bytes) return it->second.first;
        device_.destroyStorageBuffer(it->second.first);
        buffers_.erase(it);
    }
    auto id = device_.createStorageBuffer(bytes);
    if (!id) return id.error();
    buffers_.emplace(label, std::make_pair(*id, bytes));
    return *id;
}

const Status* FrameResources::check(const std::string& name) const {
    auto it = checks_.find(name);
    return it == checks_.end() ? nullptr : &it->second;
}

void FrameResources::rememberCheck(const std::string& name, Status outcome) { checks_[name] = std::move(outcome); }

}  // namespace synvis
