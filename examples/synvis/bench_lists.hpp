// The comma lists the benchmarks take (--sizes, --backends, --algorithms, --scenes), and the
// scenes they name.
#pragma once
#include <string>
#include <vector>

#include <synvis/scene.hpp>

#include "core/query/pixel_compare.hpp"

namespace CLI {
class Validator;
}

namespace synvis::cli {

struct ViewSize {
    int width = 0, height = 0;
    int side() const { return width > height ? width : height; }
    std::string text() const { return std::to_string(width) + "x" + std::to_string(height); }
};

// "a,,b," is {"a", "", "b", ""}: empty fields kept, a trailing comma included (also for CSV lines).
std::vector<std::string> splitCommas(const std::string& text);

// Each returns an empty string on success, else what is wrong (for an exit-2 message).
std::string parseSizeList(const std::string& text, std::vector<ViewSize>& sizes);  // "64,100,640x480"
std::string parseBackendList(const std::string& text, std::vector<std::string>& backends);
std::string parseAlgorithmList(const std::string& text, std::vector<Algorithm>& algorithms);
std::string parseSceneList(const std::string& text, std::vector<std::string>& scenes);

// "default": the default scene with the figure half behind the wall (eye_x 5); "many": 16 targets.
Scene benchScene(const std::string& name);
const std::vector<std::string>& benchSceneNames();

// CLI11 validators around the parsers, so a bad list is a parse error (exit 2) naming the option.
CLI::Validator sizeListValidator();
CLI::Validator backendListValidator();
CLI::Validator algorithmListValidator();
CLI::Validator sceneListValidator();

}  // namespace synvis::cli
