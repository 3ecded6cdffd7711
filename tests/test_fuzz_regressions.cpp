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

TEST_CASE("images other than PNG are refused before the image library sees them") {
    // Each a way stb 2.27 wrote or read past a buffer, or accepted nonsense, found by fuzz_image: a
    // JPEG Huffman table of more than 256 codes (three variants, one after fill bytes before SOI),
    // a JPEG whose Huffman decode indexes past its table, a 16-bit PNM, a PNM of 0 x 0.
    for (const char* name : {"regression-jpeg-huffman-overflow.jpg", "regression-jpeg-huffman-past-end.jpg",
                             "regression-jpeg-fill-before-soi.jpg", "regression-jpeg-huffman-decode.jpg",
                             "regression-pnm-16bit-overflow.pgm", "regression-pnm-zero-size.ppm"}) {
        INFO(name);
        const auto image = loadImageRgba8((kCorpus / "image" / name).string());
        REQUIRE_FALSE(image.ok());
        CHECK(image.error().kind == ErrorKind::BadInput);
        CHECK(contains(image.error().message, name));
        CHECK(contains(image.error().message, "not a PNG file: textures must be PNG"));
    }
    const auto wide = decodeImageRgba8("P6\n1234567890 1\n255\n", "wide.ppm");
    REQUIRE_FALSE(wide.ok());
    CHECK(contains(wide.error().message, "not a PNG file"));
}

TEST_CASE("a PNG chunk that claims more bytes than the file has is refused before stb allocates them") {
    const char* name = "regression-png-chunk-past-end.png";
    const auto image = loadImageRgba8((kCorpus / "image" / name).string());
    REQUIRE_FALSE(image.ok());
    CHECK(image.error().kind == ErrorKind::BadInput);
    CHECK(contains(image.error().message, name));
    CHECK(contains(image.error().message, "past the end of the file"));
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
    CHECK(inputs >= 15);
}

TEST_SUITE_END();
