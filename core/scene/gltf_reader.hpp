// glTF 2.0 files (.gltf with external or data: buffers, and .glb) for the scene file: one mesh's
// geometry ("meshes": {"m": {"gltf": ...}}) or a scene's node tree ("imports"). Read with
// nlohmann's JSON and synvis's own buffer reading, so that every byte range (byteLength, accessor
// counts, offsets, strides) is checked against the real data before anything is copied out of it.
// Every error is BadInput and starts with the glTF file's path and the JSON path inside it:
//   street.gltf: meshes[0].primitives[1].mode: expected 4 (triangles), 5 (triangle strip) or 6 (triangle fan), got 1 (lines)
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <synvis/scene.hpp>
#include <synvis/scene_file.hpp>
#include <synvis/status.hpp>

namespace synvis {

// One accessor, checked: its elements lie within its buffer view, the view within its buffer, the
// buffer within the data that backs it (GLB chunk, .bin file, data: URI).
struct GltfAccessor {
    int index = -1;
    int buffer = -1;
    std::uint64_t offset = 0;  // of element 0 in the buffer
    std::uint64_t stride = 0;  // bytes from one element to the next
    std::uint64_t count = 0;
    int component_type = 0;    // 5121 UNSIGNED_BYTE, 5123 UNSIGNED_SHORT, 5125 UNSIGNED_INT, 5126 FLOAT, ...
    int components = 0;        // 1 SCALAR, 2 VEC2, 3 VEC3
    bool normalized = false;
};

// One primitive of a mesh, checked; nothing of its data read yet.
struct GltfPrimitive {
    int index = 0;     // in its mesh's "primitives"
    int material = -1; // index into "materials"; -1: the glTF default material (white, opaque)
    int mode = 4;      // 4 triangles, 5 triangle strip, 6 triangle fan
    GltfAccessor position;
    std::optional<GltfAccessor> normal;
    std::map<int, GltfAccessor> texcoords;  // TEXCOORD_n by n
    std::optional<GltfAccessor> indices;
    std::uint64_t triangles = 0;  // after strips and fans become triangles
};

struct GltfMaterial {
    std::string name;                   // the material's name, or "materials[i]" (or "default")
    glm::vec4 base_color{1.0f};         // pbrMetallicRoughness.baseColorFactor
    int image = -1;                     // baseColorTexture's image (index into "images"); -1 none
    int tex_coord = 0;                  // baseColorTexture.texCoord: the TEXCOORD_n set it uses
    enum class AlphaMode { Opaque, Mask, Blend } alpha_mode = AlphaMode::Opaque;
    float alpha_cutoff = 0.5f;          // alphaCutoff (MASK only)
};

// A node with a mesh in the imported scene, with its name by the import rules (docs/design.md).
struct GltfMeshNode {
    int node = -1;
    int mesh = -1;
    std::string name;  // the node's name where that is unique among the scene's mesh nodes, else its path
    std::string path;  // the path components from the scene's root down, joined with '/'
    glm::dmat4 world{1.0};  // the node chain's product, parent * child, each T * R * S or its matrix
};

class GltfFile {
public:
    // Reads the JSON (a .gltf file, or a .glb's header and chunks) and checks its form: the
    // version, extensionsRequired, and that the top-level sections are arrays of objects. Buffers
    // are read later, as far as the meshes asked for need them. The .gltf text (and a .glb's JSON
    // chunk) is bounded by limits.max_file_bytes, a .glb and each .bin by limits.max_obj_file_bytes.
    static Result<std::shared_ptr<GltfFile>> open(const std::string& path, const SceneLimits& limits);

    const std::string& path() const { return path_; }
    std::size_t meshCount() const;
    std::string meshName(int mesh) const;  // "" where the mesh has none

    // The mesh's primitives, every accessor checked against its data; sizes for the scene's budget.
    // Checked once per mesh however many nodes use it; the pointer lives as long as the file.
    Result<const std::vector<GltfPrimitive>*> primitives(int mesh);

    // The given primitives of one mesh merged into one triangle list, in the mesh's own coordinates.
    // uv_set >= 0: uvs from TEXCOORD_<uv_set>, v flipped into synvis's v = 0 at the image's bottom
    // row; a primitive without that set gets (0, 0) unless uvs_required, then it is an error. Normals
    // are the file's where a primitive has them, else computed from its triangles (area-weighted).
    Result<MeshData> buildMesh(int mesh, const std::vector<GltfPrimitive>& parts, int uv_set, bool uvs_required);

    // The mesh nodes of the file's scene ("scene", else scenes[0]), depth first in file order.
    Result<std::vector<GltfMeshNode>> meshNodes();

    Result<GltfMaterial> material(int index);  // -1: the default material
    // The image decoded to RGBA8 (a PNG: a file beside the glTF, a data: URI or a buffer view).
    Result<Image> image(int index);

private:
    struct Buffer {
        bool checked = false;
        std::uint64_t byte_length = 0;
        enum class Source { Bin, File, Data } source = Source::Bin;
        std::string file;                   // Source::File: resolved path
        std::shared_ptr<std::string> data;  // loaded bytes (Bin: the whole .glb)
        std::uint64_t data_offset = 0;      // where the buffer starts in *data
    };

    GltfFile(std::string path, const SceneLimits& limits);
    Status parseContainer(std::string bytes);
    Status checkDocument();
    Error expected(const std::string& where, const std::string& what, const nlohmann::json* got) const;
    Error problem(const std::string& where, const std::string& text) const;
    const nlohmann::json* section(const char* name) const;
    Result<const nlohmann::json*> element(const char* section_name, const nlohmann::json& index,
                                          const std::string& where);
    Result<std::uint64_t> readCount(const nlohmann::json& object, const std::string& where, const char* key,
                                    std::uint64_t lo, std::uint64_t hi, std::optional<std::uint64_t> fallback);
    Status checkBuffer(int index);
    Result<const std::uint8_t*> bufferBytes(int index);
    Result<GltfAccessor> accessor(const nlohmann::json& index, const std::string& where);
    Result<std::string> resolveUri(const std::string& uri, const std::string& where) const;

    std::string path_, dir_;
    SceneLimits limits_;
    nlohmann::json root_;
    std::shared_ptr<std::string> glb_;  // the whole .glb file, its BIN chunk at bin_offset_
    bool has_bin_ = false;
    std::uint64_t bin_offset_ = 0, bin_size_ = 0;
    std::vector<Buffer> buffers_;
    std::uint64_t loaded_bytes_ = 0;  // of buffers read from .bin files and data: URIs
    std::map<int, std::vector<GltfPrimitive>> primitives_;  // by mesh, once checked
};

// Whether `text` matches the fnmatch-style `pattern`: '*' any run of characters (including '/'),
// '?' any one character, every other character itself.
bool globMatch(std::string_view pattern, std::string_view text);

// Whether `pattern` matches the '/'-joined `path` whole, or with one or more leading components
// left out: "patrol/*" and "post" both match "street/patrol/post".
bool pathMatches(std::string_view pattern, std::string_view path);

}  // namespace synvis
