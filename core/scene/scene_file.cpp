// Scene file reader. Keys and their defaults when left out (docs/design.md "Scene file"):
//   synvis_scene   required, 1
//   meshes         {}      name -> exactly one of
//                          {"obj": "path"} | {"box": [sx, sy, sz]} | {"quad": [w, h]} |
//                          {"sphere": {"radius": 1, "segments": 32}}   (segments an integer in [4, 1024])
//   materials      {}      name -> {"color": [0.8, 0.8, 0.8], "alpha": 1, "texture": "path",
//                                   "alpha_cutoff": 0 (> 0: texels with alpha below it are cut away)}
//                          (color defaults to [1, 1, 1] when a texture is given: it multiplies the texture)
//   objects        []      [{"name" required, "mesh" required, "material" required, "target": false,
//                            "transform": {"translate": [0, 0, 0], "rotate_deg": [0, 0, 0], "scale": 1}}]
//   lights         ambient [0.3, 0.3, 0.3] + directional [-1, -2, -1] [0.7, 0.7, 0.7] without shadows
//                          (docs/design.md's example); an explicit [] means no lights at all.
//                          {"type": "ambient", "color": [1, 1, 1]}
//                          {"type": "directional", "direction" required, "color": [1, 1, 1],
//                           "shadows": false}
//   fog            {"color": [0.6, 0.7, 0.8], "density": 0}
//   background     [0.4, 0.6, 0.8]
//   observers      required, at least one:
//                          [{"name": "eye", "eye" required, "look_at" required, "up": [0, 1, 0],
//                            "fov_y_deg": 60, "width": 512, "height": 512, "near": 0.1, "far": 5000,
//                            "range": none, "sensor": the detection model's}]
//   detection      DetectionModel's defaults (core/detection/detection_json.hpp lists the keys)
// Colours (material, fog, background) are in [0, 1]; light colours are >= 0 (they may brighten).
// A directional light's direction is stored normalised.
#include <synvis/scene_file.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "core/detection/detection_json.hpp"
#include "core/scene/guarded_json.hpp"
#include "core/scene/image_io.hpp"
#include "core/scene/input_limits.hpp"
#include "core/scene/transform_json.hpp"
#include "core/scene/mesh_primitives.hpp"
#include "core/scene/obj_loader.hpp"
#include "core/util/json_reader.hpp"

namespace synvis {
namespace {

using json = nlohmann::json;

constexpr int kMaxObserverSide = 16384;  // an observer's width and height; the context may allow less
constexpr int kMinSphereSegments = 4;
constexpr int kMaxSphereSegments = 1024;

// (sin, cos), exact at multiples of 90 degrees, where std::sin and std::cos leave 1e-16 residues.
glm::dvec2 sinCosDegrees(double degrees) {
    double turn = std::fmod(degrees, 360.0);
    if (turn < 0) turn += 360.0;
    if (turn == 0.0) return {0, 1};
    if (turn == 90.0) return {1, 0};
    if (turn == 180.0) return {0, -1};
    if (turn == 270.0) return {-1, 0};
    const double radians = degrees * 3.14159265358979323846 / 180.0;
    return {std::sin(radians), std::cos(radians)};
}

glm::dmat4 rotationAbout(int axis, double degrees) {
    const glm::dvec2 sin_cos = sinCosDegrees(degrees);
    const double s = sin_cos.x, c = sin_cos.y;
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;  // the plane that turns: (y, z), (z, x), (x, y)
    glm::dmat4 r(1.0);
    r[a][a] = c;
    r[a][b] = s;  // glm is column-major: r[column][row]
    r[b][a] = -s;
    r[b][b] = c;
    return r;
}

// Reads one scene document. Each read* returns the value or the first error, already worded.
class SceneReader : private JsonReader<json> {
public:
    SceneReader(std::string source_name, std::string base_dir, const SceneLimits& limits)
        : JsonReader<json>(std::move(source_name)), base_dir_(std::move(base_dir)), limits_(limits) {}

    Result<Scene> read(const json& root) {
        Scene scene;
        scene.source = source();
        if (!root.is_object()) return expected("(document)", "a JSON object", &root);
        SYNVIS_TRY(readVersion(root));
        SYNVIS_TRY(checkKeys(
            root, "",
            {"synvis_scene", "meshes", "materials", "objects", "lights", "fog", "background", "observers", "detection"}));
        noteWhatObjectsUse(root);
        SYNVIS_TRY(readMeshes(root, scene));
        SYNVIS_TRY(readMaterials(root, scene));
        SYNVIS_TRY(readObjects(root, scene));
        SYNVIS_TRY(readLights(root, scene));
        SYNVIS_TRY(readFog(root, scene));
        if (const json* background = find(root, "background")) {
            auto color = readColor(*background, "background");
            SYNVIS_TRY(color);
            scene.background = *color;
        }
        SYNVIS_TRY(readObservers(root, scene));
        if (const json* detection = find(root, "detection"))
            SYNVIS_TRY(readDetectionModel(*this, *detection, "detection", scene.detection));
        return scene;
    }

    // An object's "transform" (translate * rotateX,Y,Z * scale), in double, within float's range.
    Result<glm::dmat4> transform(const json& spec, const std::string& path) const { return readTransform(spec, path); }

private:
    // Names the objects give for meshes and materials: only those are built (a malformed object is
    // reported later, where the objects are read).
    void noteWhatObjectsUse(const json& root) {
        const json* objects = find(root, "objects");
        if (!objects || !objects->is_array()) return;
        for (const json& object : *objects) {
            if (!object.is_object()) continue;
            if (const json* mesh = find(object, "mesh"); mesh && mesh->is_string()) used_meshes_.insert(*mesh);
            if (const json* material = find(object, "material"); material && material->is_string())
                used_materials_.insert(*material);
        }
    }

    // The scene's budget, over what its objects use; each mesh is counted before it is built where its
    // size is known from the file (primitives), else right after (OBJ, bounded by its file size).
    Status spend(const std::string& path, std::uint64_t vertices, std::uint64_t triangles) {
        vertices_ += vertices;
        triangles_ += triangles;
        if (vertices_ > limits_.max_vertices)
            return problem(path, "the scene's meshes reach " + std::to_string(vertices_) + " vertices, over the limit of " +
                                     std::to_string(limits_.max_vertices) + " (SceneLimits::max_vertices)");
        if (triangles_ > limits_.max_triangles)
            return problem(path, "the scene's meshes reach " + std::to_string(triangles_) +
                                     " triangles, over the limit of " + std::to_string(limits_.max_triangles) +
                                     " (SceneLimits::max_triangles)");
        return {};
    }

    Status readVersion(const json& root) const {
        const json* version = find(root, "synvis_scene");
        if (!version || !version->is_number() || version->get<double>() != 1.0)
            return expected("synvis_scene", "1 (the scene format version)", version);
        return {};
    }

    // --- values -----------------------------------------------------------------------------

    Result<double> readPositive(const json& value, const std::string& path) const {
        auto number = readNumber(value, path, "a positive finite number");
        SYNVIS_TRY(number);
        if (!(*number > 0.0)) return expected(path, "a positive finite number", &value);
        return *number;
    }

    // `n` finite numbers, each at least `lo` (and at most `hi`) when those are given.
    Result<std::vector<double>> readNumbers(const json& value, const std::string& path, std::size_t n,
                                            const std::string& what, double lo = -HUGE_VAL,
                                            double hi = HUGE_VAL, bool lo_exclusive = false) const {
        if (!value.is_array() || value.size() != n) return expected(path, what, &value);
        std::vector<double> out;
        for (std::size_t i = 0; i < n; ++i) {
            const json& item = value[i];
            if (!item.is_number()) return expected(jsonElement(path, i), what, &item);
            const double number = item.get<double>();
            const bool low = lo_exclusive ? !(number > lo) : !(number >= lo);
            if (!finiteAsFloat(number) || low || number > hi) return expected(jsonElement(path, i), what, &item);
            out.push_back(number);
        }
        return out;
    }

    // Positions stay double (geocentric coordinates); directions and colours are float.
    Result<glm::dvec3> readPoint(const json& value, const std::string& path, const std::string& what) const {
        auto v = readNumbers(value, path, 3, what);
        SYNVIS_TRY(v);
        return glm::dvec3((*v)[0], (*v)[1], (*v)[2]);
    }

    Result<glm::vec3> readVec3(const json& value, const std::string& path, const std::string& what) const {
        auto v = readPoint(value, path, what);
        SYNVIS_TRY(v);
        return glm::vec3(*v);
    }

    Result<glm::vec3> readColor(const json& value, const std::string& path) const {
        auto v = readNumbers(value, path, 3, "[r, g, b] with each in [0, 1]", 0.0, 1.0);
        SYNVIS_TRY(v);
        return glm::vec3(float((*v)[0]), float((*v)[1]), float((*v)[2]));
    }

    Result<glm::vec3> readLightColor(const json& value, const std::string& path) const {
        auto v = readNumbers(value, path, 3, "[r, g, b] with each a finite number >= 0", 0.0);
        SYNVIS_TRY(v);
        return glm::vec3(float((*v)[0]), float((*v)[1]), float((*v)[2]));
    }

    std::string resolve(const std::string& file) const {
        const std::filesystem::path p(file);
        if (p.is_absolute() || base_dir_.empty()) return p.lexically_normal().string();
        return (std::filesystem::path(base_dir_) / p).lexically_normal().string();
    }

    // --- sections ---------------------------------------------------------------------------

    Status readMeshes(const json& root, Scene& scene) {
        const json* meshes = find(root, "meshes");
        if (!meshes) return {};
        if (!meshes->is_object()) return expected("meshes", "an object of mesh name -> mesh", meshes);
        for (auto it = meshes->begin(); it != meshes->end(); ++it) {
            const std::string path = jsonMember("meshes", it.key());
            if (it.key().empty()) return problem(path, "expected a non-empty mesh name");
            const bool used = used_meshes_.count(it.key()) > 0;
            auto mesh = readMesh(it.value(), path, used);
            SYNVIS_TRY(mesh);
            if (!used) continue;
            mesh->name = it.key();
            mesh_index_[it.key()] = int(scene.meshes.size());
            scene.meshes.push_back(std::move(*mesh));
        }
        return {};
    }

    // `build` false: the form is checked, nothing is made or loaded (an empty mesh comes back).
    Result<MeshData> readMesh(const json& spec, const std::string& path, bool build) {
        const char* kinds = "exactly one of \"obj\", \"box\", \"quad\", \"sphere\"";
        if (!spec.is_object()) return expected(path, std::string("an object with ") + kinds, &spec);
        SYNVIS_TRY(checkKeys(spec, path, {"obj", "box", "quad", "sphere"}));
        if (spec.size() != 1) return expected(path, std::string("an object with ") + kinds, &spec);
        const std::string kind = spec.begin().key();
        const json& value = spec.begin().value();
        const std::string value_path = jsonMember(path, kind);
        if (kind == "obj") {
            if (!value.is_string() || value.get<std::string>().empty())
                return expected(value_path, "the path of an OBJ file", &value);
            const std::string file = resolve(value.get<std::string>());
            if (!build) {
                // Not loaded, but a path that cannot be read is still a mistake worth a message.
                Status readable = checkReadableFile(file, "OBJ file", limits_.max_obj_file_bytes,
                                                    "SceneLimits::max_obj_file_bytes");
                if (!readable) return problem(value_path, "expected a loadable OBJ file: " + readable.error().message);
                return MeshData{};
            }
            auto mesh = loadObjMesh(file, limits_.max_obj_file_bytes);
            if (!mesh) return problem(value_path, "expected a loadable OBJ file: " + mesh.error().message);
            SYNVIS_TRY(spend(path, mesh->positions.size(), mesh->triangleCount()));
            return std::move(*mesh);
        }
        if (kind == "box") {
            auto size = readNumbers(value, value_path, 3, "[sx, sy, sz] with each a positive finite number",
                                    0.0, HUGE_VAL, true);
            SYNVIS_TRY(size);
            if (!build) return MeshData{};
            SYNVIS_TRY(spend(path, 24, 12));  // a box: 4 vertices and 2 triangles a face
            return makeBox(glm::vec3(float((*size)[0]), float((*size)[1]), float((*size)[2])));
        }
        if (kind == "quad") {
            auto size = readNumbers(value, value_path, 2, "[w, h] with each a positive finite number", 0.0,
                                    HUGE_VAL, true);
            SYNVIS_TRY(size);
            if (!build) return MeshData{};
            SYNVIS_TRY(spend(path, 4, 2));
            return makeQuad(float((*size)[0]), float((*size)[1]));
        }
        // sphere
        if (!value.is_object())
            return expected(value_path, "{\"radius\": positive number, \"segments\": integer}", &value);
        SYNVIS_TRY(checkKeys(value, value_path, {"radius", "segments"}));
        double radius = 1.0;
        int segments = 32;
        if (const json* r = find(value, "radius")) {
            auto parsed = readPositive(*r, jsonMember(value_path, "radius"));
            SYNVIS_TRY(parsed);
            radius = *parsed;
        }
        if (const json* s = find(value, "segments")) {
            auto parsed = readInt(*s, jsonMember(value_path, "segments"), kMinSphereSegments, kMaxSphereSegments);
            SYNVIS_TRY(parsed);
            segments = *parsed;
        }
        if (!build) return MeshData{};
        // Counted before it is built: 1024 segments make a million triangles.
        const std::uint64_t rings = std::uint64_t(segments) / 2;
        SYNVIS_TRY(spend(path, (std::uint64_t(segments) + 1) * (rings + 1), std::uint64_t(segments) * rings * 2));
        return makeSphere(float(radius), segments);
    }

    Status readMaterials(const json& root, Scene& scene) {
        const json* materials = find(root, "materials");
        if (!materials) return {};
        if (!materials->is_object())
            return expected("materials", "an object of material name -> material", materials);
        std::map<std::string, int> image_of_file;
        for (auto it = materials->begin(); it != materials->end(); ++it) {
            const std::string path = jsonMember("materials", it.key());
            if (it.key().empty()) return problem(path, "expected a non-empty material name");
            const json& spec = it.value();
            if (!spec.is_object())
                return expected(path, "an object with \"color\", \"alpha\", \"texture\"", &spec);
            SYNVIS_TRY(checkKeys(spec, path, {"color", "alpha", "texture", "alpha_cutoff"}));
            Material material;
            material.name = it.key();
            const bool used = used_materials_.count(it.key()) > 0;
            if (const json* texture = find(spec, "texture")) {
                const std::string texture_path = jsonMember(path, "texture");
                if (!texture->is_string() || texture->get<std::string>().empty())
                    return expected(texture_path, "the path of an image file", texture);
                const std::string file = resolve(texture->get<std::string>());
                auto known = image_of_file.find(file);
                if (!used) {
                    // An image no object shows is never decoded; its path must still be readable.
                    Status readable = checkReadableFile(file, "texture", limits_.max_texture_file_bytes,
                                                        "SceneLimits::max_texture_file_bytes");
                    if (!readable)
                        return problem(texture_path, "expected a loadable image: " + readable.error().message);
                } else if (known == image_of_file.end()) {
                    auto image = loadImageRgba8(file, limits_);
                    if (!image)
                        return problem(texture_path, "expected a loadable image: " + image.error().message);
                    texture_bytes_ += image->rgba.size();
                    if (texture_bytes_ > limits_.max_texture_bytes)
                        return problem(texture_path, "the scene's textures reach " + std::to_string(texture_bytes_) +
                                                         " bytes decoded, over the limit of " +
                                                         std::to_string(limits_.max_texture_bytes) +
                                                         " (SceneLimits::max_texture_bytes)");
                    known = image_of_file.emplace(file, int(scene.images.size())).first;
                    scene.images.push_back(std::move(*image));
                }
                if (used) material.texture = known->second;
                material.color = glm::vec3(1.0f);
            }
            if (const json* color = find(spec, "color")) {
                auto parsed = readColor(*color, jsonMember(path, "color"));
                SYNVIS_TRY(parsed);
                material.color = *parsed;
            }
            if (const json* alpha = find(spec, "alpha")) {
                const std::string alpha_path = jsonMember(path, "alpha");
                auto parsed = readNumber(*alpha, alpha_path, "a number in [0, 1]");
                SYNVIS_TRY(parsed);
                if (*parsed < 0.0 || *parsed > 1.0) return expected(alpha_path, "a number in [0, 1]", alpha);
                material.alpha = float(*parsed);
            }
            if (const json* cutoff = find(spec, "alpha_cutoff")) {
                const std::string cutoff_path = jsonMember(path, "alpha_cutoff");
                auto parsed = readNumber(*cutoff, cutoff_path, "a number in [0, 1]");
                SYNVIS_TRY(parsed);
                if (*parsed < 0.0 || *parsed > 1.0) return expected(cutoff_path, "a number in [0, 1]", cutoff);
                material.alpha_cutoff = float(*parsed);
            }
            if (!used) continue;
            material_index_[it.key()] = int(scene.materials.size());
            scene.materials.push_back(std::move(material));
        }
        return {};
    }

    Status readObjects(const json& root, Scene& scene) const {
        const json* objects = find(root, "objects");
        if (!objects) return {};
        if (!objects->is_array()) return expected("objects", "an array of objects", objects);
        std::map<std::string, std::size_t> first_with_name;
        for (std::size_t i = 0; i < objects->size(); ++i) {
            const std::string path = jsonElement("objects", i);
            const json& spec = (*objects)[i];
            if (!spec.is_object())
                return expected(path, "an object with \"name\", \"mesh\", \"material\", ...", &spec);
            SYNVIS_TRY(checkKeys(spec, path, {"name", "mesh", "material", "target", "transform"}));
            Object object;

            const json* name = find(spec, "name");
            auto parsed_name =
                name ? readString(*name, jsonMember(path, "name"), "a non-empty string")
                     : Result<std::string>(expected(jsonMember(path, "name"), "a non-empty string", name));
            SYNVIS_TRY(parsed_name);
            object.name = *parsed_name;
            const auto [earlier, fresh] = first_with_name.emplace(object.name, i);
            if (!fresh)
                return expected(jsonMember(path, "name"),
                                "a name no other object has (objects[" + std::to_string(earlier->second) +
                                    "] is already called that)",
                                name);

            auto mesh = lookUp(spec, path, "mesh", mesh_index_, "meshes");
            SYNVIS_TRY(mesh);
            object.mesh = *mesh;
            auto material = lookUp(spec, path, "material", material_index_, "materials");
            SYNVIS_TRY(material);
            object.material = *material;

            if (const json* target = find(spec, "target")) {
                auto parsed = readBool(*target, jsonMember(path, "target"));
                SYNVIS_TRY(parsed);
                object.target = *parsed;
            }
            if (const json* transform = find(spec, "transform")) {
                auto model = readTransform(*transform, jsonMember(path, "transform"));
                SYNVIS_TRY(model);
                object.model = *model;
            }
            scene.objects.push_back(std::move(object));
        }
        return {};
    }

    Result<int> lookUp(const json& spec, const std::string& path, const char* key,
                       const std::map<std::string, int>& index_of, const char* section) const {
        const std::string key_path = jsonMember(path, key);
        const std::string what = std::string("the name of an entry in \"") + section + "\"";
        const json* name = find(spec, key);
        if (!name || !name->is_string()) return expected(key_path, what, name);
        const auto it = index_of.find(name->get<std::string>());
        if (it == index_of.end()) return expected(key_path, what, name);
        return it->second;
    }

    Result<glm::dmat4> readTransform(const json& spec, const std::string& path) const {
        if (!spec.is_object())
            return expected(path, "an object with \"translate\", \"rotate_deg\", \"scale\"", &spec);
        SYNVIS_TRY(checkKeys(spec, path, {"translate", "rotate_deg", "scale"}));
        glm::dvec3 translate(0.0), rotate_deg(0.0), scale(1.0);
        if (const json* t = find(spec, "translate")) {
            auto parsed = readPoint(*t, jsonMember(path, "translate"), "[x, y, z] of finite numbers");
            SYNVIS_TRY(parsed);
            translate = *parsed;
        }
        if (const json* r = find(spec, "rotate_deg")) {
            auto parsed = readPoint(*r, jsonMember(path, "rotate_deg"), "[x, y, z] degrees, finite numbers");
            SYNVIS_TRY(parsed);
            rotate_deg = *parsed;
        }
        if (const json* s = find(spec, "scale")) {
            const std::string scale_path = jsonMember(path, "scale");
            const char* what = "a positive finite number or [sx, sy, sz]";
            if (s->is_array()) {
                auto parsed = readNumbers(*s, scale_path, 3, what, 0.0, HUGE_VAL, true);
                SYNVIS_TRY(parsed);
                scale = glm::dvec3((*parsed)[0], (*parsed)[1], (*parsed)[2]);
            } else {
                auto parsed = readNumber(*s, scale_path, what);
                SYNVIS_TRY(parsed);
                if (!(*parsed > 0.0)) return expected(scale_path, what, s);
                scale = glm::dvec3(*parsed);
            }
            // A positive double can still round to a float 0 (1e-50): the draw's float matrix would
            // have a zero scale all the same.
            if (!(float(scale.x) > 0.0f && float(scale.y) > 0.0f && float(scale.z) > 0.0f))
                return expected(scale_path, what, s);
        }
        const glm::dmat4 model = modelMatrix(translate, rotate_deg, scale);
        // Each draw rounds its eye-relative matrix to float: beyond float's range it would be infinite.
        for (int column = 0; column < 4; ++column)
            for (int row = 0; row < 4; ++row)
                if (!(std::abs(model[column][row]) <= double(std::numeric_limits<float>::max())))
                    return expected(path, "a transform whose matrix is within float's range", &spec);
        return model;
    }

    Status readLights(const json& root, Scene& scene) const {
        const json* lights = find(root, "lights");
        if (!lights) {
            scene.lights.push_back({Light::Type::Ambient, glm::vec3(0.3f), glm::vec3(0, -1, 0), false});
            scene.lights.push_back(
                {Light::Type::Directional, glm::vec3(0.7f), glm::normalize(glm::vec3(-1, -2, -1)), false});
            return {};
        }
        if (!lights->is_array()) return expected("lights", "an array of lights", lights);
        for (std::size_t i = 0; i < lights->size(); ++i) {
            const std::string path = jsonElement("lights", i);
            const json& spec = (*lights)[i];
            const char* types = "\"ambient\" or \"directional\"";
            if (!spec.is_object())
                return expected(path, std::string("an object with \"type\": ") + types, &spec);
            const json* type = find(spec, "type");
            Light light;
            if (type && *type == "ambient") {
                light.type = Light::Type::Ambient;
                SYNVIS_TRY(checkKeys(spec, path, {"type", "color"}));
            } else if (type && *type == "directional") {
                light.type = Light::Type::Directional;
                SYNVIS_TRY(checkKeys(spec, path, {"type", "direction", "color", "shadows"}));
                const std::string direction_path = jsonMember(path, "direction");
                const char* what = "[x, y, z], a non-zero vector of finite numbers";
                const json* direction = find(spec, "direction");
                if (!direction) return expected(direction_path, what, direction);
                auto parsed = readNumbers(*direction, direction_path, 3, what);
                SYNVIS_TRY(parsed);
                const glm::dvec3 d((*parsed)[0], (*parsed)[1], (*parsed)[2]);
                const double length = glm::length(d);
                if (!(length > 0.0) || !std::isfinite(length))
                    return expected(direction_path, what, direction);
                light.direction = glm::vec3(d / length);
                if (const json* shadows = find(spec, "shadows")) {
                    auto flag = readBool(*shadows, jsonMember(path, "shadows"));
                    SYNVIS_TRY(flag);
                    light.shadows = *flag;
                }
            } else {
                return expected(jsonMember(path, "type"), types, type);
            }
            if (const json* color = find(spec, "color")) {
                auto parsed = readLightColor(*color, jsonMember(path, "color"));
                SYNVIS_TRY(parsed);
                light.color = *parsed;
            }
            scene.lights.push_back(light);
        }
        return {};
    }

    Status readFog(const json& root, Scene& scene) const {
        const json* fog = find(root, "fog");
        if (!fog) return {};
        if (!fog->is_object()) return expected("fog", "an object with \"color\" and \"density\"", fog);
        SYNVIS_TRY(checkKeys(*fog, "fog", {"color", "density"}));
        if (const json* color = find(*fog, "color")) {
            auto parsed = readColor(*color, "fog.color");
            SYNVIS_TRY(parsed);
            scene.fog.color = *parsed;
        }
        if (const json* density = find(*fog, "density")) {
            const char* what = "a finite number >= 0";
            auto parsed = readNumber(*density, "fog.density", what);
            SYNVIS_TRY(parsed);
            if (*parsed < 0.0) return expected("fog.density", what, density);
            scene.fog.density = float(*parsed);
        }
        return {};
    }

    Status readObservers(const json& root, Scene& scene) const {
        const json* observers = find(root, "observers");
        const char* what = "a non-empty array of observers (a scene needs at least one eye)";
        if (!observers || !observers->is_array() || observers->empty())
            return expected("observers", what, observers);
        std::map<std::string, std::size_t> first_with_name;
        for (std::size_t i = 0; i < observers->size(); ++i) {
            const std::string path = jsonElement("observers", i);
            auto observer = readObserver((*observers)[i], path);
            SYNVIS_TRY(observer);
            const auto [earlier, fresh] = first_with_name.emplace(observer->name, i);
            if (!fresh)
                return expected(jsonMember(path, "name"),
                                "a name no other observer has (observers[" + std::to_string(earlier->second) +
                                    "] is already called that)",
                                find((*observers)[i], "name"));
            if (const json* sensor = (*observers)[i].is_object() ? find((*observers)[i], "sensor") : nullptr) {
                auto table = readSensorTable(*this, *sensor, jsonMember(path, "sensor"));
                SYNVIS_TRY(table);
                scene.detection.observer_sensors[observer->name] = std::move(*table);
            }
            scene.observers.push_back(std::move(*observer));
        }
        return {};
    }

    Result<Observer> readObserver(const json& spec, const std::string& path) const {
        if (!spec.is_object()) return expected(path, "an object with \"eye\", \"look_at\", ...", &spec);
        SYNVIS_TRY(checkKeys(
            spec, path,
            {"name", "eye", "look_at", "up", "fov_y_deg", "width", "height", "near", "far", "range", "sensor"}));
        Observer observer;
        if (const json* name = find(spec, "name")) {
            auto parsed = readString(*name, jsonMember(path, "name"), "a non-empty string");
            SYNVIS_TRY(parsed);
            observer.name = *parsed;
        }
        for (const char* key : {"eye", "look_at"}) {
            const json* point = find(spec, key);
            const char* point_what = "[x, y, z] of finite numbers";
            if (!point) return expected(jsonMember(path, key), point_what, point);
            auto parsed = readPoint(*point, jsonMember(path, key), point_what);
            SYNVIS_TRY(parsed);
            (std::string(key) == "eye" ? observer.eye : observer.look_at) = *parsed;
        }
        const glm::dvec3 view_direction = observer.look_at - observer.eye;
        const double view_length = glm::length(view_direction);
        if (!(view_length > 1e-6 * std::max(1.0, double(glm::length(observer.eye)))))
            return expected(jsonMember(path, "look_at"), "a point different from eye", find(spec, "look_at"));

        if (const json* up = find(spec, "up")) {
            auto parsed = readPoint(*up, jsonMember(path, "up"), "[x, y, z] of finite numbers");
            SYNVIS_TRY(parsed);
            observer.up = *parsed;
        }
        // glm::lookAt needs up to have a part across the view direction; parallel up gives NaN.
        const glm::dvec3 up(observer.up);
        const double up_length = glm::length(up);
        if (!(up_length > 0.0) ||
            !(glm::length(glm::cross(view_direction / view_length, up / up_length)) > 1e-6))
            return expected(jsonMember(path, "up"),
                            "a non-zero vector not parallel to the view direction (look_at - eye)",
                            find(spec, "up") ? find(spec, "up") : &kDefaultUp);

        if (const json* fov = find(spec, "fov_y_deg")) {
            const char* fov_what = "a number of degrees in (0, 180)";
            auto parsed = readNumber(*fov, jsonMember(path, "fov_y_deg"), fov_what);
            SYNVIS_TRY(parsed);
            if (!(*parsed > 0.0 && *parsed < 180.0))
                return expected(jsonMember(path, "fov_y_deg"), fov_what, fov);
            observer.fov_y_deg = float(*parsed);
        }
        for (const char* key : {"width", "height"}) {
            const json* size = find(spec, key);
            if (!size) continue;
            auto parsed = readInt(*size, jsonMember(path, key), 1, kMaxObserverSide);
            SYNVIS_TRY(parsed);
            (std::string(key) == "width" ? observer.width : observer.height) = *parsed;
        }
        if (const json* near_value = find(spec, "near")) {
            auto parsed = readPositive(*near_value, jsonMember(path, "near"));
            SYNVIS_TRY(parsed);
            observer.near_plane = float(*parsed);
            if (!(observer.near_plane > 0.0f))
                return expected(jsonMember(path, "near"), "a positive finite number", near_value);
        }
        const json* far_value = find(spec, "far");
        if (far_value) {
            auto parsed = readNumber(*far_value, jsonMember(path, "far"), "a finite number");
            SYNVIS_TRY(parsed);
            observer.far_plane = float(*parsed);
        }
        if (!(observer.far_plane > observer.near_plane) || !std::isfinite(observer.far_plane)) {
            std::ostringstream what;
            what << "a finite number greater than near (" << observer.near_plane << ")";
            const json default_far = observer.far_plane;
            return expected(jsonMember(path, "far"), what.str(), far_value ? far_value : &default_far);
        }
        if (const json* range = find(spec, "range")) {
            auto parsed = readPositive(*range, jsonMember(path, "range"));
            SYNVIS_TRY(parsed);
            observer.range = float(*parsed);
        }
        return observer;
    }

    static const json kDefaultUp;

    std::string base_dir_;
    std::map<std::string, int> mesh_index_;
    std::map<std::string, int> material_index_;
    SceneLimits limits_;
    std::set<std::string> used_meshes_, used_materials_;
    std::uint64_t vertices_ = 0, triangles_ = 0, texture_bytes_ = 0;
};

const json SceneReader::kDefaultUp = json::array({0, 1, 0});

}  // namespace

glm::dmat4 modelMatrix(const glm::dvec3& translate, const glm::dvec3& rotate_deg, const glm::dvec3& scale) {
    glm::dmat4 model = glm::translate(glm::dmat4(1.0), translate);
    model = model * rotationAbout(2, rotate_deg.z) * rotationAbout(1, rotate_deg.y) *
            rotationAbout(0, rotate_deg.x);
    return glm::scale(model, scale);
}

Result<glm::dmat4> readTransformJson(const json& spec, const std::string& source, const std::string& path) {
    return SceneReader(source, "", SceneLimits{}).transform(spec, path);
}

Result<Scene> parseSceneJson(const std::string& json_text, const std::string& base_dir,
                             const std::string& source_name, const SceneLimits& limits) {
    const std::string source = source_name.empty() ? std::string("<scene>") : source_name;
    Result<json> root = parseGuardedJson(json_text, source, "(document)", "a scene");
    if (!root) return root.error();
    try {
        return SceneReader(source, base_dir, limits).read(*root);
    } catch (const std::exception& e) {
        // Nothing above should throw past here; if it does, it is still the scene's fault to report.
        return badInput(source + ": (document): expected a readable scene: " + e.what());
    }
}

Result<Scene> loadSceneFile(const std::string& path, const SceneLimits& limits) {
    Result<std::string> text = readWholeFile(path, "scene file", limits.max_file_bytes, "SceneLimits::max_file_bytes");
    if (!text) {
        // The reason comes prefixed with the path, which this message already starts with.
        std::string reason = text.error().message;
        if (reason.rfind(path + ": ", 0) == 0) reason = reason.substr(path.size() + 2);
        return badInput(path + ": (document): expected a readable scene file: " + reason);
    }
    std::string base_dir = std::filesystem::path(path).parent_path().string();
    return parseSceneJson(*text, base_dir, path, limits);
}

}  // namespace synvis
