// Checks on an image file's bytes for inputs that Debian's stb_image (2.27) mishandles, made before
// stb sees them; each was found by fuzz/fuzz_image.cpp and has a regression input in fuzz/corpus/image.
#pragma once
#include <string>


namespace synvis {

// Empty when stb may decode `file` safely; otherwise why not ("a JPEG Huffman table of 300 codes").
std::string whyStbCannotDecode(const std::string& file);

}  // namespace synvis
