#include <synvis/results.hpp>

#include <algorithm>
#include <cassert>

#include <nlohmann/json.hpp>

namespace synvis {

const char* to_string(TargetStatus status) {
    switch (status) {
        case TargetStatus::Ok: return "ok";
        case TargetStatus::NotInView: return "not_in_view";
        case TargetStatus::OutOfRange: return "out_of_range";
        case TargetStatus::DepthAmbiguous: return "depth_ambiguous";
    }
    return "?";
}

std::optional<TargetStatus> parseTargetStatus(const std::string& text) {
    for (TargetStatus status : {TargetStatus::Ok, TargetStatus::NotInView, TargetStatus::OutOfRange,
                                TargetStatus::DepthAmbiguous})
        if (text == to_string(status)) return status;
    return std::nullopt;
}

void finaliseCounts(TargetResult& target) {
    const std::uint64_t classified = target.visible + target.hazy;
    assert(classified <= target.total && "visible + hazy exceed the target's total");
    // Clamped so that a counting bug shows as a wrong count, not as 2^64 hidden pixels.
    target.hidden = classified <= target.total ? target.total - classified : 0;
    if (target.total == 0) {
        target.visible_fraction = 0.0;
        target.hazy_fraction = 0.0;
        target.status = TargetStatus::NotInView;
        return;
    }
    target.visible_fraction = double(target.visible) / double(target.total);
    target.hazy_fraction = double(target.hazy) / double(target.total);
    target.status = TargetStatus::Ok;
}

namespace {

template <class T>
nlohmann::ordered_json orNull(const std::optional<T>& value) {
    return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

// Keys after docs/design.md's: the apparent contrast and the detection model's answer (synvis/detection.hpp).
void addDetectionKeys(nlohmann::ordered_json& j, const TargetResult& target) {
    if (target.contrast) {
        const ApparentContrast& c = *target.contrast;
        j["apparent_contrast"] = {{"contrast", c.contrast},
                                  {"target_luminance", c.target_luminance},
                                  {"background_luminance", c.background_luminance},
                                  {"target_pixels", c.target_pixels},
                                  {"ring_pixels", c.ring_pixels}};
    } else if (!target.contrast_absent_reason.empty()) {
        j["apparent_contrast"] = nullptr;
        j["contrast_absent_reason"] = target.contrast_absent_reason;
    }
    if (!target.detection) return;
    const DetectionResult& d = *target.detection;
    j["p_detect"] = orNull(d.p_detect);
    j["p_recognize"] = orNull(d.p_recognize);
    j["p_identify"] = orNull(d.p_identify);
    if (d.time_seen_s) {
        j["time_seen_s"] = *d.time_seen_s;
        j["p_detect_t"] = orNull(d.p_detect_t);
    }
    j["level"] = d.level ? nlohmann::ordered_json(to_string(*d.level)) : nlohmann::ordered_json(nullptr);
    j["detection_inputs"] = {{"presented_pixels", d.presented_pixels},
                             {"critical_dimension_mrad", d.critical_dimension_mrad},
                             {"contrast", orNull(d.contrast)},
                             {"contrast_source", d.contrast_source},
                             {"cycles_per_mrad", d.cycles_per_mrad},
                             {"cycles", d.cycles},
                             {"draw", d.draw}};
}

// ordered_json keeps docs/design.md's key order, so the output reads like the documented schema.
nlohmann::ordered_json targetObject(const TargetResult& target) {
    nlohmann::ordered_json j;
    j["name"] = target.name;
    j["total"] = target.total;
    j["visible"] = target.visible;
    j["hazy"] = target.hazy;
    j["hidden"] = target.hidden;
    j["visible_fraction"] = target.visible_fraction;
    j["hazy_fraction"] = target.hazy_fraction;
    j["mean_color_difference"] = target.mean_color_difference;
    j["status"] = to_string(target.status);
    // After docs/design.md's keys: how finely depth resolved the target, null where no pass ran.
    j["depth_resolution_m"] =
        target.depth_resolution_m > 0.0 ? nlohmann::ordered_json(target.depth_resolution_m) : nlohmann::ordered_json(nullptr);
    if (target.status == TargetStatus::DepthAmbiguous) j["depth_ambiguous_reason"] = target.depth_ambiguous_reason;
    addDetectionKeys(j, target);
    return j;
}

nlohmann::ordered_json resultObject(const QueryResult& result) {
    nlohmann::ordered_json j;
    j["observer"] = result.observer;
    j["algorithm"] = result.algorithm;
    j["backend"] = result.backend;
    j["context"] = result.context;
    j["reduction"] = result.reduction;
    j["backend_reason"] = result.backend_reason;
    j["count_encoding"] = result.count_encoding;
    j["width"] = result.width;
    j["height"] = result.height;
    j["samples_per_pixel"] = result.samples_per_pixel;
    j["sample_pattern"] = result.sample_pattern;
    j["targets"] = nlohmann::ordered_json::array();
    for (const TargetResult& target : result.targets) j["targets"].push_back(targetObject(target));
    j["timing_ms"] = {{"render", result.timing_ms.render},
                      {"compare", result.timing_ms.compare},
                      {"reduce", result.timing_ms.reduce},
                      {"total", result.timing_ms.total}};
    return j;
}

}  // namespace

std::string toJson(const QueryResult& result) { return resultObject(result).dump(2); }

std::string toJsonArray(const std::vector<QueryResult>& results) {
    nlohmann::ordered_json array = nlohmann::ordered_json::array();
    for (const QueryResult& result : results) array.push_back(resultObject(result));
    return array.dump(2);
}

}  // namespace synvis
