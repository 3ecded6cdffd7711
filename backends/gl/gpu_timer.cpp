#include "backends/gl/gpu_timer.hpp"

namespace synvis::gl {

void GpuTimer::begin(const Functions& gl, bool available) {
    if (!available || running_ || !gl.BeginQuery || !gl.GetQueryObjectui64v) return;
    if (!query_) gl.GenQueries(1, &query_);
    gl.BeginQuery(GL_TIME_ELAPSED, query_);
    running_ = true;
}

double GpuTimer::end(const Functions& gl) {
    if (!running_) return -1.0;
    gl.EndQuery(GL_TIME_ELAPSED);
    running_ = false;
    GLuint64 ns = 0;
    gl.GetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);  // waits: timings are taken after finish() anyway
    return double(ns) / 1e6;
}

void GpuTimer::release(const Functions& gl) {
    if (query_) gl.DeleteQueries(1, &query_);
    query_ = 0;
}

}  // namespace synvis::gl
