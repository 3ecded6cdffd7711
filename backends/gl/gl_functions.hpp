// One table of GL entry points per context, resolved through that context's own getProcAddress.
//
// Why not GLEW's globals: Debian's GLEW resolves through GLX, which under OSMesa hands back
// libglvnd stubs that do nothing, and one set of process-wide pointers cannot serve an EGL and
// an OSMesa context side by side (the tests use both in one process). Nothing here links libGL.
#pragma once
#define GL_GLEXT_PROTOTYPES 1  // prototypes are used only for decltype; no symbol is linked
#include <GL/gl.h>
#include <GL/glext.h>

#include <string>
#include <vector>

#include <synvis/status.hpp>

#include "backends/gl/gl_object_ledger.hpp"

namespace synvis {
class Context;
}

namespace synvis::gl {

// GL 1.0 - 1.1
#define SYNVIS_GL_FUNCTIONS_1_1(X)                                                                  \
    X(GetString) X(GetIntegerv) X(GetFloatv) X(GetError) X(Enable) X(Disable) X(Viewport) X(Scissor) \
    X(ClearColor) X(ClearDepth) X(Clear) X(ReadPixels) X(PixelStorei) X(Finish) X(Flush)          \
    X(BindTexture) X(TexImage2D) X(TexSubImage2D) X(TexParameteri)  \
    X(DepthFunc) X(DepthMask) X(ColorMask) X(BlendFunc) X(DrawElements) X(DrawArrays) X(ReadBuffer)  \
    X(DrawBuffer) X(CopyTexSubImage2D) X(GetTexImage) X(PolygonOffset) X(TexParameterfv) X(GetTexLevelParameteriv)

// Fixed function (compatibility contexts only)
#define SYNVIS_GL_FUNCTIONS_FIXED(X)                                                                \
    X(MatrixMode) X(LoadMatrixf) X(LoadIdentity) X(EnableClientState) X(DisableClientState)          \
    X(VertexPointer) X(ColorPointer) X(TexCoordPointer) X(Color4ub) X(TexEnvi) X(ShadeModel) X(AlphaFunc)     \
    X(TexGeni) X(TexGenfv)

// GL 1.3 - 2.0
#define SYNVIS_GL_FUNCTIONS_2_0(X)                                                                  \
    X(ActiveTexture) X(BindBuffer) X(BufferData)       \
    X(ShaderSource) X(CompileShader) X(GetShaderiv) X(GetShaderInfoLog)              \
    X(AttachShader) X(LinkProgram) X(GetProgramiv) X(GetProgramInfoLog)               \
    X(UseProgram) X(GetUniformLocation) X(Uniform1i) X(Uniform2i) X(Uniform3i)      \
    X(Uniform4i) X(Uniform1f) X(Uniform2f) X(Uniform3f) X(Uniform4f) X(Uniform3fv) X(UniformMatrix3fv) \
    X(UniformMatrix4fv) X(BindAttribLocation) X(VertexAttribPointer) X(EnableVertexAttribArray)       \
    X(DisableVertexAttribArray) X(DrawBuffers) X(BeginQuery)          \
    X(EndQuery) X(GetQueryObjectuiv)

// GL 3.0 - 3.3
#define SYNVIS_GL_FUNCTIONS_3_3(X)                                                                  \
    X(GetStringi) X(BindFramebuffer) X(FramebufferTexture2D)                     \
    X(CheckFramebufferStatus) X(BindRenderbuffer)          \
    X(RenderbufferStorage) X(FramebufferRenderbuffer)       \
    X(BindVertexArray) X(ClearBufferuiv) X(ClearBufferfv) X(BindFragDataLocation) \
    X(QueryCounter) X(GetQueryObjectui64v) X(Enablei) X(Disablei)

// Buffers, mipmaps and compute (GL 1.5 - 4.3): PBO read-back, mipmap and compute reductions
#define SYNVIS_GL_FUNCTIONS_4_3(X)                                                                  \
    X(BufferSubData) X(GetBufferSubData) X(MapBufferRange) X(UnmapBuffer) X(BindBufferBase)         \
    X(GenerateMipmap) X(DispatchCompute) X(MemoryBarrier)

// GL 4.5 / ARB_clip_control: [0, 1] clip depth for fbo-mrt's reversed float depth. GL 3.2 /
// ARB_texture_multisample: fbo-mrt's multisampled attachments and where their samples lie; GL 4.0 /
// ARB_sample_shading: cut-out surfaces shaded per sample there.
#define SYNVIS_GL_FUNCTIONS_4_5(X) X(ClipControl) X(TexImage2DMultisample) X(GetMultisamplefv) \
    X(MinSampleShading)

// The entries that make or delete GL objects, each counted in the device's ledger (see Counted*
// below): X(name, wrapper, counted field).
#define SYNVIS_GL_COUNTED_FUNCTIONS(X)                                                              \
    X(GenTextures, CountedNames, textures) X(DeleteTextures, DeletedNames, textures)                 \
    X(GenBuffers, CountedNames, buffers) X(DeleteBuffers, DeletedNames, buffers)                     \
    X(GenFramebuffers, CountedNames, framebuffers) X(DeleteFramebuffers, DeletedNames, framebuffers) \
    X(GenRenderbuffers, CountedNames, renderbuffers)                                                 \
    X(DeleteRenderbuffers, DeletedNames, renderbuffers)                                              \
    X(GenVertexArrays, CountedNames, vertex_arrays)                                                  \
    X(DeleteVertexArrays, DeletedNames, vertex_arrays)                                               \
    X(GenQueries, CountedNames, queries) X(DeleteQueries, DeletedNames, queries)                     \
    X(CreateShader, CreatedName, shaders) X(DeleteShader, DeletedName, shaders)                      \
    X(CreateProgram, CreatedName, programs) X(DeleteProgram, DeletedName, programs)

// glGen*(n, names): adds the non-zero names made. glDelete*(n, names): takes off the non-zero names
// given (GL ignores 0). Called like the plain pointer; `if (gl.GenBuffers)` still asks "resolved?".
template <class Fn, long long GlObjectLedger::*Field, int Sign>
struct CountedNamesT {
    Fn fn = nullptr;
    GlObjectLedger* ledger = nullptr;  // null: not counted (a caps probe's table)
    explicit operator bool() const { return fn != nullptr; }
    template <class Names>
    void operator()(GLsizei n, Names names) const {
        fn(n, names);
        if (!ledger || !names) return;
        for (GLsizei i = 0; i < n; ++i)
            if (names[i]) ledger->*Field += Sign;
    }
};
template <class Fn, long long GlObjectLedger::*Field>
using CountedNames = CountedNamesT<Fn, Field, +1>;
template <class Fn, long long GlObjectLedger::*Field>
using DeletedNames = CountedNamesT<Fn, Field, -1>;

// glCreateShader / glCreateProgram: one name returned (0 on failure).
template <class Fn, long long GlObjectLedger::*Field>
struct CreatedName {
    Fn fn = nullptr;
    GlObjectLedger* ledger = nullptr;
    explicit operator bool() const { return fn != nullptr; }
    template <class... Args>
    GLuint operator()(Args... args) const {
        const GLuint name = fn(args...);
        if (ledger && name) ledger->*Field += 1;
        return name;
    }
};

// glDeleteShader / glDeleteProgram: one name (0 is ignored).
template <class Fn, long long GlObjectLedger::*Field>
struct DeletedName {
    Fn fn = nullptr;
    GlObjectLedger* ledger = nullptr;
    explicit operator bool() const { return fn != nullptr; }
    void operator()(GLuint name) const {
        fn(name);
        if (ledger && name) ledger->*Field -= 1;
    }
};

#define SYNVIS_GL_FUNCTIONS(X) \
    SYNVIS_GL_FUNCTIONS_1_1(X) SYNVIS_GL_FUNCTIONS_FIXED(X) SYNVIS_GL_FUNCTIONS_2_0(X) SYNVIS_GL_FUNCTIONS_3_3(X) \
    SYNVIS_GL_FUNCTIONS_4_3(X) SYNVIS_GL_FUNCTIONS_4_5(X)

struct Functions {
#define SYNVIS_GL_DECLARE(name) decltype(&::gl##name) name = nullptr;
    SYNVIS_GL_FUNCTIONS(SYNVIS_GL_DECLARE)
#undef SYNVIS_GL_DECLARE
#define SYNVIS_GL_DECLARE_COUNTED(name, wrapper, field) wrapper<decltype(&::gl##name), &GlObjectLedger::field> name;
    SYNVIS_GL_COUNTED_FUNCTIONS(SYNVIS_GL_DECLARE_COUNTED)
#undef SYNVIS_GL_DECLARE_COUNTED

    // Resolves every entry point through the context; unknown ones stay null. Objects made and
    // deleted through this table are counted in `ledger` (the device's), where one is given.
    void load(const Context& context, GlObjectLedger* ledger = nullptr);

    // Names (with the gl prefix) of the 1.1 entry points that failed to resolve.
    std::vector<std::string> missingCore() const;
};

// "GL_INVALID_OPERATION" for 0x0502, etc.
const char* errorName(GLenum error);

// Reads and clears every pending GL error; empty when there was none.
std::string drainErrors(const Functions& gl);

// The pending GL errors as a GlFailure naming `where`; success when there were none.
Status errorStatus(const Functions& gl, const char* where);

}  // namespace synvis::gl
