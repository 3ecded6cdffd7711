// Counts the GL objects a device makes and deletes, per kind (rhi::GlObjectCounts), so a host can
// check that frames stop allocating and that a destroyed device left nothing behind. The counting
// happens in gl::Functions' glGen*/glCreate*/glDelete* entries (gl_functions.hpp): no call site
// can forget it. GL-free, so tests can read the destroyed-device tally.
#pragma once
#include <cstdint>

#include "core/rhi/rhi.hpp"

namespace synvis::gl {

using GlObjectLedger = rhi::GlObjectCounts;

// What every gl::DeviceBase destructor found once it had released everything (process-wide):
// a device whose objects were not all deleted counts in `with_live_objects`.
struct DestroyedDeviceTally {
    long long destroyed = 0;
    long long with_live_objects = 0;
    rhi::GlObjectCounts last;  // what the latest destroyed device still held (zero when clean)
};

// Called at the end of ~DeviceBase.
void recordDestroyedDevice(const rhi::GlObjectCounts& still_live);
DestroyedDeviceTally destroyedDeviceTally();

}  // namespace synvis::gl
