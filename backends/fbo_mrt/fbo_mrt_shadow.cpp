// fbo-mrt's shadow maps: the casters' depths into a depth texture through its own framebuffer
// object, drawn by the scene program with colour writes off (so cut-outs discard alike).
#include <glm/gtc/type_ptr.hpp>

#include "backends/fbo_mrt/fbo_mrt_device.hpp"
#include "backends/gl/scene_shader.hpp"
#include <synvis/scene.hpp>

namespace synvis {

GLuint FboMrtDevice::shadowTextureName(rhi::TextureId id) const {
    for (const ShadowSlot& slot : shadow_slots_)
        if (id && slot.texture == id) return textures_[id].name;
    return 0;
}

void FboMrtDevice::releaseShadowSlots() {
    for (ShadowSlot& slot : shadow_slots_) {
        if (slot.framebuffer) gl_.DeleteFramebuffers(1, &slot.framebuffer);
        if (slot.texture) {
            gl_.DeleteTextures(1, &textures_[slot.texture].name);
            textures_[slot.texture] = {};
        }
        slot = {};
    }
}

Result<rhi::TextureId> FboMrtDevice::drawShadowMap(const rhi::ShadowMapPassDesc& pass) {
    if (pass.slot < 0 || pass.slot > 1 || pass.size < 1 || !scene_)
        return internalError("fbo-mrt: shadow-map pass '" + pass.label + "' without a scene, slot or size");
    ShadowSlot& slot = shadow_slots_[pass.slot];
    if (slot.size != pass.size) {
        if (slot.framebuffer) gl_.DeleteFramebuffers(1, &slot.framebuffer);
        if (slot.texture) {
            gl_.DeleteTextures(1, &textures_[slot.texture].name);
            textures_[slot.texture] = {};
        }
        slot = {};
        auto name = gl::createShadowMapTexture(gl_, pass.size, "fbo-mrt");
        if (!name) return name.error();
        textures_.push_back({*name, rhi::TextureFormat::Depth24, pass.size, pass.size});
        slot.texture = rhi::TextureId(textures_.size() - 1);
        slot.size = pass.size;
        gl_.GenFramebuffers(1, &slot.framebuffer);
        gl_.BindFramebuffer(GL_FRAMEBUFFER, slot.framebuffer);
        gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, *name, 0);
        gl_.DrawBuffer(GL_NONE);
        gl_.ReadBuffer(GL_NONE);
        if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            return glFailure("fbo-mrt: a depth-only " + std::to_string(pass.size) + "x" + std::to_string(pass.size) +
                             " framebuffer for the shadow map is incomplete on this driver");
    }
    gl_.BindFramebuffer(GL_FRAMEBUFFER, slot.framebuffer);
    gl::beginShadowMapPass(gl_, pass);
    gl_.UseProgram(scene_program_);
    rhi::ScenePassDesc depth_only;  // no fog, no shadow map: only coverage and cut-outs matter
    depth_only.fog = false;
    gl::setPassUniforms(gl_, scene_uniforms_, lighting_, depth_only, 0);
    for (const rhi::ObjectDraw& draw : pass.casters) {
        if (draw.object < 0 || draw.object >= int(scene_->objects.size())) {
            gl::endShadowMapPass(gl_);
            return internalError("fbo-mrt: shadow-map pass '" + pass.label + "' draws a missing object");
        }
        gl::setObjectUniforms(gl_, scene_uniforms_, *scene_, draw, scene_textures_, false);
        const MeshRecord& mesh = meshes_[std::size_t(scene_->objects[std::size_t(draw.object)].mesh)];
        gl_.BindVertexArray(mesh.vertex_array);
        gl_.DrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
        ++counters_.draw_calls;
    }
    gl_.BindVertexArray(0);
    gl::endShadowMapPass(gl_);
    counters_.pixels_touched += pass.scissor ? pass.scissor->area() : (long long)pass.size * pass.size;
    ++counters_.passes;
    ++counters_.shadow_maps;
    SYNVIS_TRY(checkErrors(pass.label.c_str()));
    return slot.texture;
}

}  // namespace synvis
