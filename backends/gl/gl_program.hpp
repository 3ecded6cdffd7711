// Compiling and linking GLSL with messages that say which shader, which stage and what the
// driver said.
#pragma once
#include <string>
#include <vector>

#include <synvis/status.hpp>

#include "backends/gl/gl_functions.hpp"
#include "core/rhi/rhi.hpp"

namespace synvis::gl {

struct ProgramSources {
    std::string name;      // for messages
    std::string vertex_preamble;    // "#version ..." and dialect macros (glsl_dialect.hpp)
    std::string fragment_preamble;
    std::string vertex;
    std::string fragment;
    std::vector<std::pair<std::string, GLuint>> attribute_locations;  // bound before linking
    std::vector<std::pair<std::string, GLuint>> output_locations;      // fragment outputs
};

Result<GLuint> buildProgram(const Functions& gl, const ProgramSources& sources);

// A compute program from one source (GL 4.3); messages name `name`.
Result<GLuint> buildComputeProgram(const Functions& gl, const std::string& name, const std::string& preamble,
                                   const std::string& source);

// Looks up and sets one uniform on the program in use; a uniform the compiler optimised away
// is not an error (location -1 is ignored by GL too).
void setUniform(const Functions& gl, GLuint program, const rhi::Uniform& uniform);

}  // namespace synvis::gl
