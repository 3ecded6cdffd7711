#include <synvis/sampling.hpp>

namespace synvis {

const char* samplePatternName(SamplePattern pattern) {
    switch (pattern) {
        case SamplePattern::Auto: return "auto";
        case SamplePattern::Multisample: return "multisample";
        case SamplePattern::Grid: return "grid";
    }
    return "?";
}

std::optional<SamplePattern> parseSamplePattern(const std::string& name) {
    for (SamplePattern p : {SamplePattern::Auto, SamplePattern::Multisample, SamplePattern::Grid})
        if (name == samplePatternName(p)) return p;
    return std::nullopt;
}

}  // namespace synvis
