// Results: what a query and a frame return, with to_dict() equal to the library's own JSON
// (results.hpp's toJson), the detection model's functions, pass pictures as numpy arrays, and the
// line `synvis batch` writes.
#include <nlohmann/json.hpp>

#include "common.hpp"
#include "pass_image_py.hpp"

namespace synvis_py {

namespace {

using namespace synvis;

py::object jsonLoads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

std::string rectRepr(const PixelRect& r) {
    return "PixelRect(x=" + std::to_string(r.x) + ", y=" + std::to_string(r.y) + ", width=" + std::to_string(r.width) +
           ", height=" + std::to_string(r.height) + ")";
}

// The list's elements are the result's own (edits such as `target.detection = ...` change it); each
// keeps the result alive. The lists themselves are never resized from Python.
template <class Owner, class Element>
py::list elementsOf(const py::object& self, std::vector<Element> Owner::*member) {
    Owner& owner = self.cast<Owner&>();
    py::list list;
    for (Element& element : owner.*member)
        list.append(py::cast(&element, py::return_value_policy::reference_internal, self));
    return list;
}

py::object targetDict(const TargetResult& target) {
    QueryResult one;
    one.targets.push_back(target);
    return jsonLoads(toJson(one))["targets"][py::int_(0)];
}

py::dict timingDict(const TimingMs& t) {
    py::dict d;
    d["render"] = t.render;
    d["compare"] = t.compare;
    d["reduce"] = t.reduce;
    d["total"] = t.total;
    d["gpu"] = t.gpu;
    return d;
}

// The line `synvis batch` writes for one (step, observer): the step and its time, then the result as
// `synvis run --json` writes it, timing_ms left out without `timing` (examples/synvis/batch_command.cpp).
std::string batchLine(std::uint64_t step, double time_s, const QueryResult& result, bool timing) {
    const nlohmann::ordered_json body = nlohmann::ordered_json::parse(toJson(result));
    nlohmann::ordered_json line;
    line["step"] = step;
    line["time_s"] = time_s;
    for (auto it = body.begin(); it != body.end(); ++it)
        if (timing || it.key() != "timing_ms") line[it.key()] = it.value();
    return line.dump();
}

}  // namespace

py::array PassImagePy::array() const {
    const py::ssize_t h = height, w = width;
    if (!rgba || h < 1 || w < 1 || rgba->size() != std::size_t(h * w * 4))
        return py::array_t<std::uint8_t>({py::ssize_t(0), py::ssize_t(0), py::ssize_t(4)});
    // Rows arrive bottom-up (as glReadPixels gives them); the array shows them top-down, as the PNG
    // files and image libraries do, by a negative row stride over the same bytes: no copy.
    auto* keep = new std::shared_ptr<std::vector<std::uint8_t>>(rgba);
    py::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<std::vector<std::uint8_t>>*>(p); });
    std::uint8_t* last_row = rgba->data() + (h - 1) * w * 4;
    return py::array_t<std::uint8_t>({h, w, py::ssize_t(4)}, {-w * 4, py::ssize_t(4), py::ssize_t(1)}, last_row, base);
}

void bindResults(py::module_& m) {
    py::class_<PixelRect>(m, "PixelRect", "A rectangle of the observer's pixels: window coordinates, y = 0 the bottom row")
        .def(py::init([](int x, int y, int width, int height) { return PixelRect{x, y, width, height}; }),
             py::arg("x") = 0, py::arg("y") = 0, py::arg("width") = 0, py::arg("height") = 0)
        .def_readwrite("x", &PixelRect::x)
        .def_readwrite("y", &PixelRect::y)
        .def_readwrite("width", &PixelRect::width)
        .def_readwrite("height", &PixelRect::height)
        .def("empty", &PixelRect::empty)
        .def("area", &PixelRect::area)
        .def("__eq__", [](const PixelRect& a, const PixelRect& b) { return a == b; })
        .def("__iter__", [](const PixelRect& r) { return py::iter(py::make_tuple(r.x, r.y, r.width, r.height)); })
        .def("__repr__", &rectRepr);

    py::class_<ApparentContrast>(m, "ApparentContrast",
                                 "The visible surface against a ring around it in the scene pass")
        .def_readonly("contrast", &ApparentContrast::contrast)
        .def_readonly("target_luminance", &ApparentContrast::target_luminance)
        .def_readonly("background_luminance", &ApparentContrast::background_luminance)
        .def_readonly("target_pixels", &ApparentContrast::target_pixels)
        .def_readonly("ring_pixels", &ApparentContrast::ring_pixels)
        .def("__repr__", [](const ApparentContrast& c) {
            return "ApparentContrast(contrast=" + py::repr(py::float_(c.contrast)).cast<std::string>() + ")";
        });

    py::class_<DetectionResult>(m, "DetectionResult", "The detection model's answer for one (observer, target)")
        .def_readonly("presented_pixels", &DetectionResult::presented_pixels)
        .def_readonly("critical_dimension_mrad", &DetectionResult::critical_dimension_mrad)
        .def_readonly("contrast", &DetectionResult::contrast)
        .def_readonly("contrast_source", &DetectionResult::contrast_source)
        .def_readonly("cycles_per_mrad", &DetectionResult::cycles_per_mrad)
        .def_readonly("cycles", &DetectionResult::cycles)
        .def_readonly("p_detect", &DetectionResult::p_detect)
        .def_readonly("p_recognize", &DetectionResult::p_recognize)
        .def_readonly("p_identify", &DetectionResult::p_identify)
        .def_readonly("time_seen_s", &DetectionResult::time_seen_s)
        .def_readonly("p_detect_t", &DetectionResult::p_detect_t)
        .def_readonly("draw", &DetectionResult::draw)
        .def_property_readonly("level",
                               [](const DetectionResult& d) -> std::optional<std::string> {
                                   if (!d.level) return std::nullopt;
                                   return std::string(to_string(*d.level));
                               })
        .def("__repr__", [](const DetectionResult& d) {
            return std::string("DetectionResult(level=") + (d.level ? std::string("'") + to_string(*d.level) + "'" : "None") +
                   ")";
        });

    py::class_<TargetResult>(m, "TargetResult",
                             "One target's counts (pixels, or samples where samples_per_pixel > 1) and status")
        .def_readonly("name", &TargetResult::name)
        .def_readonly("total", &TargetResult::total)
        .def_readonly("visible", &TargetResult::visible)
        .def_readonly("hazy", &TargetResult::hazy)
        .def_readonly("hidden", &TargetResult::hidden)
        .def_readonly("visible_fraction", &TargetResult::visible_fraction)
        .def_readonly("hazy_fraction", &TargetResult::hazy_fraction)
        .def_readonly("mean_color_difference", &TargetResult::mean_color_difference)
        .def_property_readonly("status", [](const TargetResult& t) { return to_string(t.status); },
                               "'ok', 'not_in_view', 'out_of_range' or 'depth_ambiguous'")
        .def_readonly("not_in_view_reason", &TargetResult::not_in_view_reason)
        .def_readonly("screen_rect", &TargetResult::screen_rect)
        .def_readonly("depth_resolution_m", &TargetResult::depth_resolution_m)
        .def_readonly("depth_ambiguous_reason", &TargetResult::depth_ambiguous_reason)
        .def_readonly("contrast", &TargetResult::contrast)
        .def_readonly("contrast_absent_reason", &TargetResult::contrast_absent_reason)
        .def_readwrite("detection", &TargetResult::detection, "assess_detection's answer, where it was asked")
        .def("to_dict", &targetDict, "The target as the library's JSON writes it")
        .def("__repr__", [](const TargetResult& t) {
            return "TargetResult(name=" + py::repr(py::str(t.name)).cast<std::string>() + ", visible=" +
                   std::to_string(t.visible) + ", hazy=" + std::to_string(t.hazy) + ", total=" + std::to_string(t.total) +
                   ", status='" + to_string(t.status) + "')";
        });

    py::class_<TimingMs>(m, "TimingMs", "CPU wall clock in milliseconds; gpu -1 where there is no timer query")
        .def_readonly("render", &TimingMs::render)
        .def_readonly("compare", &TimingMs::compare)
        .def_readonly("reduce", &TimingMs::reduce)
        .def_readonly("total", &TimingMs::total)
        .def_readonly("gpu", &TimingMs::gpu)
        .def("to_dict", &timingDict)
        .def("__repr__", [](const TimingMs& t) {
            return "TimingMs(total=" + py::repr(py::float_(t.total)).cast<std::string>() + ")";
        });

    py::class_<QueryResult>(m, "QueryResult", "One observer's answer: every target of the scene, in file order")
        .def_readonly("observer", &QueryResult::observer)
        .def_readonly("algorithm", &QueryResult::algorithm)
        .def_readonly("backend", &QueryResult::backend)
        .def_readonly("context", &QueryResult::context)
        .def_readonly("reduction", &QueryResult::reduction)
        .def_readonly("backend_reason", &QueryResult::backend_reason)
        .def_readonly("count_encoding", &QueryResult::count_encoding)
        .def_readonly("width", &QueryResult::width)
        .def_readonly("height", &QueryResult::height)
        .def_readonly("samples_per_pixel", &QueryResult::samples_per_pixel)
        .def_readonly("sample_pattern", &QueryResult::sample_pattern)
        .def_property_readonly("targets", [](const py::object& self) { return elementsOf(self, &QueryResult::targets); })
        .def_readonly("timing_ms", &QueryResult::timing_ms)
        .def_readonly("warnings", &QueryResult::warnings)
        .def(
            "target",
            [](const py::object& self, const std::string& name) -> py::object {
                QueryResult& r = self.cast<QueryResult&>();
                for (TargetResult& t : r.targets)
                    if (t.name == name) return py::cast(&t, py::return_value_policy::reference_internal, self);
                throw py::key_error("no target called '" + name + "' in the result of observer '" + r.observer + "'");
            },
            py::arg("name"), "The target of that name (KeyError where there is none)")
        .def("to_json", [](const QueryResult& r) { return toJson(r); },
             "The library's JSON for the result (docs/design.md's schema), as `synvis run --json` writes each")
        .def("to_dict", [](const QueryResult& r) { return jsonLoads(toJson(r)); }, "json.loads(to_json())")
        .def("__repr__", [](const QueryResult& r) {
            return "QueryResult(observer=" + py::repr(py::str(r.observer)).cast<std::string>() + ", algorithm='" +
                   r.algorithm + "', " + std::to_string(r.targets.size()) + " targets)";
        });

    py::class_<FrameResult>(m, "FrameResult", "Every observer against every target: one QueryResult per observer")
        .def_property_readonly("observers",
                               [](const py::object& self) { return elementsOf(self, &FrameResult::observers); })
        .def_readonly("timing_ms", &FrameResult::timing_ms)
        .def_readonly("batched", &FrameResult::batched)
        .def_readonly("not_batched_reason", &FrameResult::not_batched_reason)
        .def_readonly("scene_pages", &FrameResult::scene_pages)
        .def_readonly("atlas_pages", &FrameResult::atlas_pages)
        .def_readonly("pairs_drawn", &FrameResult::pairs_drawn)
        .def(
            "observer",
            [](const py::object& self, const std::string& name) -> py::object {
                FrameResult& f = self.cast<FrameResult&>();
                for (QueryResult& r : f.observers)
                    if (r.observer == name) return py::cast(&r, py::return_value_policy::reference_internal, self);
                throw py::key_error("no observer called '" + name + "' in the frame");
            },
            py::arg("name"), "The result of the observer of that name (KeyError where there is none)")
        .def("to_dict",
             [](const FrameResult& f) {
                 py::dict d;
                 d["observers"] = jsonLoads(toJsonArray(f.observers));
                 d["timing_ms"] = timingDict(f.timing_ms);
                 d["batched"] = f.batched;
                 d["not_batched_reason"] = f.not_batched_reason;
                 d["scene_pages"] = f.scene_pages;
                 d["atlas_pages"] = f.atlas_pages;
                 d["pairs_drawn"] = f.pairs_drawn;
                 return d;
             },
             "observers: the library's JSON of each result (as `synvis run --json`); then the frame's own fields")
        .def("__len__", [](const FrameResult& f) { return f.observers.size(); })
        .def("__repr__", [](const FrameResult& f) {
            return "FrameResult(" + std::to_string(f.observers.size()) + " observers, batched=" +
                   (f.batched ? "True" : "False") + ")";
        });

    py::class_<PassImagePy>(m, "PassImage",
                            "A picture of one pass (Session.evaluate(pass_images=...)): what is named as in the "
                            "--dump-images files")
        .def_readonly("what", &PassImagePy::what)
        .def_readonly("observer", &PassImagePy::observer)
        .def_readonly("algorithm", &PassImagePy::algorithm)
        .def_readonly("width", &PassImagePy::width)
        .def_readonly("height", &PassImagePy::height)
        .def_property_readonly("rgba", &PassImagePy::array,
                               "(height, width, 4) uint8, rows top-down (a view: no copy of the pixels)")
        .def_property_readonly("file_name",
                               [](const PassImagePy& p) {
                                   std::string name = p.observer + "-" + p.algorithm + "-" + p.what;
                                   for (char& c : name)
                                       if (c == '/' || c == '\\' || c == ' ') c = '_';
                                   return name + ".png";
                               },
                               "The name --dump-images gives the same picture")
        .def("__repr__", [](const PassImagePy& p) {
            return "PassImage(what=" + py::repr(py::str(p.what)).cast<std::string>() + ", " + std::to_string(p.width) +
                   "x" + std::to_string(p.height) + ")";
        });

    m.def("pass_image_id_color", [](std::size_t i) { auto c = passImageIdColor(i); return py::make_tuple(c[0], c[1], c[2]); },
          py::arg("target_index"), "The RGB a false-colour picture gives the scene's target_index-th target");
    m.def("pass_image_other_color", [] { auto c = passImageOtherColor(); return py::make_tuple(c[0], c[1], c[2]); });
    m.def("pass_image_background_color", [] { auto c = passImageBackgroundColor(); return py::make_tuple(c[0], c[1], c[2]); });

    // ---- detection -----------------------------------------------------------------------------
    m.def("assess_detection", &assessDetection, py::arg("target"), py::arg("observer"), py::arg("model"),
          py::arg("time_seen_s") = py::none(), py::arg("samples_per_pixel") = 1,
          "The target's detection from its counts and contrast for this observer; time_seen_s given: p_detect_t too");
    m.def("assess_detections", &assessDetections, py::arg("result"), py::arg("observer"), py::arg("model"),
          "assess_detection for every target of the result, in place");
    m.def("target_transfer_probability", &targetTransferProbability, py::arg("cycles"), py::arg("n50"));
    m.def("time_dependent_detection", &timeDependentDetection, py::arg("p_inf"), py::arg("seconds"),
          py::arg("search_seconds") = 3.4);
    m.def("milliradians_per_pixel", &milliradiansPerPixel, py::arg("observer"));
    m.def("resolvable_cycles_per_mrad", &resolvableCyclesPerMrad, py::arg("sensor"), py::arg("contrast"));
    m.def("detection_draw", &detectionDraw, py::arg("seed"), py::arg("observer"), py::arg("target"));
    m.def(
        "draw_level",
        [](double draw, double p_detect, double p_recognize, double p_identify) {
            return to_string(drawLevel(draw, p_detect, p_recognize, p_identify));
        },
        py::arg("draw"), py::arg("p_detect"), py::arg("p_recognize"), py::arg("p_identify"));

    m.def("to_json_array", [](const std::vector<QueryResult>& results) { return toJsonArray(results); },
          py::arg("results"), "The document `synvis run --json` writes for these results");
    m.def("batch_line", &batchLine, py::arg("step"), py::arg("time_s"), py::arg("result"), py::arg("timing") = true,
          "The JSON line `synvis batch` writes for one (step, observer); timing=False as --no-timing");
}

}  // namespace synvis_py
