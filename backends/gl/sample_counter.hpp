// GL_SAMPLES_PASSED occlusion queries (GL 1.5 / ARB_occlusion_query) around one pass.
#pragma once
#include <cstdint>
#include <functional>

#include <synvis/status.hpp>

#include "backends/gl/gl_functions.hpp"

namespace synvis::gl {

// Waits for `query`'s GL_SAMPLES_PASSED answer; 64 bits where asked for and glGetQueryObjectui64v is loaded.
std::uint64_t samplesPassed(const Functions& gl, GLuint query, bool results_64bit);

class SampleCounter {
public:
    // Runs `draw` inside the query and waits for its answer; 64-bit results need
    // glGetQueryObjectui64v (GL 3.3 / ARB_timer_query), else 32 bits are read.
    Result<std::uint64_t> count(const Functions& gl, bool available, bool results_64bit, const char* device,
                                const std::function<Status()>& draw);
    void release(const Functions& gl);

private:
    GLuint query_ = 0;
};

}  // namespace synvis::gl
