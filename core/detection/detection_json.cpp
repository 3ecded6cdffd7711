#include "core/detection/detection_json.hpp"

#include <limits>

namespace synvis {
namespace {

using json = nlohmann::json;

// A number in [lo, hi] (lo excluded when asked), or "expected WHAT".
Result<double> readBounded(const JsonReader<json>& reader, const json& value, const std::string& path,
                           const std::string& what, double lo, double hi, bool lo_exclusive) {
    auto number = reader.readNumber(value, path, what);
    SYNVIS_TRY(number);
    const bool low = lo_exclusive ? !(*number > lo) : !(*number >= lo);
    if (low || *number > hi) return reader.expected(path, what, &value);
    return *number;
}

}  // namespace

Result<SensorTable> readSensorTable(const JsonReader<json>& reader, const json& value, const std::string& path) {
    const char* what = "an array of [contrast, cycles_per_mrad] points, contrast in (0, 1] increasing";
    if (!value.is_array() || value.empty()) return reader.expected(path, what, &value);
    SensorTable table;
    for (std::size_t i = 0; i < value.size(); ++i) {
        const std::string point_path = jsonElement(path, i);
        const json& point = value[i];
        if (!point.is_array() || point.size() != 2)
            return reader.expected(point_path, "[contrast, cycles_per_mrad]", &point);
        auto contrast = readBounded(reader, point[0], jsonElement(point_path, 0), "a contrast in (0, 1]", 0.0, 1.0, true);
        SYNVIS_TRY(contrast);
        auto cycles = readBounded(reader, point[1], jsonElement(point_path, 1),
                                  "cycles per milliradian, a finite number >= 0", 0.0, 1e6, false);
        SYNVIS_TRY(cycles);
        if (i > 0 && !(*contrast > table.back().contrast))
            return reader.expected(jsonElement(point_path, 0),
                                   "a contrast greater than the point before's (" +
                                       std::to_string(table.back().contrast) + ")",
                                   &point[0]);
        if (i > 0 && *cycles < table.back().cycles_per_mrad)
            return reader.expected(jsonElement(point_path, 1),
                                   "cycles per milliradian no fewer than the point before's (" +
                                       std::to_string(table.back().cycles_per_mrad) + ")",
                                   &point[1]);
        table.push_back({*contrast, *cycles});
    }
    return table;
}

Status readDetectionModel(const JsonReader<json>& reader, const json& value, const std::string& path,
                          DetectionModel& model) {
    if (!value.is_object())
        return reader.expected(path, "an object with \"hazy_weight\", \"n50\", \"sensor\", ...", &value);
    SYNVIS_TRY(reader.checkKeys(value, path,
                                {"hazy_weight", "n50", "search_seconds", "ring_px", "assumed_contrast", "seed", "sensor"}));
    if (const json* weight = reader.find(value, "hazy_weight")) {
        auto parsed = readBounded(reader, *weight, jsonMember(path, "hazy_weight"), "a number in [0, 1]", 0.0, 1.0, false);
        SYNVIS_TRY(parsed);
        model.hazy_weight = *parsed;
    }
    if (const json* n50 = reader.find(value, "n50")) {
        const std::string n50_path = jsonMember(path, "n50");
        if (!n50->is_object())
            return reader.expected(n50_path, "an object with \"detect\", \"recognize\", \"identify\"", n50);
        SYNVIS_TRY(reader.checkKeys(*n50, n50_path, {"detect", "recognize", "identify"}));
        for (auto [key, field] : {std::pair{"detect", &DetectionModel::n50_detect},
                                  std::pair{"recognize", &DetectionModel::n50_recognize},
                                  std::pair{"identify", &DetectionModel::n50_identify}}) {
            const json* cycles = reader.find(*n50, key);
            if (!cycles) continue;
            auto parsed = readBounded(reader, *cycles, jsonMember(n50_path, key), "a positive number of cycles", 0.0,
                                      1e6, true);
            SYNVIS_TRY(parsed);
            model.*field = *parsed;
        }
        if (!(model.n50_detect <= model.n50_recognize && model.n50_recognize <= model.n50_identify))
            return reader.problem(n50_path, "expected detect <= recognize <= identify (each level needs the one below)");
    }
    if (const json* seconds = reader.find(value, "search_seconds")) {
        auto parsed = readBounded(reader, *seconds, jsonMember(path, "search_seconds"), "a positive number of seconds",
                                  0.0, 1e9, true);
        SYNVIS_TRY(parsed);
        model.search_seconds = *parsed;
    }
    if (const json* ring = reader.find(value, "ring_px")) {
        auto parsed = reader.readInt(*ring, jsonMember(path, "ring_px"), 1, 64);
        SYNVIS_TRY(parsed);
        model.ring_px = *parsed;
    }
    if (const json* assumed = reader.find(value, "assumed_contrast")) {
        auto parsed = readBounded(reader, *assumed, jsonMember(path, "assumed_contrast"), "a contrast in [0, 1]", 0.0,
                                  1.0, false);
        SYNVIS_TRY(parsed);
        model.assumed_contrast = *parsed;
    }
    if (const json* seed = reader.find(value, "seed")) {
        if (!seed->is_number_unsigned() && !(seed->is_number_integer() && seed->get<std::int64_t>() >= 0))
            return reader.expected(jsonMember(path, "seed"), "an integer in [0, 2^64)", seed);
        model.seed = seed->get<std::uint64_t>();
    }
    if (const json* sensor = reader.find(value, "sensor")) {
        auto parsed = readSensorTable(reader, *sensor, jsonMember(path, "sensor"));
        SYNVIS_TRY(parsed);
        model.sensor = std::move(*parsed);
    }
    return {};
}

}  // namespace synvis
