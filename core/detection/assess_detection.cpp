// From a target's counts and contrast to its detection probabilities and level.
#include <synvis/detection.hpp>

#include <cmath>

#include <synvis/results.hpp>

namespace synvis {

DetectionResult assessDetection(const TargetResult& target, const Observer& observer, const DetectionModel& model,
                                std::optional<double> time_seen_s, int samples_per_pixel) {
    DetectionResult d;
    // Supersampled counts are in samples: the critical dimension is an angle from pixels (the
    // observer's own milliradians per pixel), so N samples per pixel count as one pixel.
    const double per_pixel = samples_per_pixel > 1 ? double(samples_per_pixel) : 1.0;
    d.presented_pixels = (double(target.visible) + model.hazy_weight * double(target.hazy)) / per_pixel;
    d.critical_dimension_mrad = std::sqrt(d.presented_pixels) * milliradiansPerPixel(observer);
    d.draw = detectionDraw(model.seed, observer.name, target.name);
    d.time_seen_s = time_seen_s;
    if (target.contrast) {
        d.contrast = target.contrast->contrast;
        d.contrast_source = "measured";
    } else if (model.assumed_contrast) {
        d.contrast = *model.assumed_contrast;
        d.contrast_source = "assumed";
    } else {
        d.contrast_source = target.contrast_absent_reason.empty() ? "not measured" : target.contrast_absent_reason;
    }
    // Nothing presented: nothing to detect, whatever the contrast would have been.
    if (!(d.presented_pixels > 0.0)) {
        d.p_detect = d.p_recognize = d.p_identify = 0.0;
        if (time_seen_s) d.p_detect_t = 0.0;
        d.level = DetectionLevel::Invisible;
        return d;
    }
    if (!d.contrast) return d;
    d.cycles_per_mrad = resolvableCyclesPerMrad(model.sensorFor(observer.name), *d.contrast);
    d.cycles = d.critical_dimension_mrad * d.cycles_per_mrad;
    d.p_detect = targetTransferProbability(d.cycles, model.n50_detect);
    d.p_recognize = targetTransferProbability(d.cycles, model.n50_recognize);
    d.p_identify = targetTransferProbability(d.cycles, model.n50_identify);
    double detect = *d.p_detect;
    if (time_seen_s) {
        d.p_detect_t = timeDependentDetection(*d.p_detect, *time_seen_s, model.search_seconds);
        detect = *d.p_detect_t;
    }
    d.level = drawLevel(d.draw, detect, *d.p_recognize, *d.p_identify);
    return d;
}

void assessDetections(QueryResult& result, const Observer& observer, const DetectionModel& model) {
    for (TargetResult& target : result.targets)
        target.detection = assessDetection(target, observer, model, std::nullopt, result.samples_per_pixel);
}

}  // namespace synvis
