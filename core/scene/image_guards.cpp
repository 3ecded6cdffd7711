#include "core/scene/image_guards.hpp"

#include <cstddef>
#include <cstdint>

namespace synvis {
namespace {

// A JPEG Huffman table (DHT) lists 16 code counts; stb 2.27 writes every code into a 257-entry
// array without checking that the counts add up to at most 256 (fixed upstream in 2.28), so a
// 600-byte file writes past it, in stbi_info as well as in the decoder. The walk follows the marker
// segments as stb does and looks at every DHT, also those between the scans of a progressive JPEG.
std::string checkJpegHuffmanTables(const std::string& file) {
    const std::size_t size = file.size();
    // stb reads zeros past the end of its buffer, and so does this walk.
    const auto byte = [&](std::size_t i) { return i < size ? std::uint8_t(file[i]) : std::uint8_t(0); };
    std::size_t at = 2;  // after SOI
    while (at + 1 < size) {
        if (byte(at) != 0xFF) {  // entropy-coded data of a scan: on to the next real marker
            ++at;
            continue;
        }
        const std::uint8_t marker = byte(at + 1);
        if (marker == 0xFF) {  // fill byte
            ++at;
            continue;
        }
        if (marker == 0x00 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) {  // stuffing, TEM, RSTn, SOI
            at += 2;
            continue;
        }
        if (marker == 0xD9) return {};  // EOI
        if (at + 3 >= size) return {};
        const std::size_t length = (std::size_t(byte(at + 2)) << 8) | byte(at + 3);
        const std::size_t segment = at + 4;
        if (marker == 0xC4) {
            // As stb reads it: tables back to back until the segment's length is used up, even past the
            // end of the file.
            long remaining = long(length) - 2;
            std::size_t table = segment;
            while (remaining > 0 && table < size) {
                std::size_t codes = 0;
                for (std::size_t i = 1; i <= 16; ++i) codes += byte(table + i);
                if (codes > 256)
                    return "a JPEG Huffman table of " + std::to_string(codes) + " codes (at most 256 are possible)";
                table += 17 + codes;
                remaining -= long(17 + codes);
            }
        }
        at = segment + (length >= 2 ? length - 2 : 0);
    }
    return {};
}

// A binary PGM/PPM header (P5, P6) read as stb reads it. stb 2.27 converts a 16-bit PNM (maxval
// over 255) to RGBA with its 8-bit converter, then reads twice the bytes it made (a heap overflow),
// and its header numbers overflow an int past 9 digits: both are refused here.
std::string checkPnmHeader(const std::string& file) {
    const std::size_t size = file.size();
    std::size_t at = 2;
    const auto eof = [&] { return at >= size; };
    const auto next = [&] { return at < size ? file[at++] : char(0); };
    const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; };
    char c = next();
    const auto skipSpace = [&] {
        for (;;) {
            while (!eof() && space(c)) c = next();
            if (eof() || c != '#') break;
            while (!eof() && c != '\n' && c != '\r') c = next();
        }
    };
    const auto integer = [&](long& value) {
        int digits = 0;
        value = 0;
        while (!eof() && c >= '0' && c <= '9') {
            if (++digits > 9) return false;
            value = value * 10 + (c - '0');
            c = next();
        }
        return true;
    };
    long width = 0, height = 0, max_value = 0;
    skipSpace();
    if (!integer(width)) return "a PNM width of more than 9 digits";
    skipSpace();
    if (!integer(height)) return "a PNM height of more than 9 digits";
    skipSpace();
    if (!integer(max_value)) return "a PNM maximum value of more than 9 digits";
    if (max_value > 255) return "a 16-bit PNM image (maximum value " + std::to_string(max_value) + "); use 8 bits";
    return {};
}

}  // namespace

std::string whyStbCannotDecode(const std::string& file) {
    if (file.size() >= 3 && std::uint8_t(file[0]) == 0xFF && std::uint8_t(file[1]) == 0xD8)
        return checkJpegHuffmanTables(file);
    if (file.size() >= 2 && file[0] == 'P' && (file[1] == '5' || file[1] == '6')) return checkPnmHeader(file);
    return {};
}

}  // namespace synvis
