#include "core/frame/page_pixels.hpp"

#include "core/query/query_passes.hpp"

namespace synvis {

Status readPage(rhi::Device& device, rhi::RenderTargetId target, const rhi::RenderTargetDesc& desc, rhi::Rect area,
                bool color, bool id, bool depth, PagePixels& into) {
    into.area = area;
    into.depth_format = rhi::depthTextureFormat(device.declaration().scene_depth);
    const rhi::Rect used = area;
    const std::size_t bytes = std::size_t(area.area()) * 4;
    const auto read = [&](rhi::TextureId texture, std::vector<std::uint8_t>& dst, const char* what) -> Status {
        if (!texture) return internalError(std::string("batched frame: the page has no ") + what + " to read");
        dst.resize(bytes);
        return device.readTexture(texture, used, dst.data(), dst.size());
    };
    into.color.clear(), into.id.clear(), into.depth.clear();
    if (color)
        SYNVIS_TRY(read(attachmentWithRole(device, target, desc, rhi::AttachmentRole::ShadedColor), into.color,
                        "colour attachment"));
    if (id)
        SYNVIS_TRY(read(attachmentWithRole(device, target, desc, rhi::AttachmentRole::ObjectId), into.id,
                        "ID attachment"));
    if (depth) SYNVIS_TRY(read(device.depthAttachment(target), into.depth, "depth texture"));
    return {};
}

}  // namespace synvis
