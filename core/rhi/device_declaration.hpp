// What a back end says it does with the context's capabilities, in one plain struct filled once
// when the device is created. The back end declares; core decides (core/counting/reduction_support
// turns a declaration and the caps into what runs). A back end never edits the caps to steer core:
// the caps stay the context's, after the capability mask.
#pragma once
#include <algorithm>
#include <array>
#include <vector>

#include <synvis/reduction.hpp>

#include "core/counting/count_encoding.hpp"
#include "core/rhi/depth_format.hpp"

namespace synvis::rhi {

// Where a device's render targets live, and so how a pass's output reaches a texture.
enum class TargetStorage {
    FramebufferObjects,  // rendered into textures through framebuffer objects (fbo-mrt)
    DrawableCopies,      // drawn into the context's drawable, copied with glCopyTexSubImage2D (rtt-copy)
    CpuMemory            // read back after each pass and kept in memory (cpu-readback)
};

// Whether one scene pass writes every colour attachment (MRT) or one pass per attachment does.
enum class MrtSupport { Native, Emulated };

// A sample count a device's render targets draw multisampled at, and where the context puts those
// samples in a pixel (glGetMultisamplefv): by sample index, each in [0, 1) x [0, 1) from the pixel's
// lower left corner.
struct MultisamplePattern {
    int samples = 0;
    std::vector<std::array<float, 2>> positions;
};

struct DeviceDeclaration {
    TargetStorage targets = TargetStorage::FramebufferObjects;
    // No shader passes at all: the renders are read back, compared and counted on the CPU.
    bool compares_on_cpu = false;
    // The reductions it runs as far as the device goes; the caps may still lack what one needs
    // (occlusion queries, compute shaders, float textures), which core checks. `cpu` is always here.
    std::vector<Reduction::Kind> reductions;
    // The class-buffer encodings its render targets hold exactly (empty where it compares on the
    // CPU); core takes the best of these the caps allow.
    std::vector<CountEncoding> count_encodings;
    // It draws into the context's own drawable (pbuffer, OSMesa buffer, window).
    bool needs_drawable = false;
    MrtSupport mrt = MrtSupport::Native;
    // The largest render target it makes: the context's limits that apply to how it renders
    // (renderbuffers count only where it draws into them; the GL back ends' base fills this in).
    int max_target_width = 0, max_target_height = 0;
    // The sample counts it draws multisampled (RenderTargetDesc::multisample), each with its
    // positions; empty where it has no multisampled attachments (the regular grid serves).
    std::vector<MultisamplePattern> multisample;
    // How its scene passes hold depth here: what the plan's depth range and depth trust are reckoned
    // in, and what its depth read-backs hold.
    DepthFormat scene_depth = DepthFormat::Fixed24;

    const MultisamplePattern* multisamplePattern(int samples) const {
        for (const MultisamplePattern& p : multisample)
            if (p.samples == samples) return &p;
        return nullptr;
    }
    bool runs(Reduction::Kind kind) const {
        return std::find(reductions.begin(), reductions.end(), kind) != reductions.end();
    }
    bool holds(CountEncoding encoding) const {
        return std::find(count_encodings.begin(), count_encodings.end(), encoding) != count_encodings.end();
    }
};

}  // namespace synvis::rhi
