// What the GL back ends keep behind the RHI's texture and render-target handles, and in each of
// the two shadow-map slots.
#pragma once
#include <cstdint>
#include <vector>

#include "backends/gl/gl_functions.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis::gl {

// A GL texture, or (cpu-readback's attachments, compared on the CPU) bytes in memory.
struct TextureRecord {
    GLuint name = 0;  // the GL texture; 0 for one kept in memory
    rhi::TextureFormat format = rhi::TextureFormat::RGBA8;
    int width = 0, height = 0;
    bool mip_levels = false;          // levels 1.. allocated (fbo-mrt's generateMipmaps)
    std::vector<std::uint8_t> bytes;  // in memory: bottom-up rows, bytesPerPixel(format) per texel
    bool live() const { return name != 0 || !bytes.empty(); }
};

// fbo-mrt's multisampled twin of a render target (rhi::RenderTargetDesc::multisample): where its
// scene passes draw, a pixel per block of the target's texels, before each sample is written into
// its texel of the target.
struct MultisampledTwin {
    rhi::MultisampleGrid grid;
    int width = 0, height = 0;  // in pixels: the target's size over the grid, rounded up
    GLuint framebuffer = 0;
    std::vector<GLuint> colors;  // multisampled textures, one per scene-written colour attachment (0 for others)
    GLuint depth = 0;            // multisampled depth texture, in the scene depth format
    bool live() const { return framebuffer != 0; }
};

struct TargetRecord {
    int width = 0, height = 0;
    std::vector<rhi::AttachmentDesc> colors;
    std::vector<rhi::TextureId> textures;  // one per colour attachment
    rhi::TextureId depth_texture = 0;      // where the depth can be sampled and read back
    bool depth = false;
    bool live = false;
    GLuint framebuffer = 0;   // where the device draws through a framebuffer object (fbo-mrt)
    GLuint depth_buffer = 0;  // ... its depth renderbuffer, where the depth is no texture
    MultisampledTwin multisampled;
};

struct ShadowSlot {
    rhi::TextureId texture = 0;  // a depth texture that compares on lookup
    int size = 0;
    GLuint framebuffer = 0;  // where the device draws the map through a framebuffer object
};

}  // namespace synvis::gl
