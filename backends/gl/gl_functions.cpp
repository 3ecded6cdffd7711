#include "backends/gl/gl_functions.hpp"

#include "core/rhi/context.hpp"

namespace synvis::gl {

void Functions::load(const Context& context, GlObjectLedger* ledger) {
#define SYNVIS_GL_LOAD(name) name = reinterpret_cast<decltype(name)>(context.getProcAddress("gl" #name));
    SYNVIS_GL_FUNCTIONS(SYNVIS_GL_LOAD)
#undef SYNVIS_GL_LOAD
#define SYNVIS_GL_LOAD_COUNTED(name, wrapper, field)                                         \
    name.fn = reinterpret_cast<decltype(name.fn)>(context.getProcAddress("gl" #name)); \
    name.ledger = ledger;
    SYNVIS_GL_COUNTED_FUNCTIONS(SYNVIS_GL_LOAD_COUNTED)
#undef SYNVIS_GL_LOAD_COUNTED
}

std::vector<std::string> Functions::missingCore() const {
    std::vector<std::string> missing;
#define SYNVIS_GL_CHECK(name) \
    if (!name) missing.push_back("gl" #name);
    SYNVIS_GL_FUNCTIONS_1_1(SYNVIS_GL_CHECK)
    SYNVIS_GL_CHECK(GenTextures)  // the 1.1 entries that are counted
    SYNVIS_GL_CHECK(DeleteTextures)
#undef SYNVIS_GL_CHECK
    return missing;
}

const char* errorName(GLenum error) {
    switch (error) {
        case GL_NO_ERROR: return "GL_NO_ERROR";
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
        case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
        default: return "unknown GL error";
    }
}

std::string drainErrors(const Functions& gl) {
    std::string errors;
    // A lost context can report errors forever; 16 is more than any real backlog.
    for (int i = 0; i < 16; ++i) {
        const GLenum e = gl.GetError();
        if (e == GL_NO_ERROR) break;
        if (!errors.empty()) errors += ", ";
        errors += errorName(e);
    }
    return errors;
}

Status errorStatus(const Functions& gl, const char* where) {
    const std::string e = drainErrors(gl);
    if (e.empty()) return {};
    return glFailure(std::string(where) + ": " + e);
}

}  // namespace synvis::gl
