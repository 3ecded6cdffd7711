#include "core/scene/gltf_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <utility>

#include "core/scene/gltf_uri.hpp"
#include "core/scene/image_io.hpp"
#include "core/scene/input_limits.hpp"
#include "core/util/json_reader.hpp"

namespace synvis {
namespace {

using json = nlohmann::json;

constexpr std::uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kGlbChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kGlbChunkBin = 0x004E4942;   // "BIN\0"
constexpr std::uint64_t kMaxJsonInteger = 1ull << 53;  // integers a JSON number holds exactly
// The node paths of one scene together (names for targets and objects): a chain of 100,000 nodes
// would otherwise give each of its mesh nodes a path of 100,000 components.
constexpr std::uint64_t kMaxNodePathBytes = 16ull << 20;

constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123, kUnsignedInt = 5125,
              kFloat = 5126;

std::uint32_t littleEndian32(const std::string& bytes, std::size_t at) {
    return std::uint32_t(std::uint8_t(bytes[at])) | (std::uint32_t(std::uint8_t(bytes[at + 1])) << 8) |
           (std::uint32_t(std::uint8_t(bytes[at + 2])) << 16) | (std::uint32_t(std::uint8_t(bytes[at + 3])) << 24);
}

std::uint32_t read32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[3]) << 24);
}

float readFloat(const std::uint8_t* p) {
    const std::uint32_t bits = read32(p);
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

int componentBytes(int type) {
    switch (type) {
        case kByte: case kUnsignedByte: return 1;
        case kShort: case kUnsignedShort: return 2;
        case kUnsignedInt: case kFloat: return 4;
        default: return 0;
    }
}

std::string componentName(int type) {
    switch (type) {
        case kByte: return "5120 (BYTE)";
        case kUnsignedByte: return "5121 (UNSIGNED_BYTE)";
        case kShort: return "5122 (SHORT)";
        case kUnsignedShort: return "5123 (UNSIGNED_SHORT)";
        case kUnsignedInt: return "5125 (UNSIGNED_INT)";
        case kFloat: return "5126 (FLOAT)";
        default: return std::to_string(type);
    }
}

std::string typeName(int components) {
    return components == 1 ? "SCALAR" : "VEC" + std::to_string(components);
}

std::string describeAccessor(const GltfAccessor& a) {
    return "accessors[" + std::to_string(a.index) + "] is " + typeName(a.components) + " of " +
           componentName(a.component_type) + (a.normalized ? ", normalized" : "");
}

const char* modeName(std::int64_t mode) {
    switch (mode) {
        case 0: return "points";
        case 1: return "lines";
        case 2: return "line loop";
        case 3: return "line strip";
        case 4: return "triangles";
        case 5: return "triangle strip";
        case 6: return "triangle fan";
        default: return "not a glTF mode";
    }
}

std::string quoted(const std::string& text) {
    std::string shown = text.size() > 60 ? text.substr(0, 57) + "..." : text;
    return "\"" + shown + "\"";
}

bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The longest data: URI in a JSON text, in characters as the parser would hold them (escapes
// counted once): one linear pass, so that an oversized URI is refused before the parser copies it.
std::uint64_t longestDataUri(const std::string& text) {
    std::uint64_t longest = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '"') continue;
        const bool data = text.compare(i + 1, 5, "data:") == 0;
        std::uint64_t length = 0;
        std::size_t j = i + 1;
        for (; j < text.size() && text[j] != '"'; ++j, ++length)
            if (text[j] == '\\') j += (j + 1 < text.size() && text[j + 1] == 'u') ? 5 : 1;
        if (data) longest = std::max(longest, length);
        i = j;
    }
    return longest;
}

// Area-weighted normals of one primitive's vertices from its triangles, as the OBJ reader computes
// them for a file without normals: where opposite faces cancel, one face's normal, then +Z.
void smoothNormals(const std::vector<glm::vec3>& p, const std::vector<std::uint32_t>& indices, std::size_t first_vertex,
                   std::size_t first_index, std::vector<glm::vec3>& normals) {
    const std::size_t count = p.size() - first_vertex;
    std::vector<glm::vec3> sum(count, glm::vec3(0.0f)), first_face(count, glm::vec3(0.0f));
    for (std::size_t t = first_index; t + 2 < indices.size(); t += 3) {
        const std::uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
        const glm::vec3 face = glm::cross(p[b] - p[a], p[c] - p[a]);
        for (std::uint32_t v : {a, b, c}) {
            sum[v - first_vertex] += face;
            if (first_face[v - first_vertex] == glm::vec3(0.0f)) first_face[v - first_vertex] = face;
        }
    }
    for (std::size_t v = 0; v < count; ++v) {
        const float length = glm::length(sum[v]), first_length = glm::length(first_face[v]);
        if (length > 0.0f && std::isfinite(length))
            normals.push_back(sum[v] / length);
        else if (first_length > 0.0f && std::isfinite(first_length))
            normals.push_back(first_face[v] / first_length);
        else
            normals.push_back(glm::vec3(0, 0, 1));
    }
}

// glTF's quaternion [x, y, z, w] as a rotation matrix (column-major, m[column][row]).
glm::dmat4 rotationMatrix(double x, double y, double z, double w) {
    glm::dmat4 m(1.0);
    m[0][0] = 1 - 2 * (y * y + z * z);
    m[0][1] = 2 * (x * y + w * z);
    m[0][2] = 2 * (x * z - w * y);
    m[1][0] = 2 * (x * y - w * z);
    m[1][1] = 1 - 2 * (x * x + z * z);
    m[1][2] = 2 * (y * z + w * x);
    m[2][0] = 2 * (x * z + w * y);
    m[2][1] = 2 * (y * z - w * x);
    m[2][2] = 1 - 2 * (x * x + y * y);
    return m;
}

}  // namespace

bool globMatch(std::string_view pattern, std::string_view text) {
    std::size_t p = 0, t = 0, star = std::string_view::npos, star_text = 0;
    while (t < text.size()) {
        if (p < pattern.size() && (pattern[p] == '?' || (pattern[p] != '*' && pattern[p] == text[t]))) {
            ++p;
            ++t;
        } else if (p < pattern.size() && pattern[p] == '*') {
            star = p++;
            star_text = t;
        } else if (star != std::string_view::npos) {
            p = star + 1;
            t = ++star_text;
        } else {
            return false;
        }
    }
    while (p < pattern.size() && pattern[p] == '*') ++p;
    return p == pattern.size();
}

bool pathMatches(std::string_view pattern, std::string_view path) {
    if (globMatch(pattern, path)) return true;
    for (std::size_t slash = path.find('/'); slash != std::string_view::npos; slash = path.find('/', slash + 1))
        if (globMatch(pattern, path.substr(slash + 1))) return true;
    return false;
}

GltfFile::GltfFile(std::string path, const SceneLimits& limits)
    : path_(std::move(path)), dir_(std::filesystem::path(path_).parent_path().string()), limits_(limits) {}

Error GltfFile::expected(const std::string& where, const std::string& what, const json* got) const {
    return JsonReader<json>(path_).expected(where, what, got);
}

Error GltfFile::problem(const std::string& where, const std::string& text) const {
    return JsonReader<json>(path_).problem(where, text);
}

Result<std::shared_ptr<GltfFile>> GltfFile::open(const std::string& path, const SceneLimits& limits) {
    std::shared_ptr<GltfFile> file(new GltfFile(path, limits));
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    const bool binary = extension == ".glb";
    Result<std::string> bytes =
        binary ? readWholeFile(path, "glTF binary file", limits.max_obj_file_bytes, "SceneLimits::max_obj_file_bytes")
               : readWholeFile(path, "glTF file", limits.max_file_bytes, "SceneLimits::max_file_bytes");
    if (!bytes) return bytes.error();
    SYNVIS_TRY(file->parseContainer(std::move(*bytes)));
    SYNVIS_TRY(file->checkDocument());
    return file;
}

Status GltfFile::parseContainer(std::string bytes) {
    const bool binary = bytes.size() >= 4 && littleEndian32(bytes, 0) == kGlbMagic;
    std::string extension = std::filesystem::path(path_).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    std::string json_text;
    if (binary || extension == ".glb") {
        const std::size_t size = bytes.size();
        if (size < 12)
            return badInput(path_ + ": not a binary glTF file: " + std::to_string(size) +
                            " bytes, fewer than the 12 of a GLB header");
        if (!binary)
            return badInput(path_ + ": not a binary glTF file: it does not start with the GLB magic \"glTF\"");
        if (const std::uint32_t version = littleEndian32(bytes, 4); version != 2)
            return badInput(path_ + ": the GLB header says version " + std::to_string(version) +
                            "; expected 2 (glTF 2.0)");
        if (const std::uint32_t length = littleEndian32(bytes, 8); length != size)
            return badInput(path_ + ": the GLB header says the file has " + std::to_string(length) +
                            " bytes, it has " + std::to_string(size));
        if (size < 20) return badInput(path_ + ": the GLB file ends before its first chunk's header");
        const std::uint64_t json_length = littleEndian32(bytes, 12);
        if (littleEndian32(bytes, 16) != kGlbChunkJson)
            return badInput(path_ + ": the GLB's first chunk is not its JSON chunk (expected the type \"JSON\")");
        if (20 + json_length > size)
            return badInput(path_ + ": the GLB's JSON chunk claims " + std::to_string(json_length) +
                            " bytes, past the end of the file (" + std::to_string(size) + " bytes)");
        if (json_length > limits_.max_file_bytes)
            return badInput(path_ + ": the GLB's JSON chunk has " + std::to_string(json_length) +
                            " bytes, more than the limit of " + std::to_string(limits_.max_file_bytes) +
                            " (SceneLimits::max_file_bytes)");
        json_text = bytes.substr(20, std::size_t(json_length));
        const std::uint64_t at = 20 + json_length;
        if (at + 8 <= size && littleEndian32(bytes, std::size_t(at + 4)) == kGlbChunkBin) {
            const std::uint64_t bin_length = littleEndian32(bytes, std::size_t(at));
            if (at + 8 + bin_length > size)
                return badInput(path_ + ": the GLB's BIN chunk claims " + std::to_string(bin_length) +
                                " bytes, past the end of the file (" + std::to_string(size) + " bytes)");
            has_bin_ = true;
            bin_offset_ = at + 8;
            bin_size_ = bin_length;
        }
        // The BIN chunk stays where it is, in the file's bytes: buffer 0 reads from them.
        if (has_bin_) glb_ = std::make_shared<std::string>(std::move(bytes));
    } else {
        json_text = std::move(bytes);
    }
    if (const std::uint64_t longest = longestDataUri(json_text); longest / 4 * 3 > kMaxDataUriBytes + 256)
        return badInput(path_ + ": a data: URI of " + std::to_string(longest) + " characters (about " +
                        std::to_string(longest / 4 * 3) + " bytes decoded), over the limit of " +
                        std::to_string(kMaxDataUriBytes) +
                        " bytes for embedded data: keep large buffers in a .bin file or a .glb");
    if (const int depth = jsonNestingDepth(json_text); depth > kMaxJsonNesting)
        return badInput(path_ + ": (document): arrays and objects nest " + std::to_string(depth) +
                        " deep; a glTF file nests at most " + std::to_string(kMaxJsonNesting) + " deep");
    // Parsed without a callback: nlohmann 3.11's callback parser scans an array's elements at the end
    // of each object in it, quadratic in a glTF's thousands of nodes and accessors. So no JSON path
    // in a syntax error (nlohmann's message gives the line and column), and a repeated key keeps its
    // last value, as glTF readers commonly do.
    try {
        root_ = json::parse(json_text);
    } catch (const json::exception& e) {
        std::string why = e.what();
        if (const std::size_t bracket = why.find("] "); why.rfind("[json.exception.", 0) == 0 && bracket != std::string::npos)
            why = why.substr(bracket + 2);
        return badInput(path_ + ": (document): expected valid JSON: " + why);
    }
    return {};
}

Status GltfFile::checkDocument() {
    if (!root_.is_object()) return expected("(document)", "a glTF JSON object", &root_);
    const json* asset = JsonReader<json>::find(root_, "asset");
    const json* version = asset && asset->is_object() ? JsonReader<json>::find(*asset, "version") : nullptr;
    if (!version || !version->is_string() || version->get<std::string>().rfind("2.", 0) != 0)
        return expected("asset.version", "\"2.0\" (glTF 2.0)", version);
    if (const json* min_version = JsonReader<json>::find(*asset, "minVersion");
        min_version && (!min_version->is_string() || min_version->get<std::string>() != "2.0"))
        return expected("asset.minVersion", "\"2.0\" (synvis reads glTF 2.0)", min_version);
    if (const json* required = JsonReader<json>::find(root_, "extensionsRequired")) {
        if (!required->is_array()) return expected("extensionsRequired", "an array of extension names", required);
        for (std::size_t i = 0; i < required->size(); ++i) {
            const json& name = (*required)[i];
            if (!name.is_string()) return expected(jsonElement("extensionsRequired", i), "an extension name", &name);
            return problem(jsonElement("extensionsRequired", i),
                           "the file requires the extension " + quoted(name.get<std::string>()) +
                               ", which synvis does not read (it reads glTF 2.0 without required extensions)");
        }
    }
    for (const char* name : {"buffers", "bufferViews", "accessors", "meshes", "nodes", "scenes", "materials", "textures",
                             "images"}) {
        const json* array = JsonReader<json>::find(root_, name);
        if (!array) continue;
        if (!array->is_array()) return expected(name, "an array", array);
        for (std::size_t i = 0; i < array->size(); ++i)
            if (!(*array)[i].is_object()) return expected(jsonElement(name, i), "an object", &(*array)[i]);
    }
    if (const json* buffers = section("buffers")) buffers_.resize(buffers->size());
    return {};
}

const json* GltfFile::section(const char* name) const { return JsonReader<json>::find(root_, name); }

std::size_t GltfFile::meshCount() const {
    const json* meshes = section("meshes");
    return meshes ? meshes->size() : 0;
}

std::string GltfFile::meshName(int mesh) const {
    const json& m = (*section("meshes"))[std::size_t(mesh)];
    const json* name = JsonReader<json>::find(m, "name");
    return name && name->is_string() ? name->get<std::string>() : std::string();
}

Result<const json*> GltfFile::element(const char* section_name, const json& index, const std::string& where) {
    const json* array = section(section_name);
    const std::size_t size = array ? array->size() : 0;
    const std::string what = size == 0 ? std::string("an index into \"") + section_name + "\", which the file does not have"
                                       : std::string("an index into \"") + section_name + "\" (0 to " +
                                             std::to_string(size - 1) + ")";
    if (!index.is_number_integer() || index.get<std::int64_t>() < 0 || std::uint64_t(index.get<std::int64_t>()) >= size)
        return expected(where, what, &index);
    return &(*array)[std::size_t(index.get<std::int64_t>())];
}

Result<std::uint64_t> GltfFile::readCount(const json& object, const std::string& where, const char* key, std::uint64_t lo,
                                          std::uint64_t hi, std::optional<std::uint64_t> fallback) {
    const std::string at = jsonMember(where, key);
    const json* value = JsonReader<json>::find(object, key);
    const std::string what = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!value) {
        if (fallback) return *fallback;
        return expected(at, what, nullptr);
    }
    std::uint64_t number = 0;
    if (value->is_number_unsigned()) {
        number = value->get<std::uint64_t>();
    } else if (value->is_number_float()) {
        const double d = value->get<double>();
        if (!(d >= 0.0 && d <= double(kMaxJsonInteger)) || std::floor(d) != d) return expected(at, what, value);
        number = std::uint64_t(d);
    } else {
        return expected(at, what, value);  // negative, or not a number
    }
    if (number < lo || number > hi) return expected(at, what, value);
    return number;
}

Result<std::string> GltfFile::resolveUri(const std::string& uri, const std::string& where) const {
    Result<std::string> relative = gltfRelativePath(uri);
    if (!relative)
        return problem(where, "expected a file inside the glTF file's folder, got " + quoted(uri) + ": " +
                                  relative.error().message);
    if (dir_.empty()) return std::filesystem::path(*relative).lexically_normal().string();
    return (std::filesystem::path(dir_) / *relative).lexically_normal().string();
}

Status GltfFile::checkBuffer(int index) {
    Buffer& buffer = buffers_[std::size_t(index)];
    if (buffer.checked) return {};
    const std::string where = jsonElement("buffers", std::size_t(index));
    const json& spec = (*section("buffers"))[std::size_t(index)];
    auto length = readCount(spec, where, "byteLength", 1, kMaxJsonInteger, std::nullopt);
    SYNVIS_TRY(length);
    buffer.byte_length = *length;
    const json* uri = JsonReader<json>::find(spec, "uri");
    const std::string length_path = jsonMember(where, "byteLength");
    if (!uri) {
        if (!has_bin_ || index != 0)
            return problem(where, "expected a \"uri\" (only a .glb's first buffer may leave it out, for the BIN chunk" +
                                      std::string(has_bin_ ? ")" : "; this file has none)"));
        if (buffer.byte_length > bin_size_)
            return problem(length_path, std::to_string(buffer.byte_length) + " bytes, more than the GLB's BIN chunk (" +
                                            std::to_string(bin_size_) + " bytes)");
        buffer.source = Buffer::Source::Bin;
        buffer.data = glb_;
        buffer.data_offset = bin_offset_;
    } else {
        const std::string uri_path = jsonMember(where, "uri");
        if (!uri->is_string()) return expected(uri_path, "a URI", uri);
        const std::string& text = uri->get_ref<const std::string&>();
        if (isDataUri(text)) {
            Result<DataUri> header = parseDataUri(text);
            if (!header) return problem(uri_path, "expected a base64 data: URI, got " + header.error().message);
            if (header->decoded_bytes > kMaxDataUriBytes)
                return problem(uri_path, "a data: URI of " + std::to_string(header->decoded_bytes) +
                                             " bytes decoded, over the limit of " + std::to_string(kMaxDataUriBytes) +
                                             " bytes for embedded data: keep large buffers in a .bin file or a .glb");
            if (header->decoded_bytes < buffer.byte_length)
                return problem(length_path, std::to_string(buffer.byte_length) + " bytes, more than the " +
                                                std::to_string(header->decoded_bytes) + " bytes its data: URI holds");
            buffer.source = Buffer::Source::Data;
        } else {
            auto file = resolveUri(text, uri_path);
            SYNVIS_TRY(file);
            Status readable =
                checkReadableFile(*file, "glTF buffer", limits_.max_obj_file_bytes, "SceneLimits::max_obj_file_bytes");
            if (!readable) return problem(uri_path, "expected a readable buffer file: " + readable.error().message);
            std::error_code error;
            const std::uintmax_t bytes = std::filesystem::file_size(*file, error);
            if (error || bytes < buffer.byte_length)
                return problem(length_path, std::to_string(buffer.byte_length) + " bytes, more than the " +
                                                std::to_string(error ? 0 : bytes) + " bytes of " + *file);
            buffer.source = Buffer::Source::File;
            buffer.file = *file;
        }
    }
    buffer.checked = true;
    return {};
}

Result<const std::uint8_t*> GltfFile::bufferBytes(int index) {
    SYNVIS_TRY(checkBuffer(index));
    Buffer& buffer = buffers_[std::size_t(index)];
    if (!buffer.data) {
        const std::string where = jsonElement("buffers", std::size_t(index));
        if (loaded_bytes_ + buffer.byte_length > limits_.max_obj_file_bytes)
            return problem(where, "the glTF's buffers reach " + std::to_string(loaded_bytes_ + buffer.byte_length) +
                                      " bytes, more than the limit of " + std::to_string(limits_.max_obj_file_bytes) +
                                      " (SceneLimits::max_obj_file_bytes)");
        const json& spec = (*section("buffers"))[std::size_t(index)];
        if (buffer.source == Buffer::Source::Data) {
            const std::string& uri = spec["uri"].get_ref<const std::string&>();
            Result<DataUri> header = parseDataUri(uri);
            if (!header) return problem(jsonMember(where, "uri"), header.error().message);
            Result<std::string> decoded = decodeDataUri(uri, *header);
            if (!decoded) return problem(jsonMember(where, "uri"), "expected a base64 data: URI, got " + decoded.error().message);
            buffer.data = std::make_shared<std::string>(std::move(*decoded));
        } else {
            Result<std::string> read = readFileStart(buffer.file, "glTF buffer", buffer.byte_length);
            if (!read) return problem(jsonMember(where, "uri"), "expected a readable buffer file: " + read.error().message);
            buffer.data = std::make_shared<std::string>(std::move(*read));
        }
        loaded_bytes_ += buffer.byte_length;
    }
    return reinterpret_cast<const std::uint8_t*>(buffer.data->data()) + buffer.data_offset;
}

Result<GltfAccessor> GltfFile::accessor(const json& index, const std::string& where) {
    auto spec = element("accessors", index, where);
    SYNVIS_TRY(spec);
    const json& a = **spec;
    GltfAccessor out;
    out.index = int(index.get<std::int64_t>());
    const std::string at = jsonElement("accessors", std::size_t(out.index));
    if (JsonReader<json>::find(a, "sparse")) return problem(jsonMember(at, "sparse"), "sparse accessors are not supported");
    const json* view_index = JsonReader<json>::find(a, "bufferView");
    if (!view_index)
        return problem(at, "an accessor without a \"bufferView\" (all zeros) is not supported: expected a bufferView");
    const json* type = JsonReader<json>::find(a, "type");
    if (!type || !type->is_string()) return expected(jsonMember(at, "type"), "\"SCALAR\", \"VEC2\", \"VEC3\" or \"VEC4\"", type);
    const std::string& type_name = type->get_ref<const std::string&>();
    if (type_name == "SCALAR") out.components = 1;
    else if (type_name == "VEC2") out.components = 2;
    else if (type_name == "VEC3") out.components = 3;
    else if (type_name == "VEC4") out.components = 4;
    else return expected(jsonMember(at, "type"), "\"SCALAR\", \"VEC2\", \"VEC3\" or \"VEC4\" (synvis reads no matrices)", type);
    const json* component = JsonReader<json>::find(a, "componentType");
    if (!component || !component->is_number_integer() ||
        componentBytes(int(std::clamp<std::int64_t>(component->get<std::int64_t>(), 0, 1 << 20))) == 0)
        return expected(jsonMember(at, "componentType"),
                        "5120 (BYTE), 5121 (UNSIGNED_BYTE), 5122 (SHORT), 5123 (UNSIGNED_SHORT), 5125 (UNSIGNED_INT) or "
                        "5126 (FLOAT)",
                        component);
    out.component_type = int(component->get<std::int64_t>());
    if (const json* normalized = JsonReader<json>::find(a, "normalized")) {
        if (!normalized->is_boolean()) return expected(jsonMember(at, "normalized"), "true or false", normalized);
        out.normalized = normalized->get<bool>();
        if (out.normalized && (out.component_type == kFloat || out.component_type == kUnsignedInt))
            return problem(jsonMember(at, "normalized"), "a FLOAT or UNSIGNED_INT accessor cannot be normalized");
    }
    auto count = readCount(a, at, "count", 1, kMaxJsonInteger, std::nullopt);
    SYNVIS_TRY(count);
    out.count = *count;
    auto offset = readCount(a, at, "byteOffset", 0, kMaxJsonInteger, 0);
    SYNVIS_TRY(offset);

    auto view_spec = element("bufferViews", *view_index, jsonMember(at, "bufferView"));
    SYNVIS_TRY(view_spec);
    const json& view = **view_spec;
    const std::string view_at = jsonElement("bufferViews", std::size_t(view_index->get<std::int64_t>()));
    const json* buffer_index = JsonReader<json>::find(view, "buffer");
    if (!buffer_index) return expected(jsonMember(view_at, "buffer"), "an index into \"buffers\"", nullptr);
    auto buffer_spec = element("buffers", *buffer_index, jsonMember(view_at, "buffer"));
    SYNVIS_TRY(buffer_spec);
    out.buffer = int(buffer_index->get<std::int64_t>());
    auto view_length = readCount(view, view_at, "byteLength", 1, kMaxJsonInteger, std::nullopt);
    SYNVIS_TRY(view_length);
    auto view_offset = readCount(view, view_at, "byteOffset", 0, kMaxJsonInteger, 0);
    SYNVIS_TRY(view_offset);
    SYNVIS_TRY(checkBuffer(out.buffer));
    const std::uint64_t buffer_length = buffers_[std::size_t(out.buffer)].byte_length;
    if (*view_offset + *view_length > buffer_length)
        return problem(view_at, "bytes " + std::to_string(*view_offset) + " to " + std::to_string(*view_offset + *view_length) +
                                    " reach past the end of buffers[" + std::to_string(out.buffer) + "] (" +
                                    std::to_string(buffer_length) + " bytes)");
    const std::uint64_t element_bytes = std::uint64_t(out.components) * std::uint64_t(componentBytes(out.component_type));
    out.stride = element_bytes;
    if (JsonReader<json>::find(view, "byteStride")) {
        auto stride = readCount(view, view_at, "byteStride", 4, 252, std::nullopt);
        SYNVIS_TRY(stride);
        if (*stride < element_bytes)
            return problem(jsonMember(view_at, "byteStride"), std::to_string(*stride) + " bytes, less than the " +
                                                                  std::to_string(element_bytes) + " of an element of " + at);
        out.stride = *stride;
    }
    // Every element within the view: count is at most 2^53 and the stride 252, so this cannot overflow.
    const std::uint64_t end = *offset + out.stride * (out.count - 1) + element_bytes;
    if (end > *view_length)
        return problem(at, std::to_string(out.count) + " elements of " + std::to_string(element_bytes) + " bytes, " +
                               std::to_string(out.stride) + " apart from byte " + std::to_string(*offset) +
                               ", reach byte " + std::to_string(end) + ", past the end of " + view_at + " (" +
                               std::to_string(*view_length) + " bytes)");
    out.offset = *view_offset + *offset;
    return out;
}

Result<const std::vector<GltfPrimitive>*> GltfFile::primitives(int mesh) {
    if (const auto known = primitives_.find(mesh); known != primitives_.end()) return &known->second;
    const std::string at = jsonElement("meshes", std::size_t(mesh));
    const json& spec = (*section("meshes"))[std::size_t(mesh)];
    const json* list = JsonReader<json>::find(spec, "primitives");
    if (!list || !list->is_array() || list->empty())
        return expected(jsonMember(at, "primitives"), "a non-empty array of primitives", list);
    std::vector<GltfPrimitive> out;
    for (std::size_t i = 0; i < list->size(); ++i) {
        const std::string p_at = jsonElement(jsonMember(at, "primitives"), i);
        const json& p = (*list)[i];
        if (!p.is_object()) return expected(p_at, "an object", &p);
        GltfPrimitive primitive;
        primitive.index = int(i);
        if (const json* mode = JsonReader<json>::find(p, "mode")) {
            if (!mode->is_number_integer())
                return expected(jsonMember(p_at, "mode"), "4 (triangles), 5 (triangle strip) or 6 (triangle fan)", mode);
            const std::int64_t value = mode->get<std::int64_t>();
            if (value < 4 || value > 6)
                return problem(jsonMember(p_at, "mode"),
                               "expected 4 (triangles), 5 (triangle strip) or 6 (triangle fan), got " +
                                   std::to_string(value) + " (" + modeName(value) + "): synvis draws surfaces only");
            primitive.mode = int(value);
        }
        if (const json* material = JsonReader<json>::find(p, "material")) {
            auto found = element("materials", *material, jsonMember(p_at, "material"));
            SYNVIS_TRY(found);
            primitive.material = int(material->get<std::int64_t>());
        }
        const std::string attributes_at = jsonMember(p_at, "attributes");
        const json* attributes = JsonReader<json>::find(p, "attributes");
        if (!attributes || !attributes->is_object())
            return expected(attributes_at, "an object of attributes with \"POSITION\"", attributes);
        const json* position = JsonReader<json>::find(*attributes, "POSITION");
        const std::string position_at = jsonMember(attributes_at, "POSITION");
        if (!position) return expected(position_at, "an accessor index (every primitive needs positions)", nullptr);
        auto position_accessor = accessor(*position, position_at);
        SYNVIS_TRY(position_accessor);
        primitive.position = *position_accessor;
        if (primitive.position.components != 3 || primitive.position.component_type != kFloat)
            return problem(position_at, "expected a VEC3 of 5126 (FLOAT), " + describeAccessor(primitive.position));
        const std::uint64_t vertices = primitive.position.count;
        for (auto it = attributes->begin(); it != attributes->end(); ++it) {
            const std::string& key = it.key();
            const std::string key_at = jsonMember(attributes_at, key);
            if (key == "NORMAL") {
                auto normal = accessor(it.value(), key_at);
                SYNVIS_TRY(normal);
                if (normal->components != 3 || normal->component_type != kFloat)
                    return problem(key_at, "expected a VEC3 of 5126 (FLOAT), " + describeAccessor(*normal));
                if (normal->count != vertices)
                    return problem(key_at, std::to_string(normal->count) + " normals for " + std::to_string(vertices) +
                                               " positions: expected one per position");
                primitive.normal = *normal;
            } else if (key.rfind("TEXCOORD_", 0) == 0) {
                const std::string digits = key.substr(9);
                if (digits.empty() || digits.size() > 4 || !std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c) != 0; })) continue;
                auto uv = accessor(it.value(), key_at);
                SYNVIS_TRY(uv);
                const bool fits = uv->components == 2 &&
                                  (uv->component_type == kFloat ||
                                   (uv->normalized && (uv->component_type == kUnsignedByte ||
                                                       uv->component_type == kUnsignedShort)));
                if (!fits)
                    return problem(key_at, "expected a VEC2 of 5126 (FLOAT), or of normalized 5121 (UNSIGNED_BYTE) or "
                                           "5123 (UNSIGNED_SHORT), " + describeAccessor(*uv));
                if (uv->count != vertices)
                    return problem(key_at, std::to_string(uv->count) + " texture coordinates for " +
                                               std::to_string(vertices) + " positions: expected one per position");
                primitive.texcoords[std::stoi(digits)] = *uv;
            }
            // Other attributes (tangents, colours, joints, weights, custom ones) are not drawn.
        }
        std::uint64_t corners = vertices;
        if (const json* indices = JsonReader<json>::find(p, "indices")) {
            const std::string indices_at = jsonMember(p_at, "indices");
            auto index_accessor = accessor(*indices, indices_at);
            SYNVIS_TRY(index_accessor);
            const int type = index_accessor->component_type;
            if (index_accessor->components != 1 || index_accessor->normalized ||
                (type != kUnsignedByte && type != kUnsignedShort && type != kUnsignedInt))
                return problem(indices_at, "expected a SCALAR of 5121 (UNSIGNED_BYTE), 5123 (UNSIGNED_SHORT) or 5125 "
                                           "(UNSIGNED_INT), " + describeAccessor(*index_accessor));
            primitive.indices = *index_accessor;
            corners = index_accessor->count;
        }
        if (primitive.mode == 4) {
            if (corners % 3 != 0)
                return problem(p_at, std::to_string(corners) + (primitive.indices ? " indices" : " vertices") +
                                         " for triangles: expected a multiple of 3");
            primitive.triangles = corners / 3;
        } else {
            primitive.triangles = corners >= 3 ? corners - 2 : 0;
        }
        out.push_back(std::move(primitive));
    }
    return &primitives_.emplace(mesh, std::move(out)).first->second;
}

Result<MeshData> GltfFile::buildMesh(int mesh, const std::vector<GltfPrimitive>& parts, int uv_set, bool uvs_required) {
    const std::string at = jsonElement("meshes", std::size_t(mesh));
    MeshData out;
    const std::string name = meshName(mesh);
    out.name = name.empty() ? at : name;
    for (const GltfPrimitive& primitive : parts) {
        const std::string p_at = jsonElement(jsonMember(at, "primitives"), std::size_t(primitive.index));
        const std::size_t first_vertex = out.positions.size(), first_index = out.indices.size();
        const std::uint64_t count = primitive.position.count;

        auto positions = bufferBytes(primitive.position.buffer);
        SYNVIS_TRY(positions);
        for (std::uint64_t v = 0; v < count; ++v) {
            const std::uint8_t* p = *positions + primitive.position.offset + v * primitive.position.stride;
            const glm::vec3 position(readFloat(p), readFloat(p + 4), readFloat(p + 8));
            if (!finite3(position))
                return problem(jsonMember(jsonMember(p_at, "attributes"), "POSITION"),
                               "position " + std::to_string(v) + " is not finite");
            out.positions.push_back(position);
        }

        std::vector<std::uint32_t> corners;
        if (primitive.indices) {
            const GltfAccessor& a = *primitive.indices;
            auto bytes = bufferBytes(a.buffer);
            SYNVIS_TRY(bytes);
            corners.reserve(std::size_t(a.count));
            for (std::uint64_t i = 0; i < a.count; ++i) {
                const std::uint8_t* p = *bytes + a.offset + i * a.stride;
                const std::uint32_t index = a.component_type == kUnsignedByte    ? std::uint32_t(p[0])
                                            : a.component_type == kUnsignedShort ? std::uint32_t(p[0] | (p[1] << 8))
                                                                                 : read32(p);
                if (index >= count)
                    return problem(jsonMember(p_at, "indices"),
                                   "index " + std::to_string(index) + " (element " + std::to_string(i) + " of accessors[" +
                                       std::to_string(a.index) + "]) is past the primitive's " + std::to_string(count) +
                                       " vertices");
                corners.push_back(index);
            }
        } else {
            for (std::uint64_t v = 0; v < count; ++v) corners.push_back(std::uint32_t(v));
        }
        const auto base = std::uint32_t(first_vertex);
        auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            out.indices.insert(out.indices.end(), {base + a, base + b, base + c});
        };
        if (primitive.mode == 4) {
            for (std::size_t i = 0; i + 2 < corners.size(); i += 3) triangle(corners[i], corners[i + 1], corners[i + 2]);
        } else if (primitive.mode == 5) {
            // glTF's strip: triangle i is (v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]), every one wound alike.
            for (std::size_t i = 0; i + 2 < corners.size(); ++i)
                triangle(corners[i], corners[i + 1 + i % 2], corners[i + 2 - i % 2]);
        } else {
            // glTF's fan: triangle i is (v[i + 1], v[i + 2], v[0]).
            for (std::size_t i = 0; i + 2 < corners.size(); ++i) triangle(corners[i + 1], corners[i + 2], corners[0]);
        }

        if (primitive.normal) {
            auto bytes = bufferBytes(primitive.normal->buffer);
            SYNVIS_TRY(bytes);
            for (std::uint64_t v = 0; v < count; ++v) {
                const std::uint8_t* p = *bytes + primitive.normal->offset + v * primitive.normal->stride;
                const glm::vec3 normal(readFloat(p), readFloat(p + 4), readFloat(p + 8));
                if (!finite3(normal))
                    return problem(jsonMember(jsonMember(p_at, "attributes"), "NORMAL"),
                                   "normal " + std::to_string(v) + " is not finite");
                const float length = glm::length(normal);
                out.normals.push_back(length > 0.0f && std::isfinite(length) ? normal / length : glm::vec3(0, 0, 1));
            }
        } else {
            smoothNormals(out.positions, out.indices, first_vertex, first_index, out.normals);
        }

        if (uv_set >= 0) {
            const auto found = primitive.texcoords.find(uv_set);
            if (found == primitive.texcoords.end()) {
                if (uvs_required)
                    return problem(jsonMember(p_at, "attributes"),
                                   "expected TEXCOORD_" + std::to_string(uv_set) +
                                       ": the primitive's material has a texture on that set");
                out.uvs.resize(out.positions.size(), glm::vec2(0.0f));
            } else {
                const GltfAccessor& a = found->second;
                auto bytes = bufferBytes(a.buffer);
                SYNVIS_TRY(bytes);
                out.uvs.resize(first_vertex, glm::vec2(0.0f));  // earlier primitives without the set
                for (std::uint64_t v = 0; v < count; ++v) {
                    const std::uint8_t* p = *bytes + a.offset + v * a.stride;
                    glm::vec2 uv;
                    if (a.component_type == kFloat) uv = {readFloat(p), readFloat(p + 4)};
                    else if (a.component_type == kUnsignedByte) uv = {p[0] / 255.0f, p[1] / 255.0f};
                    else uv = {float(p[0] | (p[1] << 8)) / 65535.0f, float(p[2] | (p[3] << 8)) / 65535.0f};
                    if (!std::isfinite(uv.x) || !std::isfinite(uv.y))
                        return problem(jsonMember(jsonMember(p_at, "attributes"), "TEXCOORD_" + std::to_string(uv_set)),
                                       "texture coordinate " + std::to_string(v) + " is not finite");
                    // glTF's v = 0 is the image's top row; synvis's (OpenGL's) is the bottom row.
                    out.uvs.push_back({uv.x, 1.0f - uv.y});
                }
            }
        }
    }
    if (out.indices.empty()) return problem(at, "the mesh has no triangles");
    return out;
}

Result<std::vector<GltfMeshNode>> GltfFile::meshNodes() {
    const json* scenes = section("scenes");
    const json* scene_index = JsonReader<json>::find(root_, "scene");
    const json* scene = nullptr;
    std::string scene_at;
    if (scene_index) {
        auto found = element("scenes", *scene_index, "scene");
        SYNVIS_TRY(found);
        scene = *found;
        scene_at = jsonElement("scenes", std::size_t(scene_index->get<std::int64_t>()));
    } else if (scenes && !scenes->empty()) {
        scene = &(*scenes)[0];
        scene_at = "scenes[0]";
    } else {
        return problem("scenes", "expected a scene to import (the file has no \"scenes\")");
    }
    const json* nodes = section("nodes");
    const std::size_t node_count = nodes ? nodes->size() : 0;
    // Per node: its parent (-2 not reached, -1 a root), its path component, its world transform.
    std::vector<int> parent(node_count, -2);
    std::vector<std::string> component(node_count);
    std::vector<glm::dmat4> world(node_count, glm::dmat4(1.0));

    // The component of each node in `list` (the scene's roots or one node's children): its name
    // where no other node in the list has it, else "node<index>".
    auto nameSiblings = [&](const std::vector<int>& list) {
        std::map<std::string, int> uses;
        for (int n : list) {
            const json* name = JsonReader<json>::find((*nodes)[std::size_t(n)], "name");
            if (name && name->is_string() && !name->get<std::string>().empty()) ++uses[name->get<std::string>()];
        }
        for (int n : list) {
            const json* name = JsonReader<json>::find((*nodes)[std::size_t(n)], "name");
            const bool usable = name && name->is_string() && !name->get<std::string>().empty() &&
                                uses[name->get<std::string>()] == 1;
            component[std::size_t(n)] = usable ? name->get<std::string>() : "node" + std::to_string(n);
        }
    };
    // A list of node indices (a scene's "nodes", a node's "children"), each reached for the first time.
    auto readList = [&](const json& owner, const std::string& owner_at, const char* key, int parent_index,
                        std::vector<int>& list) -> Status {
        const json* value = JsonReader<json>::find(owner, key);
        if (!value) return {};
        const std::string list_at = jsonMember(owner_at, key);
        if (!value->is_array()) return expected(list_at, "an array of indices into \"nodes\"", value);
        for (std::size_t i = 0; i < value->size(); ++i) {
            auto found = element("nodes", (*value)[i], jsonElement(list_at, i));
            SYNVIS_TRY(found);
            const int n = int((*value)[i].get<std::int64_t>());
            if (parent[std::size_t(n)] != -2)
                return problem(jsonElement(list_at, i), "nodes[" + std::to_string(n) +
                                                            "] is reached twice from the scene (the nodes must form a "
                                                            "tree: each has at most one parent)");
            parent[std::size_t(n)] = parent_index;
            list.push_back(n);
        }
        return {};
    };

    std::vector<int> roots;
    SYNVIS_TRY(readList(*scene, scene_at, "nodes", -1, roots));
    nameSiblings(roots);
    std::vector<int> stack(roots.rbegin(), roots.rend());
    std::vector<int> order;  // depth first, in file order
    while (!stack.empty()) {
        const int n = stack.back();
        stack.pop_back();
        order.push_back(n);
        const std::string n_at = jsonElement("nodes", std::size_t(n));
        const json& node = (*nodes)[std::size_t(n)];
        glm::dmat4 local(1.0);
        const json* matrix = JsonReader<json>::find(node, "matrix");
        const bool trs = JsonReader<json>::find(node, "translation") || JsonReader<json>::find(node, "rotation") ||
                         JsonReader<json>::find(node, "scale");
        if (matrix && trs)
            return problem(n_at, "a node has either \"matrix\" or \"translation\"/\"rotation\"/\"scale\", not both");
        auto numbers = [&](const json* value, const char* key, std::size_t n_numbers,
                           const char* what) -> Result<std::vector<double>> {
            const std::string key_at = jsonMember(n_at, key);
            if (!value->is_array() || value->size() != n_numbers) return expected(key_at, what, value);
            std::vector<double> out;
            for (std::size_t i = 0; i < n_numbers; ++i) {
                const json& item = (*value)[i];
                if (!item.is_number() || !finiteAsFloat(item.get<double>()))
                    return expected(jsonElement(key_at, i), what, &item);
                out.push_back(item.get<double>());
            }
            return out;
        };
        if (matrix) {
            auto m = numbers(matrix, "matrix", 16, "16 finite numbers (column-major)");
            SYNVIS_TRY(m);
            for (int column = 0; column < 4; ++column)
                for (int row = 0; row < 4; ++row) local[column][row] = (*m)[std::size_t(column * 4 + row)];
        } else {
            glm::dmat4 t(1.0), r(1.0), s(1.0);
            if (const json* value = JsonReader<json>::find(node, "translation")) {
                auto v = numbers(value, "translation", 3, "[x, y, z] of finite numbers");
                SYNVIS_TRY(v);
                t[3] = glm::dvec4((*v)[0], (*v)[1], (*v)[2], 1.0);
            }
            if (const json* value = JsonReader<json>::find(node, "rotation")) {
                auto q = numbers(value, "rotation", 4, "a quaternion [x, y, z, w] of finite numbers, not all 0");
                SYNVIS_TRY(q);
                const double length = std::sqrt((*q)[0] * (*q)[0] + (*q)[1] * (*q)[1] + (*q)[2] * (*q)[2] + (*q)[3] * (*q)[3]);
                if (!(length > 0.0) || !std::isfinite(length))
                    return expected(jsonMember(n_at, "rotation"), "a quaternion [x, y, z, w] of finite numbers, not all 0",
                                    value);
                r = rotationMatrix((*q)[0] / length, (*q)[1] / length, (*q)[2] / length, (*q)[3] / length);
            }
            if (const json* value = JsonReader<json>::find(node, "scale")) {
                auto v = numbers(value, "scale", 3, "[sx, sy, sz] of finite numbers");
                SYNVIS_TRY(v);
                s[0][0] = (*v)[0];
                s[1][1] = (*v)[1];
                s[2][2] = (*v)[2];
            }
            local = t * r * s;
        }
        const int up = parent[std::size_t(n)];
        world[std::size_t(n)] = up < 0 ? local : world[std::size_t(up)] * local;
        std::vector<int> children;
        SYNVIS_TRY(readList(node, n_at, "children", n, children));
        nameSiblings(children);
        stack.insert(stack.end(), children.rbegin(), children.rend());
    }

    std::vector<GltfMeshNode> out;
    std::map<std::string, int> name_uses;
    std::uint64_t path_bytes = 0;
    for (const int n : order) {
        const json& node = (*nodes)[std::size_t(n)];
        const json* mesh = JsonReader<json>::find(node, "mesh");
        if (!mesh) continue;
        const std::string n_at = jsonElement("nodes", std::size_t(n));
        auto found = element("meshes", *mesh, jsonMember(n_at, "mesh"));
        SYNVIS_TRY(found);
        GltfMeshNode entry;
        entry.node = n;
        entry.mesh = int(mesh->get<std::int64_t>());
        entry.world = world[std::size_t(n)];
        // The path's length first, within the bound, then the path itself, built from the root down.
        std::size_t length = 0;
        for (int at = n; at >= 0; at = parent[std::size_t(at)]) {
            length += component[std::size_t(at)].size() + 1;
            if (path_bytes + length > kMaxNodePathBytes)
                return problem(n_at, "the scene's node paths reach more than " + std::to_string(kMaxNodePathBytes) +
                                         " characters (nodes nest too deep under too many meshes)");
        }
        path_bytes += length;
        entry.path.assign(length - 1, '/');
        std::size_t end = length - 1;
        for (int at = n; at >= 0; at = parent[std::size_t(at)]) {
            const std::string& part = component[std::size_t(at)];
            end -= part.size();
            entry.path.replace(end, part.size(), part);
            if (end > 0) --end;  // the '/' before it stays
        }
        const json* name = JsonReader<json>::find(node, "name");
        if (name && name->is_string() && !name->get<std::string>().empty()) {
            entry.name = name->get<std::string>();
            ++name_uses[entry.name];
        }
        out.push_back(std::move(entry));
    }
    for (GltfMeshNode& entry : out)
        if (entry.name.empty() || name_uses[entry.name] > 1) entry.name = entry.path;
    return out;
}

Result<GltfMaterial> GltfFile::material(int index) {
    GltfMaterial out;
    if (index < 0) {
        out.name = "default";
        return out;
    }
    const std::string at = jsonElement("materials", std::size_t(index));
    const json& spec = (*section("materials"))[std::size_t(index)];
    const json* name = JsonReader<json>::find(spec, "name");
    out.name = name && name->is_string() && !name->get<std::string>().empty() ? name->get<std::string>() : at;
    if (const json* pbr = JsonReader<json>::find(spec, "pbrMetallicRoughness")) {
        const std::string pbr_at = jsonMember(at, "pbrMetallicRoughness");
        if (!pbr->is_object()) return expected(pbr_at, "an object", pbr);
        if (const json* factor = JsonReader<json>::find(*pbr, "baseColorFactor")) {
            const std::string factor_at = jsonMember(pbr_at, "baseColorFactor");
            const char* what = "[r, g, b, a] with each in [0, 1]";
            if (!factor->is_array() || factor->size() != 4) return expected(factor_at, what, factor);
            for (std::size_t i = 0; i < 4; ++i) {
                const json& item = (*factor)[i];
                if (!item.is_number() || !(item.get<double>() >= 0.0 && item.get<double>() <= 1.0))
                    return expected(jsonElement(factor_at, i), what, &item);
                out.base_color[int(i)] = float(item.get<double>());
            }
        }
        if (const json* texture = JsonReader<json>::find(*pbr, "baseColorTexture")) {
            const std::string texture_at = jsonMember(pbr_at, "baseColorTexture");
            if (!texture->is_object()) return expected(texture_at, "an object with \"index\"", texture);
            const json* texture_index = JsonReader<json>::find(*texture, "index");
            if (!texture_index) return expected(jsonMember(texture_at, "index"), "an index into \"textures\"", nullptr);
            auto texture_spec = element("textures", *texture_index, jsonMember(texture_at, "index"));
            SYNVIS_TRY(texture_spec);
            auto set = readCount(*texture, texture_at, "texCoord", 0, 9999, 0);
            SYNVIS_TRY(set);
            out.tex_coord = int(*set);
            const std::string t_at = jsonElement("textures", std::size_t(texture_index->get<std::int64_t>()));
            const json* source = JsonReader<json>::find(**texture_spec, "source");
            if (!source)
                return expected(jsonMember(t_at, "source"),
                                "an index into \"images\" (synvis reads no texture extensions)", nullptr);
            auto image_spec = element("images", *source, jsonMember(t_at, "source"));
            SYNVIS_TRY(image_spec);
            out.image = int(source->get<std::int64_t>());
        }
    }
    if (const json* mode = JsonReader<json>::find(spec, "alphaMode")) {
        const char* what = "\"OPAQUE\", \"MASK\" or \"BLEND\"";
        if (!mode->is_string()) return expected(jsonMember(at, "alphaMode"), what, mode);
        const std::string& text = mode->get_ref<const std::string&>();
        if (text == "OPAQUE") out.alpha_mode = GltfMaterial::AlphaMode::Opaque;
        else if (text == "MASK") out.alpha_mode = GltfMaterial::AlphaMode::Mask;
        else if (text == "BLEND") out.alpha_mode = GltfMaterial::AlphaMode::Blend;
        else return expected(jsonMember(at, "alphaMode"), what, mode);
    }
    if (const json* cutoff = JsonReader<json>::find(spec, "alphaCutoff")) {
        const char* what = "a finite number >= 0";
        if (!cutoff->is_number() || !finiteAsFloat(cutoff->get<double>()) || cutoff->get<double>() < 0.0)
            return expected(jsonMember(at, "alphaCutoff"), what, cutoff);
        out.alpha_cutoff = float(cutoff->get<double>());
    }
    return out;
}

Result<Image> GltfFile::image(int index) {
    const std::string at = jsonElement("images", std::size_t(index));
    const json& spec = (*section("images"))[std::size_t(index)];
    const json* uri = JsonReader<json>::find(spec, "uri");
    const json* view_index = JsonReader<json>::find(spec, "bufferView");
    if (uri && view_index) return problem(at, "an image has either \"uri\" or \"bufferView\", not both");
    const std::string name = path_ + ": " + at;
    if (uri) {
        const std::string uri_at = jsonMember(at, "uri");
        if (!uri->is_string()) return expected(uri_at, "a URI", uri);
        const std::string& text = uri->get_ref<const std::string&>();
        if (!isDataUri(text)) {
            auto file = resolveUri(text, uri_at);
            SYNVIS_TRY(file);
            Result<Image> image = loadImageRgba8(*file, limits_);
            if (!image) return problem(uri_at, "expected a loadable image: " + image.error().message);
            return image;
        }
        Result<DataUri> header = parseDataUri(text);
        if (!header) return problem(uri_at, "expected a base64 data: URI, got " + header.error().message);
        const std::uint64_t limit = std::min<std::uint64_t>(kMaxDataUriBytes, limits_.max_texture_file_bytes);
        if (header->decoded_bytes > limit)
            return problem(uri_at, "a data: URI of " + std::to_string(header->decoded_bytes) +
                                       " bytes decoded, over the limit of " + std::to_string(limit) +
                                       " bytes for an embedded image");
        Result<std::string> bytes = decodeDataUri(text, *header);
        if (!bytes) return problem(uri_at, "expected a base64 data: URI, got " + bytes.error().message);
        Result<Image> image = decodeImageRgba8(*bytes, name, limits_);
        if (!image) return problem(uri_at, "expected a loadable image: " + image.error().message);
        return image;
    }
    if (!view_index) return problem(at, "expected a \"uri\" or a \"bufferView\"");
    const std::string view_path = jsonMember(at, "bufferView");
    auto view_spec = element("bufferViews", *view_index, view_path);
    SYNVIS_TRY(view_spec);
    const json& view = **view_spec;
    const std::string view_at = jsonElement("bufferViews", std::size_t(view_index->get<std::int64_t>()));
    const json* buffer_index = JsonReader<json>::find(view, "buffer");
    if (!buffer_index) return expected(jsonMember(view_at, "buffer"), "an index into \"buffers\"", nullptr);
    auto buffer_spec = element("buffers", *buffer_index, jsonMember(view_at, "buffer"));
    SYNVIS_TRY(buffer_spec);
    const int buffer = int(buffer_index->get<std::int64_t>());
    auto length = readCount(view, view_at, "byteLength", 1, limits_.max_texture_file_bytes, std::nullopt);
    SYNVIS_TRY(length);
    auto offset = readCount(view, view_at, "byteOffset", 0, kMaxJsonInteger, 0);
    SYNVIS_TRY(offset);
    SYNVIS_TRY(checkBuffer(buffer));
    const std::uint64_t buffer_length = buffers_[std::size_t(buffer)].byte_length;
    if (*offset + *length > buffer_length)
        return problem(view_at, "bytes " + std::to_string(*offset) + " to " + std::to_string(*offset + *length) +
                                    " reach past the end of buffers[" + std::to_string(buffer) + "] (" +
                                    std::to_string(buffer_length) + " bytes)");
    auto bytes = bufferBytes(buffer);
    SYNVIS_TRY(bytes);
    const std::string file(reinterpret_cast<const char*>(*bytes + *offset), std::size_t(*length));
    Result<Image> image = decodeImageRgba8(file, name, limits_);
    if (!image) return problem(view_path, "expected a loadable image: " + image.error().message);
    return image;
}

}  // namespace synvis
