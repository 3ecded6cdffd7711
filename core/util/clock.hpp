// Wall-clock intervals in milliseconds, the unit every timing synvis reports is in.
#pragma once
#include <chrono>

namespace synvis {

using Clock = std::chrono::steady_clock;

inline double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace synvis
