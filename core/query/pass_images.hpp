// --dump-images and QueryOptions::pass_images: a picture of every pass (whole scene, false colour,
// target alone, visible surface), as a PNG file, handed to the host in memory, or both.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/counting/class_counting.hpp"
#include "core/query/depth_fit.hpp"
#include "core/rhi/rhi.hpp"
#include <synvis/session.hpp>

namespace synvis {

class PassImages {
public:
    enum class Kind { Color, Ids };

    // Disabled (every call a no-op) when the options ask for no pass images (neither
    // dump_images_dir nor a pass_images sink).
    PassImages(const QueryOptions& options, const std::string& observer, const std::string& algorithm);
    bool enabled() const { return !dir_.empty() || sink_ != nullptr; }

    // The texture as a PNG named <dir>/<observer>-<algorithm>-<what>.png and/or to the sink; IDs
    // get a palette so they can be told apart. Only `region` is meaningful when given (the rest is black).
    Status writeAttachment(rhi::Device& device, rhi::TextureId texture, int width, int height,
                           const std::string& what, Kind kind, rhi::Rect region = {});
    // The same from pixels already on the CPU (a batched frame's page read-backs): width x height
    // RGBA8 texels, rows bottom-up.
    Status writePixels(std::vector<std::uint8_t> rgba, int width, int height, const std::string& what, Kind kind,
                       rhi::Rect region = {});

    // The scene's depth ("depth"): 4-byte texels in `format` drawn with `range` (the plan's near and
    // far), shown grey by the logarithm of distance along the view axis, from white at the nearest
    // drawn pixel to dark grey at the farthest; black where nothing was drawn.
    Status writeDepthAttachment(rhi::Device& device, rhi::TextureId texture, int width, int height,
                                rhi::TextureFormat format, const DepthRange& range);
    Status writeDepthPixels(const std::vector<std::uint8_t>& texels, int width, int height, rhi::TextureFormat format,
                            const DepthRange& range);

    // Visible pixels green, hazy yellow, covered-but-hidden red, the rest black. Each target's
    // surface is also painted into one picture of every target, written by writeAllVisible().
    Status writeVisibleSurface(int width, int height, rhi::Rect rect, const ClassImage& classes,
                               const std::string& what);
    Status writeAllVisible(int width, int height);  // <dir>/<observer>-<algorithm>-visible.png

private:
    void paint(std::vector<std::uint8_t>& rgba, int width, rhi::Rect rect, const ClassImage& classes) const;
    std::vector<std::uint8_t> all_visible_;
    std::string path(const std::string& what) const;
    // One finished picture (rows bottom-up) to wherever the options asked for it.
    Status deliver(const std::string& what, int width, int height, std::vector<std::uint8_t> rgba) const;
    std::string dir_, observer_, algorithm_, prefix_;
    std::function<void(const PassImage&)> sink_;
};

}  // namespace synvis
