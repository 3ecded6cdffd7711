// The checks behind SceneLimits (<synvis/scene_file.hpp>): a file is what it claims and no larger
// than its limit before a byte of it is read; JSON nesting is bounded before a parser recurses.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include <synvis/status.hpp>

namespace synvis {

// Arrays and objects inside each other: a scene needs a handful; nlohmann's parser recurses.
constexpr int kMaxJsonNesting = 64;

// `path` is a regular file (not a directory, a device, a FIFO such as /dev/stdin) of at most
// `max_bytes`; `what` names it in the message ("scene file", "OBJ file", "texture"), `limit_name`
// says what raises the bound ("SceneLimits::max_file_bytes").
Status checkReadableFile(const std::string& path, const char* what, std::uint64_t max_bytes,
                         const char* limit_name = "the limit");

// The whole file, after checkReadableFile.
Result<std::string> readWholeFile(const std::string& path, const char* what, std::uint64_t max_bytes,
                                  const char* limit_name = "the limit");

// The deepest nesting of arrays and objects in a JSON text, strings skipped: one linear pass, so a
// file of 30,000 brackets is refused before a parser recurses into it.
int jsonNestingDepth(const std::string& text);

}  // namespace synvis
