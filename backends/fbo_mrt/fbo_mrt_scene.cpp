// fbo-mrt's scene pass: shaded colour and object ID into their attachments at once (MRT), with
// depth, through the target's framebuffer object. Meshes live in vertex arrays (DeviceBase).
#include <glm/gtc/type_ptr.hpp>

#include <synvis/scene.hpp>

#include "backends/fbo_mrt/fbo_mrt_device.hpp"

namespace synvis {

Status FboMrtDevice::drawScene(rhi::RenderTargetId id, const rhi::ScenePassDesc& pass) {
    auto target = scenePassTarget(id, pass);
    if (!target) return target.error();
    const gl::TargetRecord& rt = **target;
    gl_.BindFramebuffer(GL_FRAMEBUFFER, rt.framebuffer);
    // Output 0 (colour) and output 1 (ID) go wherever this target keeps those roles.
    GLenum buffers[2] = {GL_NONE, GL_NONE};
    for (std::size_t i = 0; i < rt.colors.size(); ++i) {
        if (rt.colors[i].role == rhi::AttachmentRole::ShadedColor) buffers[0] = GLenum(GL_COLOR_ATTACHMENT0 + i);
        if (rt.colors[i].role == rhi::AttachmentRole::ObjectId) buffers[1] = GLenum(GL_COLOR_ATTACHMENT0 + i);
    }
    gl_.DrawBuffers(2, buffers);
    const rhi::Rect view = pass.viewport.value_or(rhi::Rect{0, 0, rt.width, rt.height});
    gl_.Viewport(view.x, view.y, view.width, view.height);
    gl::scissorTo(gl_, pass.scissor);
    gl_.Disable(GL_BLEND);  // an averaged ID is a wrong ID
    gl_.DepthMask(GL_TRUE);
    const GLfloat zero[4] = {0, 0, 0, 0};
    const GLfloat one = 1.0f;
    if (buffers[0] != GL_NONE) gl_.ClearBufferfv(GL_COLOR, 0, glm::value_ptr(pass.clear_color));
    if (buffers[1] != GL_NONE) gl_.ClearBufferfv(GL_COLOR, 1, zero);
    if (rt.depth) {
        gl_.ClearBufferfv(GL_DEPTH, 0, &one);
        gl_.Enable(GL_DEPTH_TEST);
        gl_.DepthFunc(GL_LESS);
    } else {
        gl_.Disable(GL_DEPTH_TEST);
    }

    gl_.UseProgram(scene_program_);
    const GLuint shadow_texture = shadowTextureName(pass.shadow_map);
    if (pass.shadow_map && !shadow_texture)
        return internalError("fbo-mrt: scene pass '" + pass.label + "' names a shadow map that does not exist");
    gl::setPassUniforms(gl_, scene_uniforms_, lighting_, pass, shadow_texture);
    for (const rhi::ObjectDraw& draw : pass.draws) {
        // Translucent: blended over what is behind in the colour output only (an averaged ID is a
        // wrong ID), and no depth written, so what lies behind keeps its own depth.
        const bool translucent = materialOf(draw).alpha < 1.0f;
        if (translucent) {
            gl_.Enablei(GL_BLEND, 0);
            gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        } else {
            gl_.Disablei(GL_BLEND, 0);
        }
        gl_.DepthMask(translucent ? GL_FALSE : GL_TRUE);
        gl::applyDrawOverrides(gl_, draw);
        drawObjectMesh(draw, shadow_texture != 0);
    }
    gl_.BindVertexArray(0);
    gl_.Disable(GL_SCISSOR_TEST);
    gl_.Disable(GL_BLEND);
    gl_.DepthMask(GL_TRUE);
    counters_.pixels_touched += pass.scissor ? pass.scissor->area() : (long long)rt.width * rt.height;
    ++counters_.passes;
    return checkErrors(pass.label.c_str());
}

}  // namespace synvis
