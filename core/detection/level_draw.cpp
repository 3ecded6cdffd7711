// The seeded draw of a detection level: reproducible from the seed and the names alone.
#include <synvis/detection.hpp>

#include <algorithm>

namespace synvis {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

std::uint64_t fnv1a64(const std::string& text) {
    std::uint64_t h = 0xCBF29CE484222325ull;
    for (unsigned char c : text) h = (h ^ c) * 0x100000001B3ull;
    return h;
}

}  // namespace

const char* to_string(DetectionLevel level) {
    switch (level) {
        case DetectionLevel::Invisible: return "invisible";
        case DetectionLevel::Visible: return "visible";
        case DetectionLevel::Detected: return "detected";
        case DetectionLevel::Recognized: return "recognized";
        case DetectionLevel::Identified: return "identified";
    }
    return "?";
}

double detectionDraw(std::uint64_t seed, const std::string& observer, const std::string& target) {
    // Each name hashed on its own, so ("ab", "c") and ("a", "bc") draw apart.
    std::uint64_t x = splitmix64(seed);
    x = splitmix64(x ^ fnv1a64(observer));
    x = splitmix64(x ^ fnv1a64(target));
    return double(x >> 11) * (1.0 / 9007199254740992.0);  // 53 bits: [0, 1)
}

DetectionLevel drawLevel(double draw, double p_detect, double p_recognize, double p_identify) {
    const double recognize = std::min(p_recognize, p_detect);
    const double identify = std::min(p_identify, recognize);
    if (draw < identify) return DetectionLevel::Identified;
    if (draw < recognize) return DetectionLevel::Recognized;
    if (draw < p_detect) return DetectionLevel::Detected;
    return DetectionLevel::Visible;
}

}  // namespace synvis
