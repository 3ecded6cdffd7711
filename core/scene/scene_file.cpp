// Scene file reader. Keys and their defaults when left out (docs/design.md "Scene file"):
//   synvis_scene   required, 1
//   meshes         {}      name -> exactly one of
//                          {"obj": "path"} | {"box": [sx, sy, sz]} | {"quad": [w, h]} |
//                          {"sphere": {"radius": 1, "segments": 32}}   (segments an integer in [4, 1024]) |
//                          {"gltf": "path", "mesh": name or index (may be left out where the file has one mesh)} |
//                          {"heightfield": {"png" required, "size" required [sx, sz], "height" required [lo, hi]}}
//                          (core/scene/gltf_reader.hpp, core/scene/heightfield.hpp)
//   materials      {}      name -> {"color": [0.8, 0.8, 0.8], "alpha": 1, "texture": "path",
//                                   "alpha_cutoff": 0 (> 0: texels with alpha below it are cut away)}
//                          (color defaults to [1, 1, 1] when a texture is given: it multiplies the texture)
//   objects        []      [{"name" required, "mesh" required, "material" required, "target": false,
//                            "transform": {"translate": [0, 0, 0], "rotate_deg": [0, 0, 0], "scale": 1}}]
//   imports        []      [{"gltf" required, "transform": as an object's, "targets": [names, paths, globs]}]:
//                          each mesh node of the glTF's scene an object (readImports says how)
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
#include <memory>
#include <set>
#include <tuple>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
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
#include "core/scene/gltf_reader.hpp"
#include "core/scene/heightfield.hpp"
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
            {"synvis_scene", "meshes", "materials", "objects", "imports", "lights", "fog", "background", "observers",
             "detection"}));
        noteWhatObjectsUse(root);
        SYNVIS_TRY(readMeshes(root, scene));
        SYNVIS_TRY(readMaterials(root, scene));
        SYNVIS_TRY(readObjects(root, scene));
        SYNVIS_TRY(readImports(root, scene));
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
        const char* kinds =
            "exactly one of \"obj\", \"box\", \"quad\", \"sphere\", \"gltf\" (with its \"mesh\"), \"heightfield\"";
        if (!spec.is_object()) return expected(path, std::string("an object with ") + kinds, &spec);
        SYNVIS_TRY(checkKeys(spec, path, {"obj", "box", "quad", "sphere", "gltf", "mesh", "heightfield"}));
        const json* gltf_mesh = find(spec, "mesh");
        if (gltf_mesh && !find(spec, "gltf"))
            return problem(jsonMember(path, "mesh"), "\"mesh\" goes with \"gltf\": it names the glTF file's mesh to take");
        if (spec.size() != (gltf_mesh ? 2u : 1u)) return expected(path, std::string("an object with ") + kinds, &spec);
        const std::string kind = gltf_mesh ? std::string("gltf") : spec.begin().key();
        const json& value = spec.at(kind);
        const std::string value_path = jsonMember(path, kind);
        if (kind == "gltf") return readGltfMesh(value, value_path, gltf_mesh, path, build);
        if (kind == "heightfield") return readHeightfield(value, value_path, path, build);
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

    // --- glTF and heightfields ----------------------------------------------------------------

    // The glTF file at `file`, read once however many meshes and imports name it.
    Result<std::shared_ptr<GltfFile>> openGltf(const std::string& file, const std::string& value_path) {
        if (const auto known = gltf_files_.find(file); known != gltf_files_.end()) return known->second;
        auto opened = GltfFile::open(file, limits_);
        if (!opened) return problem(value_path, "expected a loadable glTF file: " + opened.error().message);
        gltf_files_.emplace(file, *opened);
        return *opened;
    }

    // Where a glTF is not loaded (no object uses the mesh) its path must still name a readable file.
    Status checkGltfReadable(const std::string& file, const std::string& value_path) const {
        const std::string extension = std::filesystem::path(file).extension().string();
        const bool binary = extension == ".glb" || extension == ".GLB";
        Status readable = binary ? checkReadableFile(file, "glTF binary file", limits_.max_obj_file_bytes,
                                                     "SceneLimits::max_obj_file_bytes")
                                 : checkReadableFile(file, "glTF file", limits_.max_file_bytes,
                                                     "SceneLimits::max_file_bytes");
        if (!readable) return problem(value_path, "expected a loadable glTF file: " + readable.error().message);
        return {};
    }

    // {"gltf": path, "mesh": name | index}: one glTF mesh, all its primitives merged, in its own
    // coordinates (no node transform); uvs from TEXCOORD_0 where any primitive has them. The
    // object's material applies: the file's materials are not read.
    Result<MeshData> readGltfMesh(const json& value, const std::string& value_path, const json* selector,
                                  const std::string& path, bool build) {
        if (!value.is_string() || value.get<std::string>().empty())
            return expected(value_path, "the path of a glTF file (.gltf or .glb)", &value);
        const std::string selector_path = jsonMember(path, "mesh");
        const char* selector_what = "a mesh's name (a non-empty string) or its index (an integer >= 0)";
        if (selector && !(selector->is_string() && !selector->get<std::string>().empty())) {
            auto index = readInt(*selector, selector_path, 0, std::numeric_limits<int>::max());
            if (!index) return expected(selector_path, selector_what, selector);
        }
        const std::string file = resolve(value.get<std::string>());
        if (!build) {
            SYNVIS_TRY(checkGltfReadable(file, value_path));
            return MeshData{};
        }
        auto gltf = openGltf(file, value_path);
        SYNVIS_TRY(gltf);
        const int count = int((*gltf)->meshCount());
        std::string names;
        for (int m = 0; m < count && m < 8; ++m)
            names += std::string(m ? ", " : "") + "\"" + (*gltf)->meshName(m) + "\"";
        if (count > 8) names += ", ...";
        int mesh = -1;
        if (!selector) {
            if (count != 1)
                return problem(path, "expected \"mesh\": " + file + " has " + std::to_string(count) +
                                         " meshes (name the one to take, by name or index)");
            mesh = 0;
        } else if (selector->is_string()) {
            int matches = 0;
            for (int m = 0; m < count; ++m)
                if ((*gltf)->meshName(m) == selector->get<std::string>()) {
                    if (!matches++) mesh = m;
                }
            if (matches == 0)
                return expected(selector_path, "the name of a mesh in " + file + " (its meshes: " + names + ")", selector);
            if (matches > 1)
                return problem(selector_path, std::to_string(matches) + " meshes in " + file +
                                                  " have that name: name the one to take by its index");
        } else {
            mesh = selector->get<int>();
            if (mesh >= count)
                return expected(selector_path,
                                "a mesh index of " + file + (count ? " (0 to " + std::to_string(count - 1) + ")" : " (it has no meshes)"),
                                selector);
        }
        auto parts = (*gltf)->primitives(mesh);
        if (!parts) return problem(value_path, "expected a loadable glTF file: " + parts.error().message);
        std::uint64_t vertices = 0, triangles = 0;
        bool any_uvs = false;
        for (const GltfPrimitive& p : **parts) {
            vertices += p.position.count;
            triangles += p.triangles;
            any_uvs = any_uvs || p.texcoords.count(0);
        }
        SYNVIS_TRY(spend(path, vertices, triangles));
        auto built = (*gltf)->buildMesh(mesh, **parts, any_uvs ? 0 : -1, false);
        if (!built) return problem(value_path, "expected a loadable glTF file: " + built.error().message);
        return std::move(*built);
    }

    // {"png": path, "size": [sx, sz], "height": [lo, hi]} (core/scene/heightfield.hpp).
    Result<MeshData> readHeightfield(const json& value, const std::string& value_path, const std::string& path,
                                     bool build) {
        const char* what = "{\"png\": path, \"size\": [sx, sz], \"height\": [lo, hi]}";
        if (!value.is_object()) return expected(value_path, what, &value);
        SYNVIS_TRY(checkKeys(value, value_path, {"png", "size", "height"}));
        const std::string png_path = jsonMember(value_path, "png");
        auto png = require(value, value_path, "png", "the path of a greyscale PNG");
        SYNVIS_TRY(png);
        if (!(*png)->is_string() || (*png)->get<std::string>().empty())
            return expected(png_path, "the path of a greyscale PNG", *png);
        const std::string size_path = jsonMember(value_path, "size");
        const char* size_what = "[sx, sz] with each a positive finite number";
        auto size_value = require(value, value_path, "size", size_what);
        SYNVIS_TRY(size_value);
        auto size = readNumbers(**size_value, size_path, 2, size_what, 0.0, HUGE_VAL, true);
        SYNVIS_TRY(size);
        const std::string height_path = jsonMember(value_path, "height");
        const char* height_what = "[lo, hi] of finite numbers with lo <= hi";
        auto height_value = require(value, value_path, "height", height_what);
        SYNVIS_TRY(height_value);
        auto height = readNumbers(**height_value, height_path, 2, height_what);
        SYNVIS_TRY(height);
        if (!((*height)[0] <= (*height)[1])) return expected(height_path, height_what, *height_value);
        const std::string file = resolve((*png)->get<std::string>());
        if (!build) {
            Status readable = checkReadableFile(file, "heightfield image", limits_.max_texture_file_bytes,
                                                "SceneLimits::max_texture_file_bytes");
            if (!readable) return problem(png_path, "expected a loadable heightfield PNG: " + readable.error().message);
            return MeshData{};
        }
        HeightfieldShape shape;
        shape.size_x = (*size)[0];
        shape.size_z = (*size)[1];
        shape.low = (*height)[0];
        shape.high = (*height)[1];
        bool over_budget = false;
        auto mesh = loadHeightfield(file, shape, limits_, [&](std::uint64_t vertices, std::uint64_t triangles) {
            Status spent = spend(path, vertices, triangles);
            over_budget = !spent.ok();
            return spent;
        });
        if (!mesh) {
            if (over_budget) return mesh.error();  // already says where and which limit
            return problem(png_path, "expected a loadable heightfield PNG: " + mesh.error().message);
        }
        return std::move(*mesh);
    }

    // An object's model within float's range (each draw rounds it) and invertible (its normals).
    Status checkModel(const glm::dmat4& model, const std::string& path, const std::string& what) const {
        for (int column = 0; column < 4; ++column)
            for (int row = 0; row < 4; ++row)
                if (!(std::abs(model[column][row]) <= double(std::numeric_limits<float>::max())))
                    return problem(path, what + ": the world transform leaves float's range");
        const double det = glm::determinant(glm::dmat3(model));
        if (!(std::abs(det) > 0.0) || !std::isfinite(det))
            return problem(path, what + ": the world transform is singular (a scale of 0 somewhere on the node chain), "
                                        "so its normals are undefined");
        return {};
    }

    // "imports": [{"gltf": path, "transform": {...}, "targets": [...]}]. Every node with a mesh in
    // the glTF's scene (its "scene", else scenes[0]) becomes an object:
    // - its model is the import's transform * the node chain's (parent * child, each T * R * S or
    //   its matrix), in double;
    // - its name is the node's where no other mesh node of that scene has it, else the node's path:
    //   the components from the root down joined with '/', each a node's name where no sibling has
    //   it (the scene's roots are siblings), else "node<index>";
    // - a mesh whose primitives use k > 1 materials gives k objects "<name>#0" ... "<name>#k-1", in
    //   the order the materials first appear;
    // - its material is the glTF material's (baseColorFactor, baseColorTexture, alphaMode; the
    //   glTF default, white and opaque, for a primitive without one); a MASK surface wholly cut away
    //   (its alpha below the cutoff without a texture, or the cutoff above alpha with one) is left out;
    // - it is a target where a "targets" entry, an fnmatch-style pattern ('*' any run of characters
    //   including '/', '?' any one), matches its name, its path, or its path with leading components
    //   left out ("patrol/*" matches "street/patrol/post"), or those of its node for a part "#j";
    //   an entry that matches nothing is an error, as is an object name the scene already has.
    Status readImports(const json& root, Scene& scene) {
        const json* imports = find(root, "imports");
        if (!imports) return {};
        if (!imports->is_array()) return expected("imports", "an array of glTF imports", imports);
        std::map<std::string, std::string> taken;  // object name -> where it comes from
        for (std::size_t i = 0; i < scene.objects.size(); ++i)
            taken[scene.objects[i].name] = "objects[" + std::to_string(i) + "]";
        // Per glTF file: its materials and images already in the scene, its meshes already built.
        std::map<std::pair<std::string, int>, int> image_index, material_index;  // -2: cut away
        std::map<std::tuple<std::string, int, int>, int> mesh_index;
        // Per glTF file and mesh: its primitives grouped by material, in the order materials first appear.
        using Groups = std::vector<std::pair<int, std::vector<GltfPrimitive>>>;
        std::map<std::pair<std::string, int>, Groups> groups_of;
        std::size_t imported = 0;
        for (std::size_t i = 0; i < imports->size(); ++i) {
            const std::string path = jsonElement("imports", i);
            const json& spec = (*imports)[i];
            if (!spec.is_object()) return expected(path, "an object with \"gltf\", \"transform\", \"targets\"", &spec);
            SYNVIS_TRY(checkKeys(spec, path, {"gltf", "transform", "targets"}));
            const std::string gltf_path = jsonMember(path, "gltf");
            const json* gltf_value = find(spec, "gltf");
            if (!gltf_value || !gltf_value->is_string() || gltf_value->get<std::string>().empty())
                return expected(gltf_path, "the path of a glTF file (.gltf or .glb)", gltf_value);
            glm::dmat4 import_model(1.0);
            if (const json* transform = find(spec, "transform")) {
                auto model = readTransform(*transform, jsonMember(path, "transform"));
                SYNVIS_TRY(model);
                import_model = *model;
            }
            const std::string targets_path = jsonMember(path, "targets");
            std::vector<std::string> patterns;
            if (const json* targets = find(spec, "targets")) {
                if (!targets->is_array()) return expected(targets_path, "an array of names, paths or patterns", targets);
                for (std::size_t t = 0; t < targets->size(); ++t) {
                    auto pattern = readString((*targets)[t], jsonElement(targets_path, t), "a name, path or pattern");
                    SYNVIS_TRY(pattern);
                    patterns.push_back(*pattern);
                }
            }
            const std::string file = resolve(gltf_value->get<std::string>());
            const std::string file_name = std::filesystem::path(file).filename().string();
            auto gltf = openGltf(file, gltf_path);
            SYNVIS_TRY(gltf);
            auto wrap = [&](const Error& error) {
                return problem(gltf_path, "expected a loadable glTF file: " + error.message);
            };
            auto nodes = (*gltf)->meshNodes();
            if (!nodes) return wrap(nodes.error());

            struct Pending {
                Object object;
                std::string path, node_name, node_path, node;
                bool part = false;
            };
            std::vector<Pending> pending;
            for (const GltfMeshNode& node : *nodes) {
                auto known_groups = groups_of.find({file, node.mesh});
                if (known_groups == groups_of.end()) {
                    auto parts = (*gltf)->primitives(node.mesh);
                    if (!parts) return wrap(parts.error());
                    Groups made;
                    std::map<int, std::size_t> group_of_material;
                    for (const GltfPrimitive& p : **parts) {
                        const auto [at, fresh] = group_of_material.emplace(p.material, made.size());
                        if (fresh) made.push_back({p.material, {}});
                        made[at->second].second.push_back(p);
                    }
                    known_groups = groups_of.emplace(std::make_pair(file, node.mesh), std::move(made)).first;
                }
                const Groups& groups = known_groups->second;
                const std::string node_at = "nodes[" + std::to_string(node.node) + "]";
                const glm::dmat4 model = import_model * node.world;
                SYNVIS_TRY(checkModel(model, gltf_path, file + ": " + node_at));
                for (std::size_t g = 0; g < groups.size(); ++g) {
                    const int gltf_material = groups[g].first;
                    auto gm = (*gltf)->material(gltf_material);
                    if (!gm) return wrap(gm.error());
                    const bool textured = gm->image >= 0;
                    auto material = importMaterial(**gltf, file, file_name, gltf_material, *gm, gltf_path, scene,
                                                   image_index, material_index);
                    SYNVIS_TRY(material);
                    if (*material == -2) continue;  // wholly cut away
                    const int uv_set = textured ? gm->tex_coord : -1;
                    const auto key = std::make_tuple(file, node.mesh, gltf_material);
                    auto built = mesh_index.find(key);
                    if (built == mesh_index.end()) {
                        std::uint64_t vertices = 0, triangles = 0;
                        for (const GltfPrimitive& p : groups[g].second) {
                            vertices += p.position.count;
                            triangles += p.triangles;
                        }
                        SYNVIS_TRY(spend(path, vertices, triangles));
                        auto mesh = (*gltf)->buildMesh(node.mesh, groups[g].second, uv_set, textured);
                        if (!mesh) return wrap(mesh.error());
                        mesh->name = file_name + ":" + mesh->name + (groups.size() > 1 ? "#" + std::to_string(g) : "");
                        built = mesh_index.emplace(key, int(scene.meshes.size())).first;
                        scene.meshes.push_back(std::move(*mesh));
                    }
                    if (++imported > kMaxImportedObjects)
                        return problem(path, "the scene's imports make more than " + std::to_string(kMaxImportedObjects) +
                                                 " objects (one per mesh node and material)");
                    Pending entry;
                    const std::string suffix = groups.size() > 1 ? "#" + std::to_string(g) : "";
                    entry.object.name = node.name + suffix;
                    entry.object.mesh = built->second;
                    entry.object.material = *material;
                    entry.object.model = model;
                    entry.path = node.path + suffix;
                    entry.node_name = node.name;
                    entry.node_path = node.path;
                    entry.node = node_at;
                    entry.part = groups.size() > 1;
                    pending.push_back(std::move(entry));
                }
            }
            // What each object answers to: its name, its path and the path's tails (components left
            // out in front), and for a part its node's. A pattern without '*' or '?' is looked up;
            // one with them is tried on each distinct string, within a bound on the characters read.
            std::unordered_map<std::string_view, std::vector<std::size_t>> answers_to;
            auto answer = [&](const std::string& text, std::size_t k, bool tails) {
                answers_to[std::string_view(text)].push_back(k);
                if (!tails) return;
                for (std::size_t slash = text.find('/'); slash != std::string::npos; slash = text.find('/', slash + 1))
                    answers_to[std::string_view(text).substr(slash + 1)].push_back(k);
            };
            for (std::size_t k = 0; k < pending.size(); ++k) {
                answer(pending[k].object.name, k, false);
                answer(pending[k].path, k, true);
                if (pending[k].part) {
                    answer(pending[k].node_name, k, false);
                    answer(pending[k].node_path, k, true);
                }
            }
            for (std::size_t t = 0; t < patterns.size(); ++t) {
                const std::string& pattern = patterns[t];
                bool matched = false;
                if (pattern.find_first_of("*?") == std::string::npos) {
                    if (const auto found = answers_to.find(pattern); found != answers_to.end()) {
                        for (std::size_t k : found->second) pending[k].object.target = true;
                        matched = true;
                    }
                } else {
                    for (const auto& [text, objects] : answers_to) {
                        match_work_ += text.size() + 1;
                        if (match_work_ > kMaxTargetMatchWork)
                            return problem(jsonElement(targets_path, t),
                                           "matching the imports' target patterns against their objects reads more than " +
                                               std::to_string(kMaxTargetMatchWork) +
                                               " characters: use fewer patterns with '*' or '?', or plain names");
                        if (!globMatch(pattern, text)) continue;
                        for (std::size_t k : objects) pending[k].object.target = true;
                        matched = true;
                    }
                }
                if (!matched) {
                    std::string names;
                    for (std::size_t k = 0; k < pending.size() && k < 8; ++k)
                        names += std::string(k ? ", " : "") + "\"" + pending[k].path + "\"";
                    if (pending.size() > 8) names += ", ...";
                    return problem(jsonElement(targets_path, t),
                                   "\"" + pattern + "\" matches no object of " + file +
                                       (pending.empty() ? " (it has none)" : " (its objects' paths: " + names + ")"));
                }
            }
            for (Pending& entry : pending) {
                const auto [earlier, fresh] = taken.emplace(entry.object.name, path + " (" + file + ": " + entry.node + ")");
                if (!fresh)
                    return problem(gltf_path, "the object \"" + entry.object.name + "\" from " + file + ": " + entry.node +
                                                  " has the name of " + earlier->second +
                                                  ": expected object names no other object has");
                scene.objects.push_back(std::move(entry.object));
            }
        }
        return {};
    }

    // The scene material for one glTF material (made once per file), or -2 where MASK cuts the
    // whole surface away. OPAQUE: the base colour, alpha 1; BLEND: translucent with the base
    // colour's alpha; MASK: opaque, texels whose alpha (times the base colour's) is below the
    // cutoff cut away, which synvis's alpha_cutoff says as cutoff / alpha of the texel alone.
    Result<int> importMaterial(GltfFile& gltf, const std::string& file, const std::string& file_name, int index,
                               const GltfMaterial& gm, const std::string& gltf_path, Scene& scene,
                               std::map<std::pair<std::string, int>, int>& image_index,
                               std::map<std::pair<std::string, int>, int>& material_index) {
        if (const auto known = material_index.find({file, index}); known != material_index.end()) return known->second;
        Material material;
        material.name = file_name + ":" + gm.name;
        material.color = glm::vec3(gm.base_color);
        const float alpha = gm.base_color.a;
        bool cut_away = false;
        if (gm.alpha_mode == GltfMaterial::AlphaMode::Blend) {
            material.alpha = alpha;
        } else if (gm.alpha_mode == GltfMaterial::AlphaMode::Mask) {
            if (gm.image < 0) cut_away = alpha < gm.alpha_cutoff;
            else if (gm.alpha_cutoff > 0.0f) {
                const float cutoff = alpha > 0.0f ? gm.alpha_cutoff / alpha : HUGE_VALF;
                if (cutoff > 1.0f) cut_away = true;
                else material.alpha_cutoff = cutoff;
            }
        }
        if (cut_away) {
            material_index[{file, index}] = -2;
            return -2;
        }
        if (gm.image >= 0) {
            auto known = image_index.find({file, gm.image});
            if (known == image_index.end()) {
                auto image = gltf.image(gm.image);
                if (!image) return problem(gltf_path, "expected a loadable glTF file: " + image.error().message);
                texture_bytes_ += image->rgba.size();
                if (texture_bytes_ > limits_.max_texture_bytes)
                    return problem(gltf_path, "the scene's textures reach " + std::to_string(texture_bytes_) +
                                                  " bytes decoded, over the limit of " +
                                                  std::to_string(limits_.max_texture_bytes) +
                                                  " (SceneLimits::max_texture_bytes)");
                known = image_index.emplace(std::make_pair(file, gm.image), int(scene.images.size())).first;
                scene.images.push_back(std::move(*image));
            }
            material.texture = known->second;
        }
        const int made = int(scene.materials.size());
        scene.materials.push_back(std::move(material));
        material_index[{file, index}] = made;
        return made;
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
    std::map<std::string, std::shared_ptr<GltfFile>> gltf_files_;  // by resolved path: each read once
    std::uint64_t match_work_ = 0;  // characters the imports' target patterns have read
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
