// The SynVision demo (examples/synvision_demo), run as a user would under an X server (Xvfb where
// there is no display): a few frames of the default scene, the window saved with --screenshot, and
// the picture checked against the layout of docs/guide/demo.md, the library's own false-colour image and the
// command line's counts for the same eye.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <synvis/default_scene.hpp>
#include <synvis/pass_image.hpp>
#include <synvis/session.hpp>
#include "core/scene/image_io.hpp"
#include "tests/support/gl_test_fixtures.hpp"

#ifdef SYNVIS_DEMO_PATH
#include "examples/synvision_demo/bitmap_font.hpp"
#endif

namespace {

namespace fs = std::filesystem;
using synvis::testing::CliRun;
using synvis::testing::runCli;
using synvis::testing::scratchDir;
using synvis::testing::shellQuoted;

#ifdef SYNVIS_DEMO_PATH

// The layout rule of docs/guide/demo.md ("The layout rule"), restated here rather than taken from the demo's
// source, so that a change to either shows. GL window coordinates: y = 0 the bottom row.
struct Box {
    int x, y, width, height;
};
struct DocumentedLayout {
    int strip_height;
    Box main_view;
    std::vector<Box> tiles;
};
DocumentedLayout documentedLayout(int W, int H) {
    const int pad = 8, w = (W - 7 * pad) / 6, t = w * (H - 26) / (W + w);
    DocumentedLayout layout{t + 26, {0, t + 26, W, H - (t + 26)}, {}};
    for (int i = 0; i < 6; ++i) layout.tiles.push_back({pad + i * (w + pad), pad, w, t});
    return layout;
}
constexpr int kFalseColourSlot = 3;
// The eye 5 m to the side: the figure about half behind the wall, so hidden is not 0.
constexpr float kEyeX = 5.0f;

// The screenshot, rows top-down as in the file; at() takes GL coordinates.
struct Picture {
    synvis::Image image;
    const std::uint8_t* at(int x, int y) const {
        return &image.rgba[(std::size_t(image.height - 1 - y) * std::size_t(image.width) + std::size_t(x)) * 4];
    }
    bool is(int x, int y, std::array<std::uint8_t, 3> rgb) const {
        const std::uint8_t* p = at(x, y);
        return p[0] == rgb[0] && p[1] == rgb[1] && p[2] == rgb[2];
    }
};

// Where the demo can open a window: the display it has, else a fresh Xvfb; empty `why` when it can.
std::string xServerPrefix(std::string& why) {
    const char* display = std::getenv("DISPLAY");
    if (display != nullptr && *display != '\0') return "";
    if (std::system("command -v xvfb-run >/dev/null 2>&1") == 0) return "xvfb-run -a -s '-screen 0 1280x1024x24' ";
    why = "the demo needs an X server: DISPLAY is not set and xvfb-run is not installed (Debian: xvfb)";
    return "";
}

CliRun runDemo(const std::string& prefix, const std::string& args) {
    return synvis::testing::runProgram(SYNVIS_DEMO_PATH, args, prefix);
}

// Reads one line of overlay text back with the demo's font: scale 2, cells 12 x 18 px, line k's top
// 10 + 18 k rows below the window's top, 10 px from the left; text pixels pure white. '#' marks a
// cell that is no glyph of the font.
std::string readOverlayLine(const Picture& picture, int k) {
    const int scale = 2, top = 10 + 18 * k, left = 10;
    std::string text;
    for (int cell = 0; left + (cell + 1) * 12 <= picture.image.width; ++cell) {
        std::uint8_t rows[synvis_demo::kGlyphHeight] = {};
        for (int r = 0; r < synvis_demo::kGlyphHeight; ++r)
            for (int c = 0; c < synvis_demo::kGlyphWidth; ++c) {
                const int x = left + cell * 12 + c * scale, y_top_down = top + r * scale;
                const std::uint8_t* p =
                    &picture.image.rgba[(std::size_t(y_top_down) * std::size_t(picture.image.width) + std::size_t(x)) * 4];
                if (p[0] == 255 && p[1] == 255 && p[2] == 255) rows[r] |= std::uint8_t(0x10 >> c);
            }
        char found = '#';
        for (char ch = synvis_demo::kFirstGlyph; ch <= synvis_demo::kLastGlyph && found == '#'; ++ch) {
            bool same = true;
            for (int r = 0; r < synvis_demo::kGlyphHeight && same; ++r) same = synvis_demo::glyphRow(ch, r) == rows[r];
            if (same) found = ch;
        }
        text += found;
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
}

// The library's own full-size false-colour picture of the same eye, through QueryOptions::pass_images.
synvis::PassImage libraryFalseColour(const std::string& context, const std::string& backend, int width, int height,
                                     synvis::TargetResult& counted) {
    synvis::SessionOptions options;
    options.context = context;
    options.backend = backend;
    auto session = synvis::Session::create(options);
    REQUIRE_MESSAGE(session.ok(), (session.ok() ? "" : session.error().message));
    const synvis::Scene scene = synvis::defaultScene(kEyeX);
    REQUIRE((*session)->setScene(scene).ok());
    synvis::Observer observer = scene.observers.at(0);
    observer.width = width;
    observer.height = height;
    synvis::PassImage picture;
    synvis::QueryOptions query;
    query.pass_images = [&](const synvis::PassImage& image) {
        if (image.what == "false-color") picture = image;
    };
    auto result = (*session)->evaluate(observer, synvis::Algorithm::FalseColor, query);
    REQUIRE_MESSAGE(result.ok(), (result.ok() ? "" : result.error().message));
    REQUIRE(result->targets.size() == 1);
    counted = result->targets[0];
    REQUIRE(picture.width == width);
    REQUIRE(picture.height == height);
    return picture;
}

#endif

}  // namespace

TEST_SUITE("demo") {
    TEST_CASE("the demo's screenshot: the strip where docs/guide/demo.md says, the false-colour tile in proportion, "
              "and the overlay's counts those of synvis run --json") {
#ifndef SYNVIS_DEMO_PATH
        SYNVIS_SKIP("synvision-demo is not built here (SYNVIS_BUILD_DEMO off, or GLFW 3.3 not found)");
#else
        std::string no_x;
        const std::string prefix = xServerPrefix(no_x);
        if (!no_x.empty()) SYNVIS_SKIP(no_x);
        SKIP_WITHOUT_GL();
        const int W = 1024, H = 768;
        const fs::path shot = scratchDir() / "demo-screenshot.png";
        const CliRun demo = runDemo(prefix, "--eye-x 5 --algorithm false-color --size " + std::to_string(W) + "x" +
                                                std::to_string(H) + " --frames 3 --print-counts --screenshot " +
                                                shellQuoted(shot.string()));
        INFO("synvision-demo: exit ", demo.exit_code, "; stderr: ", demo.err);
        // 3: no window (no GL on this X server) or no session; the library's contexts were probed above.
        if (demo.exit_code == 3 && demo.err.find("no window") != std::string::npos)
            SYNVIS_SKIP("the demo gets no GL window here: " + synvis::testing::oneLine(demo.err));
        REQUIRE(demo.exit_code == 0);
        const nlohmann::json shown = nlohmann::json::parse(demo.out, nullptr, false);
        REQUIRE_MESSAGE(shown.is_object(), "--print-counts printed: ", demo.out);
        const int vw = shown["width"], vh = shown["height"];
        const DocumentedLayout layout = documentedLayout(W, H);
        // The off-screen passes are the main view's size (the window less the strip).
        CHECK(vw == layout.main_view.width);
        CHECK(vh == layout.main_view.height);

        // The counts the demo reports equal the command line's for the same eye, size, back end and reduction.
        const CliRun cli = runCli("run --json --eye-x 5 --algorithm false-color --size " + std::to_string(vw) + "x" +
                                  std::to_string(vh) + " --backend " + shellQuoted(shown["backend"]) +
                                  " --context " + shellQuoted(shown["context"]) + " --reduction " +
                                  shellQuoted(shown["reduction"]));
        INFO("synvis run: exit ", cli.exit_code, "; stderr: ", cli.err);
        REQUIRE(cli.exit_code == 0);
        const nlohmann::json reference = nlohmann::json::parse(cli.out, nullptr, false);
        REQUIRE(reference.is_array());
        REQUIRE(reference.size() == 1);
        REQUIRE(shown["targets"].size() == 1);
        const synvis::TargetResult demo_figure = synvis::testing::targetFromJson(shown["targets"][0]);
        const synvis::TargetResult cli_figure = synvis::testing::targetFromJson(reference[0]["targets"][0]);
        CHECK(demo_figure.name == "figure");
        CHECK(demo_figure.total == cli_figure.total);
        CHECK(demo_figure.visible == cli_figure.visible);
        CHECK(demo_figure.hazy == cli_figure.hazy);
        CHECK(demo_figure.hidden == cli_figure.hidden);
        REQUIRE(cli_figure.total > 0);
        CHECK(cli_figure.hidden > 0);  // the scene at eye x 5 as docs/design.md describes it: partly hidden

        Picture picture;
        auto loaded = synvis::loadImageRgba8(shot.string());
        REQUIRE_MESSAGE(loaded.ok(), (loaded.ok() ? "" : loaded.error().message));
        picture.image = std::move(*loaded);
        REQUIRE(picture.image.width == W);
        REQUIRE(picture.image.height == H);

        // The strip: the gaps between the tiles and below them are the strip's own dark grey, every
        // tile differs from it at its centre, and the main view starts right above the strip.
        const std::uint8_t* strip = picture.at(2, 2);
        const std::array<std::uint8_t, 3> strip_rgb = {strip[0], strip[1], strip[2]};
        CHECK(strip[0] < 40);
        int strip_mismatch = 0;
        for (std::size_t i = 0; i + 1 < layout.tiles.size(); ++i) {
            const Box& tile = layout.tiles[i];
            for (int y = 0; y < tile.y + tile.height; ++y)
                strip_mismatch += !picture.is(tile.x + tile.width + 4, y, strip_rgb);
        }
        for (int x = 0; x < W; ++x) strip_mismatch += !picture.is(x, layout.tiles[0].y - 1, strip_rgb);
        CHECK(strip_mismatch == 0);
        for (const Box& tile : layout.tiles)
            CHECK_FALSE(picture.is(tile.x + tile.width / 2, tile.y + tile.height / 2, strip_rgb));
        int main_view_like_strip = 0;
        for (int x = W / 2; x < W; ++x) main_view_like_strip += picture.is(x, layout.main_view.y, strip_rgb);
        CHECK(main_view_like_strip == 0);

        // The false-colour tile: the library's false-colour picture of the same eye, scaled to the
        // tile with nearest sampling. First the picture itself: its target pixels are the count.
        synvis::TargetResult in_process;
        const synvis::PassImage ids = libraryFalseColour(shown["context"], shown["backend"], vw, vh, in_process);
        CHECK(in_process.visible == cli_figure.visible);
        const std::array<std::uint8_t, 3> id = synvis::passImageIdColor(0);
        const auto isTarget = [&](int x, int y) {
            const std::uint8_t* p = &ids.rgba[(std::size_t(y) * std::size_t(vw) + std::size_t(x)) * 4];
            return p[0] == id[0] && p[1] == id[1] && p[2] == id[2];
        };
        std::uint64_t in_picture = 0;
        for (int y = 0; y < vh; ++y)
            for (int x = 0; x < vw; ++x) in_picture += isTarget(x, y);
        CHECK(in_picture == cli_figure.visible);

        const Box& tile = layout.tiles[kFalseColourSlot];
        std::uint64_t in_tile = 0;
        for (int y = tile.y; y < tile.y + tile.height; ++y)
            for (int x = tile.x; x < tile.x + tile.width; ++x) in_tile += picture.is(x, y, id);
        // The expected proportion: visible / (vw vh) of the tile's pixels. Each tile pixel shows the
        // one source pixel under its centre; a tile pixel whose footprint (the vw/w x vh/t source
        // pixels it stands for) lies wholly inside or outside the target is exact, and one that
        // straddles the target's outline is off by less than one pixel. So the tolerance is the
        // number of straddling footprints, counted in the library's picture.
        const double sx = double(vw) / tile.width, sy = double(vh) / tile.height;
        std::uint64_t straddling = 0;
        for (int j = 0; j < tile.height; ++j)
            for (int i = 0; i < tile.width; ++i) {
                bool some = false, all = true;
                for (int y = int(j * sy); y < std::min(vh, int(std::ceil((j + 1) * sy))); ++y)
                    for (int x = int(i * sx); x < std::min(vw, int(std::ceil((i + 1) * sx))); ++x) {
                        const bool t = isTarget(x, y);
                        some = some || t;
                        all = all && t;
                    }
                straddling += some && !all;
            }
        const double expected = double(cli_figure.visible) * double(tile.width) * double(tile.height) / (double(vw) * vh);
        INFO("target pixels in the false-colour tile: ", in_tile, ", expected ", expected, " +- ", straddling);
        CHECK(in_tile > 0);
        CHECK(std::abs(double(in_tile) - expected) <= double(straddling));
        // Tighter: the very pixels nearest sampling picks (GL takes the texel under u = (i + 0.5) / w).
        // Where a sample falls within 1e-3 texel of a texel edge either neighbour may be taken.
        std::uint64_t surely = 0, maybe = 0;
        for (int j = 0; j < tile.height; ++j)
            for (int i = 0; i < tile.width; ++i) {
                const double u = (i + 0.5) * sx, v = (j + 0.5) * sy;
                const int x0 = std::min(vw - 1, int(u - 1e-3)), x1 = std::min(vw - 1, int(u + 1e-3));
                const int y0 = std::min(vh - 1, int(v - 1e-3)), y1 = std::min(vh - 1, int(v + 1e-3));
                const int hits = isTarget(x0, y0) + isTarget(x1, y0) + isTarget(x0, y1) + isTarget(x1, y1);
                surely += hits == 4;
                maybe += hits > 0;
            }
        INFO("nearest sampling predicts ", surely, " to ", maybe);
        CHECK(in_tile >= surely);
        CHECK(in_tile <= maybe);

        // The overlay: text is there, and it is the result: read back with the demo's own font.
        std::uint64_t white = 0;
        for (int y = layout.main_view.y; y < H; ++y)
            for (int x = 0; x < W / 2; ++x) white += picture.is(x, y, {255, 255, 255});
        CHECK(white > 1000);
        const std::string title = readOverlayLine(picture, 0);
        CHECK(title == "SynVision demo: <built-in default>");
        CHECK(readOverlayLine(picture, 2).rfind("algorithm false-color", 0) == 0);
        const std::string counts = readOverlayLine(picture, 5);
        INFO("overlay line 5: '", counts, "'");
        unsigned long long visible = 0, total = 0, hazy = 0, hidden = 0;
        double percent = -1;
        REQUIRE(std::sscanf(counts.c_str(), "figure: visible %llu of %llu (%lf%%) hazy %llu hidden %llu", &visible,
                            &total, &percent, &hazy, &hidden) == 5);
        CHECK(visible == cli_figure.visible);
        CHECK(total == cli_figure.total);
        CHECK(hazy == cli_figure.hazy);
        CHECK(hidden == cli_figure.hidden);
        CHECK(percent == doctest::Approx(100.0 * double(cli_figure.visible) / double(cli_figure.total)).epsilon(0.001));
#endif
    }
}
