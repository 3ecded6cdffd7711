// Scenes: observers, meshes (numpy arrays in and out), textures, materials, objects, lights, fog,
// the detection model, and the scene file reader.
#include <cstring>
#include <sstream>

#include "common.hpp"

namespace synvis_py {

namespace {

using namespace synvis;

template <class T>
void addCopy(py::class_<T>& cls) {
    cls.def("__copy__", [](const T& self) { return T(self); });
    cls.def("__deepcopy__", [](const T& self, py::dict) { return T(self); }, py::arg("memo"));
}

std::string reprText(const py::handle& value) { return py::repr(value).cast<std::string>(); }

std::string vecText(const glm::dvec3& v) {
    std::ostringstream s;
    s << "(" << reprText(py::float_(v.x)) << ", " << reprText(py::float_(v.y)) << ", " << reprText(py::float_(v.z))
      << ")";
    return s.str();
}

// (n, k) float32 from n glm vectors, and back.
template <class Vec, int K>
py::array_t<float> vectorsToArray(const std::vector<Vec>& v) {
    py::array_t<float> a({py::ssize_t(v.size()), py::ssize_t(K)});
    if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(Vec));
    return a;
}

template <class Vec, int K>
std::vector<Vec> arrayToVectors(const py::handle& value, const char* what) {
    if (value.is_none()) return {};
    auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!a) {
        PyErr_Clear();
        raiseBadInput(std::string("MeshData.") + what + ": expected an (n, " + std::to_string(K) + ") array of numbers");
    }
    if (!(a.ndim() == 2 && a.shape(1) == K) && !(a.ndim() == 1 && a.shape(0) == 0))
        raiseBadInput(std::string("MeshData.") + what + ": expected an (n, " + std::to_string(K) +
                      ") array, got shape " + reprText(py::array(a).attr("shape")));
    std::vector<Vec> out(std::size_t(a.ndim() == 2 ? a.shape(0) : 0));
    static_assert(sizeof(Vec) == K * sizeof(float), "glm vectors are packed floats");
    if (!out.empty()) std::memcpy(static_cast<void*>(out.data()), a.data(), out.size() * sizeof(Vec));
    for (const Vec& p : out)
        for (int k = 0; k < K; ++k)
            if (!std::isfinite(p[k])) raiseBadInput(std::string("MeshData.") + what + ": expected finite numbers");
    return out;
}

std::vector<std::uint32_t> arrayToIndices(const py::handle& value) {
    if (value.is_none()) return {};
    py::array original = py::array::ensure(value);
    if (!original) {
        PyErr_Clear();
        raiseBadInput("MeshData.indices: expected an array of whole numbers, three per triangle");
    }
    if (original.size() == 0) return {};
    const char kind = original.dtype().kind();
    if (kind != 'i' && kind != 'u')
        raiseBadInput(std::string("MeshData.indices: expected whole numbers (an integer array), got dtype ") +
                      py::str(original.dtype()).cast<std::string>());
    auto signed_indices = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(original);
    if (!signed_indices) {
        PyErr_Clear();
        raiseBadInput("MeshData.indices: expected an array of whole numbers, three per triangle");
    }
    const py::ssize_t n = signed_indices.size();
    if (n % 3 != 0)
        raiseBadInput("MeshData.indices: expected three per triangle, got " + std::to_string(n) + " (an (m, 3) array or a flat one)");
    std::vector<std::uint32_t> out(static_cast<std::size_t>(n));
    const std::int64_t* data = signed_indices.data();
    for (py::ssize_t i = 0; i < n; ++i) {
        if (data[i] < 0 || data[i] > std::int64_t(UINT32_MAX))
            raiseBadInput("MeshData.indices[" + std::to_string(i) + "]: " + std::to_string(data[i]) +
                          " is not a vertex index (0 .. 2^32 - 1)");
        out[std::size_t(i)] = std::uint32_t(data[i]);
    }
    return out;
}

// Area-weighted vertex normals (a vertex that no triangle uses gets +Y).
std::vector<glm::vec3> vertexNormals(const MeshData& mesh) {
    std::vector<glm::dvec3> sum(mesh.positions.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        if (a >= sum.size() || b >= sum.size() || c >= sum.size()) continue;  // checked where the scene is used
        const glm::dvec3 pa(mesh.positions[a]), pb(mesh.positions[b]), pc(mesh.positions[c]);
        const glm::dvec3 n = glm::cross(pb - pa, pc - pa);  // twice the area, along the normal
        sum[a] += n;
        sum[b] += n;
        sum[c] += n;
    }
    std::vector<glm::vec3> normals(sum.size());
    for (std::size_t i = 0; i < sum.size(); ++i)
        normals[i] = glm::length(sum[i]) > 0.0 ? glm::vec3(glm::normalize(sum[i])) : glm::vec3(0, 1, 0);
    return normals;
}

// RGBA8 rows top-down, as Image holds them, to (h, w, 4) uint8 and back.
py::array_t<std::uint8_t> imageToArray(const Image& image) {
    py::array_t<std::uint8_t> a({py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(4)});
    if (!image.rgba.empty() && image.rgba.size() == std::size_t(image.width) * image.height * 4)
        std::memcpy(a.mutable_data(), image.rgba.data(), image.rgba.size());
    else
        std::memset(a.mutable_data(), 0, std::size_t(a.size()));
    return a;
}

void setImagePixels(Image& image, const py::handle& value) {
    auto a = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!a || a.ndim() != 3 || a.shape(2) != 4 || a.shape(0) < 1 || a.shape(1) < 1) {
        PyErr_Clear();
        raiseBadInput("Image.rgba: expected an (h, w, 4) uint8 array, rows top-down");
    }
    image.height = int(a.shape(0));
    image.width = int(a.shape(1));
    image.rgba.assign(a.data(), a.data() + a.size());
}

Light::Type lightTypeArg(const std::string& name) {
    if (name == "ambient") return Light::Type::Ambient;
    if (name == "directional") return Light::Type::Directional;
    raiseBadInput("Light.type '" + name + "': expected ambient or directional");
}
const char* lightTypeName(Light::Type type) { return type == Light::Type::Ambient ? "ambient" : "directional"; }

glm::dvec3 scaleArg(const py::handle& scale) {
    if (py::isinstance<py::float_>(scale) || py::isinstance<py::int_>(scale)) return glm::dvec3(scale.cast<double>());
    try {
        return scale.cast<glm::dvec3>();
    } catch (const py::cast_error&) {
        raiseBadInput("scale: expected a positive number or (sx, sy, sz)");
    }
}

SceneLimits limitsArg(const py::handle& limits) {
    if (limits.is_none()) return SceneLimits{};
    return limits.cast<SceneLimits>();
}

}  // namespace

Status checkSceneContents(const Scene& scene) {
    const std::string source = scene.source.empty() ? std::string("<scene>") : scene.source;
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const MeshData& mesh = scene.meshes[m];
        const std::string what = source + ": meshes[" + std::to_string(m) + "] ('" + mesh.name + "')";
        if (mesh.normals.size() != mesh.positions.size())
            return badInput(what + ": " + std::to_string(mesh.normals.size()) + " normals for " +
                            std::to_string(mesh.positions.size()) + " positions (expected one per position)");
        if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size())
            return badInput(what + ": " + std::to_string(mesh.uvs.size()) + " uvs for " +
                            std::to_string(mesh.positions.size()) + " positions (expected none or one per position)");
        if (mesh.indices.size() % 3 != 0)
            return badInput(what + ": " + std::to_string(mesh.indices.size()) + " indices (expected three per triangle)");
        for (std::size_t i = 0; i < mesh.indices.size(); ++i)
            if (mesh.indices[i] >= mesh.positions.size())
                return badInput(what + ": indices[" + std::to_string(i) + "] is " + std::to_string(mesh.indices[i]) +
                                ", past its " + std::to_string(mesh.positions.size()) + " vertices");
    }
    for (std::size_t i = 0; i < scene.images.size(); ++i) {
        const Image& image = scene.images[i];
        if (image.width < 1 || image.height < 1 ||
            image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
            return badInput(source + ": images[" + std::to_string(i) + "]: " + std::to_string(image.rgba.size()) +
                            " bytes for " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                            " RGBA8 (expected width * height * 4, width and height at least 1)");
    }
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const Material& material = scene.materials[i];
        if (material.texture < -1 || material.texture >= int(scene.images.size()))
            return badInput(source + ": materials[" + std::to_string(i) + "] ('" + material.name + "') names texture " +
                            std::to_string(material.texture) + "; the scene has images 0.." +
                            std::to_string(int(scene.images.size()) - 1) + " (-1: none)");
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        if (o.mesh < 0 || o.mesh >= int(scene.meshes.size()) || o.material < 0 ||
            o.material >= int(scene.materials.size()))
            return badInput(source + ": objects[" + std::to_string(i) + "] ('" + o.name + "') names mesh " +
                            std::to_string(o.mesh) + " and material " + std::to_string(o.material) + "; the scene has " +
                            std::to_string(scene.meshes.size()) + " meshes and " +
                            std::to_string(scene.materials.size()) + " materials");
    }
    return {};
}

void bindScene(py::module_& m) {
    // ---- Observer ------------------------------------------------------------------------------
    py::class_<Observer> observer(m, "Observer",
                                  "An observer's eye and view: position in double, like world coordinates; the view's "
                                  "size in pixels; a sight range (0: none).");
    observer
        .def(py::init([](const std::string& name, const glm::dvec3& eye, const glm::dvec3& look_at, const glm::dvec3& up,
                         float fov_y_deg, int width, int height, float near_plane, float far_plane, float range,
                         double aspect) {
                 Observer o;
                 o.name = name;
                 o.eye = eye;
                 o.look_at = look_at;
                 o.up = up;
                 o.fov_y_deg = fov_y_deg;
                 o.width = width;
                 o.height = height;
                 o.near_plane = near_plane;
                 o.far_plane = far_plane;
                 o.range = range;
                 o.aspect = aspect;
                 return o;
             }),
             py::arg("name") = "eye", py::arg("eye") = glm::dvec3(0.0, 0.0, -100.0), py::arg("look_at") = glm::dvec3(0.0),
             py::arg("up") = glm::dvec3(0.0, 1.0, 0.0), py::arg("fov_y_deg") = 60.0f, py::arg("width") = 512,
             py::arg("height") = 512, py::arg("near_plane") = 0.1f, py::arg("far_plane") = 5000.0f,
             py::arg("range") = 0.0f, py::arg("aspect") = 0.0)
        .def_readwrite("name", &Observer::name)
        .def_readwrite("eye", &Observer::eye)
        .def_readwrite("look_at", &Observer::look_at)
        .def_readwrite("up", &Observer::up)
        .def_readwrite("fov_y_deg", &Observer::fov_y_deg)
        .def_readwrite("width", &Observer::width)
        .def_readwrite("height", &Observer::height)
        .def_readwrite("near_plane", &Observer::near_plane)
        .def_readwrite("far_plane", &Observer::far_plane)
        .def_readwrite("range", &Observer::range)
        .def_readwrite("aspect", &Observer::aspect)
        .def("view", &Observer::view, "glm::lookAt(eye, look_at, up) as a (4, 4) float64 array, [row, column]")
        .def("projection", &Observer::projection, "The perspective projection, (4, 4) float64, [row, column]")
        .def("aspect_ratio", &Observer::aspectRatio)
        .def("view_rotation", &Observer::viewRotation, "view() with the eye at the origin: the rotation alone")
        .def("__eq__",
             [](const Observer& a, const Observer& b) {
                 return a.name == b.name && a.eye == b.eye && a.look_at == b.look_at && a.up == b.up &&
                        a.fov_y_deg == b.fov_y_deg && a.width == b.width && a.height == b.height &&
                        a.near_plane == b.near_plane && a.far_plane == b.far_plane && a.range == b.range &&
                        a.aspect == b.aspect;
             })
        .def("__repr__", [](const Observer& o) {
            return "Observer(name=" + reprText(py::str(o.name)) + ", eye=" + vecText(o.eye) +
                   ", look_at=" + vecText(o.look_at) + ", width=" + std::to_string(o.width) +
                   ", height=" + std::to_string(o.height) + ")";
        });
    observer.attr("__hash__") = py::none();
    addCopy(observer);
    m.attr("MAX_FAR_OVER_NEAR") = kMaxFarOverNear;
    m.def("depth_range_problem", &depthRangeProblem, py::arg("near_plane"), py::arg("far_plane"),
          "Why these near and far cannot be drawn with, naming the limit and the fix; '' when they can");
    m.def("eye_relative_model", &eyeRelativeModel, py::arg("model"), py::arg("eye"),
          "The model with the eye subtracted from its translation, in double");
    m.def(
        "model_view_projection",
        [](const Observer& o, const glm::dmat4& model) { return glm::dmat4(modelViewProjection(o, model)); },
        py::arg("observer"), py::arg("model"),
        "proj * viewRotation * eyeRelativeModel, rounded once to float as every draw uses it (returned as float64)");

    // ---- MeshData ------------------------------------------------------------------------------
    py::class_<MeshData> mesh(m, "MeshData",
                              "A triangle list: positions (n, 3) and normals (n, 3) float32, uvs (n, 2) or empty, "
                              "indices uint32, three per triangle. Arrays are copied in and out.");
    mesh.def(py::init([](const std::string& name, const py::object& positions, const py::object& indices,
                         const py::object& normals, const py::object& uvs) {
                 MeshData d;
                 d.name = name;
                 d.positions = arrayToVectors<glm::vec3, 3>(positions, "positions");
                 d.indices = arrayToIndices(indices);
                 d.normals = normals.is_none() ? vertexNormals(d) : arrayToVectors<glm::vec3, 3>(normals, "normals");
                 d.uvs = arrayToVectors<glm::vec2, 2>(uvs, "uvs");
                 return d;
             }),
             py::arg("name") = "", py::arg("positions") = py::none(), py::arg("indices") = py::none(),
             py::arg("normals") = py::none(), py::arg("uvs") = py::none(),
             "normals=None: area-weighted vertex normals from the triangles")
        .def_readwrite("name", &MeshData::name)
        .def_property(
            "positions", [](const MeshData& d) { return vectorsToArray<glm::vec3, 3>(d.positions); },
            [](MeshData& d, const py::object& v) { d.positions = arrayToVectors<glm::vec3, 3>(v, "positions"); })
        .def_property(
            "normals", [](const MeshData& d) { return vectorsToArray<glm::vec3, 3>(d.normals); },
            [](MeshData& d, const py::object& v) { d.normals = arrayToVectors<glm::vec3, 3>(v, "normals"); })
        .def_property(
            "uvs", [](const MeshData& d) { return vectorsToArray<glm::vec2, 2>(d.uvs); },
            [](MeshData& d, const py::object& v) { d.uvs = arrayToVectors<glm::vec2, 2>(v, "uvs"); })
        .def_property(
            "indices",
            [](const MeshData& d) {
                py::array_t<std::uint32_t> a(py::ssize_t(d.indices.size()));
                if (!d.indices.empty())
                    std::memcpy(a.mutable_data(), d.indices.data(), d.indices.size() * sizeof(std::uint32_t));
                return a;
            },
            [](MeshData& d, const py::object& v) { d.indices = arrayToIndices(v); })
        .def("compute_normals", [](MeshData& d) { d.normals = vertexNormals(d); },
             "Replaces the normals by area-weighted vertex normals of the triangles")
        .def("triangle_count", &MeshData::triangleCount)
        .def("__repr__", [](const MeshData& d) {
            return "MeshData(name=" + reprText(py::str(d.name)) + ", " + std::to_string(d.positions.size()) +
                   " vertices, " + std::to_string(d.triangleCount()) + " triangles)";
        });
    addCopy(mesh);

    // ---- Image ---------------------------------------------------------------------------------
    py::class_<Image> image(m, "Image", "An RGBA8 texture; rgba is (h, w, 4) uint8, rows top-down as in the file");
    image
        .def(py::init([](const py::object& rgba, const std::string& path) {
                 Image i;
                 i.path = path;
                 if (!rgba.is_none()) setImagePixels(i, rgba);
                 return i;
             }),
             py::arg("rgba") = py::none(), py::arg("path") = "")
        .def_readwrite("path", &Image::path)
        .def_readonly("width", &Image::width)
        .def_readonly("height", &Image::height)
        .def_property("rgba", &imageToArray, &setImagePixels)
        .def("__repr__", [](const Image& i) {
            return "Image(" + std::to_string(i.width) + "x" + std::to_string(i.height) + ", path=" +
                   reprText(py::str(i.path)) + ")";
        });
    addCopy(image);

    // ---- Material, Object, Light, Fog ----------------------------------------------------------
    py::class_<Material> material(m, "Material");
    material
        .def(py::init([](const std::string& name, const glm::vec3& color, float alpha, int texture, float alpha_cutoff) {
                 return Material{name, color, alpha, texture, alpha_cutoff};
             }),
             py::arg("name") = "", py::arg("color") = glm::vec3(0.8f), py::arg("alpha") = 1.0f,
             py::arg("texture") = -1, py::arg("alpha_cutoff") = 0.0f)
        .def_readwrite("name", &Material::name)
        .def_readwrite("color", &Material::color)
        .def_readwrite("alpha", &Material::alpha, "< 1: translucent")
        .def_readwrite("texture", &Material::texture, "index into Scene.images, multiplied with color; -1: none")
        .def_readwrite("alpha_cutoff", &Material::alpha_cutoff, "> 0: texels whose alpha is below it are cut away")
        .def("__repr__", [](const Material& x) { return "Material(name=" + reprText(py::str(x.name)) + ")"; });
    addCopy(material);

    py::class_<Object> object(m, "Object", "A mesh with a material placed in the world; model is a (4, 4) float64 array");
    object
        .def(py::init([](const std::string& name, int mesh_index, int material_index, bool target, const glm::dmat4& model) {
                 Object o;
                 o.name = name;
                 o.mesh = mesh_index;
                 o.material = material_index;
                 o.target = target;
                 o.model = model;
                 return o;
             }),
             py::arg("name") = "", py::arg("mesh") = -1, py::arg("material") = -1, py::arg("target") = false,
             py::arg("model") = glm::dmat4(1.0))
        .def_readwrite("name", &Object::name)
        .def_readwrite("mesh", &Object::mesh)
        .def_readwrite("material", &Object::material)
        .def_readwrite("target", &Object::target)
        .def_readwrite("model", &Object::model)
        .def("__repr__", [](const Object& o) {
            return "Object(name=" + reprText(py::str(o.name)) + ", mesh=" + std::to_string(o.mesh) +
                   ", material=" + std::to_string(o.material) + ", target=" + (o.target ? "True" : "False") + ")";
        });
    addCopy(object);

    py::class_<Light> light(m, "Light", "type 'ambient' or 'directional' (direction: the way the light travels)");
    light
        .def(py::init([](const std::string& type, const glm::vec3& color, const glm::vec3& direction, bool shadows) {
                 return Light{lightTypeArg(type), color, direction, shadows};
             }),
             py::arg("type") = "ambient", py::arg("color") = glm::vec3(1.0f),
             py::arg("direction") = glm::vec3(0.0f, -1.0f, 0.0f), py::arg("shadows") = false)
        .def_property(
            "type", [](const Light& l) { return lightTypeName(l.type); },
            [](Light& l, const std::string& t) { l.type = lightTypeArg(t); })
        .def_readwrite("color", &Light::color)
        .def_readwrite("direction", &Light::direction)
        .def_readwrite("shadows", &Light::shadows)
        .def("__repr__", [](const Light& l) { return std::string("Light(type='") + lightTypeName(l.type) + "')"; });
    addCopy(light);

    py::class_<Fog> fog(m, "Fog");
    fog.def(py::init([](const glm::vec3& color, float density) { return Fog{color, density}; }),
            py::arg("color") = glm::vec3(0.6f, 0.7f, 0.8f), py::arg("density") = 0.0f)
        .def_readwrite("color", &Fog::color)
        .def_readwrite("density", &Fog::density);
    addCopy(fog);

    // ---- the detection model -------------------------------------------------------------------
    py::class_<SensorPoint> sensor_point(m, "SensorPoint");
    sensor_point
        .def(py::init([](double contrast, double cycles) { return SensorPoint{contrast, cycles}; }),
             py::arg("contrast") = 0.0, py::arg("cycles_per_mrad") = 0.0)
        .def_readwrite("contrast", &SensorPoint::contrast)
        .def_readwrite("cycles_per_mrad", &SensorPoint::cycles_per_mrad)
        .def("__repr__", [](const SensorPoint& p) {
            return "SensorPoint(contrast=" + reprText(py::float_(p.contrast)) +
                   ", cycles_per_mrad=" + reprText(py::float_(p.cycles_per_mrad)) + ")";
        });
    addCopy(sensor_point);

    py::class_<DetectionModel> detection(m, "DetectionModel",
                                         "How counts and contrast become detection levels (synvis/detection.hpp)");
    detection.def(py::init<>())
        .def_readwrite("hazy_weight", &DetectionModel::hazy_weight)
        .def_readwrite("n50_detect", &DetectionModel::n50_detect)
        .def_readwrite("n50_recognize", &DetectionModel::n50_recognize)
        .def_readwrite("n50_identify", &DetectionModel::n50_identify)
        .def_readwrite("search_seconds", &DetectionModel::search_seconds)
        .def_readwrite("ring_px", &DetectionModel::ring_px)
        .def_readwrite("assumed_contrast", &DetectionModel::assumed_contrast)
        .def_readwrite("seed", &DetectionModel::seed)
        .def_readwrite("sensor", &DetectionModel::sensor, "list of SensorPoint (a copy: assign a new list to change it)")
        .def_readwrite("observer_sensors", &DetectionModel::observer_sensors)
        .def("sensor_for", &DetectionModel::sensorFor, py::arg("observer"));
    addCopy(detection);
    m.def("unaided_eye_sensor", &unaidedEyeSensor, "The unaided eye in daylight (the default sensor table)");
    m.def("sensor_table_problem", &sensorTableProblem, py::arg("sensor"), "Why a table is unusable ('' when it is fine)");

    // ---- Scene ---------------------------------------------------------------------------------
    py::class_<Scene> scene(m, "Scene",
                            "Plain data: meshes, images, materials, objects, lights, fog, observers, detection. The "
                            "list attributes are copies: change one and assign it back, or use the add_* methods.");
    scene.def(py::init([](const std::string& source) {
                  Scene s;
                  s.source = source;
                  return s;
              }),
              py::arg("source") = "<python>")
        .def_readwrite("source", &Scene::source)
        .def_readwrite("meshes", &Scene::meshes)
        .def_readwrite("images", &Scene::images)
        .def_readwrite("materials", &Scene::materials)
        .def_readwrite("objects", &Scene::objects)
        .def_readwrite("lights", &Scene::lights)
        .def_readwrite("fog", &Scene::fog)
        .def_readwrite("background", &Scene::background)
        .def_readwrite("observers", &Scene::observers)
        .def_readwrite("detection", &Scene::detection)
        .def("add_mesh", [](Scene& s, const MeshData& x) { s.meshes.push_back(x); return s.meshes.size() - 1; },
             py::arg("mesh"), "Appends; returns its index (Object.mesh)")
        .def("add_image", [](Scene& s, const Image& x) { s.images.push_back(x); return s.images.size() - 1; },
             py::arg("image"), "Appends; returns its index (Material.texture)")
        .def("add_material", [](Scene& s, const Material& x) { s.materials.push_back(x); return s.materials.size() - 1; },
             py::arg("material"), "Appends; returns its index (Object.material)")
        .def("add_object", [](Scene& s, const Object& x) { s.objects.push_back(x); return s.objects.size() - 1; },
             py::arg("object"), "Appends; returns its index")
        .def("add_light", [](Scene& s, const Light& x) { s.lights.push_back(x); return s.lights.size() - 1; },
             py::arg("light"))
        .def("add_observer", [](Scene& s, const Observer& x) { s.observers.push_back(x); return s.observers.size() - 1; },
             py::arg("observer"))
        .def("target_indices", &Scene::targetIndices, "Indices into objects of the targets, in file order")
        .def(
            "find_observer",
            [](const Scene& s, const std::string& name) -> std::optional<Observer> {
                if (const Observer* o = s.findObserver(name)) return *o;
                return std::nullopt;
            },
            py::arg("name"), "A copy of the observer of that name, or None")
        .def("check", [](const Scene& s) { check(checkSceneContents(s)); },
             "Raises BadInputError where a mesh, texture or index would not draw (Session.set_scene checks it too)")
        .def("__repr__", [](const Scene& s) {
            return "Scene(source=" + reprText(py::str(s.source)) + ", " + std::to_string(s.meshes.size()) + " meshes, " +
                   std::to_string(s.objects.size()) + " objects, " + std::to_string(s.targetIndices().size()) +
                   " targets, " + std::to_string(s.observers.size()) + " observers)";
        });
    addCopy(scene);

    py::class_<SceneLimits> limits(m, "SceneLimits", "What a scene file may ask for before it is refused");
    limits
        .def(py::init([](py::kwargs kwargs) {
                 SceneLimits l;
                 py::object self = py::cast(l);
                 for (auto item : kwargs) {
                     const std::string key = py::str(item.first).cast<std::string>();
                     if (!py::hasattr(self, key.c_str()))
                         raiseBadInput("SceneLimits: no limit called '" + key + "'");
                     self.attr(key.c_str()) = item.second;
                 }
                 return self.cast<SceneLimits>();
             }))
        .def_readwrite("max_file_bytes", &SceneLimits::max_file_bytes)
        .def_readwrite("max_obj_file_bytes", &SceneLimits::max_obj_file_bytes)
        .def_readwrite("max_texture_file_bytes", &SceneLimits::max_texture_file_bytes)
        .def_readwrite("max_texture_side", &SceneLimits::max_texture_side)
        .def_readwrite("max_vertices", &SceneLimits::max_vertices)
        .def_readwrite("max_triangles", &SceneLimits::max_triangles)
        .def_readwrite("max_texture_bytes", &SceneLimits::max_texture_bytes);
    addCopy(limits);

    m.def(
        "load_scene",
        [](const py::object& path, const py::object& limits_arg) {
            const std::string file = pathArg(path);
            const SceneLimits l = limitsArg(limits_arg);
            Result<Scene> loaded = badInput("");
            {
                py::gil_scoped_release release;
                loaded = loadSceneFile(file, l);
            }
            return take(std::move(loaded));
        },
        py::arg("path"), py::arg("limits") = py::none(),
        "Reads a scene file (\"synvis_scene\": 1); relative mesh and texture paths are the file's folder's. "
        "BadInputError names the file, the JSON path and what was expected.");
    m.def(
        "parse_scene",
        [](const py::object& text, const py::object& base_dir, const std::string& source, const py::object& limits_arg) {
            std::string json_text;
            if (py::isinstance<py::str>(text))
                json_text = text.cast<std::string>();
            else if (py::isinstance<py::bytes>(text))
                json_text = text.cast<std::string>();
            else
                json_text = py::module_::import("json").attr("dumps")(text).cast<std::string>();
            const std::string dir = base_dir.is_none() ? std::string() : pathArg(base_dir);
            const SceneLimits l = limitsArg(limits_arg);
            Result<Scene> parsed = badInput("");
            {
                py::gil_scoped_release release;
                parsed = parseSceneJson(json_text, dir, source, l);
            }
            return take(std::move(parsed));
        },
        py::arg("text"), py::arg("base_dir") = py::none(), py::arg("source") = "<python>", py::arg("limits") = py::none(),
        "A scene from JSON text (or a dict, written as JSON first); base_dir resolves relative paths "
        "(None: the working directory); source starts every error message and becomes Scene.source.");
    m.def("default_scene", &defaultScene, py::arg("eye_x") = 0.0f,
          "The built-in scene: observer 'eye' at (eye_x, 0, -100); the target 'figure' about half hidden at eye_x=5");
    m.def(
        "model_matrix",
        [](const glm::dvec3& translate, const glm::dvec3& rotate_deg, const py::object& scale) {
            return modelMatrix(translate, rotate_deg, scaleArg(scale));
        },
        py::arg("translate") = glm::dvec3(0.0), py::arg("rotate_deg") = glm::dvec3(0.0), py::arg("scale") = 1.0,
        "The scene file's transform, translate * Rz * Ry * Rx * scale, as a (4, 4) float64 array [row, column]");
}

}  // namespace synvis_py
