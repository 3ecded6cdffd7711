// The visibility algorithms a query can run (docs/design.md): colour-based, false-colour, depth+alpha hazy.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace synvis {

enum class Algorithm { Color, FalseColor, Hazy };

const char* algorithmName(Algorithm algorithm);  // "color", "false-color", "hazy"
std::optional<Algorithm> parseAlgorithm(const std::string& name);
const std::vector<Algorithm>& allAlgorithms();

}  // namespace synvis
