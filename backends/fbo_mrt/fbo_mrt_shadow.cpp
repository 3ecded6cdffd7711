// fbo-mrt's shadow maps: the casters' depths into the slot's depth texture through a framebuffer
// object of its own, drawn by the scene program with colour writes off (so cut-outs discard alike).
#include "backends/fbo_mrt/fbo_mrt_device.hpp"

namespace synvis {

Result<rhi::TextureId> FboMrtDevice::drawShadowMap(const rhi::ShadowMapPassDesc& pass) {
    auto slot = shadowSlotFor(pass);
    if (!slot) return slot.error();
    gl::ShadowSlot& s = **slot;
    if (!s.framebuffer) {  // a new slot: its depth-only framebuffer
        gl_.GenFramebuffers(1, &s.framebuffer);
        gl_.BindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
        gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, texture(s.texture)->name, 0);
        gl_.DrawBuffer(GL_NONE);
        gl_.ReadBuffer(GL_NONE);
        if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            return glFailure("fbo-mrt: a depth-only " + std::to_string(pass.size) + "x" + std::to_string(pass.size) +
                             " framebuffer for the shadow map is incomplete on this driver");
    }
    gl_.BindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
    gl::beginShadowMapPass(gl_, pass);
    gl_.UseProgram(scene_program_);
    rhi::ScenePassDesc depth_only;  // no fog, no shadow map: only coverage and cut-outs matter
    depth_only.fog = false;
    gl::setPassUniforms(gl_, scene_uniforms_, lighting_, depth_only, 0);
    for (const rhi::ObjectDraw& draw : pass.casters) drawObjectMesh(draw, false);
    gl_.BindVertexArray(0);
    gl::endShadowMapPass(gl_);
    return finishShadowMapPass(pass, s);
}

}  // namespace synvis
