// Many GL_SAMPLES_PASSED queries in flight at once: issued pass by pass, answered together at
// the end of a frame, so the CPU waits once per frame instead of once per query.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include <synvis/status.hpp>

#include "backends/gl/gl_functions.hpp"

namespace synvis::gl {

class SampleQueryPool {
public:
    // Runs `draw` inside a query and returns its id (1-based) without waiting.
    Result<std::uint32_t> begin(const Functions& gl, bool available, const char* device,
                                const std::function<Status()>& draw);
    // Waits for the answer of `id`; 64-bit results where GL 3.3 / ARB_timer_query has them.
    Result<std::uint64_t> answer(const Functions& gl, bool results_64bit, const char* device, std::uint32_t id);
    void release(const Functions& gl);

private:
    std::vector<GLuint> queries_;
    std::vector<bool> busy_;
};

}  // namespace synvis::gl
