// Where on screen an object can touch pixels: the rectangle its passes are limited to.
#pragma once
#include <glm/glm.hpp>

#include "core/rhi.hpp"

namespace synvis {

struct MeshData;

// Conservative: every pixel whose centre the object covers lies inside. Empty when the object's
// bounding box lies wholly outside one frustum plane (off-screen, behind the eye, past far).
rhi::Rect screenRect(const MeshData& mesh, const glm::mat4& mvp, int width, int height);

}  // namespace synvis
