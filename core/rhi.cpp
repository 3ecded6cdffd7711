#include "core/rhi.hpp"

namespace synvis::rhi {

std::size_t bytesPerPixel(TextureFormat format) {
    switch (format) {
        case TextureFormat::RGBA8: return 4;
        case TextureFormat::RGBA32UI: return 16;
        case TextureFormat::RGBA32F: return 16;
        case TextureFormat::Depth24: return 4;
    }
    return 0;
}

Status checkRenderTargetSize(const char* device, const RenderTargetDesc& desc, const Caps& caps) {
    if (desc.width > 0 && desc.height > 0 && desc.width <= caps.maxTargetWidth() && desc.height <= caps.maxTargetHeight())
        return {};
    return badInput(std::string(device) + ": render target '" + desc.label + "' of " + std::to_string(desc.width) +
                    "x" + std::to_string(desc.height) + " is outside 1.." + std::to_string(caps.maxTargetWidth()) +
                    " x 1.." + std::to_string(caps.maxTargetHeight()));
}

Status checkReadBack(const char* device, Rect rect, int width, int height, std::size_t bytes_per_pixel,
                     std::size_t dst_bytes) {
    if (rect.x >= 0 && rect.y >= 0 && rect.width >= 0 && rect.height >= 0 && rect.x + rect.width <= width &&
        rect.y + rect.height <= height && dst_bytes >= std::size_t(rect.area()) * bytes_per_pixel)
        return {};
    return internalError(std::string(device) + ": read-back rectangle outside the texture or buffer too small");
}

Uniform Uniform::ints(std::string name, int a, int b, int c, int d, int n) {
    Uniform u;
    u.name = std::move(name);
    u.components = n;
    u.integer = true;
    u.i = {a, b, c, d};
    return u;
}

Uniform Uniform::floats(std::string name, float a, float b, float c, float d, int n) {
    Uniform u;
    u.name = std::move(name);
    u.components = n;
    u.f = {a, b, c, d};
    return u;
}

}  // namespace synvis::rhi
