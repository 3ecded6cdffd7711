// Reading a JSON document whose every error names the source, the JSON path and what was expected:
//   scene.json: objects[3].transform.scale: expected a positive finite number, got "big"
// One reader for every file synvis reads (the scene, the calibration), over nlohmann's json or
// ordered_json.
#pragma once
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <utility>

#include <synvis/status.hpp>

namespace synvis {

std::string jsonMember(const std::string& parent, const std::string& key);  // "a.b"; "b" at the top
std::string jsonElement(const std::string& parent, std::size_t index);     // "a[3]"

// Everything ends up in floats: a double past FLT_MAX would become infinity there.
inline bool finiteAsFloat(double number) { return std::isfinite(number) && std::isfinite(float(number)); }

template <class Json>
class JsonReader {
public:
    // `source` starts every message: a file name, or "calibration file PATH".
    explicit JsonReader(std::string source) : source_(std::move(source)) {}

    // What a value is, short enough for one line of an error message.
    static std::string describe(const Json& value) {
        if (value.is_number_float() && !std::isfinite(value.template get<double>())) return "a non-finite number";
        std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
        constexpr std::size_t kMax = 60;
        if (text.size() > kMax) text = text.substr(0, kMax - 3) + "...";
        return text;
    }

    Error expected(const std::string& path, const std::string& what, const Json* got) const {
        return badInput(source_ + ": " + (path.empty() ? "(document)" : path) + ": expected " + what + ", " +
                        (got ? "got " + describe(*got) : std::string("missing")));
    }
    Error problem(const std::string& path, const std::string& text) const {
        return badInput(source_ + ": " + (path.empty() ? "(document)" : path) + ": " + text);
    }

    static const Json* find(const Json& object, const char* key) {
        const auto it = object.find(key);
        return it == object.end() ? nullptr : &*it;
    }

    // Unknown keys are an error, not silently ignored.
    Status checkKeys(const Json& object, const std::string& path, std::initializer_list<const char*> allowed) const {
        for (auto it = object.begin(); it != object.end(); ++it) {
            bool known = false;
            for (const char* key : allowed) known = known || it.key() == key;
            if (known) continue;
            std::string list;
            for (const char* key : allowed) list += std::string(list.empty() ? "" : ", ") + "\"" + key + "\"";
            return problem(jsonMember(path, it.key()), "unknown key (expected one of " + list + ")");
        }
        return {};
    }

    Result<double> readNumber(const Json& value, const std::string& path, const std::string& what) const {
        if (!value.is_number()) return expected(path, what, &value);
        const double number = value.template get<double>();
        if (!finiteAsFloat(number)) return expected(path, what, &value);
        return number;
    }

    Result<int> readInt(const Json& value, const std::string& path, int lo, int hi) const {
        const std::string what = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        if (!value.is_number()) return expected(path, what, &value);
        const double number = value.template get<double>();
        if (!std::isfinite(number) || std::floor(number) != number || number < lo || number > hi)
            return expected(path, what, &value);
        return int(number);
    }

    Result<bool> readBool(const Json& value, const std::string& path) const {
        if (!value.is_boolean()) return expected(path, "true or false", &value);
        return value.template get<bool>();
    }

    Result<std::string> readString(const Json& value, const std::string& path, const std::string& what,
                                   bool may_be_empty = false) const {
        if (!value.is_string() || (!may_be_empty && value.template get<std::string>().empty()))
            return expected(path, what, &value);
        return value.template get<std::string>();
    }

    // A member that must be there: the value, or "expected WHAT, missing" at its path.
    Result<const Json*> require(const Json& object, const std::string& path, const char* key,
                                const std::string& what) const {
        const Json* value = find(object, key);
        if (!value) return expected(jsonMember(path, key), what, nullptr);
        return value;
    }

    const std::string& source() const { return source_; }

private:
    std::string source_;
};

}  // namespace synvis
