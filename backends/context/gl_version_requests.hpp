// The GL versions a context provider asks for, whatever its window-system binding (EGL, GLX).
#pragma once
#include <string>

namespace synvis::context_versions {

struct VersionRequest {
    int major;
    int minor;
};

// Highest first: asking for more than the implementation has fails, and a lower request may be
// answered with exactly that version, so walking down finds the highest it gives.
inline constexpr VersionRequest kCompatibilityVersions[] = {{4, 6}, {4, 5}, {4, 4}, {4, 3}, {4, 2}, {4, 1},
                                                            {4, 0}, {3, 3}, {3, 2}, {3, 1}, {3, 0}};
inline constexpr VersionRequest kCoreVersions[] = {{4, 6}, {4, 5}, {4, 4}, {4, 3}, {4, 2}, {4, 1}, {4, 0}, {3, 3}};

inline std::string versionName(const VersionRequest& version) {
    return std::to_string(version.major) + "." + std::to_string(version.minor);
}

}  // namespace synvis::context_versions
