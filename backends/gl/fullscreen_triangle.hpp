// The one triangle that covers any viewport ((-1,-1), (3,-1), (-1,3) in clip space, attribute 0),
// which every full-screen pass draws.
#pragma once
#include "backends/gl/gl_functions.hpp"

namespace synvis::gl {

class FullscreenTriangle {
public:
    // `own_vertex_array`: its attribute binding lives in a vertex array (GL 3.0); otherwise it is
    // bound for each draw and unbound after (GL 2.x, where vertex arrays may not exist).
    void create(const Functions& gl, bool own_vertex_array);
    void draw(const Functions& gl) const;
    void release(const Functions& gl);

private:
    GLuint vertex_array_ = 0, buffer_ = 0;
};

}  // namespace synvis::gl
