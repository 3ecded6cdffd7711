// A page's attachments read back once, and the pixel lookups the CPU compare needs.
#pragma once
#include <cstdint>
#include <vector>

#include "core/query/depth_key.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis {

struct PagePixels {
    rhi::Rect area;  // what was read; lookups take page (view) coordinates inside it
    std::vector<std::uint8_t> color, id, depth;  // RGBA8, RGBA8-packed ID, 4-byte depth texels
    rhi::TextureFormat depth_format = rhi::TextureFormat::Depth24;  // of `depth`: the device's scene depth

    std::size_t offset(int x, int y) const {
        return (std::size_t(y - area.y) * std::size_t(area.width) + std::size_t(x - area.x)) * 4;
    }
    const std::uint8_t* colorAt(int x, int y) const { return color.empty() ? nullptr : &color[offset(x, y)]; }
    std::uint32_t idAt(int x, int y) const {
        if (id.empty()) return 0;
        const std::uint8_t* p = &id[offset(x, y)];
        return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16);
    }
    // The depth as an ordered integer (depthKey): 24-bit window depth, or the float's bits.
    std::uint32_t depthAt(int x, int y) const { return depth.empty() ? 0 : depthKey(depth_format, &depth[offset(x, y)]); }
};

// Reads `area` of the attachments asked for (colour, id, depth) from the target.
Status readPage(rhi::Device& device, rhi::RenderTargetId target, const rhi::RenderTargetDesc& desc, rhi::Rect area,
                bool color, bool id, bool depth, PagePixels& into);

}  // namespace synvis
