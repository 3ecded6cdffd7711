// The extension module synvis._synvis: errors, argument forms, sessions' and worlds' handles, and
// what the library can say about its context providers and back ends.
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "common.hpp"
#include "core/rhi/backend.hpp"
#include "core/rhi/caps.hpp"
#include "core/rhi/context.hpp"

namespace synvis_py {

namespace {

// The exception classes, made once at import and kept for the process (never released: the
// translator may run late in interpreter shutdown).
struct ErrorClasses {
    PyObject* base = nullptr;
    PyObject* bad_input = nullptr;
    PyObject* unavailable = nullptr;
    PyObject* gl = nullptr;
    PyObject* internal = nullptr;
} g_errors;

PyObject* classFor(synvis::ErrorKind kind) {
    switch (kind) {
        case synvis::ErrorKind::BadInput: return g_errors.bad_input;
        case synvis::ErrorKind::Unavailable: return g_errors.unavailable;
        case synvis::ErrorKind::GlFailure: return g_errors.gl;
        case synvis::ErrorKind::Internal: return g_errors.internal;
    }
    return g_errors.internal;
}

PyObject* makeErrorClass(py::module_& m, const char* name, const char* doc, py::tuple bases, const char* kind,
                         int exit_code) {
    const std::string qualified = std::string("synvis.") + name;
    PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
    if (!cls) throw py::error_already_set();
    py::handle h(cls);
    h.attr("kind") = kind ? py::object(py::str(kind)) : py::object(py::none());
    h.attr("exit_code") = exit_code;
    m.add_object(name, py::reinterpret_borrow<py::object>(h));
    return cls;  // the reference PyErr_NewExceptionWithDoc gave stays with g_errors
}

void raiseAsPython(const synvis::Error& error) {
    PyObject* cls = classFor(error.kind);
    py::object instance = py::reinterpret_borrow<py::object>(cls)(error.message);
    instance.attr("message") = error.message;
    PyErr_SetObject(cls, instance.ptr());
}

}  // namespace

const char* kindName(synvis::ErrorKind kind) {
    switch (kind) {
        case synvis::ErrorKind::BadInput: return "bad_input";
        case synvis::ErrorKind::Unavailable: return "unavailable";
        case synvis::ErrorKind::GlFailure: return "gl";
        case synvis::ErrorKind::Internal: return "internal";
    }
    return "internal";
}

void bindErrors(py::module_& m) {
    g_errors.base = makeErrorClass(
        m, "Error",
        "What the library reports instead of aborting: `kind` says which tier (\"bad_input\", \"unavailable\", "
        "\"gl\", \"internal\"), `message` what happened, `exit_code` what the command line exits with for it.",
        py::make_tuple(py::handle(PyExc_Exception)), nullptr, 1);
    py::handle base(g_errors.base);
    g_errors.bad_input = makeErrorClass(m, "BadInputError", "A scene, option or size the caller can fix (exit code 2).",
                                        py::make_tuple(base, py::handle(PyExc_ValueError)), "bad_input",
                                        synvis::exitCodeFor(synvis::ErrorKind::BadInput));
    g_errors.unavailable = makeErrorClass(m, "UnavailableError",
                                          "No usable context, back end or capability here (exit code 3).",
                                          py::make_tuple(base, py::handle(PyExc_RuntimeError)), "unavailable",
                                          synvis::exitCodeFor(synvis::ErrorKind::Unavailable));
    g_errors.gl = makeErrorClass(m, "GLError", "A GL error, or a shader that failed to compile or link (exit code 1).",
                                 py::make_tuple(base, py::handle(PyExc_RuntimeError)), "gl",
                                 synvis::exitCodeFor(synvis::ErrorKind::GlFailure));
    g_errors.internal = makeErrorClass(m, "InternalError", "Anything else (exit code 1).",
                                       py::make_tuple(base, py::handle(PyExc_RuntimeError)), "internal",
                                       synvis::exitCodeFor(synvis::ErrorKind::Internal));
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const ErrorException& e) {
            raiseAsPython(e.error);
        }
    });
    m.def(
        "_raise", [](const std::string& kind, const std::string& message) {
            for (synvis::ErrorKind k : {synvis::ErrorKind::BadInput, synvis::ErrorKind::Unavailable,
                                        synvis::ErrorKind::GlFailure, synvis::ErrorKind::Internal})
                if (kind == kindName(k)) raise({k, message});
            raiseBadInput("kind '" + kind + "': expected bad_input, unavailable, gl or internal");
        },
        py::arg("kind"), py::arg("message"), "Raises the synvis.Error of that kind (for tests and wrappers).");
}

// ---- arguments ---------------------------------------------------------------------------------

synvis::Algorithm algorithmArg(const std::string& name) {
    if (auto a = synvis::parseAlgorithm(name)) return *a;
    raiseBadInput("algorithm '" + name + "': expected color, false-color or hazy");
}

synvis::Reduction reductionArg(const std::string& text) {
    if (auto r = synvis::parseReduction(text)) return *r;
    raiseBadInput("reduction '" + text +
                  "': expected auto, cpu, occlusion, compute, mipmap, pingpong[:K] or copy-reduce[:K]");
}

synvis::SamplePattern samplingArg(const std::string& name) {
    if (auto p = synvis::parseSamplePattern(name)) return *p;
    raiseBadInput("sampling '" + name + "': expected auto, multisample or grid");
}

std::string pathArg(const py::handle& path) {
    py::object text = py::module_::import("os").attr("fspath")(path);
    if (!py::isinstance<py::str>(text)) raiseBadInput("a path: expected str or os.PathLike of str");
    return text.cast<std::string>();
}

std::string commaList(const py::handle& names, const char* what) {
    if (names.is_none()) return "";
    if (py::isinstance<py::str>(names)) return names.cast<std::string>();
    std::string joined;
    try {
        for (py::handle item : names) {
            const std::string name = py::str(item).cast<std::string>();
            joined += (joined.empty() ? "" : ",") + name;
        }
    } catch (const py::error_already_set&) {
        raiseBadInput(std::string(what) + ": expected a string \"a,b\" or a list of strings");
    }
    return joined;
}

PyCallable::~PyCallable() {
    if (!function) return;
    // At interpreter shutdown the GIL may no longer be taken: the reference is then left behind.
#if PY_VERSION_HEX >= 0x030D0000
    const bool finalizing = Py_IsFinalizing();
#else
    const bool finalizing = _Py_IsFinalizing();
#endif
    if (!Py_IsInitialized() || finalizing) {
        function.release();
        return;
    }
    py::gil_scoped_acquire gil;
    function = py::object();
}

// ---- handles -----------------------------------------------------------------------------------

void raiseOffThread(const char* what, const char* call) {
    raiseBadInput(std::string(what) + "." + call + ": called from a thread other than the one that created the " +
                  (std::string(what) == "World" ? "world" : "session") +
                  "; its GL context belongs to that thread: call it from there, or make one on each thread");
}

synvis::Session& SessionHandle::get(const char* call) {
    if (!session) raiseBadInput(std::string("Session.") + call + ": the session is closed");
    return *session;
}

void SessionHandle::close(const char* call) {
    if (!session) return;
    if (std::this_thread::get_id() != owner) raiseOffThread("Session", call);
    for (const std::weak_ptr<WorldHandle>& weak : worlds)
        if (std::shared_ptr<WorldHandle> world = weak.lock()) world->close();
    worlds.clear();
    session.reset();
    log.reset();
}

namespace {
void leaveAlive(const char* what) {
    if (!Py_IsInitialized()) return;
    py::gil_scoped_acquire gil;
    const std::string message = std::string("synvis.") + what +
                                " released on a thread other than its own: left alive (its GL context belongs to "
                                "that thread; close() it there)";
    if (PyErr_WarnEx(PyExc_ResourceWarning, message.c_str(), 1) < 0) PyErr_Clear();
}
}  // namespace

SessionHandle::~SessionHandle() {
    if (session && std::this_thread::get_id() != owner) {
        (void)session.release();
        leaveAlive("Session");
    }
}

synvis::World& WorldHandle::get(const char* call) {
    if (!world)
        raiseBadInput(std::string("World.") + call + ": the world is closed (its session was closed)");
    return *world;
}

synvis::World& WorldHandle::getOnOwner(const char* call) {
    synvis::World& w = get(call);
    if (std::this_thread::get_id() != owner) raiseOffThread("World", call);
    return w;
}

void WorldHandle::close() {
    if (world && std::this_thread::get_id() == owner) world.reset();
}

WorldHandle::~WorldHandle() {
    if (world && std::this_thread::get_id() != owner) {
        (void)world.release();
        leaveAlive("World");
    }
}

// ---- contexts, back ends, info -----------------------------------------------------------------

namespace {

std::vector<std::pair<const char*, bool>> capabilityFlags(const synvis::Caps& caps) {
    return {{"shaders", caps.shaders},
            {"glsl_330", caps.glsl_330},
            {"framebuffer_object", caps.framebuffer_object},
            {"texture_float", caps.texture_float},
            {"texture_integer", caps.texture_integer},
            {"depth_texture", caps.depth_texture},
            {"occlusion_query", caps.occlusion_query},
            {"timer_query", caps.timer_query},
            {"compute_shader", caps.compute_shader},
            {"pixel_buffer_object", caps.pixel_buffer_object},
            {"vertex_array_object", caps.vertex_array_object},
            {"clip_control", caps.clip_control},
            {"depth_buffer_float", caps.depth_buffer_float},
            {"texture_multisample", caps.texture_multisample},
            {"sample_shading", caps.sample_shading},
            {"fixed_function", caps.fixed_function},
            {"default_framebuffer", caps.default_framebuffer}};
}

nlohmann::ordered_json capsObject(const synvis::Caps& caps) {
    nlohmann::ordered_json j;
    j["version_line"] = caps.versionLine();
    j["vendor"] = caps.vendor;
    j["renderer"] = caps.renderer;
    j["version"] = caps.version;
    j["gl_version"] = {caps.gl_major, caps.gl_minor};
    j["glsl_version"] = {caps.glsl_major, caps.glsl_minor};
    j["core_profile"] = caps.core_profile;
    j["limits"] = {{"max_texture_size", caps.max_texture_size},
                   {"max_renderbuffer_size", caps.max_renderbuffer_size},
                   {"max_viewport", {caps.max_viewport_width, caps.max_viewport_height}},
                   {"max_color_attachments", caps.max_color_attachments},
                   {"max_draw_buffers", caps.max_draw_buffers},
                   {"max_texture_samples", {caps.max_color_texture_samples, caps.max_depth_texture_samples}},
                   {"max_target_size", {caps.maxTargetWidth(), caps.maxTargetHeight()}}};
    nlohmann::ordered_json flags = nlohmann::ordered_json::object();
    for (const auto& [name, has] : capabilityFlags(caps)) flags[name] = has;
    j["capabilities"] = flags;
    j["disabled"] = caps.disabled;
    return j;
}

nlohmann::ordered_json backendList() {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const synvis::BackendInfo& backend : synvis::backends())
        list.push_back({{"name", backend.name}, {"summary", backend.summary}, {"needs", backend.needs}});
    return list;
}

// `synvis info --json`'s document: every provider tried in turn, each context closed before the next.
nlohmann::ordered_json infoDocument(const std::string& disable) {
    nlohmann::ordered_json j;
    j["synvis_version"] = SYNVIS_VERSION_STRING;
    j["contexts"] = nlohmann::ordered_json::array();
    for (const synvis::ContextProviderInfo& provider : synvis::contextProviders()) {
        nlohmann::ordered_json c;
        c["name"] = provider.name;
        c["summary"] = provider.summary;
        synvis::Result<std::unique_ptr<synvis::Context>> context =
            synvis::createContext(provider.name, synvis::ContextOptions{});
        std::optional<synvis::Caps> caps;
        std::string error, description;
        if (!context) {
            error = context.error().message;
        } else {
            description = (*context)->description();
            synvis::Result<synvis::Caps> queried = synvis::queryCaps(**context, disable);
            if (queried)
                caps = std::move(*queried);
            else
                error = queried.error().message;
        }
        c["works"] = caps.has_value();
        if (!caps) {
            c["error"] = error;
        } else {
            c["description"] = description;
            c["caps"] = capsObject(*caps);
            c["backends"] = nlohmann::ordered_json::array();
            for (const synvis::BackendInfo& backend : synvis::backends()) {
                const std::string why_not = synvis::whyBackendCannotRun(backend.name, *caps);
                c["backends"].push_back({{"name", backend.name},
                                         {"can_run", why_not.empty()},
                                         {"why_not", why_not},
                                         {"depth", synvis::sceneDepthText(backend.name, *caps)}});
            }
        }
        j["contexts"].push_back(c);
    }
    j["backends"] = backendList();
    return j;
}

py::object fromJson(const nlohmann::ordered_json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

}  // namespace

void bindInfo(py::module_& m) {
    m.def(
        "contexts",
        [] {
            py::list list;
            for (const synvis::ContextProviderInfo& provider : synvis::contextProviders()) {
                py::dict d;
                d["name"] = provider.name;
                d["summary"] = provider.summary;
                list.append(d);
            }
            return list;
        },
        "The context providers, in the order `synvis info` lists them: [{'name', 'summary'}, ...]. "
        "Session(context=NAME) takes a name, or 'auto'.");
    m.def(
        "backends", [] { return fromJson(backendList()); },
        "The back ends, in the order 'auto' tries them: [{'name', 'summary', 'needs'}, ...].");
    m.def(
        "info",
        [](const py::object& disable) {
            const std::string mask = commaList(disable, "disable");
            nlohmann::ordered_json document;
            {
                py::gil_scoped_release release;
                document = infoDocument(mask);
            }
            return fromJson(document);
        },
        py::arg("disable") = py::none(),
        "What `synvis info --json` says: each context provider tried here (works, description or error, "
        "capabilities, which back ends can run on it) and the back ends. Each context is closed before the next.");
}

}  // namespace synvis_py

PYBIND11_MODULE(_synvis, m) {
    m.doc() = "synvis: which targets an observer sees, from rendered images (the C++ library's Python module)";
    m.attr("__version__") = SYNVIS_VERSION_STRING;
    m.attr("version_info") = py::make_tuple(SYNVIS_VERSION_MAJOR, SYNVIS_VERSION_MINOR, SYNVIS_VERSION_PATCH);
    synvis_py::bindErrors(m);
    synvis_py::bindScene(m);
    synvis_py::bindResults(m);
    synvis_py::bindSession(m);
    synvis_py::bindInfo(m);
}
