// Detection levels from measured pixels: what a simulation's detection model consumes
// (docs/guide/frames-and-worlds.md, "Detection levels", says where every number comes from). A
// model of trained observers, not a measurement: the pixels are measured, the probabilities are
// the target transfer probability function applied to them.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <synvis/observer.hpp>

namespace synvis {

struct TargetResult;
struct QueryResult;

// One point of a sensor's resolution curve: at this apparent contrast (modulation, 0..1) the
// sensor and its observer resolve this many cycles per milliradian.
struct SensorPoint {
    double contrast = 0.0;
    double cycles_per_mrad = 0.0;
};
// Points with contrast strictly increasing in (0, 1] and cycles never decreasing. Below the first
// contrast nothing is resolved (0 cycles); between points, linear in log10(contrast); above the
// last, the last.
using SensorTable = std::vector<SensorPoint>;

// The unaided eye in daylight: the high-frequency limb of the Mannos-Sakrison (1974) contrast
// sensitivity function, scaled to a peak sensitivity of 100 (a 1% threshold at about 8 cycles per
// degree), inverted so that each contrast gives the highest frequency still above threshold.
const SensorTable& unaidedEyeSensor();

// Cycles per milliradian the table resolves at `contrast`.
double resolvableCyclesPerMrad(const SensorTable& sensor, double contrast);

// Why a table is unusable ("" when it is fine): for the scene reader and hosts that build one.
std::string sensorTableProblem(const SensorTable& sensor);

// The model's parameters. Every default is the one docs/guide/frames-and-worlds.md cites.
struct DetectionModel {
    // Hazy pixels (seen through glass, fog, a net, or in another's shadow) count this much of a
    // clear pixel toward the presented area: an assumption, not a published value.
    double hazy_weight = 0.5;
    // Cycles across the critical dimension for a 50% probability (the NVESD TTPF values of the
    // Johnson criteria for a two-dimensional critical dimension).
    double n50_detect = 0.75, n50_recognize = 3.0, n50_identify = 6.0;
    // Seconds: the mean time to detect is this over P_inf (the NVESD search model's 3.4 s).
    double search_seconds = 3.4;
    // The ring of surroundings: pixels within this many (Chebyshev distance) of the visible surface.
    int ring_px = 2;
    // Used where the contrast cannot be measured (false-colour; one query at a time); none: the
    // probabilities are then unknown.
    std::optional<double> assumed_contrast;
    std::uint64_t seed = 0;  // the levels' draws
    SensorTable sensor = unaidedEyeSensor();
    std::map<std::string, SensorTable> observer_sensors;  // by observer name; the others use `sensor`

    const SensorTable& sensorFor(const std::string& observer) const;
};

// Mean relative luminance of the target's visible surface and of the ring around it, in the scene
// pass, and their modulation |Lt - Lb| / (Lt + Lb).
struct ApparentContrast {
    double target_luminance = 0.0, background_luminance = 0.0;
    double contrast = 0.0;
    std::uint64_t target_pixels = 0, ring_pixels = 0;
};

enum class DetectionLevel { Invisible, Visible, Detected, Recognized, Identified };
const char* to_string(DetectionLevel level);  // "invisible", "visible", "detected", "recognized", "identified"

struct DetectionResult {
    // Inputs.
    double presented_pixels = 0.0;         // visible + hazy_weight * hazy
    double critical_dimension_mrad = 0.0;  // sqrt(presented_pixels) * mrad per pixel
    std::optional<double> contrast;        // measured, or the model's assumed contrast
    std::string contrast_source;           // "measured", "assumed", or why there is none
    double cycles_per_mrad = 0.0, cycles = 0.0;
    // The steady-state (infinite time) probabilities; none where the contrast is unknown.
    std::optional<double> p_detect, p_recognize, p_identify;
    // Over time (a time-stepped batch): seconds the observer has seen the target, and
    // P(t) = P_inf (1 - exp(-t P_inf / search_seconds)).
    std::optional<double> time_seen_s, p_detect_t;
    double draw = 0.0;  // the uniform number the level was drawn with
    std::optional<DetectionLevel> level;  // none where the probabilities are unknown and pixels were presented
};

// P = (N/N50)^E / (1 + (N/N50)^E), E = 2.7 + 0.7 N/N50.
double targetTransferProbability(double cycles, double n50);
// P(t) = P_inf (1 - exp(-t P_inf / search_seconds)).
double timeDependentDetection(double p_inf, double seconds, double search_seconds = 3.4);
// Milliradians one pixel spans at the centre of the observer's view: 2 tan(fov_y / 2) / height.
double milliradiansPerPixel(const Observer& observer);

// The uniform number in [0, 1) the pair's levels are drawn with: a function of the seed and the two
// names only, so a run reproduces whatever the sharding, the order or the step. One number per pair
// samples the time-dependent P(t) as the distribution it is: once detected, a target stays detected
// while P(t) does not fall.
double detectionDraw(std::uint64_t seed, const std::string& observer, const std::string& target);

// The highest level whose probability exceeds `draw`; each level needs the one below (the
// probabilities are capped by the one below).
DetectionLevel drawLevel(double draw, double p_detect, double p_recognize, double p_identify);

// The target's detection from its counts and contrast (TargetResult::contrast, else the model's
// assumed contrast) for this observer. `time_seen_s` given: p_detect_t too, and the level drawn with it.
// `samples_per_pixel` (QueryResult::samples_per_pixel): the counts are in samples, and the model works
// in the observer's pixels, so they are divided by it first.
DetectionResult assessDetection(const TargetResult& target, const Observer& observer, const DetectionModel& model,
                                std::optional<double> time_seen_s = std::nullopt, int samples_per_pixel = 1);

// assessDetection for every target of the result (the observer's own, in pixels), in place, with the
// result's samples_per_pixel.
void assessDetections(QueryResult& result, const Observer& observer, const DetectionModel& model);

}  // namespace synvis
