// PNG/JPEG/... textures in (stb_image) and PNG images out (stb_image_write).
#pragma once
#include <cstdint>
#include <string>

#include <synvis/scene.hpp>
#include <synvis/scene_file.hpp>
#include <synvis/status.hpp>

namespace synvis {

// Any format stb_image reads, converted to RGBA8, rows top-down as in the file. BadInput naming the
// path when the file is missing or not a readable image.
// Limits default to SceneLimits' and are checked before decoding (the header's size first).
Result<Image> loadImageRgba8(const std::string& path, const SceneLimits& limits = {});

// The same from a file's bytes already in memory (the fuzz target's way in); `path` names the
// image in messages and in Image::path. Only the limits on decoded size apply here.
Result<Image> decodeImageRgba8(const std::string& file_bytes, const std::string& path,
                               const SceneLimits& limits = {});

// width * height * 4 bytes, rows bottom-up as glReadPixels returns them, tightly packed (RGBA8 rows
// are 4-byte aligned, so GL's default GL_PACK_ALIGNMENT gives exactly that); the PNG comes out upright.
Status writePngRgba8(const std::string& path, int width, int height, const std::uint8_t* rgba_bottom_up_rows);

// As above, rows already top-down (an Image, or a CPU-made buffer).
Status writePngRgba8TopDown(const std::string& path, int width, int height,
                            const std::uint8_t* rgba_top_down_rows);

}  // namespace synvis
