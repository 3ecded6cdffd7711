// OBJ text into MeshData: a triangle mesh whose every index is in range and every number finite, or
// a BadInput error. The checks after a successful parse are the loader's promises to the renderer.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/scene/obj_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    synvis::Result<synvis::MeshData> mesh = synvis::parseObjMesh(text, "fuzz.obj");
    if (!mesh) {
        if (mesh.error().kind != synvis::ErrorKind::BadInput || mesh.error().message.empty()) std::abort();
        return 0;
    }
    const std::size_t vertices = mesh->positions.size();
    if (mesh->indices.empty() || mesh->indices.size() % 3 != 0) std::abort();
    if (mesh->normals.size() != vertices || (!mesh->uvs.empty() && mesh->uvs.size() != vertices)) std::abort();
    for (std::uint32_t index : mesh->indices)
        if (index >= vertices) std::abort();
    for (std::size_t v = 0; v < vertices; ++v)
        for (int axis = 0; axis < 3; ++axis)
            if (!std::isfinite(mesh->positions[v][axis]) || !std::isfinite(mesh->normals[v][axis])) std::abort();
    return 0;
}
