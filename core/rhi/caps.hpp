// One plain capabilities struct, filled once per context; algorithms and the planner read
// these, never a back end's name.
#pragma once
#include <string>
#include <vector>

namespace synvis {

struct Caps {
    std::string vendor, renderer, version;  // glGetString, verbatim
    int gl_major = 0, gl_minor = 0;
    int glsl_major = 0, glsl_minor = 0;  // 0.0 when there are no shaders
    bool core_profile = false;

    bool shaders = false;             // GLSL >= 1.10 usable
    bool framebuffer_object = false;  // GL 3.0 / ARB_framebuffer_object
    bool texture_float = false;       // GL 3.0 / ARB_texture_float
    bool texture_integer = false;     // GL 3.0 / EXT_texture_integer (exact uint counts)
    bool depth_texture = false;       // GL 1.4 / ARB_depth_texture
    bool occlusion_query = false;     // GL 1.5 / ARB_occlusion_query
    bool timer_query = false;         // GL 3.3 / ARB_timer_query
    bool compute_shader = false;      // GL 4.3 / ARB_compute_shader
    bool pixel_buffer_object = false; // GL 2.1 / ARB_pixel_buffer_object
    bool vertex_array_object = false; // GL 3.0 / ARB_vertex_array_object
    bool glsl_330 = false;            // GLSL 3.30 (the fbo-mrt dialect)
    bool fixed_function = false;      // a compatibility context with the GL 1.x pipeline
    bool default_framebuffer = false; // the context has a drawable (pbuffer, OSMesa buffer, window)
    bool clip_control = false;        // GL 4.5 / ARB_clip_control (glClipControl: [0, 1] clip depth)
    bool depth_buffer_float = false;  // GL 3.0 / ARB_depth_buffer_float (GL_DEPTH_COMPONENT32F)
    bool texture_multisample = false; // GL 3.2 / ARB_texture_multisample (sampler2DMS, texelFetch per sample)
    bool sample_shading = false;      // GL 4.0 / ARB_sample_shading (a fragment per sample, glMinSampleShading)

    int max_texture_size = 0;
    int max_renderbuffer_size = 0;
    int max_viewport_width = 0, max_viewport_height = 0;
    int max_color_attachments = 0;
    int max_draw_buffers = 0;
    // The most samples a multisampled texture may have: colour (GL_MAX_COLOR_TEXTURE_SAMPLES) and
    // depth (GL_MAX_DEPTH_TEXTURE_SAMPLES), both also bounded by GL_MAX_SAMPLES; 0 without
    // texture_multisample.
    int max_color_texture_samples = 0, max_depth_texture_samples = 0;

    std::vector<std::string> disabled;  // removed by the capability mask (SYNVIS_DISABLE)

    // Largest W and H a render target may have here (renderbuffers' limit included where there are FBOs).
    int maxTargetWidth() const;
    int maxTargetHeight() const;
    // The same for a device that draws into no renderbuffer (the drawable, copied into textures).
    int maxTextureTargetWidth() const;
    int maxTextureTargetHeight() const;
    std::string versionLine() const;  // "GL 4.5 (compat), GLSL 4.50, llvmpipe"
};

// Names the capability mask understands, e.g. "framebuffer_object", "texture_float".
const std::vector<std::string>& maskableCapabilityNames();

// Removes the capabilities named in `mask` ("a,b,c"); unknown names are an error message.
// Returns an empty string on success.
std::string applyCapabilityMask(Caps& caps, const std::string& mask);

}  // namespace synvis
