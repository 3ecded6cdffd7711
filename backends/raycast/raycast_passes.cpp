// raycast's passes. A scene pass is cast in groups of draws that share a scissor and viewport (one
// group, or one per draw in a batched frame's pass of targets alone): each group's draws become
// instances of their meshes with their eye-relative models (ObjectDraw::eye_model), and a ray goes
// from the eye through each pixel centre of the group's rectangle, its direction from the view's own
// projection (ObjectDraw::mvp times the inverse eye-relative model, in double). Per pixel it writes
// what the scene shaders write (shaders/scene_*.glsl): the ID; the colour, lit per vertex and
// interpolated with the hit's barycentrics (GL interpolates perspective-correctly, which in object
// space is exactly these weights), textured with GL_LINEAR at the interpolated uv, fogged per
// vertex, translucent layers in front of the first opaque surface blended over it in draw order (the
// planner's far to near) and quantised to 8 bits after each blend as a framebuffer does; the window
// depth of the first opaque surface, as Depth24 reads back.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_inverse.hpp>

#include <synvis/scene.hpp>

#include "backends/raycast/raycast_device.hpp"
#include "backends/raycast/raycast_rays.hpp"

namespace synvis {
namespace {

std::uint8_t toByte(float c) { return std::uint8_t(std::floor(std::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f)); }

void putColor(std::uint8_t* out, const glm::vec4& c) {
    for (int k = 0; k < 4; ++k) out[k] = toByte(c[k]);
}

// As Depth24 reads back as GL_UNSIGNED_INT: the 24-bit value in the high bits.
std::uint32_t depthWord(double window_depth) {
    const double d = std::clamp(window_depth, 0.0, 1.0);
    const auto d24 = std::uint32_t(std::floor(d * 16777215.0 + 0.5));
    return (d24 << 8) | (d24 >> 16);
}

bool sameRect(const std::optional<rhi::Rect>& a, const std::optional<rhi::Rect>& b) {
    return a.has_value() == b.has_value() && (!a || *a == *b);
}

rhi::Rect intersect(const rhi::Rect& a, const rhi::Rect& b) {
    const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
    const int x1 = std::min(a.x + a.width, b.x + b.width), y1 = std::min(a.y + a.height, b.y + b.height);
    return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

// One draw as the shading needs it.
struct DrawShading {
    const rhi::ObjectDraw* draw = nullptr;
    const MeshData* mesh = nullptr;
    const Material* material = nullptr;
    const Image* texture = nullptr;  // applied to the colour (material texture with uvs)
    const std::uint32_t* indices = nullptr;
    glm::mat3 normal_matrix{1.0f};
    bool receives_shadow = false;
};

// The vertex shader's outputs at one vertex.
struct VertexLight {
    glm::vec3 light{0.0f}, shadowed{0.0f};
    float fog = 1.0f;
};

VertexLight lightVertex(const DrawShading& d, const Lighting& lighting, std::uint32_t vertex) {
    const glm::vec3 p = d.mesh->positions[vertex];
    const glm::vec3 to_eye = -glm::vec3(d.draw->eye_model * glm::vec4(p, 1.0f));
    glm::vec3 n = vertex < d.mesh->normals.size() ? d.normal_matrix * d.mesh->normals[vertex] : glm::vec3(0.0f);
    n = glm::dot(n, n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f, 0.0f, 1.0f);
    if (glm::dot(n, to_eye) < 0.0f) n = -n;
    VertexLight out;
    out.light = lighting.ambient;
    for (int i = 0; i < lighting.directional_count && i < kMaxDirectionalLights; ++i) {
        const glm::vec3 term = lighting.color[i] * std::max(glm::dot(n, lighting.to_light[i]), 0.0f);
        if (i == lighting.shadow_light)
            out.shadowed += term;
        else
            out.light += term;
    }
    out.fog = std::exp(-lighting.fog_density * glm::length(to_eye));
    return out;
}

glm::dvec3 objectPoint(const DrawShading& d, unsigned primitive, float u, float v) {
    const std::uint32_t* c = &d.indices[3 * std::size_t(primitive)];
    const double w0 = 1.0 - double(u) - double(v);
    return w0 * glm::dvec3(d.mesh->positions[c[0]]) + double(u) * glm::dvec3(d.mesh->positions[c[1]]) +
           double(v) * glm::dvec3(d.mesh->positions[c[2]]);
}

// The fragment shader's colour at a hit; `lit` gates the shadowing light's term.
glm::vec4 shade(const DrawShading& d, const Lighting& lighting, unsigned primitive, float u, float v, float lit) {
    const std::uint32_t* c = &d.indices[3 * std::size_t(primitive)];
    const float w[3] = {1.0f - u - v, u, v};
    glm::vec3 light(0.0f), shadowed(0.0f);
    float fog = 0.0f;
    for (int k = 0; k < 3; ++k) {
        const VertexLight at = lightVertex(d, lighting, c[k]);
        light += w[k] * at.light;
        shadowed += w[k] * at.shadowed;
        fog += w[k] * at.fog;
    }
    glm::vec4 base(d.material->color, d.material->alpha);
    if (d.texture) {
        const glm::vec2 uv = raycast::uvAt(*d.mesh, d.indices, primitive, u, v);
        base *= raycast::sampleTexture(*d.texture, uv.x, uv.y);
    }
    const glm::vec3 lit_color = glm::clamp(glm::vec3(base) * (light + shadowed * lit), 0.0f, 1.0f);
    return glm::vec4(glm::mix(lighting.fog_color, lit_color, fog), base.a);
}

// GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA over an RGBA8 pixel (alpha blended alike), quantised.
void blendOver(std::uint8_t* pixel, const glm::vec4& src) {
    for (int k = 0; k < 4; ++k) {
        const float s = k < 3 ? src[k] : src.a;
        pixel[k] = toByte(s * src.a + (float(pixel[k]) / 255.0f) * (1.0f - src.a));
    }
}

}  // namespace

Status RaycastDevice::drawScene(rhi::RenderTargetId id, const rhi::ScenePassDesc& pass) {
    if (id == 0 || id >= targets_.size() || !targets_[id].live || !scene_)
        return internalError("raycast: scene pass '" + pass.label + "' without a target or scene");
    for (const rhi::ObjectDraw& draw : pass.draws)
        if (draw.object < 0 || draw.object >= int(scene_->objects.size()))
            return internalError("raycast: scene pass '" + pass.label + "' draws a missing object");
    Target& rt = targets_[id];
    const rhi::Rect whole{0, 0, rt.width, rt.height};
    const rhi::Rect region = intersect(pass.scissor.value_or(whole), whole);
    const Rays::ShadowSlot* shadow = nullptr;
    if (pass.shadow_map) {
        for (const Rays::ShadowSlot& slot : rays_->shadow_slots)
            if (slot.texture == pass.shadow_map && slot.casters) shadow = &slot;
        if (!shadow)
            return internalError("raycast: scene pass '" + pass.label + "' names a shadow map that does not exist");
    }
    Lighting lighting = lighting_;
    if (!pass.fog) lighting.fog_density = 0.0f;

    // The attachments by role, and the depth buffer.
    std::vector<std::uint8_t*> colors, ids;
    for (std::size_t i = 0; i < rt.colors.size(); ++i) {
        std::uint8_t* bytes = textures_[rt.textures[i]].bytes.data();
        if (rt.colors[i].role == rhi::AttachmentRole::ShadedColor) colors.push_back(bytes);
        if (rt.colors[i].role == rhi::AttachmentRole::ObjectId) ids.push_back(bytes);
    }
    std::uint32_t* depth = depthOf(rt);
    std::uint8_t clear[4];
    putColor(clear, pass.clear_color);
    for (int y = region.y; y < region.y + region.height; ++y)
        for (int x = region.x; x < region.x + region.width; ++x) {
            const std::size_t p = std::size_t(y) * std::size_t(rt.width) + std::size_t(x);
            for (std::uint8_t* c : colors) std::memcpy(c + 4 * p, clear, 4);
            for (std::uint8_t* c : ids) std::memset(c + 4 * p, 0, 4);
            if (depth) depth[p] = 0xFFFFFFFFu;
        }

    // Groups of consecutive draws with the same scissor and viewport.
    for (std::size_t first = 0; first < pass.draws.size();) {
        std::size_t last = first + 1;
        while (last < pass.draws.size() && sameRect(pass.draws[last].scissor, pass.draws[first].scissor) &&
               sameRect(pass.draws[last].viewport, pass.draws[first].viewport))
            ++last;
        const std::vector<rhi::ObjectDraw> draws(pass.draws.begin() + std::ptrdiff_t(first),
                                                 pass.draws.begin() + std::ptrdiff_t(last));
        first = last;
        const rhi::Rect rect = draws.front().scissor ? intersect(region, *draws.front().scissor) : region;
        if (rect.empty()) continue;
        const rhi::Rect view = draws.front().viewport.value_or(pass.viewport.value_or(whole));

        std::vector<glm::mat4> transforms;
        std::vector<DrawShading> shading(draws.size());
        for (std::size_t k = 0; k < draws.size(); ++k) {
            const rhi::ObjectDraw& draw = draws[k];
            transforms.push_back(draw.eye_model);
            auto part = rays_->meshScene(*scene_, levels_, draw.object, draw.level);
            if (!part) return part.error();
            const Object& object = scene_->objects[std::size_t(draw.object)];
            DrawShading& d = shading[k];
            d.draw = &draw;
            d.mesh = (*part)->surface.mesh;
            d.indices = (*part)->surface.indices;
            d.material = &scene_->materials[std::size_t(object.material)];
            if (d.material->texture >= 0 && d.material->texture < int(scene_->images.size()) && !d.mesh->uvs.empty() &&
                !scene_->images[std::size_t(d.material->texture)].rgba.empty())
                d.texture = &scene_->images[std::size_t(d.material->texture)];
            d.normal_matrix = glm::transpose(glm::inverse(glm::mat3(draw.eye_model)));
            d.receives_shadow = shadow && d.material->alpha >= 1.0f;
        }
        auto instances = rays_->instances(*scene_, levels_, draws, transforms);
        if (!instances) return instances.error();
        const InstanceScene& scene = **instances;
        // The view's projection with the eye at the origin: every draw of a group is one observer's.
        const glm::dmat4 view_proj = glm::dmat4(draws.front().mvp) * glm::inverse(glm::dmat4(draws.front().eye_model));
        const glm::dmat4 unproject = glm::inverse(view_proj);

        const auto row = [&](int first_row, int last_row) {
            RayContext context;
            RayContext shadow_context;
            for (int y = rect.y + first_row; y < rect.y + last_row; ++y) {
                for (int x = rect.x; x < rect.x + rect.width; ++x) {
                    const double nx = 2.0 * (x + 0.5 - view.x) / view.width - 1.0;
                    const double ny = 2.0 * (y + 0.5 - view.y) / view.height - 1.0;
                    glm::dvec4 near_point = unproject * glm::dvec4(nx, ny, -1.0, 1.0);
                    glm::dvec4 far_point = unproject * glm::dvec4(nx, ny, 1.0, 1.0);
                    const glm::dvec3 origin = glm::dvec3(near_point) / near_point.w;
                    const glm::dvec3 direction = glm::dvec3(far_point) / far_point.w - origin;
                    RayResult hit;
                    Rays::cast(scene, origin, direction, 0.0f, 1.0f, context, hit);
                    const std::size_t p = std::size_t(y) * std::size_t(rt.width) + std::size_t(x);
                    const auto depthAt = [&](float t) {
                        const glm::dvec3 at = origin + double(t) * direction;
                        const glm::dvec4 clip = view_proj * glm::dvec4(at, 1.0);
                        return depthWord(0.5 * clip.z / clip.w + 0.5);
                    };
                    std::uint32_t front = depth ? depth[p] : 0xFFFFFFFFu;
                    bool opaque = hit.instance != RTC_INVALID_GEOMETRY_ID;
                    std::uint32_t opaque_depth = 0;
                    if (opaque) {
                        opaque_depth = depthAt(hit.t);
                        // Groups may overlap only in rare layouts: the depth test between them as GL's.
                        if (depth && opaque_depth >= front && front != 0xFFFFFFFFu) opaque = false;
                    }
                    if (opaque) {
                        const DrawShading& d = shading[hit.instance];
                        if (depth) depth[p] = front = opaque_depth;
                        for (std::uint8_t* c : ids)
                            putColor(c + 4 * p, idColor(d.draw->id));
                        if (!colors.empty()) {
                            float lit = 1.0f;
                            if (d.receives_shadow) {
                                const glm::dvec4 s4 = glm::dmat4(d.draw->shadow_lookup) *
                                                      glm::dvec4(objectPoint(d, hit.primitive, hit.u, hit.v), 1.0);
                                const glm::dvec3 s = glm::dvec3(s4) / s4.w;
                                // Outside the map the border is the far plane: lit. The reference depth
                                // is clamped to [0, 1], as a fixed-point depth texture compares.
                                if (s.x >= 0.0 && s.x <= 1.0 && s.y >= 0.0 && s.y <= 1.0) {
                                    const double reference = std::clamp(s.z, 0.0, 1.0);
                                    RayResult blocker;
                                    Rays::cast(*shadow->casters, {2.0 * s.x - 1.0, 2.0 * s.y - 1.0, -1.0},
                                               {0.0, 0.0, 1.0}, 0.0f, float(2.0 * reference), shadow_context, blocker);
                                    if (blocker.instance != RTC_INVALID_GEOMETRY_ID) lit = 0.0f;
                                }
                            }
                            const glm::vec4 color = shade(d, lighting, hit.primitive, hit.u, hit.v, lit);
                            for (std::uint8_t* c : colors) putColor(c + 4 * p, color);
                        }
                    }
                    if (context.layer_count == 0) continue;
                    // Translucent layers in front of the depth buffer, in draw order.
                    RayLayer layers[kMaxRayLayers];
                    int count = 0;
                    for (int k = 0; k < context.layer_count; ++k) {
                        const RayLayer& layer = context.layers[k];
                        if (opaque && layer.t >= hit.t) continue;
                        if (front != 0xFFFFFFFFu && depthAt(layer.t) >= front) continue;
                        layers[count++] = layer;
                    }
                    std::sort(layers, layers + count,
                              [](const RayLayer& a, const RayLayer& b) { return a.instance < b.instance; });
                    for (int k = 0; k < count; ++k) {
                        const DrawShading& d = shading[layers[k].instance];
                        for (std::uint8_t* c : ids) putColor(c + 4 * p, idColor(d.draw->id));
                        if (colors.empty()) continue;
                        const glm::vec4 color = shade(d, lighting, layers[k].primitive, layers[k].u, layers[k].v, 1.0f);
                        for (std::uint8_t* c : colors) blendOver(c + 4 * p, color);
                    }
                }
            }
        };
        rays_->parallelRows(rect.height, row);
        counters_.draw_calls += (long long)draws.size();
    }
    counters_.pixels_touched += region.area();
    ++counters_.passes;
    return checkErrors(pass.label.c_str());
}

Result<rhi::TextureId> RaycastDevice::drawShadowMap(const rhi::ShadowMapPassDesc& pass) {
    if (pass.slot < 0 || pass.slot > 1 || pass.size < 1 || !scene_)
        return internalError("raycast: shadow-map pass '" + pass.label + "' without a scene, slot or size");
    for (const rhi::ObjectDraw& draw : pass.casters)
        if (draw.object < 0 || draw.object >= int(scene_->objects.size()))
            return internalError("raycast: shadow-map pass '" + pass.label + "' draws a missing object");
    Rays::ShadowSlot& slot = rays_->shadow_slots[pass.slot];
    if (!slot.texture) {
        Texture handle;
        handle.format = rhi::TextureFormat::Depth24;
        handle.width = handle.height = pass.size;
        handle.shadow_slot = pass.slot;
        slot.texture = keepTexture(std::move(handle));
    }
    textures_[slot.texture].width = textures_[slot.texture].height = pass.size;
    // The casters in the light's clip space (the map pass's matrices): a shadow ray there runs
    // straight along +z from the map's near plane to the receiver's biased depth.
    std::vector<glm::mat4> transforms;
    for (const rhi::ObjectDraw& draw : pass.casters) transforms.push_back(draw.mvp);
    auto casters = rays_->instances(*scene_, levels_, pass.casters, transforms);
    if (!casters) return casters.error();
    slot.casters = std::move(*casters);
    counters_.pixels_touched += pass.scissor ? pass.scissor->area() : (long long)pass.size * pass.size;
    counters_.draw_calls += (long long)pass.casters.size();
    ++counters_.passes;
    ++counters_.shadow_maps;
    SYNVIS_TRY(checkErrors(pass.label.c_str()));
    return slot.texture;
}

}  // namespace synvis
