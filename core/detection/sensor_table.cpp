// Sensor tables: resolvable cycles per milliradian against apparent contrast.
#include <synvis/detection.hpp>

#include <cmath>

namespace synvis {

const SensorTable& unaidedEyeSensor() {
    // Mannos & Sakrison (1974): A(f) = 2.6 (0.0192 + 0.114 f) exp(-(0.114 f)^1.1), f in cycles per
    // degree, peak 0.981 at 7.89 cycles/degree. With a peak sensitivity of 100 the threshold at f is
    // C(f) = A(peak) / (100 A(f)); above the peak, solved for f at each contrast and converted at
    // 17.453 mrad per degree. At contrast 1 this is 54 cycles/degree, the eye's usual cut-off; below
    // 1% nothing is resolved.
    static const SensorTable table = {
        {0.01, 0.452}, {0.015, 0.960}, {0.02, 1.162}, {0.03, 1.411}, {0.05, 1.693}, {0.07, 1.868}, {0.1, 2.047},
        {0.15, 2.243}, {0.2, 2.379},  {0.3, 2.566},   {0.5, 2.797},  {0.7, 2.946},  {1.0, 3.102},
    };
    return table;
}

double resolvableCyclesPerMrad(const SensorTable& sensor, double contrast) {
    if (sensor.empty() || !(contrast >= sensor.front().contrast)) return 0.0;
    if (contrast >= sensor.back().contrast) return sensor.back().cycles_per_mrad;
    for (std::size_t i = 1; i < sensor.size(); ++i) {
        const SensorPoint& a = sensor[i - 1];
        const SensorPoint& b = sensor[i];
        if (contrast > b.contrast) continue;
        // Contrast sensitivity curves are straight-ish on a log contrast axis, not a linear one.
        const double t = std::log10(contrast / a.contrast) / std::log10(b.contrast / a.contrast);
        return a.cycles_per_mrad + t * (b.cycles_per_mrad - a.cycles_per_mrad);
    }
    return sensor.back().cycles_per_mrad;
}

std::string sensorTableProblem(const SensorTable& sensor) {
    if (sensor.empty()) return "at least one [contrast, cycles_per_mrad] point";
    for (std::size_t i = 0; i < sensor.size(); ++i) {
        const SensorPoint& p = sensor[i];
        const std::string at = "point " + std::to_string(i) + ": ";
        if (!(p.contrast > 0.0 && p.contrast <= 1.0)) return at + "a contrast in (0, 1]";
        if (!(p.cycles_per_mrad >= 0.0) || !std::isfinite(p.cycles_per_mrad))
            return at + "cycles per milliradian, a finite number >= 0";
        if (i > 0 && !(p.contrast > sensor[i - 1].contrast)) return at + "contrasts strictly increasing";
        if (i > 0 && p.cycles_per_mrad < sensor[i - 1].cycles_per_mrad)
            return at + "cycles per milliradian that never decrease as contrast grows";
    }
    return "";
}

const SensorTable& DetectionModel::sensorFor(const std::string& observer) const {
    const auto it = observer_sensors.find(observer);
    return it == observer_sensors.end() ? sensor : it->second;
}

}  // namespace synvis
