// What the fuzz targets (fuzz/) found, replayed on every build, with any compiler: each regression
// input in fuzz/corpus is refused with a clear BadInput naming what is wrong, and every seed and
// regression input in the corpus either loads or is refused as BadInput (never a crash or another
// kind of error), as the fuzz targets demand.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <synvis/scene_file.hpp>

#include "core/scene/image_io.hpp"
#include "core/scene/obj_loader.hpp"

namespace fs = std::filesystem;
using namespace synvis;

namespace {

const fs::path kCorpus = fs::path(SYNVIS_SOURCE_DIR) / "fuzz" / "corpus";

std::string bytesOf(const fs::path& path) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << file.rdbuf();
    return bytes.str();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_SUITE_BEGIN("fuzz-regressions");

TEST_CASE("a PNM header of 0 x 0 is refused, not taken for an empty texture") {
    const auto image = loadImageRgba8((kCorpus / "image" / "regression-pnm-zero-size.ppm").string());
    REQUIRE_FALSE(image.ok());
    CHECK(image.error().kind == ErrorKind::BadInput);
    CHECK(contains(image.error().message, "regression-pnm-zero-size.ppm"));
    CHECK(contains(image.error().message, "is 0x0; expected at least 1x1"));
}

TEST_CASE("a JPEG Huffman table of more than 256 codes is refused before stb writes past its table") {
    for (const char* name : {"regression-jpeg-huffman-overflow.jpg", "regression-jpeg-huffman-past-end.jpg"}) {
        INFO(name);
        const auto image = loadImageRgba8((kCorpus / "image" / name).string());
        REQUIRE_FALSE(image.ok());
        CHECK(image.error().kind == ErrorKind::BadInput);
        CHECK(contains(image.error().message, name));
        CHECK(contains(image.error().message, "a JPEG Huffman table of"));
        CHECK(contains(image.error().message, "at most 256"));
    }
}

TEST_CASE("a 16-bit PNM is refused before stb's 8-bit conversion reads past its buffer") {
    const auto image = loadImageRgba8((kCorpus / "image" / "regression-pnm-16bit-overflow.pgm").string());
    REQUIRE_FALSE(image.ok());
    CHECK(image.error().kind == ErrorKind::BadInput);
    CHECK(contains(image.error().message, "a 16-bit PNM image (maximum value 265)"));
    // Nine digits is a number stb reads; ten would overflow its int.
    const std::string ten_digits = "P6\n1234567890 1\n255\n";
    const auto wide = decodeImageRgba8(ten_digits, "wide.ppm");
    REQUIRE_FALSE(wide.ok());
    CHECK(contains(wide.error().message, "a PNM width of more than 9 digits"));
}

TEST_CASE("a PNG whose first IDAT chunk is empty is refused as corrupt, as stb says") {
    const auto image = loadImageRgba8((kCorpus / "image" / "regression-png-empty-idat.png").string());
    REQUIRE_FALSE(image.ok());
    CHECK(image.error().kind == ErrorKind::BadInput);
    CHECK(contains(image.error().message, "not a readable image"));
}

TEST_CASE("every input in the fuzz corpus loads or is refused as bad input") {
    int inputs = 0;
    for (const char* kind : {"scene", "obj", "image"}) {
        for (const fs::directory_entry& entry : fs::directory_iterator(kCorpus / kind)) {
            const std::string path = entry.path().string();
            INFO(path);
            ++inputs;
            Error error;
            bool loaded = false;
            if (std::string(kind) == "scene") {
                const auto scene = loadSceneFile(path);
                loaded = scene.ok();
                if (!loaded) error = scene.error();
            } else if (std::string(kind) == "obj") {
                const auto mesh = parseObjMesh(bytesOf(entry.path()), path);
                loaded = mesh.ok();
                if (!loaded) error = mesh.error();
            } else {
                const auto image = decodeImageRgba8(bytesOf(entry.path()), path);
                loaded = image.ok();
                if (!loaded) error = image.error();
            }
            if (!loaded) {
                CHECK(error.kind == ErrorKind::BadInput);
                CHECK(contains(error.message, path));
            }
            // The seeds themselves are good files: only the regression inputs may be refused.
            if (entry.path().filename().string().rfind("regression-", 0) != 0) CHECK_MESSAGE(loaded, error.message);
        }
    }
    CHECK(inputs >= 20);
}

TEST_SUITE_END();
