// DeviceBase's scene: the upload (meshes as the device keeps them, textures, lighting), the checks
// every scene pass starts with, and the two shadow-map slots.
#include <synvis/scene.hpp>

#include "backends/gl/gl_device_base.hpp"

namespace synvis::gl {

Status DeviceBase::uploadScene(const Scene& scene, const std::vector<MeshLevels>& levels) {
    SYNVIS_TRY(context_.makeCurrent());
    releaseScene();
    if (!levels.empty() && levels.size() != scene.meshes.size())
        return internalError(where("uploading the scene: levels of detail for " + std::to_string(levels.size()) +
                                   " meshes, the scene has " + std::to_string(scene.meshes.size())));
    levels_ = levels;
    static const MeshLevels kNoLevels;
    if (mesh_storage_ != MeshStorage::ClientArrays)
        for (std::size_t m = 0; m < scene.meshes.size(); ++m)
            meshes_.push_back(uploadMesh(gl_, scene.meshes[m], levels_.empty() ? kNoLevels : levels_[m],
                                         mesh_storage_ == MeshStorage::VertexArrays));
    scene_textures_ = uploadSceneTextures(gl_, scene);
    scene_ = &scene;
    lighting_ = lightingOf(scene);
    return checkErrors(where("uploading the scene").c_str());
}

void DeviceBase::releaseScene() {
    for (MeshBuffers& mesh : meshes_) releaseMesh(gl_, mesh);
    meshes_.clear();
    if (!scene_textures_.empty()) gl_.DeleteTextures(GLsizei(scene_textures_.size()), scene_textures_.data());
    scene_textures_.clear();
    scene_ = nullptr;
    levels_.clear();
}

Result<const TargetRecord*> DeviceBase::scenePassTarget(rhi::RenderTargetId id, const rhi::ScenePassDesc& pass) const {
    const TargetRecord* rt = target(id);
    if (!rt || !scene_) return internalError(where("scene pass '" + pass.label + "' without a target or scene"));
    for (const rhi::ObjectDraw& draw : pass.draws)
        if (draw.object < 0 || draw.object >= int(scene_->objects.size()))
            return internalError(where("scene pass '" + pass.label + "' draws a missing object"));
    return rt;
}

Result<DeviceBase::AttachmentPasses> DeviceBase::beginAttachmentPasses(
    rhi::RenderTargetId id, const rhi::ScenePassDesc& pass, const std::function<Status(int, int)>& bind_surface) {
    auto found = scenePassTarget(id, pass);
    if (!found) return found.error();
    const TargetRecord& rt = **found;
    SYNVIS_TRY(bind_surface(rt.width, rt.height));
    const rhi::Rect region = pass.scissor.value_or(rhi::Rect{0, 0, rt.width, rt.height});
    const rhi::Rect view = pass.viewport.value_or(rhi::Rect{0, 0, rt.width, rt.height});
    gl_.Viewport(view.x, view.y, view.width, view.height);
    gl_.Enable(GL_SCISSOR_TEST);
    gl_.Scissor(region.x, region.y, region.width, region.height);
    gl_.DepthMask(GL_TRUE);
    gl_.DepthFunc(GL_LESS);
    if (rt.depth)
        gl_.Enable(GL_DEPTH_TEST);
    else
        gl_.Disable(GL_DEPTH_TEST);
    return AttachmentPasses{&rt, region};
}

const Material& DeviceBase::materialOf(const rhi::ObjectDraw& draw) const {
    return scene_->materials[std::size_t(scene_->objects[std::size_t(draw.object)].material)];
}

void DeviceBase::drawObjectMesh(const rhi::ObjectDraw& draw, bool shadowed) {
    setObjectUniforms(gl_, scene_uniforms_, *scene_, draw, scene_textures_, shadowed);
    drawMesh(gl_, meshes_[std::size_t(scene_->objects[std::size_t(draw.object)].mesh)], draw.level);
    ++counters_.draw_calls;
}

// ---- shadow maps ------------------------------------------------------------------------------

Result<ShadowSlot*> DeviceBase::shadowSlotFor(const rhi::ShadowMapPassDesc& pass) {
    if (pass.slot < 0 || pass.slot > 1 || pass.size < 1 || !scene_)
        return internalError(where("shadow-map pass '" + pass.label + "' without a scene, slot or size"));
    if (!caps_.depth_texture)
        return unavailable(where("shadows need depth textures (GL 1.4 / ARB_depth_texture), which this context "
                                 "lacks; set \"shadows\": false to render without them"));
    for (const rhi::ObjectDraw& draw : pass.casters)
        if (draw.object < 0 || draw.object >= int(scene_->objects.size()))
            return internalError(where("shadow-map pass '" + pass.label + "' draws a missing object"));
    ShadowSlot& slot = shadow_slots_[pass.slot];
    if (slot.size != pass.size) {
        releaseShadowSlot(slot);
        auto name = createShadowMapTexture(gl_, pass.size, name_);
        if (!name) return name.error();
        slot.texture = keepTexture({*name, rhi::TextureFormat::Depth24, pass.size, pass.size});
        slot.size = pass.size;
    }
    return &slot;
}

Result<rhi::TextureId> DeviceBase::finishShadowMapPass(const rhi::ShadowMapPassDesc& pass, const ShadowSlot& slot) {
    counters_.pixels_touched += pass.scissor ? pass.scissor->area() : (long long)pass.size * pass.size;
    ++counters_.passes;
    ++counters_.shadow_maps;
    SYNVIS_TRY(checkErrors(pass.label.c_str()));
    return slot.texture;
}

GLuint DeviceBase::shadowTextureName(rhi::TextureId id) const {
    for (const ShadowSlot& slot : shadow_slots_)
        if (id && slot.texture == id) return texture(id) ? texture(id)->name : 0;
    return 0;
}

void DeviceBase::releaseShadowSlot(ShadowSlot& slot) {
    if (slot.framebuffer) gl_.DeleteFramebuffers(1, &slot.framebuffer);
    releaseTexture(slot.texture);
    slot = {};
}

}  // namespace synvis::gl
