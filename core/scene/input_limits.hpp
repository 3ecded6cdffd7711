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

// A glTF data: URI (an embedded buffer or image) decodes to at most this many bytes: larger data
// belongs in a .bin file or a .glb, which are read without base64's extra third. Checked from the
// URI's length before a byte is decoded.
constexpr std::uint64_t kMaxDataUriBytes = 64ull << 20;

// Objects the scene's glTF imports make together (one per mesh node and material): a few bytes of
// JSON per node would otherwise give millions of objects, each drawn on its own.
constexpr std::size_t kMaxImportedObjects = std::size_t(1) << 18;

// Characters that the imports' target patterns with '*' or '?' may read, over every object's name
// and path: enough for thousands of patterns over thousands of objects, and well under a second.
constexpr std::uint64_t kMaxTargetMatchWork = 1ull << 28;

// `path` is a regular file (not a directory, a device, a FIFO such as /dev/stdin) of at most
// `max_bytes`; `what` names it in the message ("scene file", "OBJ file", "texture"), `limit_name`
// says what raises the bound ("SceneLimits::max_file_bytes").
Status checkReadableFile(const std::string& path, const char* what, std::uint64_t max_bytes,
                         const char* limit_name = "the limit");

// The whole file, after checkReadableFile, read into a string of the file's size (no second copy).
Result<std::string> readWholeFile(const std::string& path, const char* what, std::uint64_t max_bytes,
                                  const char* limit_name = "the limit");

// The first `bytes` bytes of a file that checkReadableFile has already passed (a glTF buffer's
// byteLength of its .bin file); BadInput naming the path where the file is shorter.
Result<std::string> readFileStart(const std::string& path, const char* what, std::uint64_t bytes);

// The deepest nesting of arrays and objects in a JSON text, strings skipped: one linear pass, so a
// file of 30,000 brackets is refused before a parser recurses into it.
int jsonNestingDepth(const std::string& text);

}  // namespace synvis
