#include "core/rhi/depth_format.hpp"

namespace synvis {

const char* depthFormatText(DepthFormat format) {
    return format == DepthFormat::ReversedFloat32 ? "32-bit float, reversed" : "24-bit fixed";
}

}  // namespace synvis
