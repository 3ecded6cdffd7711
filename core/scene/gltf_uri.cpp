#include "core/scene/gltf_uri.hpp"

#include <cctype>

namespace synvis {
namespace {

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

int base64Value(unsigned char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

}  // namespace

bool isDataUri(const std::string& uri) { return uri.compare(0, 5, "data:") == 0; }

Result<std::string> gltfRelativePath(const std::string& uri) {
    if (uri.empty()) return badInput("an empty URI");
    // A scheme is letters, digits, '+', '-', '.' before the first ':' (and before any '/'):
    // "http://x", "file:///etc/passwd", and a drive letter "C:/x" alike.
    const std::size_t colon = uri.find(':');
    if (colon != std::string::npos && uri.find('/') > colon)
        return badInput("a URI with a scheme (\"" + uri.substr(0, colon + 1) +
                        "\"): expected a path relative to the glTF file's folder, or a data: URI");
    std::string path;
    path.reserve(uri.size());
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] != '%') {
            path.push_back(uri[i]);
            continue;
        }
        const int high = i + 2 < uri.size() ? hexValue(uri[i + 1]) : -1;
        const int low = i + 2 < uri.size() ? hexValue(uri[i + 2]) : -1;
        if (high < 0 || low < 0) return badInput("a malformed percent escape at character " + std::to_string(i + 1));
        path.push_back(char(high * 16 + low));
        i += 2;
    }
    if (path.find('\0') != std::string::npos) return badInput("a URI holding a NUL character");
    if (path.find('\\') != std::string::npos)
        return badInput("a URI holding a backslash: expected '/' between the folders of a relative path");
    if (path.front() == '/')
        return badInput("an absolute path: expected a path relative to the glTF file's folder, or a data: URI");
    std::size_t start = 0;
    while (start <= path.size()) {
        std::size_t end = path.find('/', start);
        if (end == std::string::npos) end = path.size();
        if (path.compare(start, end - start, "..") == 0 && end - start == 2)
            return badInput("a path that reaches outside the glTF file's folder (a \"..\" segment)");
        start = end + 1;
    }
    return path;
}

Result<DataUri> parseDataUri(const std::string& uri) {
    if (!isDataUri(uri)) return badInput("not a data: URI");
    const std::size_t comma = uri.find(',');
    if (comma == std::string::npos) return badInput("a data: URI without a ',' before its data");
    const std::string header = uri.substr(5, comma - 5);
    const std::string base64_tag = ";base64";
    if (header.size() < base64_tag.size() || header.compare(header.size() - base64_tag.size(), base64_tag.size(), base64_tag) != 0)
        return badInput("a data: URI that is not base64 (expected \"data:<media type>;base64,<data>\")");
    DataUri parsed;
    parsed.media_type = header.substr(0, header.find(';'));
    parsed.payload_at = comma + 1;
    const std::uint64_t length = uri.size() - parsed.payload_at;
    if (length % 4 != 0)
        return badInput("a data: URI whose base64 data has " + std::to_string(length) +
                        " characters, not a multiple of 4");
    std::uint64_t padding = 0;
    if (length >= 1 && uri[uri.size() - 1] == '=') ++padding;
    if (length >= 2 && uri[uri.size() - 2] == '=') ++padding;
    parsed.decoded_bytes = length / 4 * 3 - padding;
    return parsed;
}

Result<std::string> decodeDataUri(const std::string& uri, const DataUri& header) {
    std::string out;
    out.reserve(std::size_t(header.decoded_bytes));
    const std::size_t end = uri.size();
    std::uint32_t bits = 0;
    int held = 0;
    for (std::size_t i = header.payload_at; i < end; ++i) {
        const unsigned char c = static_cast<unsigned char>(uri[i]);
        if (c == '=') {
            if (end - i > 2 || (end - i == 2 && uri[end - 1] != '='))
                return badInput("a data: URI with '=' inside its base64 data, at character " + std::to_string(i + 1));
            break;
        }
        const int value = base64Value(c);
        if (value < 0)
            return badInput("a data: URI with a character that is not base64 at character " + std::to_string(i + 1));
        bits = (bits << 6) | std::uint32_t(value);
        held += 6;
        if (held >= 8) {
            held -= 8;
            out.push_back(char((bits >> held) & 0xFF));
        }
    }
    if (out.size() != header.decoded_bytes) return badInput("a data: URI whose base64 data does not decode evenly");
    return out;
}

}  // namespace synvis
