// cpu-readback's shadows in fixed function (GL 1.4: depth textures, ARB_shadow, texgen):
//  - the map: casters drawn depth only, copied into a depth texture that compares on lookup;
//  - the colour: one render lit, one with the shadowing light's term taken out, and a white "lit
//    mask" whose texture unit 1 looks each fragment up in the map (object-linear texgen from the
//    same lookup matrix the shaders use, so the same texel is compared); the CPU keeps, per pixel,
//    the render the mask says. Translucent surfaces are blended alike in both renders and stay out
//    of the mask: they receive no shadows, as in the shader back ends.
#include <algorithm>
#include <cstring>

#include <synvis/scene.hpp>

#include "backends/cpu_readback/cpu_readback_device.hpp"
#include "backends/gl/scene_shader.hpp"

namespace synvis {

Result<rhi::TextureId> CpuReadbackDevice::drawShadowMap(const rhi::ShadowMapPassDesc& pass) {
    auto slot = shadowSlotFor(pass);
    if (!slot) return slot.error();
    SYNVIS_TRY(bindSurface(pass.size, pass.size));
    gl_.Disable(GL_LIGHTING);
    gl_.Disable(GL_CULL_FACE);
    gl::beginShadowMapPass(gl_, pass);
    rhi::ScenePassDesc depth_only;  // ID drawing: flat, with cut-outs alpha-tested
    depth_only.label = pass.label;
    depth_only.fog = false;
    depth_only.draws = pass.casters;
    drawObjects(depth_only, rhi::AttachmentRole::ObjectId, lighting_);
    gl::endShadowMapPass(gl_);
    gl_.BindTexture(GL_TEXTURE_2D, shadowTextureName((*slot)->texture));
    const rhi::Rect r = pass.scissor.value_or(rhi::Rect{0, 0, pass.size, pass.size});
    gl_.CopyTexSubImage2D(GL_TEXTURE_2D, 0, r.x, r.y, r.x, r.y, r.width, r.height);
    gl_.BindTexture(GL_TEXTURE_2D, 0);
    return finishShadowMapPass(pass, **slot);
}

void CpuReadbackDevice::drawLitMask(const rhi::ScenePassDesc& pass, GLuint shadow_map) {
    // Unit 1: the map's comparison (luminance 1 lit, 0 in shadow) times the white of the ID drawing.
    gl_.ActiveTexture(GL_TEXTURE0 + gl::kShadowMapUnit);
    gl_.Enable(GL_TEXTURE_2D);
    gl_.BindTexture(GL_TEXTURE_2D, shadow_map);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    gl_.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
    const GLenum enables[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
    for (int c = 0; c < 4; ++c) {
        gl_.TexGeni(coords[c], GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        gl_.Enable(enables[c]);
    }
    gl_.ActiveTexture(GL_TEXTURE0);
    // One opaque object per drawObjects call: the planes follow each draw's lookup matrix.
    rhi::ScenePassDesc one;
    one.label = pass.label;
    one.draws.resize(1);
    for (const rhi::ObjectDraw& draw : pass.draws) {
        const Object& object = scene_->objects[std::size_t(draw.object)];
        if (scene_->materials[std::size_t(object.material)].alpha < 1.0f) continue;
        gl_.ActiveTexture(GL_TEXTURE0 + gl::kShadowMapUnit);
        for (int c = 0; c < 4; ++c) {
            const GLfloat plane[4] = {draw.shadow_lookup[0][c], draw.shadow_lookup[1][c], draw.shadow_lookup[2][c],
                                      draw.shadow_lookup[3][c]};
            gl_.TexGenfv(coords[c], GL_OBJECT_PLANE, plane);
        }
        gl_.ActiveTexture(GL_TEXTURE0);
        one.draws[0] = draw;
        one.draws[0].id = 0xFFFFFF;  // white: the mask is the comparison itself
        drawObjects(one, rhi::AttachmentRole::ObjectId, lighting_);
    }
    gl_.ActiveTexture(GL_TEXTURE0 + gl::kShadowMapUnit);
    for (GLenum e : enables) gl_.Disable(e);
    gl_.Disable(GL_TEXTURE_2D);
    gl_.BindTexture(GL_TEXTURE_2D, 0);
    gl_.ActiveTexture(GL_TEXTURE0);
}

Status CpuReadbackDevice::drawShadowedColor(const rhi::ScenePassDesc& pass, rhi::TextureId color_texture,
                                            const rhi::Rect& region, bool keep_depth, rhi::TextureId depth_texture) {
    const GLuint shadow_map = shadowTextureName(pass.shadow_map);
    if (!shadow_map)
        return internalError("cpu-readback: scene pass '" + pass.label + "' names a shadow map that does not exist");
    const std::size_t bytes = std::size_t(region.area()) * 4;
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);

    clearSurface(pass.clear_color);
    drawObjects(pass, rhi::AttachmentRole::ShadedColor, inShadow(lighting_));
    shadowed_scratch_.resize(bytes);
    gl_.ReadPixels(region.x, region.y, region.width, region.height, GL_RGBA, GL_UNSIGNED_BYTE,
                   shadowed_scratch_.data());

    clearSurface(pass.clear_color);
    drawObjects(pass, rhi::AttachmentRole::ShadedColor, lighting_);
    readRegionInto(color_texture, region, GL_RGBA, GL_UNSIGNED_BYTE);
    if (keep_depth) readRegionInto(depth_texture, region, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT);

    clearSurface(glm::vec4(1.0f));  // where no opaque surface is, nothing is in shadow
    drawLitMask(pass, shadow_map);
    mask_scratch_.resize(bytes);
    gl_.ReadPixels(region.x, region.y, region.width, region.height, GL_RGBA, GL_UNSIGNED_BYTE, mask_scratch_.data());
    counters_.pixels_read_back += 2 * region.area();
    counters_.passes += 2;
    counters_.pixels_touched += 2 * region.area();

    gl::TextureRecord& t = *texture(color_texture);
    for (int row = 0; row < region.height; ++row) {
        for (int column = 0; column < region.width; ++column) {
            const std::size_t i = (std::size_t(row) * std::size_t(region.width) + std::size_t(column)) * 4;
            if (mask_scratch_[i] >= 128) continue;
            const std::size_t o =
                ((std::size_t(region.y + row) * std::size_t(t.width)) + std::size_t(region.x + column)) * 4;
            std::memcpy(&t.bytes[o], &shadowed_scratch_[i], 4);
        }
    }
    return checkErrors(pass.label.c_str());
}

}  // namespace synvis
