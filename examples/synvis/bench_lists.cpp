#include "examples/synvis/bench_lists.hpp"

#include <sstream>

#include <CLI/CLI.hpp>

#include <synvis/default_scene.hpp>

#include "core/rhi/backend.hpp"
#include "core/scene/bench_scenes.hpp"
#include "examples/synvis/cli_options.hpp"

namespace synvis::cli {

std::vector<std::string> splitCommas(const std::string& text) {
    std::vector<std::string> parts;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, ',')) parts.push_back(part);
    if (!text.empty() && text.back() == ',') parts.push_back("");
    return parts;
}

namespace {

template <class Parse>
CLI::Validator listValidator(Parse parse, const char* description) {
    return CLI::Validator(
        [parse](std::string& text) -> std::string { return parse(text); },
        description);
}

}  // namespace

std::string parseSizeList(const std::string& text, std::vector<ViewSize>& sizes) {
    sizes.clear();
    if (text.empty()) return "an empty size list; expected e.g. 64,128,512x384";
    for (const std::string& part : splitCommas(text)) {
        ImageSize size;
        const std::string square = part.find('x') == std::string::npos ? part + "x" + part : part;
        const std::string problem = parseSize(square, size);
        if (part.empty() || !problem.empty())
            return "'" + part + "' in '" + text + "' is not a size; expected N (N x N) or WxH with positive integers";
        sizes.push_back({size.width, size.height});
    }
    return {};
}

std::string parseBackendList(const std::string& text, std::vector<std::string>& out) {
    out.clear();
    std::string known;
    for (const BackendInfo& b : backends()) known += (known.empty() ? "" : ", ") + std::string(b.name);
    for (const std::string& part : splitCommas(text)) {
        bool found = false;
        for (const BackendInfo& b : backends()) found = found || part == b.name;
        if (!found) return "'" + part + "' is not a back end; expected a comma list of " + known;
        out.push_back(part);
    }
    if (out.empty()) return "an empty back end list; expected a comma list of " + known;
    return {};
}

std::string parseAlgorithmList(const std::string& text, std::vector<Algorithm>& out) {
    out.clear();
    for (const std::string& part : splitCommas(text)) {
        const auto algorithm = parseAlgorithm(part);
        if (!algorithm) return "'" + part + "' is not an algorithm; expected a comma list of false-color, color, hazy";
        out.push_back(*algorithm);
    }
    if (out.empty()) return "an empty algorithm list; expected a comma list of false-color, color, hazy";
    return {};
}

const std::vector<std::string>& benchSceneNames() {
    static const std::vector<std::string> names = {"default", "many"};
    return names;
}

std::string parseSceneList(const std::string& text, std::vector<std::string>& out) {
    out.clear();
    for (const std::string& part : splitCommas(text)) {
        if (part != "default" && part != "many")
            return "'" + part + "' is not a benchmark scene; expected a comma list of default (the figure half "
                   "behind the wall), many (16 targets)";
        out.push_back(part);
    }
    if (out.empty()) return "an empty scene list; expected default, many";
    return {};
}

Scene benchScene(const std::string& name) {
    if (name == "many") return manyTargetScene(kManyTargetFigures);
    Scene scene = defaultScene(5.0f);
    scene.source = "<default scene, eye_x 5>";
    return scene;
}

CLI::Validator sizeListValidator() {
    return listValidator([](const std::string& t) { std::vector<ViewSize> v; return parseSizeList(t, v); }, "N[,WxH...]");
}
CLI::Validator backendListValidator() {
    return listValidator([](const std::string& t) { std::vector<std::string> v; return parseBackendList(t, v); },
                         "BACKEND[,...]");
}
CLI::Validator algorithmListValidator() {
    return listValidator([](const std::string& t) { std::vector<Algorithm> v; return parseAlgorithmList(t, v); },
                         "ALGORITHM[,...]");
}
CLI::Validator sceneListValidator() {
    return listValidator([](const std::string& t) { std::vector<std::string> v; return parseSceneList(t, v); },
                         "SCENE[,...]");
}

}  // namespace synvis::cli
