// The scene's lights reduced to what a pass needs, and the one shading model every back end
// implements (GLSL in shaders/scene_fragment.glsl, C++ here for fixed-function paths).
#pragma once
#include <glm/glm.hpp>

namespace synvis {

struct Scene;
struct Material;

constexpr int kMaxDirectionalLights = 4;

struct Lighting {
    glm::vec3 ambient{0.0f};
    int directional_count = 0;
    glm::vec3 to_light[kMaxDirectionalLights];  // unit vectors toward each light
    glm::vec3 color[kMaxDirectionalLights];
    // The directional light whose term a shadow map gates (the first with "shadows": true), -1: none.
    int shadow_light = -1;
    glm::vec3 fog_color{0.0f};
    float fog_density = 0.0f;
};

// Ambient lights add up; directional lights past kMaxDirectionalLights are ignored.
Lighting lightingOf(const Scene& scene);

// How many directional lights ask for shadows: only the first casts them.
int shadowingLightCount(const Scene& scene);

// The same lighting with the shadowing light's term taken out: what a point in its shadow receives.
Lighting inShadow(const Lighting& lighting);

// Lambert + fog at one point, the normal turned toward the eye (two-sided surfaces).
// `base` is material colour times texture; returns linear RGB in [0, 1] before quantisation.
glm::vec3 shadePoint(const Lighting& lighting, const glm::vec3& base, const glm::vec3& world_position,
                     const glm::vec3& world_normal, const glm::vec3& eye);

// The ID written by ObjectId attachments, as the bytes/255 colour a shader outputs.
glm::vec4 idColor(unsigned id);

}  // namespace synvis
