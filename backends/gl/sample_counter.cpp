#include "backends/gl/sample_counter.hpp"

#include <string>

namespace synvis::gl {

std::uint64_t samplesPassed(const Functions& gl, GLuint query, bool results_64bit) {
    if (results_64bit && gl.GetQueryObjectui64v) {  // counts past 2^32 stay exact
        GLuint64 samples = 0;
        gl.GetQueryObjectui64v(query, GL_QUERY_RESULT, &samples);
        return std::uint64_t(samples);
    }
    GLuint samples = 0;
    gl.GetQueryObjectuiv(query, GL_QUERY_RESULT, &samples);
    return std::uint64_t(samples);
}

Result<std::uint64_t> SampleCounter::count(const Functions& gl, bool available, bool results_64bit,
                                           const char* device, const std::function<Status()>& draw) {
    if (!available || !gl.BeginQuery)
        return unavailable(std::string(device) + ": occlusion queries (GL 1.5 / ARB_occlusion_query) are missing");
    if (!query_) gl.GenQueries(1, &query_);
    gl.BeginQuery(GL_SAMPLES_PASSED, query_);
    const Status drawn = draw();
    gl.EndQuery(GL_SAMPLES_PASSED);
    if (!drawn) return drawn.error();
    return samplesPassed(gl, query_, results_64bit);
}

void SampleCounter::release(const Functions& gl) {
    if (query_) gl.DeleteQueries(1, &query_);
    query_ = 0;
}

}  // namespace synvis::gl
