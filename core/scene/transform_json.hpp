// The scene file's "transform" object, for other readers of scene-shaped JSON (`synvis batch`'s
// time steps): one reader, one set of rules and messages.
#pragma once
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <synvis/status.hpp>

namespace synvis {

// {"translate": [x, y, z], "rotate_deg": [x, y, z], "scale": s | [sx, sy, sz]} as the scene file
// reads it; errors start with `source` and name `path`.
Result<glm::dmat4> readTransformJson(const nlohmann::json& spec, const std::string& source, const std::string& path);

}  // namespace synvis
