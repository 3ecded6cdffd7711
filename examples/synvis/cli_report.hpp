// Every message to the user goes to stderr, each line starting with "synvis: ".
#pragma once
#include <string>

#include "core/status.hpp"

namespace synvis::cli {

void printMessage(const std::string& message);

// Prints the error and returns its exit code (DESIGN.md: 2 bad input, 3 unavailable, 1 other).
int reportError(const Error& error);

}  // namespace synvis::cli
