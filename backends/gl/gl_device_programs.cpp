// DeviceBase's programs: the scene program, full-screen programs and passes (and occlusion counts
// around them), and the refusals of a device without shaders.
#include "backends/gl/gl_device_base.hpp"
#include "backends/gl/gl_program.hpp"
#include "core/rhi/shader_sources.hpp"

namespace synvis::gl {

Status DeviceBase::buildSceneProgram(const std::string& label, GlslDialect dialect,
                                     const std::vector<rhi::ShaderOutput>& outputs,
                                     const std::vector<std::string>& defines) {
    const ProgramSources scene{label,
                               glslPreamble(dialect, ShaderStage::Vertex, {}),
                               glslPreamble(dialect, ShaderStage::Fragment, outputs, defines),
                               shaderSource("scene_vertex"),
                               shaderSource("scene_fragment"),
                               {{"a_position", 0}, {"a_normal", 1}, {"a_uv", 2}},
                               {}};
    auto program = buildProgram(gl_, scene);
    if (!program) return program.error();
    scene_program_ = *program;
    scene_uniforms_ = SceneShaderUniforms::lookUp(gl_, scene_program_);
    return {};
}

Result<rhi::ProgramId> DeviceBase::buildFullscreenProgram(const rhi::ProgramDesc& desc, GlslDialect dialect,
                                                          const std::string& label,
                                                          const std::vector<std::string>& defines) {
    SYNVIS_TRY(context_.makeCurrent());
    const ProgramSources sources{label,
                                 glslPreamble(dialect, ShaderStage::Vertex, {}),
                                 glslPreamble(dialect, ShaderStage::Fragment, desc.outputs, defines),
                                 shaderSource("fullscreen_vertex"),
                                 desc.fragment_source,
                                 {{"a_corner", 0}},
                                 {}};
    return keepProgram(buildProgram(gl_, sources));
}

Result<rhi::ProgramId> DeviceBase::keepProgram(Result<GLuint> program) {
    if (!program) return program.error();
    programs_.push_back(*program);
    return rhi::ProgramId(programs_.size() - 1);
}

GLuint DeviceBase::programName(rhi::ProgramId id) const { return id < programs_.size() ? programs_[id] : 0; }

Status DeviceBase::bindPassTextures(GLuint program, const std::string& label,
                                    const std::vector<rhi::TextureBinding>& textures) {
    for (std::size_t unit = 0; unit < textures.size(); ++unit) {
        const TextureRecord* t = texture(textures[unit].texture);
        if (!t) return internalError(where("pass '" + label + "' binds a dead texture to " + textures[unit].sampler));
        gl_.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
        gl_.BindTexture(GL_TEXTURE_2D, t->name);
        gl_.Uniform1i(gl_.GetUniformLocation(program, textures[unit].sampler.c_str()), GLint(unit));
    }
    gl_.ActiveTexture(GL_TEXTURE0);  // the bindings stay on their units
    return {};
}

Result<GLuint> DeviceBase::beginFullscreenPass(const rhi::FullscreenPassDesc& pass) {
    const GLuint program = programName(pass.program);
    if (!program) return internalError(where("full-screen pass '" + pass.label + "' names no live program"));
    gl_.Disable(GL_DEPTH_TEST);
    gl_.Disable(GL_BLEND);
    gl_.Disable(GL_SCISSOR_TEST);
    gl_.Viewport(pass.viewport.x, pass.viewport.y, pass.viewport.width, pass.viewport.height);
    gl_.UseProgram(program);
    SYNVIS_TRY(bindPassTextures(program, pass.label, pass.textures));
    for (const rhi::Uniform& u : pass.uniforms) setUniform(gl_, program, u);
    return program;
}

Status DeviceBase::endFullscreenPass(const rhi::FullscreenPassDesc& pass) {
    counters_.pixels_touched += pass.viewport.area();
    ++counters_.passes;
    ++counters_.draw_calls;
    return checkErrors(pass.label.c_str());
}

Result<rhi::ProgramId> DeviceBase::createProgram(const rhi::ProgramDesc& desc) {
    return unavailable(where("runs no shaders (program '" + desc.name + "'): it compares on the CPU"));
}

Status DeviceBase::drawFullscreen(rhi::RenderTargetId, const rhi::FullscreenPassDesc& pass) {
    return unavailable(where("runs no shaders (pass '" + pass.label + "'): it compares on the CPU"));
}

Result<std::uint64_t> DeviceBase::countSamples(rhi::RenderTargetId target, const rhi::FullscreenPassDesc& pass) {
    return sample_counter_.count(gl_, caps_.occlusion_query, caps_.timer_query, name_,
                                 [&] { return drawFullscreen(target, pass); });
}

}  // namespace synvis::gl
