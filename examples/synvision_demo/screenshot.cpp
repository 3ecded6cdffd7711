#include "screenshot.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include <stb_image_write.h>

#include "gl_api.hpp"

namespace synvis_demo {

std::string saveScreenshot(const std::string& path, int width, int height) {
    const std::size_t row = std::size_t(width) * 4;
    std::vector<std::uint8_t> pixels(row * std::size_t(height));
    gl::ReadBuffer(GL_BACK);
    gl::PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl::ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    std::vector<std::uint8_t> top_down(pixels.size());
    for (int y = 0; y < height; ++y)
        std::copy_n(&pixels[std::size_t(height - 1 - y) * row], row, &top_down[std::size_t(y) * row]);
    for (std::size_t i = 3; i < top_down.size(); i += 4) top_down[i] = 255;  // the window has no alpha to keep
    if (!stbi_write_png(path.c_str(), width, height, 4, top_down.data(), int(row)))
        return "cannot write the screenshot " + path;
    return {};
}

}  // namespace synvis_demo
