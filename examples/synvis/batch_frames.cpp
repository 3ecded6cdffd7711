#include "examples/synvis/batch_frames.hpp"

#include <nlohmann/json.hpp>

#include "core/scene/guarded_json.hpp"
#include "core/scene/transform_json.hpp"
#include "core/util/json_reader.hpp"

namespace synvis::cli {
namespace {

using json = nlohmann::json;

class FrameLineReader : private JsonReader<json> {
public:
    FrameLineReader(std::string source, const std::function<bool(const std::string&)>& has_entity,
                    const std::function<const Observer*(const std::string&)>& observer_named)
        : JsonReader<json>(std::move(source)), has_entity_(has_entity), observer_named_(observer_named) {}

    Result<FrameLine> read(const json& root) const {
        if (!root.is_object()) return expected("", "an object with \"step\", \"dt\", \"entities\", \"observers\"", &root);
        SYNVIS_TRY(checkKeys(root, "", {"step", "dt", "entities", "observers"}));
        FrameLine line;
        if (const json* step = find(root, "step")) {
            if (!step->is_number_unsigned() && !(step->is_number_integer() && step->get<std::int64_t>() >= 0))
                return expected("step", "a whole number >= 0", step);
            line.step = step->get<std::uint64_t>();
        }
        if (const json* dt = find(root, "dt")) {
            auto seconds = readNumber(*dt, "dt", "a number of seconds >= 0");
            SYNVIS_TRY(seconds);
            if (*seconds < 0.0) return expected("dt", "a number of seconds >= 0", dt);
            line.dt = *seconds;
        }
        if (const json* entities = find(root, "entities")) {
            if (!entities->is_object()) return expected("entities", "an object of entity name -> changes", entities);
            for (auto it = entities->begin(); it != entities->end(); ++it) {
                auto update = readEntity(it.key(), it.value(), jsonMember("entities", it.key()));
                SYNVIS_TRY(update);
                line.entities.push_back(std::move(*update));
            }
        }
        if (const json* observers = find(root, "observers")) {
            if (!observers->is_object()) return expected("observers", "an object of observer name -> changes", observers);
            for (auto it = observers->begin(); it != observers->end(); ++it) {
                auto update = readObserver(it.key(), it.value(), jsonMember("observers", it.key()));
                SYNVIS_TRY(update);
                line.observers.push_back(std::move(*update));
            }
        }
        return line;
    }

private:
    Result<glm::dvec3> readPoint(const json& value, const std::string& path) const {
        const char* what = "[x, y, z] of finite numbers";
        if (!value.is_array() || value.size() != 3) return expected(path, what, &value);
        glm::dvec3 v;  // double: observers may stand at geocentric coordinates
        for (int i = 0; i < 3; ++i) {
            auto number = readNumber(value[std::size_t(i)], jsonElement(path, std::size_t(i)), what);
            SYNVIS_TRY(number);
            v[i] = *number;
        }
        return v;
    }

    Result<glm::dmat4> readTransform(const json& spec, const std::string& path) const {
        return readTransformJson(spec, source(), path);  // the scene file's rules and messages
    }

    Result<EntityUpdate> readEntity(const std::string& name, const json& spec, const std::string& path) const {
        if (!has_entity_(name)) return problem(path, "expected the name of an object in the scene (no object is called that)");
        if (!spec.is_object()) return expected(path, "an object with \"transform\", \"visible\", \"target\"", &spec);
        SYNVIS_TRY(checkKeys(spec, path, {"transform", "visible", "target"}));
        EntityUpdate update;
        update.name = name;
        if (const json* transform = find(spec, "transform")) {
            auto model = readTransform(*transform, jsonMember(path, "transform"));
            SYNVIS_TRY(model);
            update.model = *model;
        }
        if (const json* visible = find(spec, "visible")) {
            auto flag = readBool(*visible, jsonMember(path, "visible"));
            SYNVIS_TRY(flag);
            update.visible = *flag;
        }
        if (const json* target = find(spec, "target")) {
            auto flag = readBool(*target, jsonMember(path, "target"));
            SYNVIS_TRY(flag);
            update.target = *flag;
        }
        return update;
    }

    Result<ObserverUpdate> readObserver(const std::string& name, const json& spec, const std::string& path) const {
        const Observer* current = observer_named_(name);
        if (!current) return problem(path, "expected the name of an observer in the scene (no observer is called that)");
        if (!spec.is_object()) return expected(path, "an object with \"eye\", \"look_at\", ...", &spec);
        SYNVIS_TRY(checkKeys(spec, path, {"eye", "look_at", "up", "fov_y_deg", "width", "height", "near", "far", "range"}));
        ObserverUpdate update{name, *current};
        Observer& o = update.observer;
        for (const char* key : {"eye", "look_at", "up"}) {
            const json* point = find(spec, key);
            if (!point) continue;
            auto v = readPoint(*point, jsonMember(path, key));
            SYNVIS_TRY(v);
            (std::string(key) == "eye" ? o.eye : std::string(key) == "look_at" ? o.look_at : o.up) = *v;
        }
        const glm::dvec3 view = o.look_at - o.eye;
        if (!(glm::length(view) > 1e-6 * std::max(1.0, double(glm::length(o.eye)))))
            return problem(jsonMember(path, "look_at"), "expected a point different from eye");
        if (!(glm::length(glm::cross(glm::normalize(view), o.up)) > 1e-6 * glm::length(o.up)) ||
            !(glm::length(o.up) > 0.0))
            return problem(jsonMember(path, "up"), "expected a non-zero vector not parallel to the view direction");
        if (const json* fov = find(spec, "fov_y_deg")) {
            auto degrees = readNumber(*fov, jsonMember(path, "fov_y_deg"), "a number of degrees in (0, 180)");
            SYNVIS_TRY(degrees);
            if (!(*degrees > 0.0 && *degrees < 180.0))
                return expected(jsonMember(path, "fov_y_deg"), "a number of degrees in (0, 180)", fov);
            o.fov_y_deg = float(*degrees);
        }
        for (const char* key : {"width", "height"}) {
            const json* size = find(spec, key);
            if (!size) continue;
            auto pixels = readInt(*size, jsonMember(path, key), 1, 16384);
            SYNVIS_TRY(pixels);
            (std::string(key) == "width" ? o.width : o.height) = *pixels;
        }
        for (const char* key : {"near", "far", "range"}) {
            const json* value = find(spec, key);
            if (!value) continue;
            auto metres = readNumber(*value, jsonMember(path, key), "a positive finite number");
            SYNVIS_TRY(metres);
            // Held as float: a value that rounds to 0 there is refused here, naming its key, not when drawn.
            if (!(*metres > 0.0) || !(float(*metres) > 0.0f))
                return expected(jsonMember(path, key), "a positive finite number (at least 2^-149, float's least)", value);
            (std::string(key) == "near" ? o.near_plane : std::string(key) == "far" ? o.far_plane : o.range) = float(*metres);
        }
        if (!(o.far_plane > o.near_plane)) return problem(jsonMember(path, "far"), "expected far greater than near");
        return update;
    }

    const std::function<bool(const std::string&)>& has_entity_;
    const std::function<const Observer*(const std::string&)>& observer_named_;
};

}  // namespace

Result<FrameLine> parseFrameLine(const std::string& text, const std::string& source,
                                 const std::function<bool(const std::string&)>& has_entity,
                                 const std::function<const Observer*(const std::string&)>& observer_named) {
    Result<json> root = parseGuardedJson(text, source, "(line)", "a frames line");
    if (!root) return root.error();
    return FrameLineReader(source, has_entity, observer_named).read(*root);
}

}  // namespace synvis::cli
