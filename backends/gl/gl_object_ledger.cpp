#include "backends/gl/gl_object_ledger.hpp"

#include <mutex>

namespace synvis::gl {

namespace {
std::mutex tally_mutex;  // sessions may be destroyed on several threads
DestroyedDeviceTally tally;
}  // namespace

void recordDestroyedDevice(const rhi::GlObjectCounts& still_live) {
    const std::lock_guard<std::mutex> lock(tally_mutex);
    ++tally.destroyed;
    if (still_live != rhi::GlObjectCounts{}) ++tally.with_live_objects;
    tally.last = still_live;
}

DestroyedDeviceTally destroyedDeviceTally() {
    const std::lock_guard<std::mutex> lock(tally_mutex);
    return tally;
}

}  // namespace synvis::gl
