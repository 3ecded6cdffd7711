// The version `synvis --version` prints; the build may pass the project's version in.
#pragma once

#ifndef SYNVIS_VERSION_STRING
#define SYNVIS_VERSION_STRING "0.1.0"
#endif

namespace synvis::cli {

inline const char* versionString() { return SYNVIS_VERSION_STRING; }

}  // namespace synvis::cli
