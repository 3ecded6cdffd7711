#include "core/query/pass_images.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <utility>
#include <vector>

#include "core/query/depth_key.hpp"
#include "core/query/pixel_compare.hpp"
#include "core/scene/image_io.hpp"

namespace synvis {
namespace {

// Distinct, bright colours for target IDs; "other" grey, background black.
std::array<std::uint8_t, 3> paletteRgb(std::uint32_t id) {
    if (id == 0) return {0, 0, 0};
    if (id == kOtherId) return {110, 110, 110};
    const std::uint32_t h = id * 2654435761u;  // Knuth's multiplicative hash spreads neighbours apart
    return {std::uint8_t(96 + (h >> 24) % 160), std::uint8_t(96 + (h >> 16) % 160), std::uint8_t(96 + (h >> 8) % 160)};
}

void paletteColor(std::uint32_t id, std::uint8_t* out) {
    const std::array<std::uint8_t, 3> rgb = paletteRgb(id);
    out[0] = rgb[0], out[1] = rgb[1], out[2] = rgb[2];
    out[3] = 255;
}

}  // namespace

std::array<std::uint8_t, 3> passImageIdColor(std::size_t target_index) { return paletteRgb(targetId(int(target_index))); }
std::array<std::uint8_t, 3> passImageOtherColor() { return paletteRgb(kOtherId); }
std::array<std::uint8_t, 3> passImageBackgroundColor() { return paletteRgb(0); }

PassImages::PassImages(const QueryOptions& options, const std::string& observer, const std::string& algorithm)
    : dir_(options.dump_images_dir),
      observer_(observer),
      algorithm_(algorithm),
      prefix_(observer + "-" + algorithm + "-"),
      sink_(options.pass_images) {}

Status PassImages::deliver(const std::string& what, int width, int height, std::vector<std::uint8_t> rgba) const {
    if (!dir_.empty()) SYNVIS_TRY(writePngRgba8(path(what), width, height, rgba.data()));
    if (sink_) {
        PassImage image;
        image.what = what;
        image.observer = observer_;
        image.algorithm = algorithm_;
        image.width = width;
        image.height = height;
        image.rgba = std::move(rgba);  // the last use: the host gets the buffer without a copy
        sink_(image);
    }
    return {};
}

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
    return writePixels(std::move(rgba), width, height, what, kind, region);
}

Status PassImages::writePixels(std::vector<std::uint8_t> rgba, int width, int height, const std::string& what,
                               Kind kind, rhi::Rect region) {
    if (!enabled()) return {};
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
    return deliver(what, width, height, std::move(rgba));
}

Status PassImages::writeDepthAttachment(rhi::Device& device, rhi::TextureId texture, int width, int height,
                                        rhi::TextureFormat format, const DepthRange& range) {
    if (!enabled() || texture == 0) return {};
    std::vector<std::uint8_t> texels(std::size_t(width) * std::size_t(height) * 4);
    SYNVIS_TRY(device.readTexture(texture, {0, 0, width, height}, texels.data(), texels.size()));
    return writeDepthPixels(texels, width, height, format, range);
}

Status PassImages::writeDepthPixels(const std::vector<std::uint8_t>& texels, int width, int height,
                                    rhi::TextureFormat format, const DepthRange& range) {
    if (!enabled()) return {};
    const double n = range.near_plane, f = range.far_plane;
    const std::size_t count = std::size_t(width) * std::size_t(height);
    // Window depth back to distance along the view axis: GL's row (0 at near, 1 at far) or the
    // reversed float row (1 at near, 0 at far; core/query/depth_fit.hpp), each inverted exactly.
    // 0 where nothing was drawn (the clear value).
    std::vector<double> distance(count, 0.0);
    double nearest = f, farthest = n;
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint32_t key = depthKey(format, &texels[i * 4]);
        double z = 0.0;
        if (format == rhi::TextureFormat::DepthFloat32) {
            float d;
            std::memcpy(&d, &key, 4);
            if (d > 0.0f) z = n * f / (n + double(d) * (f - n));
        } else if (key < 0xFFFFFFu) {
            z = n * f / (f - double(key) / 16777215.0 * (f - n));
        }
        if (z <= 0.0) continue;
        distance[i] = z;
        nearest = std::min(nearest, z), farthest = std::max(farthest, z);
    }
    // Grey by the logarithm of distance over what this view shows: white the nearest, dark grey the
    // farthest, black nothing, so that near and far both keep detail.
    const double span = farthest > nearest ? std::log(farthest / nearest) : 1.0;
    std::vector<std::uint8_t> rgba(count * 4);
    for (std::size_t i = 0; i < count; ++i) {
        const double t = distance[i] > 0.0 ? std::clamp(std::log(distance[i] / nearest) / span, 0.0, 1.0) : 0.0;
        const std::uint8_t grey = distance[i] > 0.0 ? std::uint8_t(std::lround(255.0 - 200.0 * t)) : 0;
        rgba[i * 4] = rgba[i * 4 + 1] = rgba[i * 4 + 2] = grey;
        rgba[i * 4 + 3] = 255;
    }
    return deliver("depth", width, height, std::move(rgba));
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
    return deliver(what, width, height, std::move(rgba));
}

Status PassImages::writeAllVisible(int width, int height) {
    if (!enabled() || all_visible_.empty()) return {};
    return deliver("visible", width, height, all_visible_);
}

}  // namespace synvis
