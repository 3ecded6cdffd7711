#include "core/query/pass_images.hpp"

#include <filesystem>
#include <vector>

#include "core/query/pixel_compare.hpp"
#include "core/scene/image_io.hpp"

namespace synvis {
namespace {

// Distinct, bright colours for target IDs; "other" grey, background black.
void paletteColor(std::uint32_t id, std::uint8_t* out) {
    if (id == 0) {
        out[0] = out[1] = out[2] = 0;
    } else if (id == kOtherId) {
        out[0] = out[1] = out[2] = 110;
    } else {
        const std::uint32_t h = id * 2654435761u;  // Knuth's multiplicative hash spreads neighbours apart
        out[0] = std::uint8_t(96 + (h >> 24) % 160);
        out[1] = std::uint8_t(96 + (h >> 16) % 160);
        out[2] = std::uint8_t(96 + (h >> 8) % 160);
    }
    out[3] = 255;
}

}  // namespace

PassImages::PassImages(std::string dir, const std::string& observer, const std::string& algorithm)
    : dir_(std::move(dir)), prefix_(observer + "-" + algorithm + "-") {}

std::string PassImages::path(const std::string& what) const {
    std::string name = prefix_ + what;
    for (char& c : name)
        if (c == '/' || c == '\\' || c == ' ') c = '_';
    return (std::filesystem::path(dir_) / (name + ".png")).string();
}

Status PassImages::writeAttachment(rhi::Device& device, rhi::TextureId texture, int width, int height,
                                   const std::string& what, Kind kind, rhi::Rect region) {
    if (!enabled() || texture == 0) return {};
    std::vector<std::uint8_t> rgba(std::size_t(width) * std::size_t(height) * 4);
    SYNVIS_TRY(device.readTexture(texture, {0, 0, width, height}, rgba.data(), rgba.size()));
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = &rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
            const bool inside = region.empty() || (x >= region.x && y >= region.y && x < region.x + region.width &&
                                                   y < region.y + region.height);
            if (!inside) {
                p[0] = p[1] = p[2] = 0;
                p[3] = 255;
            } else if (kind == Kind::Ids) {
                paletteColor(decodeId(p), p);
            } else {
                p[3] = 255;
            }
        }
    }
    return writePngRgba8(path(what), width, height, rgba.data());
}

void PassImages::paint(std::vector<std::uint8_t>& rgba, int width, rhi::Rect rect, const ClassImage& classes) const {
    for (int y = 0; y < rect.height; ++y) {
        for (int x = 0; x < rect.width; ++x) {
            const PixelClass c = classes[std::size_t(y) * std::size_t(rect.width) + std::size_t(x)];
            if (!c.covered) continue;
            std::uint8_t* p = &rgba[(std::size_t(rect.y + y) * std::size_t(width) + std::size_t(rect.x + x)) * 4];
            if (c.visible) {
                p[0] = 0, p[1] = 220, p[2] = 0;
            } else if (c.hazy) {
                p[0] = 230, p[1] = 200, p[2] = 0;
            } else {
                p[0] = 200, p[1] = 0, p[2] = 0;
            }
        }
    }
}

Status PassImages::writeVisibleSurface(int width, int height, rhi::Rect rect, const ClassImage& classes,
                                       const std::string& what) {
    if (!enabled()) return {};
    const std::size_t bytes = std::size_t(width) * std::size_t(height) * 4;
    std::vector<std::uint8_t> rgba(bytes, 0);
    for (std::size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
    if (all_visible_.size() != bytes) all_visible_ = rgba;
    paint(rgba, width, rect, classes);
    paint(all_visible_, width, rect, classes);
    return writePngRgba8(path(what), width, height, rgba.data());
}

Status PassImages::writeAllVisible(int width, int height) {
    if (!enabled() || all_visible_.empty()) return {};
    return writePngRgba8(path("visible"), width, height, all_visible_.data());
}

}  // namespace synvis
