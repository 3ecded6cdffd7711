// fbo-mrt's scene: meshes in vertex arrays, and the MRT scene pass.
#include <glm/gtc/type_ptr.hpp>

#include "backends/fbo_mrt/fbo_mrt_device.hpp"
#include "backends/gl/scene_shader.hpp"
#include <synvis/scene.hpp>

namespace synvis {

using gl::uploadBuffer;

void FboMrtDevice::releaseScene() {
    for (MeshRecord& m : meshes_) {
        gl_.DeleteBuffers(4, m.buffers);
        gl_.DeleteVertexArrays(1, &m.vertex_array);
    }
    meshes_.clear();
    if (!scene_textures_.empty()) gl_.DeleteTextures(GLsizei(scene_textures_.size()), scene_textures_.data());
    scene_textures_.clear();
    scene_ = nullptr;
}

Status FboMrtDevice::uploadScene(const Scene& scene) {
    SYNVIS_TRY(context_.makeCurrent());
    releaseScene();
    for (const MeshData& mesh : scene.meshes) {
        MeshRecord m;
        gl_.GenVertexArrays(1, &m.vertex_array);
        gl_.BindVertexArray(m.vertex_array);
        const std::vector<glm::vec2> uvs = gl::uvsOrZeros(mesh);
        m.buffers[0] = uploadBuffer(gl_, GL_ARRAY_BUFFER, mesh.positions);
        gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        m.buffers[1] = uploadBuffer(gl_, GL_ARRAY_BUFFER, mesh.normals);
        gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        m.buffers[2] = uploadBuffer(gl_, GL_ARRAY_BUFFER, uvs);
        gl_.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
        for (GLuint a = 0; a < 3; ++a) gl_.EnableVertexAttribArray(a);
        m.buffers[3] = uploadBuffer(gl_, GL_ELEMENT_ARRAY_BUFFER, mesh.indices);
        m.index_count = GLsizei(mesh.indices.size());
        meshes_.push_back(m);
    }
    gl_.BindVertexArray(0);
    scene_textures_ = gl::uploadSceneTextures(gl_, scene);
    scene_ = &scene;
    lighting_ = lightingOf(scene);
    return checkErrors("fbo-mrt: uploading the scene");
}

Status FboMrtDevice::drawScene(rhi::RenderTargetId id, const rhi::ScenePassDesc& pass) {
    const TargetRecord* rt = target(id);
    if (!rt || !scene_) return internalError("fbo-mrt: scene pass '" + pass.label + "' without a target or scene");
    gl_.BindFramebuffer(GL_FRAMEBUFFER, rt->framebuffer);
    // Output 0 (colour) and output 1 (ID) go wherever this target keeps those roles.
    GLenum buffers[2] = {GL_NONE, GL_NONE};
    for (std::size_t i = 0; i < rt->colors.size(); ++i) {
        if (rt->colors[i].role == rhi::AttachmentRole::ShadedColor) buffers[0] = GLenum(GL_COLOR_ATTACHMENT0 + i);
        if (rt->colors[i].role == rhi::AttachmentRole::ObjectId) buffers[1] = GLenum(GL_COLOR_ATTACHMENT0 + i);
    }
    gl_.DrawBuffers(2, buffers);
    gl_.Viewport(0, 0, rt->width, rt->height);
    if (pass.scissor) {
        gl_.Enable(GL_SCISSOR_TEST);
        gl_.Scissor(pass.scissor->x, pass.scissor->y, pass.scissor->width, pass.scissor->height);
    } else {
        gl_.Disable(GL_SCISSOR_TEST);
    }
    gl_.Disable(GL_BLEND);  // an averaged ID is a wrong ID
    gl_.DepthMask(GL_TRUE);
    const GLfloat zero[4] = {0, 0, 0, 0};
    const GLfloat one = 1.0f;
    if (buffers[0] != GL_NONE) gl_.ClearBufferfv(GL_COLOR, 0, glm::value_ptr(pass.clear_color));
    if (buffers[1] != GL_NONE) gl_.ClearBufferfv(GL_COLOR, 1, zero);
    if (rt->depth || rt->depth_texture) {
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
        if (draw.object < 0 || draw.object >= int(scene_->objects.size()))
            return internalError("fbo-mrt: scene pass '" + pass.label + "' draws a missing object");
        const Object& object = scene_->objects[std::size_t(draw.object)];
        const Material& material = scene_->materials[std::size_t(object.material)];
        gl::setObjectUniforms(gl_, scene_uniforms_, *scene_, draw, scene_textures_, shadow_texture != 0);
        // Translucent: blended over what is behind in the colour output only (an averaged ID is a
        // wrong ID), and no depth written, so what lies behind keeps its own depth.
        const bool translucent = material.alpha < 1.0f;
        if (translucent) {
            gl_.Enablei(GL_BLEND, 0);
            gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        } else {
            gl_.Disablei(GL_BLEND, 0);
        }
        gl_.DepthMask(translucent ? GL_FALSE : GL_TRUE);
        const MeshRecord& mesh = meshes_[std::size_t(object.mesh)];
        gl_.BindVertexArray(mesh.vertex_array);
        gl_.DrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
        ++counters_.draw_calls;
    }
    gl_.BindVertexArray(0);
    gl_.Disable(GL_SCISSOR_TEST);
    gl_.Disable(GL_BLEND);
    gl_.DepthMask(GL_TRUE);
    counters_.pixels_touched += pass.scissor ? pass.scissor->area() : (long long)rt->width * rt->height;
    ++counters_.passes;
    return checkErrors(pass.label.c_str());
}

}  // namespace synvis
