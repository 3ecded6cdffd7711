// What a ground truth says about each target: exact counts, and how many pixels it cannot decide.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace synvis::truth {

struct TargetTruth {
    std::string name;
    std::uint64_t total = 0;    // pixels the target covers when drawn alone
    std::uint64_t visible = 0;  // pixels where the target is the front-most surface of the whole scene
    // Pixels whose answer GL's tie-breaking decides (centre on or next to an edge, depths that tie):
    // a correct renderer may count each of them either way, so |gl - truth| <= ambiguous.
    std::uint64_t total_ambiguous = 0;
    std::uint64_t visible_ambiguous = 0;
};

struct TruthCounts {
    int width = 0, height = 0;
    std::vector<TargetTruth> targets;  // in the scene's target order

    const TargetTruth* find(const std::string& name) const {
        for (const TargetTruth& t : targets)
            if (t.name == name) return &t;
        return nullptr;
    }
};

// |measured - truth| <= ambiguous, in unsigned arithmetic.
inline bool withinAmbiguity(std::uint64_t measured, std::uint64_t truth, std::uint64_t ambiguous) {
    const std::uint64_t difference = measured > truth ? measured - truth : truth - measured;
    return difference <= ambiguous;
}

}  // namespace synvis::truth
