// The target transfer probability function, its time-dependent form, and the observer's optics.
#include <synvis/detection.hpp>

#include <cmath>

namespace synvis {

double targetTransferProbability(double cycles, double n50) {
    if (!(cycles > 0.0) || !(n50 > 0.0)) return 0.0;
    const double ratio = cycles / n50;
    const double exponent = 2.7 + 0.7 * ratio;
    const double power = std::pow(ratio, exponent);
    if (!std::isfinite(power)) return 1.0;  // far past N50
    return power / (1.0 + power);
}

double timeDependentDetection(double p_inf, double seconds, double search_seconds) {
    if (!(p_inf > 0.0) || !(seconds > 0.0) || !(search_seconds > 0.0)) return 0.0;
    return p_inf * (1.0 - std::exp(-seconds * p_inf / search_seconds));
}

double milliradiansPerPixel(const Observer& observer) {
    const double half_fov = double(observer.fov_y_deg) * 3.14159265358979323846 / 360.0;
    return 2000.0 * std::tan(half_fov) / double(observer.height > 0 ? observer.height : 1);
}

}  // namespace synvis
