#include "core/algorithm.hpp"

#include <cstdlib>

namespace synvis {

const char* algorithmName(Algorithm a) {
    switch (a) {
        case Algorithm::Color: return "color";
        case Algorithm::FalseColor: return "false-color";
    }
    return "?";
}

std::optional<Algorithm> parseAlgorithm(const std::string& name) {
    for (Algorithm a : allAlgorithms())
        if (name == algorithmName(a)) return a;
    return std::nullopt;
}

const std::vector<Algorithm>& allAlgorithms() {
    static const std::vector<Algorithm> all = {Algorithm::Color, Algorithm::FalseColor};
    return all;
}

AlgorithmNeeds needsOf(Algorithm a) {
    AlgorithmNeeds n;
    switch (a) {
        case Algorithm::Color:
            n.scene_color = true;
            n.target_only_color = true;
            n.compare_shader = "compare_color";
            break;
        case Algorithm::FalseColor:
            n.scene_id = true;
            n.compare_shader = "compare_false_color";
            break;
    }
    return n;
}

bool colorsMatch(const std::uint8_t* a, const std::uint8_t* b, int tolerance) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(int(a[c]) - int(b[c])) > tolerance) return false;
    return true;
}

PixelClass classifyPixel(Algorithm algorithm, std::uint32_t target_id, const std::uint8_t* scene_rgba,
                         std::uint32_t scene_id, const std::uint8_t* target_rgba, std::uint32_t target_only_id) {
    PixelClass c;
    c.covered = target_only_id == target_id;
    if (!c.covered) return c;
    switch (algorithm) {
        case Algorithm::Color: c.visible = colorsMatch(scene_rgba, target_rgba); break;
        case Algorithm::FalseColor: c.visible = scene_id == target_id; break;
    }
    return c;
}

}  // namespace synvis
