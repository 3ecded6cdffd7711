// One line of a `synvis batch` frames file: what changes for one time step.
//   {"step": 12, "dt": 0.5,
//    "entities":  {"tank": {"transform": {"translate": [x, y, z], "rotate_deg": [...], "scale": s},
//                           "visible": true, "target": true}},
//    "observers": {"south post": {"eye": [x, y, z], "look_at": [...], "up": [...], "fov_y_deg": 40,
//                                 "width": 320, "height": 240, "near": 0.1, "far": 5000, "range": 100}}}
// Every key is optional. A transform replaces the entity's (the scene file's form and defaults);
// an observer's keys replace those fields only. "step" defaults to the line's ordinal among frame
// lines (from 0), "dt" (seconds the step lasts) to --dt.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <synvis/observer.hpp>
#include <synvis/status.hpp>

namespace synvis::cli {

struct EntityUpdate {
    std::string name;
    std::optional<glm::dmat4> model;
    std::optional<bool> visible, target;
};

struct ObserverUpdate {
    std::string name;
    Observer observer;  // the observer as it is after the line
};

struct FrameLine {
    std::optional<std::uint64_t> step;
    std::optional<double> dt;
    std::vector<EntityUpdate> entities;
    std::vector<ObserverUpdate> observers;
};

// `source` starts every message ("frames.jsonl:3"); names are checked against the world's.
Result<FrameLine> parseFrameLine(const std::string& text, const std::string& source,
                                 const std::function<bool(const std::string&)>& has_entity,
                                 const std::function<const Observer*(const std::string&)>& observer_named);

}  // namespace synvis::cli
