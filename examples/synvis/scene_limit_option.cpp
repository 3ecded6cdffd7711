#include "examples/synvis/scene_limit_option.hpp"

#include <cstdint>
#include <limits>
#include <string>

namespace synvis::cli {
namespace {

struct LimitField {
    const char* name;
    std::uint64_t SceneLimits::*bytes_or_count;  // null for the one int field
};

const LimitField kFields[] = {
    {"max_file_bytes", &SceneLimits::max_file_bytes},
    {"max_obj_file_bytes", &SceneLimits::max_obj_file_bytes},
    {"max_texture_file_bytes", &SceneLimits::max_texture_file_bytes},
    {"max_texture_side", nullptr},
    {"max_vertices", &SceneLimits::max_vertices},
    {"max_triangles", &SceneLimits::max_triangles},
    {"max_texture_bytes", &SceneLimits::max_texture_bytes},
};

}  // namespace

std::vector<std::string> sceneLimitNames() {
    std::vector<std::string> names;
    for (const LimitField& field : kFields) names.push_back(field.name);
    return names;
}

std::string applySceneLimit(const std::string& assignment, SceneLimits& limits) {
    const std::size_t equals = assignment.find('=');
    std::string list;
    for (const std::string& name : sceneLimitNames()) list += (list.empty() ? "" : ", ") + name;
    if (equals == std::string::npos) return "'" + assignment + "': expected NAME=VALUE, NAME one of " + list;
    const std::string name = assignment.substr(0, equals), value = assignment.substr(equals + 1);
    std::uint64_t number = 0;
    std::size_t used = 0;
    try {
        number = std::stoull(value, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (value.empty() || used != value.size() || value[0] == '-' || number == 0)
        return "'" + assignment + "': expected a positive whole number after '='";
    for (const LimitField& field : kFields) {
        if (name != field.name) continue;
        if (!field.bytes_or_count) {
            if (number > std::uint64_t(std::numeric_limits<int>::max()))
                return "'" + assignment + "': " + name + " is at most " + std::to_string(std::numeric_limits<int>::max());
            limits.max_texture_side = int(number);
        } else {
            limits.*field.bytes_or_count = number;
        }
        return {};
    }
    return "'" + name + "' is not a scene limit; the limits are " + list;
}

}  // namespace synvis::cli
