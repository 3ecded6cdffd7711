#include "core/scene/image_guards.hpp"

#include <cstddef>
#include <cstdint>

namespace synvis {
namespace {

// stb 2.27 grows its buffer for a PNG's image data (IDAT) to the length a chunk claims before it
// reads the chunk, so a 300-byte file claiming a 1 GiB chunk allocates 2 GiB (found by CI's
// fuzz_image run). Every chunk must lie within the file: length, type, data and CRC.
std::string checkPngChunks(const std::string& file) {
    const std::size_t size = file.size();
    std::size_t at = 8;  // after the signature
    while (at + 8 <= size) {
        const std::uint64_t length = (std::uint64_t(std::uint8_t(file[at])) << 24) |
                                     (std::uint64_t(std::uint8_t(file[at + 1])) << 16) |
                                     (std::uint64_t(std::uint8_t(file[at + 2])) << 8) | std::uint8_t(file[at + 3]);
        if (at + 12 + length > size)
            return "a PNG chunk claims " + std::to_string(length) + " bytes, past the end of the file (" +
                   std::to_string(size) + " bytes)";
        if (file.compare(at + 4, 4, "IEND") == 0) return {};
        at += 12 + std::size_t(length);
    }
    return {};
}

}  // namespace

std::string whyStbCannotDecode(const std::string& file) {
    // PNG only: fuzzing found stb 2.27's JPEG decoder writing past its Huffman tables three ways in
    // as many minutes, and its PNM reader reading past its buffer; its PNG decoder ran clean once
    // chunks are checked to lie within the file.
    static const char kPngSignature[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
    if (file.size() < 8 || file.compare(0, 8, std::string(kPngSignature, 8)) != 0)
        return "not a PNG file: textures must be PNG (synvis refuses the image library's other formats, whose "
               "decoders fuzzing found unsafe)";
    return checkPngChunks(file);
}

}  // namespace synvis
