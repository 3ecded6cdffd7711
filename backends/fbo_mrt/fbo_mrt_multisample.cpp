// fbo-mrt's multisampled attachments (GL 3.2 / ARB_texture_multisample): which sample counts this
// context draws and where it puts the samples, each render target's multisampled twin, and the pass
// that writes each sample of the twin into its own texel of the target (shaders/unpack_samples.glsl),
// after which compares, reductions and read-backs read samples as they read pixels.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <set>

#include "backends/fbo_mrt/fbo_mrt_device.hpp"
#include "backends/gl/gl_formats.hpp"
#include "core/rhi/shader_sources.hpp"

namespace synvis {
namespace {

// The counts `--samples` has beyond one.
constexpr int kCounts[] = {2, 4, 8, 16};

GLuint multisampledTexture(const gl::Functions& gl, int samples, GLint internal, int width, int height) {
    GLuint name = 0;
    gl.GenTextures(1, &name);
    gl.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, name);
    // Fixed sample locations: every texture of a target, and every pixel, has the same pattern.
    gl.TexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GLenum(internal), width, height, GL_TRUE);
    gl.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    return name;
}

// A whole block of the grid, as the twin's pixels; nothing where `r` is not whole blocks.
std::optional<rhi::Rect> inPixels(const rhi::Rect& r, const rhi::MultisampleGrid& g) {
    const auto whole = [](int v, int step) { return v % step == 0; };
    if (!whole(r.x, g.columns) || !whole(r.width, g.columns) || !whole(r.y, g.rows) || !whole(r.height, g.rows))
        return std::nullopt;
    return rhi::Rect{r.x / g.columns, r.y / g.rows, r.width / g.columns, r.height / g.rows};
}

}  // namespace

std::vector<rhi::MultisamplePattern> FboMrtDevice::probeMultisamplePatterns() {
    std::vector<rhi::MultisamplePattern> patterns;
    if (!caps_.texture_multisample) return patterns;
    const GLint depth_internal = gl::glFormatOf(rhi::depthTextureFormat(declaration_.scene_depth)).internal;
    GLuint framebuffer = 0;
    gl_.GenFramebuffers(1, &framebuffer);
    for (int n : kCounts) {
        if (n > caps_.max_color_texture_samples || n > caps_.max_depth_texture_samples) continue;
        // As a scene pass's twin has them: colour and depth, both with n samples.
        const GLuint color = multisampledTexture(gl_, n, GL_RGBA8, 4, 4);
        const GLuint depth = multisampledTexture(gl_, n, depth_internal, 4, 4);
        GLint color_samples = 0, depth_samples = 0;
        gl_.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, color);
        gl_.GetTexLevelParameteriv(GL_TEXTURE_2D_MULTISAMPLE, 0, GL_TEXTURE_SAMPLES, &color_samples);
        gl_.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, depth);
        gl_.GetTexLevelParameteriv(GL_TEXTURE_2D_MULTISAMPLE, 0, GL_TEXTURE_SAMPLES, &depth_samples);
        gl_.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
        gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, color, 0);
        gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D_MULTISAMPLE, depth, 0);
        rhi::MultisamplePattern pattern{n, {}};
        // A context may give more samples than asked (the next count it has): such a count is not n.
        if (color_samples == n && depth_samples == n &&
            gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE) {
            std::set<std::array<float, 2>> distinct;
            for (int i = 0; i < n; ++i) {
                GLfloat at[2] = {-1.0f, -1.0f};
                gl_.GetMultisamplefv(GL_SAMPLE_POSITION, GLuint(i), at);
                pattern.positions.push_back({at[0], at[1]});
                distinct.insert({at[0], at[1]});
            }
            const bool inside = std::all_of(pattern.positions.begin(), pattern.positions.end(), [](const auto& p) {
                return p[0] >= 0.0f && p[0] < 1.0f && p[1] >= 0.0f && p[1] < 1.0f;
            });
            // n samples at n places in the pixel, or it is not what a count in samples means.
            if (int(distinct.size()) == n && inside) patterns.push_back(std::move(pattern));
        }
        gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
        gl_.DeleteTextures(1, &color);
        gl_.DeleteTextures(1, &depth);
    }
    gl_.DeleteFramebuffers(1, &framebuffer);
    gl::drainErrors(gl_);  // a count the context refuses raises an error, answered above
    return patterns;
}

Status FboMrtDevice::createMultisampledTwin(gl::TargetRecord& rt, const rhi::RenderTargetDesc& desc) {
    gl::MultisampledTwin& twin = rt.multisampled;
    twin.grid = desc.multisample;
    const int n = desc.multisample.samples();
    twin.width = (desc.width + twin.grid.columns - 1) / twin.grid.columns;
    twin.height = (desc.height + twin.grid.rows - 1) / twin.grid.rows;
    gl_.GenFramebuffers(1, &twin.framebuffer);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, twin.framebuffer);
    for (std::size_t i = 0; i < desc.colors.size(); ++i) {
        const rhi::AttachmentRole role = desc.colors[i].role;
        const bool scene_written = role == rhi::AttachmentRole::ShadedColor || role == rhi::AttachmentRole::ObjectId;
        twin.colors.push_back(scene_written ? multisampledTexture(gl_, n, gl::glFormatOf(desc.colors[i].format).internal,
                                                                  twin.width, twin.height)
                                            : 0);
        if (twin.colors.back())
            gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + i), GL_TEXTURE_2D_MULTISAMPLE,
                                     twin.colors.back(), 0);
    }
    if (desc.depth) {
        twin.depth = multisampledTexture(gl_, n, gl::glFormatOf(rhi::depthTextureFormat(declaration_.scene_depth)).internal, twin.width,
                                         twin.height);
        gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D_MULTISAMPLE, twin.depth, 0);
    }
    const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        return glFailure("fbo-mrt: the multisampled framebuffer of '" + desc.label + "' (" + std::to_string(n) +
                         " samples, " + std::to_string(twin.width) + "x" + std::to_string(twin.height) +
                         ") is incomplete (status 0x" + [&] {
                             char hex[16];
                             std::snprintf(hex, sizeof hex, "%04X", unsigned(status));
                             return std::string(hex);
                         }() + "); --sampling grid supersamples instead");
    return checkErrors("fbo-mrt: creating a multisampled render target");
}

Result<rhi::ScenePassDesc> FboMrtDevice::inTwinPixels(const rhi::ScenePassDesc& pass, const gl::TargetRecord& rt) const {
    const rhi::MultisampleGrid& grid = rt.multisampled.grid;
    const auto convert = [&](const std::optional<rhi::Rect>& r, const char* what) -> Result<std::optional<rhi::Rect>> {
        if (!r) return std::optional<rhi::Rect>{};
        auto pixels = inPixels(*r, grid);
        if (!pixels)
            return internalError("fbo-mrt: scene pass '" + pass.label + "': its " + what +
                                 " is not whole blocks of the " + std::to_string(grid.columns) + "x" +
                                 std::to_string(grid.rows) + " sample grid (the planner keeps them so)");
        return pixels;
    };
    rhi::ScenePassDesc out = pass;
    auto viewport = convert(pass.viewport.value_or(rhi::Rect{0, 0, rt.width, rt.height}), "viewport");
    if (!viewport) return viewport.error();
    out.viewport = *viewport;
    auto scissor = convert(pass.scissor, "scissor");
    if (!scissor) return scissor.error();
    out.scissor = *scissor;
    for (rhi::ObjectDraw& draw : out.draws) {
        auto draw_scissor = convert(draw.scissor, "draw's scissor");
        if (!draw_scissor) return draw_scissor.error();
        draw.scissor = *draw_scissor;
        auto draw_viewport = convert(draw.viewport, "draw's viewport");
        if (!draw_viewport) return draw_viewport.error();
        draw.viewport = *draw_viewport;
    }
    return out;
}

Result<GLuint> FboMrtDevice::unpackProgram(bool color, bool id, bool depth) {
    const int key = (color ? 1 : 0) | (id ? 2 : 0) | (depth ? 4 : 0);
    if (unpack_programs_[key]) return programName(unpack_programs_[key]);
    std::vector<std::string> defines;
    if (color) defines.push_back("SV_UNPACK_COLOR 1");
    if (id) defines.push_back("SV_UNPACK_ID 1");
    if (depth) defines.push_back("SV_UNPACK_DEPTH 1");
    const char* source = shaderSource("unpack_samples");
    if (!source) return internalError("fbo-mrt: no shader named 'unpack_samples' was embedded at build time");
    auto program = buildFullscreenProgram({"unpack_samples", source, {{"vec4", "o_color"}, {"vec4", "o_id"}}},
                                          gl::GlslDialect::Glsl330, "unpack samples", defines);
    if (!program) return program.error();
    unpack_programs_[key] = *program;
    return programName(*program);
}

Status FboMrtDevice::unpackSamples(const gl::TargetRecord& rt, const rhi::ScenePassDesc& pass) {
    const gl::MultisampledTwin& twin = rt.multisampled;
    GLuint color = 0, id = 0;
    GLenum buffers[2] = {GL_NONE, GL_NONE};
    for (std::size_t i = 0; i < rt.colors.size(); ++i) {
        if (rt.colors[i].role == rhi::AttachmentRole::ShadedColor) color = twin.colors[i], buffers[0] = GLenum(GL_COLOR_ATTACHMENT0 + i);
        if (rt.colors[i].role == rhi::AttachmentRole::ObjectId) id = twin.colors[i], buffers[1] = GLenum(GL_COLOR_ATTACHMENT0 + i);
    }
    // Only a depth that is read (a depth texture) is kept: a depth buffer serves the pass's own test.
    const bool depth = rt.depth_texture != 0 && twin.depth != 0;
    auto program = unpackProgram(color != 0, id != 0, depth);
    if (!program) return program.error();
    gl_.BindFramebuffer(GL_FRAMEBUFFER, rt.framebuffer);
    gl_.DrawBuffers(2, buffers);
    gl_.Viewport(0, 0, rt.width, rt.height);
    gl::scissorTo(gl_, pass.scissor);
    gl_.Disable(GL_BLEND);
    if (depth) {
        gl_.Enable(GL_DEPTH_TEST);
        gl_.DepthFunc(GL_ALWAYS);
        gl_.DepthMask(GL_TRUE);
    } else {
        gl_.Disable(GL_DEPTH_TEST);
    }
    gl_.UseProgram(*program);
    int unit = 0;
    const auto bind = [&](const char* sampler, GLuint texture) {
        if (!texture) return;
        gl_.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
        gl_.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, texture);
        gl_.Uniform1i(gl_.GetUniformLocation(*program, sampler), unit);
        ++unit;
    };
    bind("u_color", color);
    bind("u_id", id);
    bind("u_depth", depth ? twin.depth : 0);
    gl_.Uniform2i(gl_.GetUniformLocation(*program, "u_grid"), twin.grid.columns, twin.grid.rows);
    fullscreen_.draw(gl_);
    for (int u = unit - 1; u >= 0; --u) {
        gl_.ActiveTexture(GLenum(GL_TEXTURE0 + u));
        gl_.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    }
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.DepthFunc(declaration_.scene_depth == DepthFormat::ReversedFloat32 ? GL_GREATER : GL_LESS);
    gl_.Disable(GL_DEPTH_TEST);
    gl_.Disable(GL_SCISSOR_TEST);
    counters_.pixels_touched += pass.scissor ? pass.scissor->area() : (long long)rt.width * rt.height;
    ++counters_.passes;
    ++counters_.draw_calls;
    return checkErrors(("unpacking the samples of '" + pass.label + "'").c_str());
}

}  // namespace synvis
