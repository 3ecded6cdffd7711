// rtt-copy's scene: meshes in vertex buffers (GL 1.5), drawn with the GLSL 1.10 scene shader
// into the drawable once per attachment, each copied into its texture; shadow maps the same way,
// depth only, copied into depth textures.
#include <glm/gtc/type_ptr.hpp>

#include "backends/gl/scene_shader.hpp"
#include "backends/rtt_copy/rtt_copy_device.hpp"
#include <synvis/scene.hpp>

namespace synvis {

using gl::uploadBuffer;

void RttCopyDevice::releaseScene() {
    for (MeshRecord& m : meshes_) gl_.DeleteBuffers(4, m.buffers);
    meshes_.clear();
    if (!scene_textures_.empty()) gl_.DeleteTextures(GLsizei(scene_textures_.size()), scene_textures_.data());
    scene_textures_.clear();
    scene_ = nullptr;
}

Status RttCopyDevice::uploadScene(const Scene& scene) {
    SYNVIS_TRY(context_.makeCurrent());
    releaseScene();
    for (const MeshData& mesh : scene.meshes) {
        MeshRecord m;
        const std::vector<glm::vec2> uvs = gl::uvsOrZeros(mesh);
        m.buffers[0] = uploadBuffer(gl_, GL_ARRAY_BUFFER, mesh.positions);
        m.buffers[1] = uploadBuffer(gl_, GL_ARRAY_BUFFER, mesh.normals);
        m.buffers[2] = uploadBuffer(gl_, GL_ARRAY_BUFFER, uvs);
        m.buffers[3] = uploadBuffer(gl_, GL_ELEMENT_ARRAY_BUFFER, mesh.indices);
        m.index_count = GLsizei(mesh.indices.size());
        meshes_.push_back(m);
    }
    gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
    gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    scene_textures_ = gl::uploadSceneTextures(gl_, scene);
    scene_ = &scene;
    lighting_ = lightingOf(scene);
    return checkErrors("rtt-copy: uploading the scene");
}

Status RttCopyDevice::drawObjects(const rhi::ScenePassDesc& pass, bool write_id) {
    const GLuint shadow_texture = shadowTextureName(pass.shadow_map);
    if (pass.shadow_map && !shadow_texture)
        return internalError("rtt-copy: scene pass '" + pass.label + "' names a shadow map that does not exist");
    gl_.UseProgram(scene_program_);
    gl::setPassUniforms(gl_, scene_uniforms_, lighting_, pass, shadow_texture);
    gl_.Uniform1i(scene_uniforms_.write_id, write_id ? 1 : 0);
    for (GLuint a = 0; a < 3; ++a) gl_.EnableVertexAttribArray(a);
    for (const rhi::ObjectDraw& draw : pass.draws) {
        const Object& object = scene_->objects[std::size_t(draw.object)];
        const Material& material = scene_->materials[std::size_t(object.material)];
        gl::setObjectUniforms(gl_, scene_uniforms_, *scene_, draw, scene_textures_, shadow_texture != 0);
        // Translucent: blended in colour passes only (an averaged ID is a wrong ID); no depth written.
        const bool translucent = material.alpha < 1.0f;
        if (translucent && !write_id) {
            gl_.Enable(GL_BLEND);
            gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        } else {
            gl_.Disable(GL_BLEND);
        }
        gl_.DepthMask(translucent ? GL_FALSE : GL_TRUE);
        const MeshRecord& mesh = meshes_[std::size_t(object.mesh)];
        gl_.BindBuffer(GL_ARRAY_BUFFER, mesh.buffers[0]);
        gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        gl_.BindBuffer(GL_ARRAY_BUFFER, mesh.buffers[1]);
        gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        gl_.BindBuffer(GL_ARRAY_BUFFER, mesh.buffers[2]);
        gl_.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
        gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.buffers[3]);
        gl_.DrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
        ++counters_.draw_calls;
    }
    for (GLuint a = 0; a < 3; ++a) gl_.DisableVertexAttribArray(a);
    gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
    gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    gl_.Disable(GL_BLEND);
    gl_.DepthMask(GL_TRUE);
    return {};
}

Status RttCopyDevice::drawScene(rhi::RenderTargetId id, const rhi::ScenePassDesc& pass) {
    if (id == 0 || id >= targets_.size() || !targets_[id].live || !scene_)
        return internalError("rtt-copy: scene pass '" + pass.label + "' without a target or scene");
    for (const rhi::ObjectDraw& draw : pass.draws)
        if (draw.object < 0 || draw.object >= int(scene_->objects.size()))
            return internalError("rtt-copy: scene pass '" + pass.label + "' draws a missing object");
    const TargetRecord& rt = targets_[id];
    SYNVIS_TRY(ensureDrawable(rt.width, rt.height));
    const rhi::Rect region = pass.scissor.value_or(rhi::Rect{0, 0, rt.width, rt.height});
    gl_.Viewport(0, 0, rt.width, rt.height);
    gl_.Enable(GL_SCISSOR_TEST);
    gl_.Scissor(region.x, region.y, region.width, region.height);
    gl_.DepthMask(GL_TRUE);
    gl_.DepthFunc(GL_LESS);
    if (rt.depth)
        gl_.Enable(GL_DEPTH_TEST);
    else
        gl_.Disable(GL_DEPTH_TEST);
    // MRT emulated: the same draws once per attachment, each copied into its texture.
    for (std::size_t i = 0; i < rt.colors.size(); ++i) {
        const rhi::AttachmentRole role = rt.colors[i].role;
        if (role == rhi::AttachmentRole::ShaderOutput) continue;
        const glm::vec4 clear = role == rhi::AttachmentRole::ShadedColor ? pass.clear_color : glm::vec4(0.0f);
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

GLuint RttCopyDevice::shadowTextureName(rhi::TextureId id) const {
    for (const ShadowSlot& slot : shadow_slots_)
        if (id && slot.texture == id) return textures_[id].name;
    return 0;
}

Result<rhi::TextureId> RttCopyDevice::drawShadowMap(const rhi::ShadowMapPassDesc& pass) {
    if (pass.slot < 0 || pass.slot > 1 || pass.size < 1 || !scene_)
        return internalError("rtt-copy: shadow-map pass '" + pass.label + "' without a scene, slot or size");
    for (const rhi::ObjectDraw& draw : pass.casters)
        if (draw.object < 0 || draw.object >= int(scene_->objects.size()))
            return internalError("rtt-copy: shadow-map pass '" + pass.label + "' draws a missing object");
    ShadowSlot& slot = shadow_slots_[pass.slot];
    if (slot.size != pass.size) {
        if (slot.texture) {
            gl_.DeleteTextures(1, &textures_[slot.texture].name);
            textures_[slot.texture] = {};
            if (mirror_.texture == slot.texture) mirror_ = {};
        }
        slot = {};
        auto name = gl::createShadowMapTexture(gl_, pass.size, "rtt-copy");
        if (!name) return name.error();
        textures_.push_back({*name, rhi::TextureFormat::Depth24, pass.size, pass.size});
        slot = {rhi::TextureId(textures_.size() - 1), pass.size};
    }
    SYNVIS_TRY(ensureDrawable(pass.size, pass.size));
    gl::beginShadowMapPass(gl_, pass);
    rhi::ScenePassDesc depth_only;  // no fog, no shadow map: only coverage and cut-outs matter
    depth_only.label = pass.label;
    depth_only.fog = false;
    depth_only.draws = pass.casters;
    const Status drawn = drawObjects(depth_only, false);
    gl::endShadowMapPass(gl_);
    SYNVIS_TRY(drawn);
    copyDrawableInto(slot.texture, pass.scissor.value_or(rhi::Rect{0, 0, pass.size, pass.size}));
    counters_.pixels_touched += pass.scissor ? pass.scissor->area() : (long long)pass.size * pass.size;
    ++counters_.passes;
    ++counters_.shadow_maps;
    SYNVIS_TRY(checkErrors(pass.label.c_str()));
    return slot.texture;
}

}  // namespace synvis
