#include "core/scene/obj_numbers.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace synvis {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t'; }

// A decimal number as tinyobjloader reads one ([+-]digits[.digits][(e|E)[+-]digits]) and finite.
bool finiteDecimal(const std::string& token) {
    if (token.empty() || token.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    return end == token.c_str() + token.size() && std::isfinite(value);
}

}  // namespace

Status checkObjNumbers(const std::string& text, const std::string& path) {
    std::size_t start = 0, line = 1;
    while (start < text.size()) {
        // Lines end at \n, \r\n or a lone \r, as tinyobjloader ends them.
        std::size_t end = text.find_first_of("\r\n", start);
        if (end == std::string::npos) end = text.size();
        std::size_t at = start;
        while (at < end && isBlank(text[at])) ++at;
        std::size_t word_end = at;
        while (word_end < end && !isBlank(text[word_end])) ++word_end;
        const std::string word = text.substr(at, word_end - at);
        const int needed = word == "v" ? 3 : word == "vn" ? 3 : word == "vt" ? 1 : 0;
        if (needed > 0) {
            int numbers = 0;
            for (at = word_end; at < end;) {
                while (at < end && isBlank(text[at])) ++at;
                if (at >= end || text[at] == '#') break;
                std::size_t token_end = at;
                while (token_end < end && !isBlank(text[token_end])) ++token_end;
                const std::string token = text.substr(at, token_end - at);
                if (!finiteDecimal(token))
                    return badInput(path + ":" + std::to_string(line) + ": OBJ '" + word + "' statement: '" + token +
                                    "' is not a finite decimal number");
                ++numbers;
                at = token_end;
            }
            if (numbers < needed)
                return badInput(path + ":" + std::to_string(line) + ": OBJ '" + word + "' statement: " +
                                std::to_string(numbers) + (numbers == 1 ? " number" : " numbers") + ", at least " +
                                std::to_string(needed) + " expected");
        }
        if (end < text.size() && text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n') ++end;
        start = end + 1;
        ++line;
    }
    return {};
}

}  // namespace synvis
