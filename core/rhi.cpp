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
