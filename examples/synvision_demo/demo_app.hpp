// The demo's frame loop: input, one evaluation, the picture (main view, strip, overlay), and the
// screenshot when asked for.
#pragma once
#include "demo_options.hpp"

namespace synvis_demo {

// The process's exit code: 0, 2 bad input, 3 no window or no session, 1 anything else.
int runDemo(const DemoOptions& options);

}  // namespace synvis_demo
