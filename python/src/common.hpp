// What every part of the module shares: glm <-> Python conversions, errors as synvis.Error, and
// the few argument forms (algorithm names, paths, option strings) the bindings read.
#pragma once
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <synvis/synvis.hpp>

namespace py = pybind11;

// ---- glm values --------------------------------------------------------------------------------
// Vectors are tuples of floats (any sequence of numbers goes in); matrices are (4, 4) float64 numpy
// arrays indexed [row, column], the mathematical convention (glm stores them column by column).
namespace pybind11::detail {

template <class Vec, int N>
struct synvis_vec_caster {
    bool load(handle src, bool) {
        if (!src || PyUnicode_Check(src.ptr()) || PyBytes_Check(src.ptr()) || !PySequence_Check(src.ptr())) return false;
        const Py_ssize_t size = PySequence_Size(src.ptr());
        if (size != N) {
            if (size < 0) PyErr_Clear();
            return false;
        }
        for (int i = 0; i < N; ++i) {
            object item = reinterpret_steal<object>(PySequence_GetItem(src.ptr(), i));
            if (!item) {
                PyErr_Clear();
                return false;
            }
            if (!PyNumber_Check(item.ptr()) || PyBool_Check(item.ptr())) return false;
            const double v = PyFloat_AsDouble(item.ptr());
            if (v == -1.0 && PyErr_Occurred()) {
                PyErr_Clear();
                return false;
            }
            value[i] = typename Vec::value_type(v);
        }
        return true;
    }
    static handle cast(const Vec& v, return_value_policy, handle) {
        tuple t(N);
        for (int i = 0; i < N; ++i) t[size_t(i)] = float_(double(v[i]));
        return t.release();
    }
    PYBIND11_TYPE_CASTER(Vec, const_name("tuple[float, ...]"));
};

template <>
struct type_caster<glm::dvec3> : synvis_vec_caster<glm::dvec3, 3> {};
template <>
struct type_caster<glm::vec3> : synvis_vec_caster<glm::vec3, 3> {};
template <>
struct type_caster<glm::vec2> : synvis_vec_caster<glm::vec2, 2> {};

template <>
struct type_caster<glm::dmat4> {
    bool load(handle src, bool) {
        if (!src || src.is_none()) return false;
        auto a = array_t<double, array::forcecast>::ensure(src);
        if (!a) {
            PyErr_Clear();
            return false;
        }
        if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4) return false;
        auto r = a.unchecked<2>();
        for (int row = 0; row < 4; ++row)
            for (int column = 0; column < 4; ++column) value[column][row] = r(row, column);
        return true;
    }
    static handle cast(const glm::dmat4& m, return_value_policy, handle) {
        array_t<double> a({4, 4});
        auto w = a.mutable_unchecked<2>();
        for (int row = 0; row < 4; ++row)
            for (int column = 0; column < 4; ++column) w(row, column) = m[column][row];
        return a.release();
    }
    PYBIND11_TYPE_CASTER(glm::dmat4, const_name("numpy.ndarray"));
};

}  // namespace pybind11::detail

namespace synvis_py {

// ---- errors ------------------------------------------------------------------------------------

// A synvis::Error on its way to Python: the module's translator raises the synvis.Error subclass
// for its kind (module.cpp).
struct ErrorException : std::exception {
    synvis::Error error;
    explicit ErrorException(synvis::Error e) : error(std::move(e)) {}
    const char* what() const noexcept override { return error.message.c_str(); }
};

[[noreturn]] inline void raise(synvis::Error error) { throw ErrorException(std::move(error)); }
[[noreturn]] inline void raiseBadInput(std::string message) { raise(synvis::badInput(std::move(message))); }

inline void check(const synvis::Status& status) {
    if (!status) raise(status.error());
}
template <class T>
T take(synvis::Result<T>&& result) {
    if (!result) raise(result.error());
    return std::move(result.value());
}

// "bad_input", "unavailable", "gl", "internal".
const char* kindName(synvis::ErrorKind kind);

// ---- arguments ---------------------------------------------------------------------------------

synvis::Algorithm algorithmArg(const std::string& name);
synvis::Reduction reductionArg(const std::string& text);
synvis::SamplePattern samplingArg(const std::string& name);
std::string pathArg(const py::handle& path);  // str or os.PathLike
// "a,b" or ["a", "b"]
std::string commaList(const py::handle& names, const char* what);

// A Python callable the library may copy and call on the calling thread while the GIL is released:
// every call and the last release take the GIL.
struct PyCallable {
    py::object function;
    explicit PyCallable(py::object f) : function(std::move(f)) {}
    ~PyCallable();
    PyCallable(const PyCallable&) = delete;
    PyCallable& operator=(const PyCallable&) = delete;
};

// ---- sessions and worlds -----------------------------------------------------------------------

struct WorldHandle;

// A session and the thread it belongs to. Destroyed on another thread it is left alive (its GL
// context cannot be released from there) with a ResourceWarning; close() there is refused.
struct SessionHandle {
    std::unique_ptr<synvis::Session> session;
    std::thread::id owner = std::this_thread::get_id();
    std::vector<std::weak_ptr<WorldHandle>> worlds;  // closed with the session
    std::shared_ptr<PyCallable> log;

    synvis::Session& get(const char* call);  // raises where closed
    void close(const char* call);
    ~SessionHandle();
};

struct WorldHandle {
    std::shared_ptr<SessionHandle> session;
    std::unique_ptr<synvis::World> world;
    std::thread::id owner = std::this_thread::get_id();

    synvis::World& get(const char* call);         // raises where closed
    synvis::World& getOnOwner(const char* call);  // also raises off the owner thread
    void close();
    ~WorldHandle();
};

[[noreturn]] void raiseOffThread(const char* what, const char* call);

// ---- the parts of the module -------------------------------------------------------------------

// The scene's meshes, materials, textures and objects as the device will read them: a scene built
// in code can break what a scene file cannot (an index past its mesh's vertices, a texture index
// past the images). BadInput naming the first problem.
synvis::Status checkSceneContents(const synvis::Scene& scene);

void bindErrors(py::module_& m);
void bindScene(py::module_& m);
void bindResults(py::module_& m);
void bindSession(py::module_& m);
void bindInfo(py::module_& m);

}  // namespace synvis_py
