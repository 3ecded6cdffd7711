// rtt-copy's scene: meshes in vertex buffers (GL 1.5, DeviceBase), drawn with the GLSL 1.10 scene
// shader into the drawable once per attachment, each copied into its texture; shadow maps the same
// way, depth only, copied into depth textures.
#include <synvis/scene.hpp>

#include "backends/rtt_copy/rtt_copy_device.hpp"

namespace synvis {

Status RttCopyDevice::drawObjects(const rhi::ScenePassDesc& pass, bool write_id) {
    const GLuint shadow_texture = shadowTextureName(pass.shadow_map);
    if (pass.shadow_map && !shadow_texture)
        return internalError("rtt-copy: scene pass '" + pass.label + "' names a shadow map that does not exist");
    gl_.UseProgram(scene_program_);
    gl::setPassUniforms(gl_, scene_uniforms_, lighting_, pass, shadow_texture);
    gl_.Uniform1i(scene_uniforms_.write_id, write_id ? 1 : 0);
    for (GLuint a = 0; a < 3; ++a) gl_.EnableVertexAttribArray(a);
    for (const rhi::ObjectDraw& draw : pass.draws) {
        // Translucent: blended in colour passes only (an averaged ID is a wrong ID); no depth written.
        const bool translucent = materialOf(draw).alpha < 1.0f;
        if (translucent && !write_id) {
            gl_.Enable(GL_BLEND);
            gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        } else {
            gl_.Disable(GL_BLEND);
        }
        gl_.DepthMask(translucent ? GL_FALSE : GL_TRUE);
        gl::applyDrawOverrides(gl_, draw);
        drawObjectMesh(draw, shadow_texture != 0);
    }
    for (GLuint a = 0; a < 3; ++a) gl_.DisableVertexAttribArray(a);
    gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
    gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    gl_.Disable(GL_BLEND);
    gl_.DepthMask(GL_TRUE);
    return {};
}

Status RttCopyDevice::drawScene(rhi::RenderTargetId id, const rhi::ScenePassDesc& pass) {
    auto passes = beginAttachmentPasses(id, pass, [&](int w, int h) { return ensureDrawable(w, h); });
    if (!passes) return passes.error();
    const gl::TargetRecord& rt = *passes->target;
    const rhi::Rect region = passes->region;
    // MRT emulated: the same draws once per attachment, each copied into its texture.
    for (std::size_t i = 0; i < rt.colors.size(); ++i) {
        const rhi::AttachmentRole role = rt.colors[i].role;
        if (role == rhi::AttachmentRole::ShaderOutput) continue;
        const glm::vec4 clear = role == rhi::AttachmentRole::ShadedColor ? pass.clear_color : glm::vec4(0.0f);
        // Draws with a scissor of their own (ObjectDraw::scissor) leave theirs set: each attachment
        // pass clears the pass's whole region again.
        gl_.Scissor(region.x, region.y, region.width, region.height);
        gl_.ClearColor(clear.r, clear.g, clear.b, clear.a);
        gl_.ClearDepth(1.0);
        gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        SYNVIS_TRY(drawObjects(pass, role == rhi::AttachmentRole::ObjectId));
        // Every attachment pass leaves the same depths: copy them once, after the first.
        if (rt.depth_texture && i == 0) copyDrawableInto(rt.depth_texture, region);
        copyDrawableInto(rt.textures[i], region);
        counters_.pixels_touched += region.area();
        ++counters_.passes;
    }
    gl_.Disable(GL_SCISSOR_TEST);
    return checkErrors(pass.label.c_str());
}

Result<rhi::TextureId> RttCopyDevice::drawShadowMap(const rhi::ShadowMapPassDesc& pass) {
    auto slot = shadowSlotFor(pass);
    if (!slot) return slot.error();
    SYNVIS_TRY(ensureDrawable(pass.size, pass.size));
    gl::beginShadowMapPass(gl_, pass);
    rhi::ScenePassDesc depth_only;  // no fog, no shadow map: only coverage and cut-outs matter
    depth_only.label = pass.label;
    depth_only.fog = false;
    depth_only.draws = pass.casters;
    const Status drawn = drawObjects(depth_only, false);
    gl::endShadowMapPass(gl_);
    SYNVIS_TRY(drawn);
    copyDrawableInto((*slot)->texture, pass.scissor.value_or(rhi::Rect{0, 0, pass.size, pass.size}));
    return finishShadowMapPass(pass, **slot);
}

}  // namespace synvis
