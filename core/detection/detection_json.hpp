// The scene file's detection parameters: a top-level "detection" object and an observer's "sensor".
//   "detection": {"hazy_weight": 0.5, "n50": {"detect": 0.75, "recognize": 3.0, "identify": 6.0},
//                 "search_seconds": 3.4, "ring_px": 2, "assumed_contrast": 0.3, "seed": 0,
//                 "sensor": [[contrast, cycles_per_mrad], ...]}
//   observers[i].sensor: [[contrast, cycles_per_mrad], ...]   (that observer's own)
// Every key is optional; the defaults are DetectionModel's.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include <synvis/detection.hpp>

#include "core/util/json_reader.hpp"

namespace synvis {

Status readDetectionModel(const JsonReader<nlohmann::json>& reader, const nlohmann::json& value,
                          const std::string& path, DetectionModel& model);

Result<SensorTable> readSensorTable(const JsonReader<nlohmann::json>& reader, const nlohmann::json& value,
                                    const std::string& path);

}  // namespace synvis
