#include "backends/gl/gl_program.hpp"

namespace synvis::gl {
namespace {

// A shader's or a program's info log, through the matching pair of entry points.
template <class GetIv, class GetInfoLog>
std::string infoLog(GetIv get_iv, GetInfoLog get_info_log, GLuint object) {
    GLint length = 0;
    get_iv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(length > 1 ? length : 1), '\0');
    get_info_log(object, GLsizei(log.size()), nullptr, log.data());
    return log.c_str();
}

std::string shaderLog(const Functions& gl, GLuint shader) {
    return infoLog(gl.GetShaderiv, gl.GetShaderInfoLog, shader);
}

std::string programLog(const Functions& gl, GLuint program) {
    return infoLog(gl.GetProgramiv, gl.GetProgramInfoLog, program);
}

// `program` once glLinkProgram has run: deleted, with its log, where the link failed.
Result<GLuint> checkLinked(const Functions& gl, GLuint program, const std::string& what) {
    GLint ok = GL_FALSE;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok) return program;
    const std::string log = programLog(gl, program);
    gl.DeleteProgram(program);
    return glFailure(what + " failed to link:\n" + log);
}

Result<GLuint> compile(const Functions& gl, GLenum stage, const ProgramSources& s, const std::string& preamble,
                       const std::string& body) {
    const GLuint shader = gl.CreateShader(stage);
    if (!shader) return glFailure("shader '" + s.name + "': glCreateShader failed (" + drainErrors(gl) + ")");
    const char* parts[] = {preamble.c_str(), "#line 1\n", body.c_str()};
    gl.ShaderSource(shader, 3, parts, nullptr);
    gl.CompileShader(shader);
    GLint ok = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        const std::string log = shaderLog(gl, shader);
        gl.DeleteShader(shader);
        const char* stage_name = stage == GL_VERTEX_SHADER ? "vertex" : stage == GL_COMPUTE_SHADER ? "compute" : "fragment";
        return glFailure("shader '" + s.name + "' (" + stage_name +
                         ") failed to compile as '" + preamble.substr(0, preamble.find('\n')) +
                         "':\n" + log);
    }
    return shader;
}

}  // namespace

Result<GLuint> buildProgram(const Functions& gl, const ProgramSources& s) {
    auto vs = compile(gl, GL_VERTEX_SHADER, s, s.vertex_preamble, s.vertex);
    if (!vs) return vs.error();
    auto fs = compile(gl, GL_FRAGMENT_SHADER, s, s.fragment_preamble, s.fragment);
    if (!fs) {
        gl.DeleteShader(*vs);
        return fs.error();
    }
    const GLuint program = gl.CreateProgram();
    gl.AttachShader(program, *vs);
    gl.AttachShader(program, *fs);
    for (const auto& [name, location] : s.attribute_locations) gl.BindAttribLocation(program, location, name.c_str());
    if (gl.BindFragDataLocation)
        for (const auto& [name, location] : s.output_locations) gl.BindFragDataLocation(program, location, name.c_str());
    gl.LinkProgram(program);
    gl.DeleteShader(*vs);  // flagged; freed with the program
    gl.DeleteShader(*fs);
    return checkLinked(gl, program, "shader program '" + s.name + "'");
}

Result<GLuint> buildComputeProgram(const Functions& gl, const std::string& name, const std::string& preamble,
                                   const std::string& source) {
    if (!gl.DispatchCompute) return unavailable("shader '" + name + "': this context has no glDispatchCompute (GL 4.3)");
    const ProgramSources s{name, {}, {}, {}, {}, {}, {}};
    auto cs = compile(gl, GL_COMPUTE_SHADER, s, preamble, source);
    if (!cs) return cs.error();
    const GLuint program = gl.CreateProgram();
    gl.AttachShader(program, *cs);
    gl.LinkProgram(program);
    gl.DeleteShader(*cs);
    return checkLinked(gl, program, "compute program '" + name + "'");
}

void setUniform(const Functions& gl, GLuint program, const rhi::Uniform& u) {
    const GLint loc = gl.GetUniformLocation(program, u.name.c_str());
    if (loc < 0) return;
    if (u.integer) {
        switch (u.components) {
            case 1: gl.Uniform1i(loc, u.i[0]); break;
            case 2: gl.Uniform2i(loc, u.i[0], u.i[1]); break;
            case 3: gl.Uniform3i(loc, u.i[0], u.i[1], u.i[2]); break;
            default: gl.Uniform4i(loc, u.i[0], u.i[1], u.i[2], u.i[3]); break;
        }
    } else {
        switch (u.components) {
            case 1: gl.Uniform1f(loc, u.f[0]); break;
            case 2: gl.Uniform2f(loc, u.f[0], u.f[1]); break;
            case 3: gl.Uniform3f(loc, u.f[0], u.f[1], u.f[2]); break;
            default: gl.Uniform4f(loc, u.f[0], u.f[1], u.f[2], u.f[3]); break;
        }
    }
}

}  // namespace synvis::gl
