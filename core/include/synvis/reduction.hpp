// How a per-pixel class buffer becomes counts.
#pragma once
#include <optional>
#include <string>

namespace synvis {

struct Reduction {
    enum class Kind {
        Auto,      // the device's best
        PingPong,    // quarter-area GPU passes between FBO textures down to k x k, the CPU adds the rest
        CopyReduce,  // the same steps drawn into the drawable and copied back (glCopyTexSubImage2D)
        Cpu,         // read the class buffer back and count on the CPU
        Occlusion,   // the compare discards what is not counted; GL_SAMPLES_PASSED counts the rest
        Compute,     // one compute dispatch adds every pixel's classes into a histogram with atomics (GL 4.3)
        Mipmap       // glGenerateMipmap averages the class buffer; only where that is exact
    };
    Kind kind = Kind::Auto;
    int stop_size = 1;  // k, for PingPong and CopyReduce

    std::string name() const;  // "auto", "pingpong:1", "copy-reduce:16", "cpu", "compute"
};

// "auto", "cpu", "occlusion", "compute", "mipmap", "pingpong" / "copy-reduce" (k = 1) or "pingpong:K" / "copy-reduce:K".
std::optional<Reduction> parseReduction(const std::string& text);

}  // namespace synvis
