// Sessions and worlds: the GIL is released while the library works, and taken again for the log
// and the pass pictures, which call back into Python on the calling thread.
#include <filesystem>
#include <optional>
#include <system_error>

#include "common.hpp"
#include "pass_image_py.hpp"

namespace synvis_py {

namespace {

using namespace synvis;

LogCallback logCallback(const std::shared_ptr<PyCallable>& callable) {
    return [callable](LogLevel level, const std::string& message) {
        py::gil_scoped_acquire gil;
        try {
            callable->function(to_string(level), message);
        } catch (py::error_already_set& e) {
            // The library is mid-call: the error cannot travel through it. Python's own way for that.
            e.discard_as_unraisable("synvis log callback");
        } catch (const std::exception& e) {
            PyErr_SetString(PyExc_RuntimeError, e.what());
            py::error_already_set().discard_as_unraisable("synvis log callback");
        }
    };
}

// The pass pictures' sink: each picture to the Python callable; the first exception it raises stops
// the rest and is raised again once evaluate() returns.
struct PassImageSink {
    std::shared_ptr<PyCallable> callable;
    std::optional<py::error_already_set> error;
};

std::function<void(const PassImage&)> passImageCallback(const std::shared_ptr<PassImageSink>& sink) {
    return [sink](const PassImage& image) {
        py::gil_scoped_acquire gil;
        if (sink->error) return;
        PassImagePy picture;
        picture.what = image.what;
        picture.observer = image.observer;
        picture.algorithm = image.algorithm;
        picture.width = image.width;
        picture.height = image.height;
        // One copy: the library hands a const picture. Every array of it is then a view of this copy.
        picture.rgba = std::make_shared<std::vector<std::uint8_t>>(image.rgba);
        try {
            sink->callable->function(py::cast(std::move(picture)));
        } catch (py::error_already_set& e) {
            sink->error = std::move(e);
        } catch (const std::exception& e) {
            PyErr_SetString(PyExc_RuntimeError, e.what());
            sink->error = py::error_already_set();
        }
    };
}

// pass_images=callable: the sink the options hand each picture to (none where it is None).
std::shared_ptr<PassImageSink> attachPassImages(QueryOptions& options, const py::object& pass_images, const char* call) {
    if (pass_images.is_none()) return nullptr;
    if (!PyCallable_Check(pass_images.ptr()))
        raiseBadInput(std::string(call) + ": pass_images: expected a callable (PassImage), e.g. a list's append");
    auto sink = std::make_shared<PassImageSink>();
    sink->callable = std::make_shared<PyCallable>(pass_images);
    options.pass_images = passImageCallback(sink);
    return sink;
}

// The evaluation's result, or the first exception the pass pictures' callable raised.
template <class T>
T finish(Result<T>&& result, const std::shared_ptr<PassImageSink>& sink) {
    if (sink && sink->error) throw py::error_already_set(*sink->error);
    return take(std::move(result));
}

std::string dumpDirectory(const py::handle& dir) {
    if (dir.is_none()) return "";
    const std::string path = pathArg(dir);
    if (path.empty()) return "";
    std::error_code error;
    std::filesystem::create_directories(path, error);
    if (error) raiseBadInput("dump_images " + path + ": cannot create the directory: " + error.message());
    if (!std::filesystem::is_directory(path)) raiseBadInput("dump_images " + path + ": exists and is not a directory");
    return path;
}

std::string observerNames(const Scene& scene) {
    std::string names;
    for (const Observer& o : scene.observers) names += (names.empty() ? "" : ", ") + o.name;
    return names.empty() ? std::string("none") : names;
}

// An Observer, or the name of one in `scene`.
Observer observerArg(const py::handle& value, const Scene* scene, const char* call) {
    if (py::isinstance<Observer>(value)) return value.cast<Observer>();
    if (py::isinstance<py::str>(value)) {
        const std::string name = value.cast<std::string>();
        if (!scene) raiseBadInput(std::string(call) + ": observer '" + name + "' by name needs a scene (set_scene first)");
        if (const Observer* o = scene->findObserver(name)) return *o;
        raiseBadInput(std::string(call) + ": the scene has no observer called '" + name + "'; it has: " + observerNames(*scene));
    }
    raiseBadInput(std::string(call) + ": expected an Observer or the name of one in the scene, got " +
                  py::repr(value).cast<std::string>());
}

std::vector<Observer> observersArg(const py::handle& value, const Scene* scene, const char* call) {
    if (value.is_none()) {
        if (!scene) raiseBadInput(std::string(call) + ": no scene (set_scene first)");
        return scene->observers;
    }
    if (py::isinstance<Observer>(value) || py::isinstance<py::str>(value))
        return {observerArg(value, scene, call)};
    std::vector<Observer> list;
    for (py::handle item : value) list.push_back(observerArg(item, scene, call));
    return list;
}

QueryOptions queryOptions(const std::string& reduction, bool plan, const py::object& dump_images, double lod_error,
                          int samples, const std::string& sampling) {
    QueryOptions o;
    o.reduction = reductionArg(reduction);
    o.plan = plan;
    o.dump_images_dir = dumpDirectory(dump_images);
    o.lod_error_px = lod_error;
    o.samples = samples;
    o.sample_pattern = samplingArg(sampling);
    return o;
}

FrameOptions frameOptions(bool batch, const std::string& reduction, bool plan, const py::object& dump_images,
                          double lod_error, int samples, const std::string& sampling) {
    FrameOptions o;
    o.batch = batch;
    o.reduction = reductionArg(reduction);
    o.plan = plan;
    o.dump_images_dir = dumpDirectory(dump_images);
    o.lod_error_px = lod_error;
    o.samples = samples;
    o.sample_pattern = samplingArg(sampling);
    return o;
}

// Session and World calls: the library's work without the GIL.
template <class T, class F>
T released(F&& work) {
    std::optional<T> out;
    {
        py::gil_scoped_release release;
        out.emplace(work());
    }
    return std::move(*out);
}

// Names are looked up here, on the world's thread; ids go to the library, which refuses other threads.
EntityId entityArg(WorldHandle& h, const py::handle& id, const char* call) {
    if (py::isinstance<py::str>(id)) {
        World& world = h.getOnOwner(call);
        const std::string name = id.cast<std::string>();
        if (std::optional<EntityId> found = world.findEntity(name)) return *found;
        raiseBadInput(std::string("World.") + call + ": no entity called '" + name + "'");
    }
    if (!py::isinstance<py::int_>(id) || py::isinstance<py::bool_>(id))
        raiseBadInput(std::string("World.") + call + ": expected an entity id (int) or name (str)");
    const long long v = id.cast<long long>();
    if (v < 0) raiseBadInput(std::string("World.") + call + ": no entity " + std::to_string(v) + " (ids are 0 or more)");
    return EntityId(v);
}

ObserverId observerIdArg(WorldHandle& h, const py::handle& id, const char* call) {
    if (py::isinstance<py::str>(id)) {
        World& world = h.getOnOwner(call);
        const std::string name = id.cast<std::string>();
        const std::vector<ObserverId> ids = world.observerIds();
        const Scene& now = world.scene();  // its observers are the live ones, in the ids' order
        for (std::size_t i = 0; i < ids.size() && i < now.observers.size(); ++i)
            if (now.observers[i].name == name) return ids[i];
        raiseBadInput(std::string("World.") + call + ": no observer called '" + name + "'");
    }
    if (!py::isinstance<py::int_>(id) || py::isinstance<py::bool_>(id))
        raiseBadInput(std::string("World.") + call + ": expected an observer id (int) or name (str)");
    const long long v = id.cast<long long>();
    if (v < 0) raiseBadInput(std::string("World.") + call + ": no observer " + std::to_string(v) + " (ids are 0 or more)");
    return ObserverId(v);
}

std::vector<ObserverId> observerIdsArg(WorldHandle& h, const py::handle& ids, const char* call) {
    std::vector<ObserverId> list;
    if (py::isinstance<py::str>(ids) || py::isinstance<py::int_>(ids)) return {observerIdArg(h, ids, call)};
    for (py::handle item : ids) list.push_back(observerIdArg(h, item, call));
    return list;
}

}  // namespace

void bindSession(py::module_& m) {
    // ---- Session -------------------------------------------------------------------------------
    py::class_<SessionHandle, std::shared_ptr<SessionHandle>> session(
        m, "Session",
        "A GL context, a back end on it, a scene, and visibility queries. It belongs to the thread that made it: "
        "a call from another thread raises BadInputError. close() it (or use `with`) on that thread.");
    session
        .def(py::init([](const std::string& context, const std::string& backend, const py::object& disable, int width,
                         int height, const py::object& log) {
                 SessionOptions options;
                 options.context = context;
                 options.backend = backend;
                 options.disable = commaList(disable, "disable");
                 options.width = width;
                 options.height = height;
                 auto handle = std::make_shared<SessionHandle>();
                 if (!log.is_none()) {
                     if (!PyCallable_Check(log.ptr())) raiseBadInput("Session: log: expected a callable (level, message)");
                     handle->log = std::make_shared<PyCallable>(log);
                     options.log = logCallback(handle->log);
                 }
                 handle->session = take(released<Result<std::unique_ptr<Session>>>([&] { return Session::create(options); }));
                 return handle;
             }),
             py::arg("context") = "auto", py::arg("backend") = "auto", py::arg("disable") = py::none(),
             py::arg("width") = 512, py::arg("height") = 512, py::arg("log") = py::none(),
             "context: egl, egl-device, egl-pbuffer, osmesa, glx, glfw or auto; backend: fbo-mrt, rtt-copy, "
             "cpu-readback or auto; disable: capabilities to mask ('a,b' or a list; SYNVIS_DISABLE adds to it); "
             "log: callable(level, message), level 'debug', 'info' or 'warning' (none: silent)")
        .def(
            "set_scene",
            [](SessionHandle& h, const Scene& scene) {
                Session& s = h.get("set_scene");
                check(checkSceneContents(scene));
                auto shared = std::make_shared<const Scene>(scene);
                check(released<Status>([&] { return s.setScene(shared); }));
            },
            py::arg("scene"), "Uploads the scene (a copy); queries then refer to it")
        .def_property_readonly(
            "scene",
            [](SessionHandle& h) -> std::optional<Scene> {
                if (const Scene* s = h.get("scene").scene()) return *s;
                return std::nullopt;
            },
            "A copy of the scene set last (None before set_scene)")
        .def(
            "prepare_levels_of_detail",
            [](SessionHandle& h) {
                Session& s = h.get("prepare_levels_of_detail");
                check(released<Status>([&] { return s.prepareLevelsOfDetail(); }));
            },
            "Simplifies every mesh once, so no query with lod_error > 0 pays for it")
        .def(
            "evaluate",
            [](SessionHandle& h, const py::object& observer, const std::string& algorithm, const std::string& reduction,
               bool plan, const py::object& dump_images, const py::object& pass_images, double lod_error, int samples,
               const std::string& sampling) {
                Session& s = h.get("evaluate");
                const Observer o = observerArg(observer, s.scene(), "Session.evaluate");
                const Algorithm a = algorithmArg(algorithm);
                QueryOptions options = queryOptions(reduction, plan, dump_images, lod_error, samples, sampling);
                const auto sink = attachPassImages(options, pass_images, "Session.evaluate");
                return finish(released<Result<QueryResult>>([&] { return s.evaluate(o, a, options); }), sink);
            },
            py::arg("observer"), py::arg("algorithm"), py::kw_only(), py::arg("reduction") = "auto",
            py::arg("plan") = true, py::arg("dump_images") = py::none(), py::arg("pass_images") = py::none(),
            py::arg("lod_error") = 0.0, py::arg("samples") = 1, py::arg("sampling") = "auto",
            "One observer (an Observer, or the name of one in the scene) against every target. algorithm: color, "
            "false-color or hazy. dump_images: a folder for a PNG of every pass; pass_images: a callable given each "
            "pass's PassImage (e.g. a list's append); lod_error: pixels of geometric error allowed (0: full detail); "
            "samples: 1, 2, 4, 8 or 16 per pixel; sampling: auto, multisample or grid.")
        .def(
            "explain",
            [](SessionHandle& h, const py::object& observer, const std::string& algorithm, const std::string& reduction,
               bool plan, double lod_error, int samples, const std::string& sampling) {
                Session& s = h.get("explain");
                if (std::this_thread::get_id() != h.owner) raiseOffThread("Session", "explain");
                const Observer o = observerArg(observer, s.scene(), "Session.explain");
                const Algorithm a = algorithmArg(algorithm);
                const QueryOptions options = queryOptions(reduction, plan, py::none(), lod_error, samples, sampling);
                return released<std::string>([&] { return s.explain(o, a, options); });
            },
            py::arg("observer"), py::arg("algorithm"), py::kw_only(), py::arg("reduction") = "auto",
            py::arg("plan") = true, py::arg("lod_error") = 0.0, py::arg("samples") = 1, py::arg("sampling") = "auto",
            "What evaluate() would run, and what it leaves out and why (`synvis run --explain`)")
        .def(
            "evaluate_frame",
            [](SessionHandle& h, const py::object& observers, const std::string& algorithm, bool batch,
               const std::string& reduction, bool plan, const py::object& dump_images, const py::object& pass_images,
               double lod_error, int samples, const std::string& sampling) {
                Session& s = h.get("evaluate_frame");
                const std::vector<Observer> list = observersArg(observers, s.scene(), "Session.evaluate_frame");
                const Algorithm a = algorithmArg(algorithm);
                FrameOptions options = frameOptions(batch, reduction, plan, dump_images, lod_error, samples, sampling);
                const auto sink = attachPassImages(options, pass_images, "Session.evaluate_frame");
                return finish(released<Result<FrameResult>>([&] { return s.evaluateFrame(list, a, options); }), sink);
            },
            py::arg("observers"), py::arg("algorithm"), py::kw_only(), py::arg("batch") = true,
            py::arg("reduction") = "auto", py::arg("plan") = true, py::arg("dump_images") = py::none(),
            py::arg("pass_images") = py::none(), py::arg("lod_error") = 0.0, py::arg("samples") = 1, py::arg("sampling") = "auto",
            "Every given observer (Observers or names; None: the scene's) against every target as one frame, batched "
            "unless batch=False (reduction applies to the one-at-a-time path). Same counts as evaluate(). pass_images: as "
            "evaluate()'s, for every observer of the frame.")
        .def(
            "explain_frame",
            [](SessionHandle& h, const py::object& observers, const std::string& algorithm, bool batch,
               const std::string& reduction, bool plan, double lod_error, int samples, const std::string& sampling) {
                Session& s = h.get("explain_frame");
                if (std::this_thread::get_id() != h.owner) raiseOffThread("Session", "explain_frame");
                const std::vector<Observer> list = observersArg(observers, s.scene(), "Session.explain_frame");
                const Algorithm a = algorithmArg(algorithm);
                const FrameOptions options = frameOptions(batch, reduction, plan, py::none(), lod_error, samples, sampling);
                return released<std::string>([&] { return s.explainFrame(list, a, options); });
            },
            py::arg("observers"), py::arg("algorithm"), py::kw_only(), py::arg("batch") = true,
            py::arg("reduction") = "auto", py::arg("plan") = true, py::arg("lod_error") = 0.0, py::arg("samples") = 1,
            py::arg("sampling") = "auto", "The frame's passes: pages, tiles, atlas pages, read-backs, what was left out")
        .def_property_readonly("backend_name", [](SessionHandle& h) { return h.get("backend_name").backendName(); })
        .def_property_readonly("context_name", [](SessionHandle& h) { return h.get("context_name").contextName(); })
        .def_property_readonly("context_description",
                               [](SessionHandle& h) { return h.get("context_description").contextDescription(); })
        .def_property_readonly("gl_version", [](SessionHandle& h) { return h.get("gl_version").glVersion(); })
        .def_property_readonly("implementation_choices",
                               [](SessionHandle& h) { return h.get("implementation_choices").implementationChoices(); })
        .def_property_readonly("selection_reason",
                               [](SessionHandle& h) { return h.get("selection_reason").selectionReason(); })
        .def_property_readonly("max_view_width", [](SessionHandle& h) { return h.get("max_view_width").maxViewWidth(); })
        .def_property_readonly("max_view_height", [](SessionHandle& h) { return h.get("max_view_height").maxViewHeight(); })
        .def_property_readonly("closed", [](const SessionHandle& h) { return !h.session; })
        .def("close", [](SessionHandle& h) { h.close("close"); },
             "Releases the context now (and ends the session's worlds); on the session's own thread")
        .def("__enter__", [](const py::object& self) { return self; })
        .def("__exit__", [](SessionHandle& h, const py::args&) { h.close("__exit__"); })
        .def("__repr__", [](const SessionHandle& h) {
            if (!h.session) return std::string("Session(closed)");
            return "Session(context='" + h.session->contextName() + "', backend='" + h.session->backendName() + "')";
        });

    // ---- Entity and World ----------------------------------------------------------------------
    py::class_<Entity> entity(m, "Entity", "A thing in a World: a mesh and material of its scene, placed by model");
    entity
        .def(py::init([](const std::string& name, int mesh_index, int material_index, const glm::dmat4& model, bool target,
                         bool visible) { return Entity{name, mesh_index, material_index, model, target, visible}; }),
             py::arg("name") = "", py::arg("mesh") = -1, py::arg("material") = -1, py::arg("model") = glm::dmat4(1.0),
             py::arg("target") = false, py::arg("visible") = true)
        .def_readwrite("name", &Entity::name)
        .def_readwrite("mesh", &Entity::mesh)
        .def_readwrite("material", &Entity::material)
        .def_readwrite("model", &Entity::model)
        .def_readwrite("target", &Entity::target)
        .def_readwrite("visible", &Entity::visible)
        .def("__copy__", [](const Entity& e) { return Entity(e); })
        .def("__deepcopy__", [](const Entity& e, py::dict) { return Entity(e); }, py::arg("memo"))
        .def("__repr__", [](const Entity& e) {
            return "Entity(name=" + py::repr(py::str(e.name)).cast<std::string>() + ", mesh=" + std::to_string(e.mesh) +
                   ", material=" + std::to_string(e.material) + ", target=" + (e.target ? "True" : "False") +
                   ", visible=" + (e.visible ? "True" : "False") + ")";
        });

    py::class_<WorldHandle, std::shared_ptr<WorldHandle>> world(
        m, "World",
        "A world a simulation steps: the scene's meshes, textures and materials uploaded once; its objects become "
        "entities (ids 0, 1, ... in file order) and its observers the world's. Entities and observers are named by "
        "id or by name. It belongs to its session's thread.");
    world
        .def(py::init([](const std::shared_ptr<SessionHandle>& s, const Scene& scene) {
                 Session& session_ref = s->get("World");
                 check(checkSceneContents(scene));
                 auto handle = std::make_shared<WorldHandle>();
                 handle->session = s;
                 handle->world = take(released<Result<std::unique_ptr<World>>>(
                     [&] { return World::create(session_ref, scene); }));
                 s->worlds.push_back(handle);
                 return handle;
             }),
             py::arg("session"), py::arg("scene"))
        .def_property_readonly("session", [](const WorldHandle& h) { return h.session; })
        .def(
            "add_entity",
            [](WorldHandle& h, const Entity& e) { return take(h.get("add_entity").addEntity(e)); }, py::arg("entity"),
            "Adds an entity (mesh and material indices of the world's scene); returns its id")
        .def(
            "remove_entity", [](WorldHandle& h, const py::object& id) { check(h.get("remove_entity").removeEntity(entityArg(h, id, "remove_entity"))); },
            py::arg("entity"))
        .def(
            "set_transform",
            [](WorldHandle& h, const py::object& id, const glm::dmat4& model) {
                check(h.get("set_transform").setTransform(entityArg(h, id, "set_transform"), model));
            },
            py::arg("entity"), py::arg("model"), "model: (4, 4) array [row, column], e.g. synvis.model_matrix(...)")
        .def(
            "set_visible",
            [](WorldHandle& h, const py::object& id, bool visible) {
                check(h.get("set_visible").setVisible(entityArg(h, id, "set_visible"), visible));
            },
            py::arg("entity"), py::arg("visible"))
        .def(
            "set_target",
            [](WorldHandle& h, const py::object& id, bool target) {
                check(h.get("set_target").setTarget(entityArg(h, id, "set_target"), target));
            },
            py::arg("entity"), py::arg("target"))
        .def(
            "find_entity",
            [](WorldHandle& h, const std::string& name) { return h.getOnOwner("find_entity").findEntity(name); },
            py::arg("name"), "The id of the entity of that name, or None")
        .def(
            "entity",
            [](WorldHandle& h, const py::object& id) -> std::optional<Entity> {
                World& w = h.getOnOwner("entity");
                if (py::isinstance<py::str>(id)) {
                    const std::optional<EntityId> found = w.findEntity(id.cast<std::string>());
                    if (!found) return std::nullopt;
                    return *w.entity(*found);
                }
                const long long v = id.cast<long long>();
                if (v < 0) return std::nullopt;
                if (const Entity* e = w.entity(EntityId(v))) return *e;
                return std::nullopt;
            },
            py::arg("entity"), "A copy of the entity, or None where it was removed or never made")
        .def(
            "add_observer", [](WorldHandle& h, const Observer& o) { return take(h.get("add_observer").addObserver(o)); },
            py::arg("observer"), "Returns its id")
        .def(
            "set_observer",
            [](WorldHandle& h, const py::object& id, const Observer& o) {
                check(h.get("set_observer").setObserver(observerIdArg(h, id, "set_observer"), o));
            },
            py::arg("observer_id"), py::arg("observer"))
        .def(
            "remove_observer",
            [](WorldHandle& h, const py::object& id) {
                check(h.get("remove_observer").removeObserver(observerIdArg(h, id, "remove_observer")));
            },
            py::arg("observer_id"))
        .def("observer_ids", [](WorldHandle& h) { return h.getOnOwner("observer_ids").observerIds(); },
             "The live observers' ids, in the order frames evaluate them")
        .def("target_ids", [](WorldHandle& h) { return h.getOnOwner("target_ids").targetIds(); },
             "The live, visible targets' entity ids, in entity order (the order of each result's targets)")
        .def(
            "evaluate",
            [](WorldHandle& h, const std::string& algorithm, const py::object& observers, bool batch,
               const std::string& reduction, bool plan, const py::object& dump_images, const py::object& pass_images,
               double lod_error, int samples, const std::string& sampling) {
                World& w = h.get("evaluate");
                const Algorithm a = algorithmArg(algorithm);
                FrameOptions options = frameOptions(batch, reduction, plan, dump_images, lod_error, samples, sampling);
                const auto sink = attachPassImages(options, pass_images, "World.evaluate");
                if (observers.is_none())
                    return finish(released<Result<FrameResult>>([&] { return w.evaluate(a, options); }), sink);
                const std::vector<ObserverId> ids = observerIdsArg(h, observers, "evaluate");
                return finish(released<Result<FrameResult>>([&] { return w.evaluate(ids, a, options); }), sink);
            },
            py::arg("algorithm"), py::arg("observers") = py::none(), py::kw_only(), py::arg("batch") = true,
            py::arg("reduction") = "auto", py::arg("plan") = true, py::arg("dump_images") = py::none(),
            py::arg("pass_images") = py::none(), py::arg("lod_error") = 0.0, py::arg("samples") = 1, py::arg("sampling") = "auto",
            "Every live observer (or those given, by id or name) against every target in its range: one QueryResult per "
            "observer, each listing the targets in entity order (target_ids() says which)")
        .def(
            "explain",
            [](WorldHandle& h, const std::string& algorithm, bool batch, const std::string& reduction, bool plan,
               double lod_error, int samples, const std::string& sampling) {
                World& w = h.getOnOwner("explain");
                const Algorithm a = algorithmArg(algorithm);
                const FrameOptions options = frameOptions(batch, reduction, plan, py::none(), lod_error, samples, sampling);
                return released<std::string>([&] { return w.explain(a, options); });
            },
            py::arg("algorithm"), py::kw_only(), py::arg("batch") = true, py::arg("reduction") = "auto",
            py::arg("plan") = true, py::arg("lod_error") = 0.0, py::arg("samples") = 1, py::arg("sampling") = "auto",
            "The frame's passes and what was left out")
        .def_property_readonly(
            "scene", [](WorldHandle& h) { return Scene(h.getOnOwner("scene").scene()); },
            "A copy of the world now, as a scene: visible entities as objects, live observers")
        .def_property_readonly("closed", [](const WorldHandle& h) { return !h.world; })
        .def("__repr__", [](const WorldHandle& h) { return std::string(h.world ? "World()" : "World(closed)"); });
}

}  // namespace synvis_py
