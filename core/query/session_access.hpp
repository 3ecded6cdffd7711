// The machinery behind a Session, for the library's own tools and tests (benchmarks count passes,
// tests read caps): not part of the public API.
#pragma once
#include <synvis/session.hpp>

#include "core/rhi/caps.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis {

struct SessionAccess {
    static rhi::Device& device(Session& session);
    static const Caps& caps(const Session& session);
};

}  // namespace synvis
