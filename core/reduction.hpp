// How a per-pixel class buffer becomes counts.
#pragma once
#include <optional>
#include <string>

namespace synvis {

struct Reduction {
    enum class Kind {
        Auto,      // the device's best
        PingPong,  // quarter-area GPU passes down to k x k, then the CPU adds the rest
        Cpu        // read the class buffer back and count on the CPU
    };
    Kind kind = Kind::Auto;
    int stop_size = 1;  // k, for PingPong

    std::string name() const;  // "auto", "pingpong:1", "cpu"
};

// "auto", "cpu", "pingpong" (k = 1) or "pingpong:K".
std::optional<Reduction> parseReduction(const std::string& text);

}  // namespace synvis
