// The few GL entry points the demo's window draws with, fetched through GLFW once the window's
// context exists. The demo links no libGL and no loader library: GLFW already opened one, and the
// synvis library fetches its own entry points the same way for its own context.
#pragma once
#include <GL/glcorearb.h>

#include <string>

namespace synvis_demo::gl {

#define SYNVIS_DEMO_GL_FUNCTIONS(X)                                                                 \
    X(PFNGLGETSTRINGPROC, GetString)                                                                 \
    X(PFNGLGETERRORPROC, GetError)                                                                   \
    X(PFNGLVIEWPORTPROC, Viewport)                                                                   \
    X(PFNGLCLEARCOLORPROC, ClearColor)                                                               \
    X(PFNGLCLEARPROC, Clear)                                                                         \
    X(PFNGLENABLEPROC, Enable)                                                                       \
    X(PFNGLDISABLEPROC, Disable)                                                                     \
    X(PFNGLBLENDFUNCPROC, BlendFunc)                                                                 \
    X(PFNGLGENTEXTURESPROC, GenTextures)                                                             \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                                       \
    X(PFNGLBINDTEXTUREPROC, BindTexture)                                                             \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                                         \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                                               \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                                         \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                                                             \
    X(PFNGLREADBUFFERPROC, ReadBuffer)                                                               \
    X(PFNGLREADPIXELSPROC, ReadPixels)                                                               \
    X(PFNGLFINISHPROC, Finish)                                                                       \
    X(PFNGLCREATESHADERPROC, CreateShader)                                                           \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                                           \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                                         \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                                             \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                                   \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                                           \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                                         \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                                           \
    X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                                               \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                                             \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                                           \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                                 \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                                         \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                                               \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                                               \
    X(PFNGLUNIFORM1IPROC, Uniform1i)                                                                 \
    X(PFNGLUNIFORM4FPROC, Uniform4f)                                                                 \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                                               \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                                         \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                                               \
    X(PFNGLBUFFERDATAPROC, BufferData)                                                               \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                                             \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                                     \
    X(PFNGLDRAWARRAYSPROC, DrawArrays)

#define SYNVIS_DEMO_DECLARE(type, name) extern type name;
SYNVIS_DEMO_GL_FUNCTIONS(SYNVIS_DEMO_DECLARE)
#undef SYNVIS_DEMO_DECLARE

// Vertex array objects exist only from GL 3.0 (a core profile needs one); null on a 2.1 context.
extern PFNGLGENVERTEXARRAYSPROC GenVertexArrays;
extern PFNGLBINDVERTEXARRAYPROC BindVertexArray;
extern PFNGLDELETEVERTEXARRAYSPROC DeleteVertexArrays;

// With the window's context current. Empty on success, else the first entry point missing.
std::string load();

}  // namespace synvis_demo::gl
