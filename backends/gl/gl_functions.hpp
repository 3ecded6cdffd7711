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

namespace synvis {
class Context;
}

namespace synvis::gl {

// GL 1.0 - 1.1
#define SYNVIS_GL_FUNCTIONS_1_1(X)                                                                  \
    X(GetString) X(GetIntegerv) X(GetFloatv) X(GetError) X(Enable) X(Disable) X(Viewport) X(Scissor) \
    X(ClearColor) X(ClearDepth) X(Clear) X(ReadPixels) X(PixelStorei) X(Finish) X(Flush)          \
    X(GenTextures) X(DeleteTextures) X(BindTexture) X(TexImage2D) X(TexSubImage2D) X(TexParameteri)  \
    X(DepthFunc) X(DepthMask) X(ColorMask) X(BlendFunc) X(DrawElements) X(DrawArrays) X(ReadBuffer)  \
    X(DrawBuffer) X(CopyTexSubImage2D) X(GetTexImage) X(PolygonOffset) X(TexParameterfv)

// Fixed function (compatibility contexts only)
#define SYNVIS_GL_FUNCTIONS_FIXED(X)                                                                \
    X(MatrixMode) X(LoadMatrixf) X(LoadIdentity) X(EnableClientState) X(DisableClientState)          \
    X(VertexPointer) X(ColorPointer) X(TexCoordPointer) X(Color4ub) X(TexEnvi) X(ShadeModel) X(AlphaFunc)     \
    X(TexGeni) X(TexGenfv)

// GL 1.3 - 2.0
#define SYNVIS_GL_FUNCTIONS_2_0(X)                                                                  \
    X(ActiveTexture) X(GenBuffers) X(BindBuffer) X(BufferData) X(DeleteBuffers) X(CreateShader)      \
    X(ShaderSource) X(CompileShader) X(GetShaderiv) X(GetShaderInfoLog) X(CreateProgram)             \
    X(AttachShader) X(LinkProgram) X(GetProgramiv) X(GetProgramInfoLog) X(DeleteShader)              \
    X(DeleteProgram) X(UseProgram) X(GetUniformLocation) X(Uniform1i) X(Uniform2i) X(Uniform3i)      \
    X(Uniform4i) X(Uniform1f) X(Uniform2f) X(Uniform3f) X(Uniform4f) X(Uniform3fv) X(UniformMatrix3fv) \
    X(UniformMatrix4fv) X(BindAttribLocation) X(VertexAttribPointer) X(EnableVertexAttribArray)       \
    X(DisableVertexAttribArray) X(DrawBuffers) X(GenQueries) X(DeleteQueries) X(BeginQuery)          \
    X(EndQuery) X(GetQueryObjectuiv)

// GL 3.0 - 3.3
#define SYNVIS_GL_FUNCTIONS_3_3(X)                                                                  \
    X(GetStringi) X(GenFramebuffers) X(BindFramebuffer) X(FramebufferTexture2D)                     \
    X(CheckFramebufferStatus) X(DeleteFramebuffers) X(GenRenderbuffers) X(BindRenderbuffer)          \
    X(RenderbufferStorage) X(FramebufferRenderbuffer) X(DeleteRenderbuffers) X(GenVertexArrays)      \
    X(BindVertexArray) X(DeleteVertexArrays) X(ClearBufferuiv) X(ClearBufferfv) X(BindFragDataLocation) \
    X(QueryCounter) X(GetQueryObjectui64v) X(Enablei) X(Disablei)

// Buffers, mipmaps and compute (GL 1.5 - 4.3): PBO read-back, mipmap and compute reductions
#define SYNVIS_GL_FUNCTIONS_4_3(X)                                                                  \
    X(BufferSubData) X(GetBufferSubData) X(MapBufferRange) X(UnmapBuffer) X(BindBufferBase)         \
    X(GenerateMipmap) X(DispatchCompute) X(MemoryBarrier)

#define SYNVIS_GL_FUNCTIONS(X) \
    SYNVIS_GL_FUNCTIONS_1_1(X) SYNVIS_GL_FUNCTIONS_FIXED(X) SYNVIS_GL_FUNCTIONS_2_0(X) SYNVIS_GL_FUNCTIONS_3_3(X) \
    SYNVIS_GL_FUNCTIONS_4_3(X)

struct Functions {
#define SYNVIS_GL_DECLARE(name) decltype(&::gl##name) name = nullptr;
    SYNVIS_GL_FUNCTIONS(SYNVIS_GL_DECLARE)
#undef SYNVIS_GL_DECLARE

    // Resolves every entry point through the context; unknown ones stay null.
    void load(const Context& context);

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
