#include <synvis/algorithm.hpp>

namespace synvis {

const char* algorithmName(Algorithm a) {
    switch (a) {
        case Algorithm::Color: return "color";
        case Algorithm::FalseColor: return "false-color";
        case Algorithm::Hazy: return "hazy";
    }
    return "?";
}

std::optional<Algorithm> parseAlgorithm(const std::string& name) {
    for (Algorithm a : allAlgorithms())
        if (name == algorithmName(a)) return a;
    return std::nullopt;
}

const std::vector<Algorithm>& allAlgorithms() {
    static const std::vector<Algorithm> all = {Algorithm::Color, Algorithm::FalseColor, Algorithm::Hazy};
    return all;
}

}  // namespace synvis
