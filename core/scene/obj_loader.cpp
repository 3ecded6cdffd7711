#include "core/scene/obj_loader.hpp"

#include "core/scene/input_limits.hpp"
#include "core/scene/obj_numbers.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>

#include <tiny_obj_loader.h>

namespace synvis {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Per file position (not per output vertex), so that a uv seam does not become a shading seam;
// area-weighted (unnormalised cross products) so that small slivers do not dominate.
std::vector<glm::vec3> smoothNormals(const MeshData& mesh, const std::vector<std::uint32_t>& file_position_of,
                                     std::size_t file_position_count) {
    std::vector<glm::vec3> sum(file_position_count, glm::vec3(0.0f));
    std::vector<glm::vec3> first_face(file_position_count, glm::vec3(0.0f));
    const auto& p = mesh.positions;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        const glm::vec3 face = glm::cross(p[b] - p[a], p[c] - p[a]);
        for (std::uint32_t v : {file_position_of[a], file_position_of[b], file_position_of[c]}) {
            sum[v] += face;
            if (first_face[v] == glm::vec3(0.0f)) first_face[v] = face;
        }
    }
    // Where opposite faces cancel out, fall back to one face's normal, then to +Z.
    for (std::size_t v = 0; v < sum.size(); ++v) {
        const float len = glm::length(sum[v]);
        const float first_len = glm::length(first_face[v]);
        if (len > 0.0f && std::isfinite(len))
            sum[v] /= len;
        else if (first_len > 0.0f && std::isfinite(first_len))
            sum[v] = first_face[v] / first_len;
        else
            sum[v] = glm::vec3(0, 0, 1);
    }
    std::vector<glm::vec3> normals;
    normals.reserve(mesh.positions.size());
    for (std::uint32_t file_position : file_position_of) normals.push_back(sum[file_position]);
    return normals;
}

// The lines synvis draws from (positions, normals, texture coordinates, faces, and the grouping lines
// that carry no numbers); every other statement is dropped before parsing. Material libraries are
// never opened, and statements synvis has no use for (free-form curves: `vw 0 3e33 1` overflows
// inside the parser) never reach it.
std::string drawableStatements(const std::string& text) {
    std::string kept;
    kept.reserve(text.size());
    std::size_t start = 0;
    while (start < text.size()) {
        // tinyobjloader ends a line at \r as well as \n: so must this filter, or a kept line could
        // carry a statement it never sees past a lone \r (found by fuzz_obj: "vw" after a \r).
        std::size_t end = text.find_first_of("\r\n", start);
        if (end == std::string::npos) end = text.size();
        std::size_t first = start;
        while (first < end && (text[first] == ' ' || text[first] == '\t')) ++first;
        std::size_t word_end = first;
        while (word_end < end && text[word_end] != ' ' && text[word_end] != '\t' && text[word_end] != '\r') ++word_end;
        const std::string word = text.substr(first, word_end - first);
        if (word == "v" || word == "vn" || word == "vt" || word == "f" || word == "o" || word == "g" || word == "s")
            kept.append(text, start, end - start).push_back('\n');
        start = end + 1;
    }
    return kept;
}

}  // namespace

Result<MeshData> loadObjMesh(const std::string& path, std::uint64_t max_file_bytes) {
    Result<std::string> text = readWholeFile(path, "OBJ file", max_file_bytes, "SceneLimits::max_obj_file_bytes");
    if (!text) return text.error();
    return parseObjMesh(*text, path);
}

Result<MeshData> parseObjMesh(const std::string& obj_text, const std::string& path) {
    SYNVIS_TRY(checkObjNumbers(obj_text, path));
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    // From the text with an empty material library: no path inside an OBJ can reach outside its
    // folder (synvis draws the scene file's materials).
    if (!reader.ParseFromString(drawableStatements(obj_text), std::string(), config)) {
        std::string why = reader.Error();
        while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
        return badInput(path + ": cannot parse OBJ file: " + (why.empty() ? "unknown error" : why));
    }

    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    const std::size_t position_count = attrib.vertices.size() / 3;
    const std::size_t normal_count = attrib.normals.size() / 3;
    const std::size_t uv_count = attrib.texcoords.size() / 2;

    bool all_have_normals = true, any_has_uv = false;
    std::size_t triangle_corners = 0;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        for (const tinyobj::index_t& idx : shape.mesh.indices) {
            if (idx.vertex_index < 0 || std::size_t(idx.vertex_index) >= position_count)
                return badInput(path + ": OBJ face refers to vertex " + std::to_string(idx.vertex_index + 1) +
                                ", the file has " + std::to_string(position_count));
            if (idx.normal_index >= 0 && std::size_t(idx.normal_index) >= normal_count)
                return badInput(path + ": OBJ face refers to normal " + std::to_string(idx.normal_index + 1) +
                                ", the file has " + std::to_string(normal_count));
            if (idx.texcoord_index >= 0 && std::size_t(idx.texcoord_index) >= uv_count)
                return badInput(path + ": OBJ face refers to texture coordinate " +
                                std::to_string(idx.texcoord_index + 1) + ", the file has " +
                                std::to_string(uv_count));
            all_have_normals = all_have_normals && idx.normal_index >= 0;
            any_has_uv = any_has_uv || idx.texcoord_index >= 0;
        }
        // Triangulation leaves 3 indices per face; lines and points live elsewhere in shape_t.
        triangle_corners += shape.mesh.indices.size();
    }
    if (triangle_corners < 3) return badInput(path + ": OBJ file has no triangles (no faces)");

    MeshData mesh;
    mesh.name = std::filesystem::path(path).stem().string();
    // One output vertex per distinct (position, normal, uv) triple; with computed normals the
    // normal follows the position, so it is left out of the key.
    std::map<std::tuple<int, int, int>, std::uint32_t> vertex_of;
    std::vector<std::uint32_t> file_position_of;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        for (const tinyobj::index_t& idx : shape.mesh.indices) {
            const int normal_key = all_have_normals ? idx.normal_index : -1;
            const auto key = std::make_tuple(idx.vertex_index, normal_key, idx.texcoord_index);
            auto found = vertex_of.find(key);
            if (found == vertex_of.end()) {
                const auto new_index = std::uint32_t(mesh.positions.size());
                const std::size_t v = std::size_t(idx.vertex_index);
                const glm::vec3 p(float(attrib.vertices[3 * v]), float(attrib.vertices[3 * v + 1]),
                                  float(attrib.vertices[3 * v + 2]));
                if (!finite(p))
                    return badInput(path + ": OBJ vertex " + std::to_string(v + 1) + " is not finite");
                mesh.positions.push_back(p);
                file_position_of.push_back(std::uint32_t(v));
                if (all_have_normals) {
                    const std::size_t n = std::size_t(idx.normal_index);
                    glm::vec3 normal(float(attrib.normals[3 * n]), float(attrib.normals[3 * n + 1]),
                                     float(attrib.normals[3 * n + 2]));
                    const float len = glm::length(normal);
                    if (!finite(normal))
                        return badInput(path + ": OBJ normal " + std::to_string(n + 1) + " is not finite");
                    mesh.normals.push_back(len > 0.0f ? normal / len : glm::vec3(0, 0, 1));
                }
                if (any_has_uv) {
                    glm::vec2 uv(0.0f);
                    if (idx.texcoord_index >= 0) {
                        const std::size_t t = std::size_t(idx.texcoord_index);
                        uv = {float(attrib.texcoords[2 * t]), float(attrib.texcoords[2 * t + 1])};
                        if (!std::isfinite(uv.x) || !std::isfinite(uv.y))
                            return badInput(path + ": OBJ texture coordinate " + std::to_string(t + 1) +
                                            " is not finite");
                    }
                    mesh.uvs.push_back(uv);
                }
                found = vertex_of.emplace(key, new_index).first;
            }
            mesh.indices.push_back(found->second);
        }
    }
    if (!all_have_normals) mesh.normals = smoothNormals(mesh, file_position_of, position_count);
    return mesh;
}

}  // namespace synvis
