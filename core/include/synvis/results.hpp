// What a visibility query returns (docs/design.md's counts), and its JSON rendering.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <synvis/detection.hpp>
#include <synvis/pixel_rect.hpp>

namespace synvis {

enum class TargetStatus {
    Ok,              // counted
    NotInView,       // total is 0: outside the frustum, behind the eye, covering no pixel centre
    OutOfRange,      // farther than the observer's range: not drawn
    DepthAmbiguous,  // an occluder lies closer to the target than the depth buffer resolves there
};

const char* to_string(TargetStatus status);  // "ok", "not_in_view", "out_of_range", "depth_ambiguous"
std::optional<TargetStatus> parseTargetStatus(const std::string& text);

struct TargetResult {
    std::string name;
    std::uint64_t total = 0, visible = 0, hazy = 0, hidden = 0;
    double visible_fraction = 0.0, hazy_fraction = 0.0, mean_color_difference = 0.0;
    TargetStatus status = TargetStatus::Ok;
    std::string not_in_view_reason;  // why no pass ran: "outside the view frustum", "behind the eye", ...
    PixelRect screen_rect;           // where its passes ran (empty when not in view)
    // The distance along the view axis that depth tells apart at the target's far side, in the
    // depth format and range its passes drew with (metres; 0 where no pass ran). Occluders nearer
    // to it than this may be drawn in either order: status depth_ambiguous then says so, and why.
    double depth_resolution_m = 0.0;
    std::string depth_ambiguous_reason;
    // The visible surface against a ring around it in the scene pass (core/detection); none where
    // the scene's shaded colour was not read back, and then the reason.
    std::optional<ApparentContrast> contrast;
    std::string contrast_absent_reason;
    std::optional<DetectionResult> detection;  // assessDetection's answer, where it was asked
};

struct TimingMs {
    double render = 0, compare = 0, reduce = 0, total = 0;  // CPU wall clock, with a finish at each boundary
    double gpu = -1;  // GPU time of the whole query from a timer query; -1 where there is none
};

struct QueryResult {
    std::string observer, algorithm, backend, context, reduction;
    std::string backend_reason;  // why this back end: "asked for", or auto's one line
    std::string count_encoding;  // how the GPU held counts: "uint32", "float32", "rgba8-digits"; "cpu" when none
    int width = 0, height = 0;  // the observer's pixels, whatever the samples
    // Samples each pixel was counted at (QueryOptions::samples): total/visible/hazy/hidden are in
    // samples, fractions are of samples; screen_rect stays in pixels.
    int samples_per_pixel = 1;
    // How they were drawn: "grid" (supersampled on a regular grid; one sample, the pixel centre, is
    // a 1x1 grid) or "multisample" (multisampled attachments, the context's sample positions).
    std::string sample_pattern = "grid";
    std::vector<TargetResult> targets;
    TimingMs timing_ms;
    std::vector<std::string> warnings;  // what the scene asked for that this query could not honour
};

// Fills hidden and the fractions from total/visible/hazy, and the status.
void finaliseCounts(TargetResult& target);

std::string toJson(const QueryResult& result);  // one object, docs/design.md's schema
std::string toJsonArray(const std::vector<QueryResult>& results);

}  // namespace synvis
