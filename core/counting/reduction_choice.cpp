#include "core/counting/reduction_choice.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/counting/reduction_support.hpp"
#include "core/util/json_reader.hpp"

namespace synvis {
namespace {

constexpr int kCalibrationVersion = 1;

// ---- the default table --------------------------------------------------------------------------
// Used where no calibration exists for this renderer and back end. Source: `synvis bench crossover`
// (default grid, 2026-12-13) on Mesa 22.3.6 llvmpipe (LLVM 15), 2 cores: per back end and size, the
// strategy with the lowest geometric mean of (count time / fastest count time) over the default and
// the many-target scene and the three algorithms (docs/notes/crossover.md). On llvmpipe reading the
// compare buffer back is nearly free, so `cpu` (compare on the GPU, read back, add on the CPU) wins on
// fbo-mrt at every size (1.00-1.19 of the fastest; compute and part-way ping-pong 1.1-2.2); on
// rtt-copy `cpu` wins up to 512 and occlusion queries from 1000 to 3000 (1.01-1.14 of the fastest), the
// two tying at 4096. Rows are keyed by how a device renders (DeviceDeclaration::targets), not by its
// name; devicesOf says which back end each row's figures were measured on. A row whose strategy does
// not run here (occlusion masked away) takes its fallback.
struct DefaultRow {
    rhi::TargetStorage targets;  // the devices the row is for
    int max_side;                // the view's larger side at most this
    const char* reduction;       // what to use there
    const char* fallback;        // where that does not run
};

constexpr int kAnySize = std::numeric_limits<int>::max();
constexpr DefaultRow kDefaultTable[] = {
    {rhi::TargetStorage::FramebufferObjects, kAnySize, "cpu", "cpu"},
    {rhi::TargetStorage::DrawableCopies, 512, "cpu", "cpu"},
    {rhi::TargetStorage::DrawableCopies, kAnySize, "occlusion", "cpu"},
    {rhi::TargetStorage::CpuMemory, kAnySize, "cpu", "cpu"},
};

// The devices a row is for, in words, with the back end its figures were measured on.
const char* devicesOf(rhi::TargetStorage targets) {
    switch (targets) {
        case rhi::TargetStorage::FramebufferObjects: return "back ends that render through framebuffer objects (fbo-mrt)";
        case rhi::TargetStorage::DrawableCopies: return "back ends that copy from their drawable (rtt-copy)";
        case rhi::TargetStorage::CpuMemory: return "back ends that compare on the CPU (cpu-readback)";
    }
    return "?";
}

bool runsOn(const Reduction& reduction, const Caps& caps, const rhi::DeviceDeclaration& device) {
    return resolveReduction(reduction, caps, device).ok();
}

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

std::string joined(const std::vector<std::string>& names) {
    std::vector<std::string> sorted = names;
    std::sort(sorted.begin(), sorted.end());
    std::string out;
    for (const std::string& n : sorted) out += (out.empty() ? "" : ",") + n;
    return out;
}

// ---- reading ------------------------------------------------------------------------------------

using Json = nlohmann::ordered_json;  // keeps the order of "candidates", so a file round-trips

// A calibration read with the JSON-path reader every synvis file uses; a file that does not read
// is one `synvis calibrate` writes anew, and the message says so.
class CalibrationReader : private JsonReader<Json> {
public:
    explicit CalibrationReader(const std::string& path) : JsonReader<Json>("calibration file " + path) {}

    Result<CalibrationFile> read(const Json& root) const {
        auto file = readFile(root);
        if (!file) return withHint(file.error());
        return file;
    }

private:
    static Error withHint(Error error) {
        error.message += " (`synvis calibrate` writes the file anew)";
        return error;
    }

    Result<CalibrationFile> readFile(const Json& root) const {
        if (!root.is_object()) return expected("", "a JSON object", &root);
        const Json* version = find(root, "synvis_calibration");
        if (!version || *version != kCalibrationVersion)
            return expected("synvis_calibration", std::to_string(kCalibrationVersion) + " (the file format version)",
                            version);
        auto calibrations = require(root, "", "calibrations", "an array of calibrations");
        SYNVIS_TRY(calibrations);
        if (!(*calibrations)->is_array()) return expected("calibrations", "an array of calibrations", *calibrations);
        CalibrationFile file;
        for (std::size_t i = 0; i < (*calibrations)->size(); ++i) {
            auto calibration = readCalibration((**calibrations)[i], jsonElement("calibrations", i));
            SYNVIS_TRY(calibration);
            file.calibrations.push_back(std::move(*calibration));
        }
        return file;
    }

    Result<std::string> text(const Json& object, const std::string& path, const char* key) const {
        auto value = require(object, path, key, "a string");
        SYNVIS_TRY(value);
        return readString(**value, jsonMember(path, key), "a string", /*may_be_empty=*/true);
    }

    Result<Calibration> readCalibration(const Json& c, const std::string& path) const {
        if (!c.is_object()) return expected(path, "an object", &c);
        Calibration calibration;
        auto renderer = text(c, path, "renderer");
        SYNVIS_TRY(renderer);
        auto version = text(c, path, "version");
        SYNVIS_TRY(version);
        auto backend = text(c, path, "backend");
        SYNVIS_TRY(backend);
        auto disabled = text(c, path, "disabled");
        SYNVIS_TRY(disabled);
        calibration.key = {*renderer, *version, *backend, *disabled};
        // For the reader only: kept when they are there.
        if (const Json* context = find(c, "context"); context && context->is_string()) calibration.context = *context;
        if (const Json* measured = find(c, "measured"); measured && measured->is_string())
            calibration.measured = *measured;
        auto entries = require(c, path, "entries", "an array of entries");
        SYNVIS_TRY(entries);
        const std::string entries_path = jsonMember(path, "entries");
        if (!(*entries)->is_array()) return expected(entries_path, "an array of entries", *entries);
        for (std::size_t j = 0; j < (*entries)->size(); ++j) {
            auto entry = readEntry((**entries)[j], jsonElement(entries_path, j));
            SYNVIS_TRY(entry);
            calibration.entries.push_back(std::move(*entry));
        }
        return calibration;
    }

    Result<CalibrationEntry> readEntry(const Json& e, const std::string& path) const {
        if (!e.is_object()) return expected(path, "an object", &e);
        CalibrationEntry entry;
        auto algorithm = text(e, path, "algorithm");
        SYNVIS_TRY(algorithm);
        if (!parseAlgorithm(*algorithm))
            return expected(jsonMember(path, "algorithm"), "an algorithm (color, false-color, hazy)", find(e, "algorithm"));
        entry.algorithm = *algorithm;
        for (const char* key : {"width", "height"}) {
            auto size = require(e, path, key, "a positive integer");
            SYNVIS_TRY(size);
            auto parsed = readInt(**size, jsonMember(path, key), 1, std::numeric_limits<int>::max());
            SYNVIS_TRY(parsed);
            (std::string(key) == "width" ? entry.width : entry.height) = *parsed;
        }
        auto reduction = text(e, path, "reduction");
        SYNVIS_TRY(reduction);
        const auto parsed_reduction = parseReduction(*reduction);
        if (!parsed_reduction || parsed_reduction->kind == Reduction::Kind::Auto)
            return expected(jsonMember(path, "reduction"), "a reduction strategy (not auto)", find(e, "reduction"));
        entry.reduction = *reduction;
        auto ms = require(e, path, "count_ms", "a number of milliseconds");
        SYNVIS_TRY(ms);
        auto count_ms = readNumber(**ms, jsonMember(path, "count_ms"), "a number of milliseconds");
        SYNVIS_TRY(count_ms);
        entry.count_ms = *count_ms;
        if (const Json* candidates = find(e, "candidates"); candidates && candidates->is_object())
            for (const auto& [name, value] : candidates->items())
                if (value.is_number()) entry.candidates.emplace_back(name, value.template get<double>());
        return entry;
    }
};

}  // namespace

std::string calibrationPath() {
    if (const char* explicit_path = std::getenv("SYNVIS_CALIBRATION"); explicit_path && *explicit_path)
        return explicit_path;
    if (const char* cache = std::getenv("XDG_CACHE_HOME"); cache && *cache)
        return std::string(cache) + "/synvis/calibration.json";
    const char* home = std::getenv("HOME");
    return std::string(home && *home ? home : ".") + "/.cache/synvis/calibration.json";
}

CalibrationKey calibrationKey(const Caps& caps, const std::string& backend) {
    return {caps.renderer, caps.version, backend, joined(caps.disabled)};
}

Result<CalibrationFile> readCalibrationFile(const std::string& path) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) return CalibrationFile{};
    std::ifstream in(path, std::ios::binary);
    if (!in) return badInput("calibration file " + path + ": cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    const Json root = Json::parse(text.str(), nullptr, false);
    if (root.is_discarded())
        return badInput("calibration file " + path + ": not valid JSON (`synvis calibrate` writes the file anew)");
    return CalibrationReader(path).read(root);
}

std::string calibrationToJson(const CalibrationFile& file) {
    nlohmann::ordered_json root;
    root["synvis_calibration"] = kCalibrationVersion;
    root["calibrations"] = nlohmann::ordered_json::array();
    for (const Calibration& c : file.calibrations) {
        nlohmann::ordered_json o;
        o["renderer"] = c.key.renderer;
        o["version"] = c.key.version;
        o["backend"] = c.key.backend;
        o["disabled"] = c.key.disabled;
        o["context"] = c.context;
        o["measured"] = c.measured;
        o["entries"] = nlohmann::ordered_json::array();
        for (const CalibrationEntry& e : c.entries) {
            nlohmann::ordered_json j;
            j["algorithm"] = e.algorithm;
            j["width"] = e.width;
            j["height"] = e.height;
            j["reduction"] = e.reduction;
            j["count_ms"] = e.count_ms;
            j["candidates"] = nlohmann::ordered_json::object();
            for (const auto& [name, ms] : e.candidates) j["candidates"][name] = ms;
            o["entries"].push_back(std::move(j));
        }
        root["calibrations"].push_back(std::move(o));
    }
    return root.dump(2) + "\n";
}

Status writeCalibrationFile(const std::string& path, const CalibrationFile& file) {
    std::error_code error;
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent, error);
    if (error) return badInput("calibration file " + path + ": cannot create " + parent.string() + ": " + error.message());
    // Written beside and renamed, so a reader never sees half a file.
    const std::string temporary = path + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << calibrationToJson(file);
        if (!out) return badInput("calibration file " + path + ": cannot write " + temporary);
    }
    std::filesystem::rename(temporary, path, error);
    if (error) return badInput("calibration file " + path + ": cannot replace it: " + error.message());
    return {};
}

void replaceCalibration(CalibrationFile& file, Calibration calibration) {
    for (Calibration& c : file.calibrations)
        if (c.key == calibration.key) {
            c = std::move(calibration);
            return;
        }
    file.calibrations.push_back(std::move(calibration));
}

ReductionChoice defaultTableChoice(const Caps& caps, const rhi::DeviceDeclaration& device, Algorithm algorithm,
                                   int width, int height) {
    (void)algorithm;  // one row serves every algorithm: their best strategies agreed in the sweep
    const int side = std::max(width, height);
    for (const DefaultRow& row : kDefaultTable) {
        if (device.targets != row.targets || side > row.max_side) continue;
        const std::string where = std::string(" for ") + devicesOf(row.targets) +
                                  (row.max_side == kAnySize ? std::string(" at any size")
                                                            : " up to " + std::to_string(row.max_side) + " pixels a side");
        const char* note = " (measured on llvmpipe; `synvis calibrate` measures this machine)";
        const auto reduction = parseReduction(row.reduction);
        if (reduction && runsOn(*reduction, caps, device))
            return {*reduction, std::string("default table: ") + row.reduction + where + note};
        const auto fallback = parseReduction(row.fallback);
        if (fallback && runsOn(*fallback, caps, device))
            return {*fallback, std::string("default table: ") + row.fallback + where + " (" + row.reduction +
                                   " does not run here)" + note};
        break;
    }
    // Where no row fits: the device's own full reduction (resolveReduction's `auto`).
    const Reduction classic = *resolveReduction(Reduction{}, caps, device);
    return {classic, "default table: no row for this back end at " + sizeText(width, height) +
                         " on these capabilities; the classic " + classic.name()};
}

ReductionChoice chooseReduction(const CalibrationFile& file, const Caps& caps, const rhi::DeviceDeclaration& device,
                                const std::string& backend, Algorithm algorithm, int width, int height) {
    const CalibrationKey key = calibrationKey(caps, backend);
    const double pixels = double(width) * double(height);
    for (const Calibration& c : file.calibrations) {
        if (!(c.key == key)) continue;
        // Nearest in pixel count (on a log scale: 2048^2 is nearer 4096^2 than 128^2), this
        // algorithm's entries first, then any algorithm's.
        for (const bool same_algorithm : {true, false}) {
            const CalibrationEntry* best = nullptr;
            double best_distance = std::numeric_limits<double>::max();
            for (const CalibrationEntry& e : c.entries) {
                if ((e.algorithm == algorithmName(algorithm)) != same_algorithm) continue;
                const auto reduction = parseReduction(e.reduction);
                if (!reduction || !runsOn(*reduction, caps, device)) continue;
                const double distance = std::fabs(std::log(double(e.width) * double(e.height) / pixels));
                if (distance < best_distance) best = &e, best_distance = distance;
            }
            if (best)
                return {*parseReduction(best->reduction),
                        "calibrated: " + best->reduction + " was fastest for " + best->algorithm + " at " +
                            sizeText(best->width, best->height) + " on " + backend + " (" + calibrationPath() + ")"};
        }
    }
    return defaultTableChoice(caps, device, algorithm, width, height);
}

}  // namespace synvis
