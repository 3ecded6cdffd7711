#include "backends/gl/sample_query_pool.hpp"

#include <string>

#include "backends/gl/sample_counter.hpp"

namespace synvis::gl {

Result<std::uint32_t> SampleQueryPool::begin(const Functions& gl, bool available, const char* device,
                                             const std::function<Status()>& draw) {
    if (!available || !gl.BeginQuery)
        return unavailable(std::string(device) + ": occlusion queries (GL 1.5 / ARB_occlusion_query) are missing");
    std::size_t slot = 0;
    while (slot < busy_.size() && busy_[slot]) ++slot;
    if (slot == queries_.size()) {
        GLuint query = 0;
        gl.GenQueries(1, &query);
        queries_.push_back(query);
        busy_.push_back(false);
    }
    gl.BeginQuery(GL_SAMPLES_PASSED, queries_[slot]);
    const Status drawn = draw();
    gl.EndQuery(GL_SAMPLES_PASSED);
    if (!drawn) return drawn.error();
    busy_[slot] = true;
    return std::uint32_t(slot + 1);
}

Result<std::uint64_t> SampleQueryPool::answer(const Functions& gl, bool results_64bit, const char* device,
                                              std::uint32_t id) {
    if (id == 0 || id > queries_.size() || !busy_[id - 1])
        return internalError(std::string(device) + ": answer asked of an occlusion query that is not in flight");
    busy_[id - 1] = false;
    return samplesPassed(gl, queries_[id - 1], results_64bit);
}

void SampleQueryPool::release(const Functions& gl) {
    if (!queries_.empty()) gl.DeleteQueries(GLsizei(queries_.size()), queries_.data());
    queries_.clear();
    busy_.clear();
}

}  // namespace synvis::gl
