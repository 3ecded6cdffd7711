// Every message to the user goes to stderr, each line starting with "synvis: ".
#pragma once
#include <string>

#include <synvis/log.hpp>
#include <synvis/status.hpp>

namespace synvis::cli {

void printMessage(const std::string& message);

// Prints the error, with a hint at the options that change it, and returns its exit code (docs/design.md:
// 2 bad input, 3 unavailable, 1 other).
int reportError(const Error& error);

// The library's diagnostics on stderr: warnings and the one-line choice always, the whole why with -v.
LogCallback logToStderr(bool verbose);

}  // namespace synvis::cli
