// Whether a reduction runs on a device: the one place that decides. A query asks here before it
// counts, and the default table and the calibration ask here before `auto` picks, so what `auto`
// picks is never refused afterwards.
#pragma once
#include <synvis/reduction.hpp>
#include <synvis/status.hpp>

#include "core/rhi/caps.hpp"
#include "core/rhi/device_declaration.hpp"

namespace synvis {

// `asked` as it is where it runs on a device with this declaration on a context with these caps;
// `auto` becomes the device's classic full reduction (its GPU steps down to 1x1, or cpu where it
// compares on the CPU). Otherwise an Unavailable error names what is missing and which reductions
// run here instead.
Result<Reduction> resolveReduction(const Reduction& asked, const Caps& caps, const rhi::DeviceDeclaration& device);

}  // namespace synvis
