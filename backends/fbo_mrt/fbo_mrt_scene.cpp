// fbo-mrt's scene pass: shaded colour and object ID into their attachments at once (MRT), with
// depth, through the target's framebuffer object. Meshes live in vertex arrays (DeviceBase).
#include <glm/gtc/type_ptr.hpp>

#include <synvis/scene.hpp>

#include "backends/fbo_mrt/fbo_mrt_device.hpp"

namespace synvis {
namespace {

// Reversed Z for one scene pass: clip depth [0, 1] (glClipControl), so the projection's reversed
// depth row (near 1, far 0) reaches the float depth buffer without the [-1, 1] -> [0, 1] remap that
// would round away float's fine steps near 0, where the far surfaces are. Put back to GL's default
// on every way out, so shadow maps (24-bit, standard) and everything else draw as before.
class ReversedClipDepth {
public:
    ReversedClipDepth(const gl::Functions& gl, bool on) : gl_(gl), on_(on) {
        if (on_) gl_.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    }
    ~ReversedClipDepth() {
        if (on_) gl_.ClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    }
    ReversedClipDepth(const ReversedClipDepth&) = delete;
    ReversedClipDepth& operator=(const ReversedClipDepth&) = delete;

private:
    const gl::Functions& gl_;
    const bool on_;
};

}  // namespace

Status FboMrtDevice::drawScene(rhi::RenderTargetId id, const rhi::ScenePassDesc& pass) {
    auto target = scenePassTarget(id, pass);
    if (!target) return target.error();
    const gl::TargetRecord& rt = **target;
    if (!rt.multisampled.live()) return drawScenePass(rt, rt.framebuffer, pass);
    // Multisampled: drawn at the twin's pixels, then every sample into its texel of the target.
    auto in_pixels = inTwinPixels(pass, rt);
    if (!in_pixels) return in_pixels.error();
    SYNVIS_TRY(drawScenePass(rt, rt.multisampled.framebuffer, *in_pixels));
    return unpackSamples(rt, pass);
}

Status FboMrtDevice::drawScenePass(const gl::TargetRecord& rt, GLuint framebuffer, const rhi::ScenePassDesc& pass) {
    const bool multisampled = framebuffer == rt.multisampled.framebuffer && rt.multisampled.live();
    gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    // Output 0 (colour) and output 1 (ID) go wherever this target keeps those roles.
    GLenum buffers[2] = {GL_NONE, GL_NONE};
    for (std::size_t i = 0; i < rt.colors.size(); ++i) {
        if (rt.colors[i].role == rhi::AttachmentRole::ShadedColor) buffers[0] = GLenum(GL_COLOR_ATTACHMENT0 + i);
        if (rt.colors[i].role == rhi::AttachmentRole::ObjectId) buffers[1] = GLenum(GL_COLOR_ATTACHMENT0 + i);
    }
    gl_.DrawBuffers(2, buffers);
    const rhi::Rect view = pass.viewport.value_or(rhi::Rect{0, 0, rt.width, rt.height});  // set for a twin
    gl_.Viewport(view.x, view.y, view.width, view.height);
    gl::scissorTo(gl_, pass.scissor);
    gl_.Disable(GL_BLEND);  // an averaged ID is a wrong ID
    gl_.DepthMask(GL_TRUE);
    const GLfloat zero[4] = {0, 0, 0, 0};
    // Cleared to the far plane's depth: 1, or 0 reversed. A fragment passes where it is strictly
    // nearer (LESS, or GREATER reversed), so of two at the same depth the first drawn wins, alike.
    const bool reversed = declaration_.scene_depth == DepthFormat::ReversedFloat32;
    const GLfloat far_depth = reversed ? 0.0f : 1.0f;
    if (buffers[0] != GL_NONE) gl_.ClearBufferfv(GL_COLOR, 0, glm::value_ptr(pass.clear_color));
    if (buffers[1] != GL_NONE) gl_.ClearBufferfv(GL_COLOR, 1, zero);
    // With or without a depth buffer: the clip volume's depth must match the matrices' depth row,
    // or what straddles near or far would be clipped otherwise than in the 24-bit path.
    const ReversedClipDepth clip_depth(gl_, reversed);
    if (rt.depth) {
        gl_.ClearBufferfv(GL_DEPTH, 0, &far_depth);
        gl_.Enable(GL_DEPTH_TEST);
        gl_.DepthFunc(reversed ? GL_GREATER : GL_LESS);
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
        // Multisampled, a cut-out surface is shaded per sample, so each sample keeps or cuts its own
        // texel as a ray through it would; every other surface is shaded once per pixel, alike in
        // the scene pass and alone, and keeps coverage, depth and ID per sample all the same.
        const bool per_sample = multisampled && caps_.sample_shading && materialOf(draw).alpha_cutoff > 0.0f;
        if (per_sample) {
            gl_.Enable(GL_SAMPLE_SHADING);
            gl_.MinSampleShading(1.0f);
        }
        drawObjectMesh(draw, shadow_texture != 0);
        if (per_sample) gl_.Disable(GL_SAMPLE_SHADING);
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
