#include "core/scene/input_limits.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace synvis {

Status checkReadableFile(const std::string& path, const char* what, std::uint64_t max_bytes,
                         const char* limit_name) {
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (error || !std::filesystem::exists(status))
        return badInput(path + ": " + what + " not found");
    if (!std::filesystem::is_regular_file(status))
        return badInput(path + ": expected a regular " + what + ", not a directory, device or pipe");
    const std::uintmax_t bytes = std::filesystem::file_size(path, error);
    if (error) return badInput(path + ": cannot read the size of the " + what + ": " + error.message());
    if (bytes > max_bytes)
        return badInput(path + ": the " + what + " has " + std::to_string(bytes) + " bytes, more than the limit of " +
                        std::to_string(max_bytes) + " (" + limit_name + ")");
    return {};
}

Result<std::string> readWholeFile(const std::string& path, const char* what, std::uint64_t max_bytes,
                                  const char* limit_name) {
    SYNVIS_TRY(checkReadableFile(path, what, max_bytes, limit_name));
    std::error_code error;
    const std::uintmax_t bytes = std::filesystem::file_size(path, error);
    if (error) return badInput(path + ": cannot read the size of the " + what + ": " + error.message());
    std::ifstream file(path, std::ios::binary);
    if (!file) return badInput(path + ": cannot open the " + what);
    std::string text(std::size_t(bytes), '\0');
    file.read(text.data(), std::streamsize(text.size()));
    if (file.bad() || std::uintmax_t(file.gcount()) != bytes) return badInput(path + ": reading the " + what + " failed");
    // A file that grew after its size was checked is read as far as that size, never further.
    return text;
}

Result<std::string> readFileStart(const std::string& path, const char* what, std::uint64_t bytes) {
    std::ifstream file(path, std::ios::binary);
    if (!file) return badInput(path + ": cannot open the " + what);
    std::string data(std::size_t(bytes), '\0');
    file.read(data.data(), std::streamsize(data.size()));
    if (file.bad()) return badInput(path + ": reading the " + what + " failed");
    if (std::uint64_t(file.gcount()) != bytes)
        return badInput(path + ": the " + what + " has " + std::to_string(file.gcount()) + " bytes, expected at least " +
                        std::to_string(bytes));
    return data;
}

int jsonNestingDepth(const std::string& text) {
    int depth = 0, deepest = 0;
    bool in_string = false, escaped = false;
    for (const char c : text) {
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
            continue;
        }
        if (c == '"') in_string = true;
        else if (c == '[' || c == '{') deepest = std::max(deepest, ++depth);
        else if (c == ']' || c == '}') --depth;
    }
    return deepest;
}

}  // namespace synvis
