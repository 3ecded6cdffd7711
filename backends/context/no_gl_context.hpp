// What a session holds instead of a GL context when its back end draws with none (raycast): no
// entry points, nothing to make current, no drawable. Its provider is "none".
#pragma once
#include <memory>

#include "core/rhi/context.hpp"

namespace synvis {

std::unique_ptr<Context> createNoGlContext();

}  // namespace synvis
