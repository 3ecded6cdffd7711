// The scene: what the observer looks at. Plain data; loading lives in scene_json.cpp.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <synvis/detection.hpp>
#include <synvis/observer.hpp>

namespace synvis {

// Triangle list; normals and uvs are per vertex, same length as positions (uvs may be empty).
struct MeshData {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;
    std::vector<std::uint32_t> indices;  // three per triangle

    std::size_t triangleCount() const { return indices.size() / 3; }
};

// RGBA8, rows top-down as stored in the file (stb_image's order).
struct Image {
    std::string path;
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;

    // Rows reordered bottom-up, as glTexImage2D expects them for OBJ's v = 0 at the bottom.
    std::vector<std::uint8_t> bottomUpRows() const;
};

struct Material {
    std::string name;
    glm::vec3 color{0.8f, 0.8f, 0.8f};
    float alpha = 1.0f;  // < 1: translucent
    int texture = -1;    // index into Scene::images, multiplied with color
    float alpha_cutoff = 0.0f;  // > 0: texels whose alpha is below it are cut away (foliage, nets)
};

struct Object {
    std::string name;
    int mesh = -1;      // index into Scene::meshes
    int material = -1;  // index into Scene::materials
    bool target = false;
    // translate * rotateX,Y,Z * scale, in double: world coordinates may be geocentric (millions of
    // metres), and each draw takes it relative to the observer's eye before rounding to float.
    glm::dmat4 model{1.0};
};

struct Light {
    enum class Type { Ambient, Directional };
    Type type = Type::Ambient;
    glm::vec3 color{1.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // the way the light travels (directional only)
    bool shadows = false;
};

struct Fog {
    glm::vec3 color{0.6f, 0.7f, 0.8f};
    float density = 0.0f;
};

struct Scene {
    std::string source;  // file it came from, or "<built-in default>"
    std::vector<MeshData> meshes;
    std::vector<Image> images;
    std::vector<Material> materials;
    std::vector<Object> objects;
    std::vector<Light> lights;
    Fog fog;
    glm::vec3 background{0.4f, 0.6f, 0.8f};
    std::vector<Observer> observers;
    DetectionModel detection;  // how counts and contrast become detection levels (synvis/detection.hpp)

    std::vector<int> targetIndices() const;  // indices into objects, in file order
    const Observer* findObserver(const std::string& name) const;
};

}  // namespace synvis
