// Where the CLI's results go. Drivers write to stdout on their own (Mesa prints its override warnings
// there), which would break `synvis run --json | tool`; so once the command line is parsed, file
// descriptor 1 is pointed at stderr and the results keep a private copy of the real stdout.
#pragma once
#include <ostream>

namespace synvis::cli {

// Moves whatever else writes to stdout (the driver, a library) over to stderr. Call once, before any
// GL context exists; later calls do nothing.
void keepStdoutForResults();

// The real stdout (std::cout until keepStdoutForResults has run).
std::ostream& resultOutput();

}  // namespace synvis::cli
