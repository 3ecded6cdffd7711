#include "core/query/lighting.hpp"

#include <cmath>

#include <synvis/scene.hpp>

namespace synvis {

Lighting lightingOf(const Scene& scene) {
    Lighting l;
    for (const Light& light : scene.lights) {
        if (light.type == Light::Type::Ambient) {
            l.ambient += light.color;
        } else if (l.directional_count < kMaxDirectionalLights) {
            const float len = glm::length(light.direction);
            l.to_light[l.directional_count] = len > 0.0f ? -light.direction / len : glm::vec3(0.0f, 1.0f, 0.0f);
            l.color[l.directional_count] = light.color;
            if (light.shadows && l.shadow_light < 0) l.shadow_light = l.directional_count;
            ++l.directional_count;
        }
    }
    l.fog_color = scene.fog.color;
    l.fog_density = scene.fog.density;
    return l;
}

int shadowingLightCount(const Scene& scene) {
    int n = 0;
    for (const Light& light : scene.lights) n += light.type == Light::Type::Directional && light.shadows;
    return n;
}

Lighting inShadow(const Lighting& lighting) {
    Lighting dark = lighting;
    if (lighting.shadow_light >= 0) dark.color[lighting.shadow_light] = glm::vec3(0.0f);
    dark.shadow_light = -1;
    return dark;
}

glm::vec3 shadePoint(const Lighting& lighting, const glm::vec3& base, const glm::vec3& p, const glm::vec3& normal,
                     const glm::vec3& eye) {
    const glm::vec3 to_eye = eye - p;
    glm::vec3 n = glm::length(normal) > 0.0f ? glm::normalize(normal) : glm::vec3(0.0f, 0.0f, 1.0f);
    if (glm::dot(n, to_eye) < 0.0f) n = -n;
    glm::vec3 light = lighting.ambient;
    for (int i = 0; i < lighting.directional_count; ++i)
        light += lighting.color[i] * std::max(glm::dot(n, lighting.to_light[i]), 0.0f);
    const glm::vec3 shaded = base * light;
    const float fog = std::exp(-lighting.fog_density * glm::length(to_eye));
    return glm::clamp(glm::mix(lighting.fog_color, shaded, fog), glm::vec3(0.0f), glm::vec3(1.0f));
}

glm::vec4 idColor(unsigned id) {
    return {float(id & 0xFFu) / 255.0f, float((id >> 8) & 0xFFu) / 255.0f, float((id >> 16) & 0xFFu) / 255.0f, 1.0f};
}

}  // namespace synvis
