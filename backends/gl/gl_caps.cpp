// Fills the capabilities struct once per context from GL's own answers.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include "backends/gl/gl_functions.hpp"
#include "core/rhi/backend.hpp"

namespace synvis {
namespace {

std::string str(const gl::Functions& gl, GLenum name) {
    const GLubyte* s = gl.GetString(name);
    return s ? reinterpret_cast<const char*>(s) : "";
}

std::set<std::string> extensions(const gl::Functions& gl, int gl_major) {
    std::set<std::string> out;
    if (gl_major >= 3 && gl.GetStringi) {
        GLint n = 0;
        gl.GetIntegerv(GL_NUM_EXTENSIONS, &n);
        for (GLint i = 0; i < n; ++i)
            if (const GLubyte* e = gl.GetStringi(GL_EXTENSIONS, GLuint(i))) out.insert(reinterpret_cast<const char*>(e));
        if (!out.empty()) return out;
    }
    std::string all = str(gl, GL_EXTENSIONS);
    std::size_t start = 0;
    while (start < all.size()) {
        std::size_t end = all.find(' ', start);
        if (end == std::string::npos) end = all.size();
        if (end > start) out.insert(all.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

int getInt(const gl::Functions& gl, GLenum name) {
    GLint v[2] = {0, 0};
    gl.GetIntegerv(name, v);
    return v[0];
}

}  // namespace

Result<Caps> queryCaps(Context& context, const std::string& mask) {
    SYNVIS_TRY(context.makeCurrent());
    gl::Functions gl;
    gl.load(context);
    const std::vector<std::string> missing = gl.missingCore();
    if (!missing.empty())
        return unavailable(std::string(context.provider()) + ": GL entry point " + missing.front() +
                           " did not resolve; the context is unusable");

    Caps c;
    c.vendor = str(gl, GL_VENDOR);
    c.renderer = str(gl, GL_RENDERER);
    c.version = str(gl, GL_VERSION);
    if (c.version.empty())
        return unavailable(std::string(context.provider()) +
                           ": glGetString(GL_VERSION) returned nothing; no context is current");
    // "OpenGL ES 3.2 Mesa" or "4.5 (Compatibility Profile) Mesa 22.3.6"
    const char* v = c.version.c_str();
    while (*v && (*v < '0' || *v > '9')) ++v;
    std::sscanf(v, "%d.%d", &c.gl_major, &c.gl_minor);
    const auto ext = extensions(gl, c.gl_major);
    const auto has = [&](const char* e) { return ext.count(e) > 0; };
    const auto atLeast = [&](int major, int minor) {
        return c.gl_major > major || (c.gl_major == major && c.gl_minor >= minor);
    };

    if (atLeast(3, 2)) c.core_profile = (getInt(gl, GL_CONTEXT_PROFILE_MASK) & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
    const std::string glsl = (atLeast(2, 0) || has("GL_ARB_shading_language_100")) ? str(gl, GL_SHADING_LANGUAGE_VERSION) : "";
    if (!glsl.empty()) std::sscanf(glsl.c_str(), "%d.%d", &c.glsl_major, &c.glsl_minor);
    // GL 2.0 mandates GLSL 1.10. Mesa answers no string at all when told to pretend to be GLSL 1.10
    // (MESA_GLSL_VERSION_OVERRIDE=110: "Invalid GLSL version in shading_language_version()"),
    // yet compiles #version 110; the version number decides, not the missing string.
    if (c.glsl_major == 0 && atLeast(2, 0) && gl.CreateShader) c.glsl_major = 1, c.glsl_minor = 10;
    c.shaders = (c.glsl_major > 1 || (c.glsl_major == 1 && c.glsl_minor >= 10)) && gl.CreateShader && gl.LinkProgram;
    c.glsl_330 = c.shaders && (c.glsl_major > 3 || (c.glsl_major == 3 && c.glsl_minor >= 30));
    c.framebuffer_object = (atLeast(3, 0) || has("GL_ARB_framebuffer_object")) && gl.GenFramebuffers;
    c.texture_float = atLeast(3, 0) || has("GL_ARB_texture_float");
    c.texture_integer = atLeast(3, 0) || has("GL_EXT_texture_integer");
    c.depth_texture = atLeast(1, 4) || has("GL_ARB_depth_texture");
    c.occlusion_query = (atLeast(1, 5) || has("GL_ARB_occlusion_query")) && gl.BeginQuery;
    c.timer_query = (atLeast(3, 3) || has("GL_ARB_timer_query")) && gl.QueryCounter;
    c.compute_shader = atLeast(4, 3) || has("GL_ARB_compute_shader");
    c.pixel_buffer_object = (atLeast(2, 1) || has("GL_ARB_pixel_buffer_object")) && gl.BindBuffer;
    c.vertex_array_object = (atLeast(3, 0) || has("GL_ARB_vertex_array_object")) && gl.GenVertexArrays;
    c.clip_control = (atLeast(4, 5) || has("GL_ARB_clip_control")) && gl.ClipControl;
    c.depth_buffer_float = atLeast(3, 0) || has("GL_ARB_depth_buffer_float");
    c.texture_multisample = (atLeast(3, 2) || has("GL_ARB_texture_multisample")) && gl.TexImage2DMultisample &&
                            gl.GetMultisamplefv;
    c.sample_shading = (atLeast(4, 0) || has("GL_ARB_sample_shading")) && gl.MinSampleShading;

    c.fixed_function = !c.core_profile && gl.MatrixMode && gl.VertexPointer && gl.Color4ub;
    c.default_framebuffer = context.hasDefaultFramebuffer();

    c.max_texture_size = getInt(gl, GL_MAX_TEXTURE_SIZE);
    GLint viewport[2] = {0, 0};
    gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    c.max_viewport_width = viewport[0];
    c.max_viewport_height = viewport[1];
    if (c.framebuffer_object) {
        c.max_renderbuffer_size = getInt(gl, GL_MAX_RENDERBUFFER_SIZE);
        c.max_color_attachments = getInt(gl, GL_MAX_COLOR_ATTACHMENTS);
    }
    c.max_draw_buffers = (atLeast(2, 0) || has("GL_ARB_draw_buffers")) ? getInt(gl, GL_MAX_DRAW_BUFFERS) : 1;
    if (c.texture_multisample) {
        const int max_samples = getInt(gl, GL_MAX_SAMPLES);
        c.max_color_texture_samples = std::min(max_samples, getInt(gl, GL_MAX_COLOR_TEXTURE_SAMPLES));
        c.max_depth_texture_samples = std::min(max_samples, getInt(gl, GL_MAX_DEPTH_TEXTURE_SAMPLES));
    }
    gl::drainErrors(gl);  // queries a profile lacks may raise GL_INVALID_ENUM; they are answered above

    std::string env_mask;
    if (const char* e = std::getenv("SYNVIS_DISABLE")) env_mask = e;
    const std::string full_mask = mask + (mask.empty() || env_mask.empty() ? "" : ",") + env_mask;
    const std::string bad = applyCapabilityMask(c, full_mask);
    if (!bad.empty()) return badInput("capability mask '" + full_mask + "' (from SessionOptions::disable and SYNVIS_DISABLE): " + bad);
    return c;
}

}  // namespace synvis
