// --dump-images: a PNG of every pass (whole scene, false colour, target alone, visible surface).
#pragma once
#include <string>
#include <vector>

#include "core/counting/class_counting.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis {

class PassImages {
public:
    enum class Kind { Color, Ids };

    // Disabled (every call a no-op) when dir is empty.
    PassImages(std::string dir, const std::string& observer, const std::string& algorithm);
    bool enabled() const { return !dir_.empty(); }

    // The texture as a PNG named <dir>/<observer>-<algorithm>-<what>.png; IDs get a palette so
    // they can be told apart. Only `region` is meaningful when given (the rest is black).
    Status writeAttachment(rhi::Device& device, rhi::TextureId texture, int width, int height,
                           const std::string& what, Kind kind, rhi::Rect region = {});

    // Visible pixels green, hazy yellow, covered-but-hidden red, the rest black. Each target's
    // surface is also painted into one picture of every target, written by writeAllVisible().
    Status writeVisibleSurface(int width, int height, rhi::Rect rect, const ClassImage& classes,
                               const std::string& what);
    Status writeAllVisible(int width, int height);  // <dir>/<observer>-<algorithm>-visible.png

private:
    void paint(std::vector<std::uint8_t>& rgba, int width, rhi::Rect rect, const ClassImage& classes) const;
    std::vector<std::uint8_t> all_visible_;
    std::string path(const std::string& what) const;
    std::string dir_, prefix_;
};

}  // namespace synvis
