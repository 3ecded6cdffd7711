// The URIs inside a glTF file (buffers[].uri, images[].uri): a file beside it, or a data: URI.
// Both are checked before anything is read or decoded.
#pragma once
#include <cstdint>
#include <string>

#include <synvis/status.hpp>

namespace synvis {

bool isDataUri(const std::string& uri);  // starts with "data:"

// A relative URI percent-decoded into a path below the glTF file's folder: refused (BadInput whose
// message says why, without a path prefix) when it is empty, absolute ("/x", "C:/x"), has a scheme
// ("http:", "file:"), a backslash or a NUL, a ".." segment, or a malformed %XX escape.
Result<std::string> gltfRelativePath(const std::string& uri);

struct DataUri {
    std::string media_type;  // "application/octet-stream", "image/png", ... ("" where the URI gives none)
    std::size_t payload_at = 0;  // where the base64 text starts in the URI
    std::uint64_t decoded_bytes = 0;
};

// The header of "data:[<media type>][;parameters];base64,<base64>": only base64 data is accepted.
// decoded_bytes follows from the payload's length and padding; nothing is decoded yet.
Result<DataUri> parseDataUri(const std::string& uri);

// The payload decoded (standard alphabet, '=' padding only at the end); BadInput on any other character.
Result<std::string> decodeDataUri(const std::string& uri, const DataUri& header);

}  // namespace synvis
