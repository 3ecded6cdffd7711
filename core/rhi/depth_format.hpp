// How a device's scene passes hold depth: part of what a back end declares
// (rhi::DeviceDeclaration::scene_depth), read by the planner's depth range and depth trust, the
// CPU compares' depth keys and the read-backs.
#pragma once

namespace synvis {

enum class DepthFormat {
    Fixed24,          // 24-bit fixed point, window depth 0 at near and 1 at far (every back end)
    ReversedFloat32,  // 32-bit float, reversed: 1 at near, 0 at far (fbo-mrt with clip_control and depth_buffer_float)
};

// "24-bit fixed", "32-bit float, reversed".
const char* depthFormatText(DepthFormat format);

// The bits a depth value of this format holds: 24 or 32.
inline int depthFormatBits(DepthFormat format) { return format == DepthFormat::ReversedFloat32 ? 32 : 24; }

}  // namespace synvis
