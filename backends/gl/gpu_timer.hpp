// GL_TIME_ELAPSED timer queries (GL 3.3 / ARB_timer_query) for the GL back ends.
#pragma once
#include "backends/gl/gl_functions.hpp"

namespace synvis::gl {

class GpuTimer {
public:
    void begin(const Functions& gl, bool available);
    double end(const Functions& gl);  // milliseconds; -1 when no query ran
    void release(const Functions& gl);

private:
    GLuint query_ = 0;
    bool running_ = false;
};

}  // namespace synvis::gl
