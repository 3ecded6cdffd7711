// What the creator table (backend_registry.cpp) says beyond core/rhi/backend.hpp: back ends that
// draw with no GL context (raycast), and the rule by which `auto` prefers them.
#pragma once
#include <string>

#include "core/rhi/caps.hpp"
#include <synvis/status.hpp>

namespace synvis {

// True for a back end that needs no GL context: a session makes none for it.
bool backendNeedsNoContext(const std::string& backend);
// Its capabilities (no GL), after the capability mask `mask`.
Result<Caps> capsWithoutContext(const std::string& backend, const std::string& mask);

// A software rasteriser's renderer string (llvmpipe, softpipe, swrast, OSMesa): GL that runs on the CPU.
bool isSoftwareRenderer(const Caps& caps);
// The back end `auto` takes where the only GL is a software rasteriser, or no GL context can be
// made at all: "raycast" where it is built, else empty (auto then keeps to the GL back ends).
std::string autoBackendWithoutGpu();
// The rule's switch: SYNVIS_AUTO_RAYCAST=1 turns it on (off by default until every test that means
// a GL back end names one); with it off `auto` takes the first GL back end that runs, as before.
bool autoPrefersBackendWithoutGpu();

}  // namespace synvis
