// Levels of detail on a context: a bound of 0 gives the counts of a session that never built a
// level; a bound of B pixels moves coverage (and false-colour's visible pixels) only within the band
// of pixels that B allows around the full-detail silhouettes (measured on the full-detail pictures
// of every target's classes); and
// the batched frame draws the same levels as the one-at-a-time path, bit for bit.
#include <doctest/doctest.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <synvis/frame.hpp>
#include <synvis/pass_image.hpp>
#include <synvis/session.hpp>

#include "examples/synvis/scale_scene.hpp"
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_skips.hpp"

using namespace synvis;

namespace {

// Figures from data/models (the bunny of 69,000 triangles among them) before walls, seen by
// two observers from 15 to 40 m: 10 to 40 pixels tall at 256 x 256.
Result<Scene> figureScene() {
    cli::ScaleSceneOptions options;
    options.observers = 2;
    options.targets = 16;
    options.walls = 12;
    options.width = options.height = 256;
    options.arena_radius = 16.0f;
    options.target_models = cli::scaleSceneModels(SYNVIS_SOURCE_DIR "/data/models");
    options.seed = 5;
    if (options.target_models.empty()) return badInput("no models in data/models");
    return cli::makeScaleScene(options);
}

// Per pixel of the "<target>-visible" picture: 0 not covered, 1 visible, 2 hazy, 3 covered but hidden.
std::vector<int> classesOf(const PassImage& image) {
    std::vector<int> classes(std::size_t(image.width) * std::size_t(image.height), 0);
    for (std::size_t i = 0; i < classes.size(); ++i) {
        const std::uint8_t* p = &image.rgba[4 * i];
        if (p[1] == 220 && p[0] == 0) classes[i] = 1;
        else if (p[0] == 230) classes[i] = 2;
        else if (p[0] == 200) classes[i] = 3;
    }
    return classes;
}

// How many pixels have, within `radius` pixels (centre to centre), one whose `key` differs: the
// pixels whose centre a boundary moved by at most radius - 1 can cross.
int bandPixels(const std::vector<int>& classes, int width, int height, double radius, int (*key)(int)) {
    const int r = int(radius);
    int band = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int mine = key(classes[std::size_t(y) * std::size_t(width) + std::size_t(x)]);
            bool near_boundary = false;
            for (int dy = -r; dy <= r && !near_boundary; ++dy)
                for (int dx = -r; dx <= r && !near_boundary; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= width || ny >= height || dx * dx + dy * dy > radius * radius) continue;
                    near_boundary = key(classes[std::size_t(ny) * std::size_t(width) + std::size_t(nx)]) != mine;
                }
            band += near_boundary ? 1 : 0;
        }
    return band;
}

int covered(int c) { return c != 0 ? 1 : 0; }
int visibleOnly(int c) { return c == 1 ? 1 : 0; }

void checkSameCounts(const FrameResult& a, const FrameResult& b, const std::string& what) {
    REQUIRE(a.observers.size() == b.observers.size());
    for (std::size_t o = 0; o < a.observers.size(); ++o) {
        REQUIRE(a.observers[o].targets.size() == b.observers[o].targets.size());
        for (std::size_t t = 0; t < a.observers[o].targets.size(); ++t) {
            const TargetResult& x = a.observers[o].targets[t];
            const TargetResult& y = b.observers[o].targets[t];
            INFO(what, ": ", a.observers[o].observer, " / ", x.name, ": ", x.total, "/", x.visible, "/", x.hazy,
                 " vs ", y.total, "/", y.visible, "/", y.hazy);
            CHECK(x.total == y.total);
            CHECK(x.visible == y.visible);
            CHECK(x.hazy == y.hazy);
        }
    }
}

}  // namespace

TEST_SUITE("lod-gl") {

TEST_CASE("a bound of 0 gives the counts of a session that never built a level, on every back end") {
    SKIP_WITHOUT_GL();
    Result<Scene> scene = figureScene();
    if (!scene) {
        MESSAGE("not tested: ", scene.error().message);
        return;
    }
    for (const char* backend : {"fbo-mrt", "cpu-readback"}) {
        auto plain = testing::requireSession("egl", backend, 256, 256);
        auto levelled = testing::requireSession("egl", backend, 256, 256);
        REQUIRE(plain->setScene(*scene).ok());
        REQUIRE(levelled->setScene(*scene).ok());
        REQUIRE(levelled->prepareLevelsOfDetail().ok());
        for (Algorithm algorithm : {Algorithm::FalseColor, Algorithm::Color}) {
            Result<FrameResult> a = plain->evaluateFrame(scene->observers, algorithm);
            Result<FrameResult> b = levelled->evaluateFrame(scene->observers, algorithm);
            REQUIRE(a.ok());
            REQUIRE(b.ok());
            checkSameCounts(*a, *b, std::string(backend) + "/" + algorithmName(algorithm) + ", bound 0");
        }
        // And the levels are there to be used: a bound of 2 px draws some object coarser.
        FrameOptions coarse;
        coarse.lod_error_px = 2.0;
        const std::string explained = levelled->explainFrame(scene->observers, Algorithm::Color, coarse);
        CHECK_MESSAGE(explained.find("levels of detail") != std::string::npos, explained);
        CHECK(explained.find(": level 0 of") != std::string::npos);
        bool coarser = false;
        for (int level = 1; level < 10; ++level)
            coarser = coarser || explained.find(": level " + std::to_string(level) + " of") != std::string::npos;
        CHECK_MESSAGE(coarser, explained);
    }
}

TEST_CASE("with a bound of B pixels every count stays within the silhouette band B allows; batched equals one at a time") {
    SKIP_WITHOUT_GL();
    Result<Scene> scene = figureScene();
    if (!scene) {
        MESSAGE("not tested: ", scene.error().message);
        return;
    }
    auto session = testing::requireSession("egl", "fbo-mrt", 256, 256);
    REQUIRE(session->setScene(*scene).ok());
    for (Algorithm algorithm : {Algorithm::FalseColor, Algorithm::Color}) {
        // Full detail, one at a time, with every target's class picture.
        std::map<std::string, std::vector<int>> classes;  // "observer/target"
        std::vector<QueryResult> full;
        for (const Observer& observer : scene->observers) {
            QueryOptions options;
            options.pass_images = [&](const PassImage& image) {
                const std::string suffix = "-visible";
                if (image.what.size() > suffix.size() && image.what.compare(image.what.size() - suffix.size(), suffix.size(), suffix) == 0)
                    classes[image.observer + "/" + image.what.substr(0, image.what.size() - suffix.size())] = classesOf(image);
            };
            Result<QueryResult> result = session->evaluate(observer, algorithm, options);
            REQUIRE(result.ok());
            full.push_back(*result);
        }
        for (double bound : {0.5, 1.0, 2.0}) {
            FrameOptions batched, one_by_one;
            batched.lod_error_px = one_by_one.lod_error_px = bound;
            one_by_one.batch = false;
            Result<FrameResult> a = session->evaluateFrame(scene->observers, algorithm, batched);
            Result<FrameResult> b = session->evaluateFrame(scene->observers, algorithm, one_by_one);
            REQUIRE(a.ok());
            REQUIRE(b.ok());
            const std::string what = std::string(algorithmName(algorithm)) + ", bound " + std::to_string(bound);
            checkSameCounts(*a, *b, what + ": batched vs one at a time");
            long long moved = 0, in_view = 0;
            for (std::size_t o = 0; o < full.size(); ++o)
                for (std::size_t t = 0; t < full[o].targets.size(); ++t) {
                    const TargetResult& exact = full[o].targets[t];
                    const TargetResult& lod = a->observers[o].targets[t];
                    if (exact.total == 0 && lod.total == 0) continue;
                    ++in_view;
                    const auto found = classes.find(full[o].observer + "/" + exact.name);
                    REQUIRE_MESSAGE(found != classes.end(), full[o].observer, "/", exact.name);
                    const int w = full[o].width, h = full[o].height;
                    const double radius = bound + 1.0;  // the boundary's move, and a pixel to the next centre
                    const long long total_band = bandPixels(found->second, w, h, radius, covered);
                    const long long visible_band = bandPixels(found->second, w, h, radius, visibleOnly);
                    const long long d_total = std::llabs((long long)lod.total - (long long)exact.total);
                    const long long d_visible = std::llabs((long long)lod.visible - (long long)exact.visible);
                    INFO(what, ": ", full[o].observer, " / ", exact.name, ": total ", exact.total, " -> ", lod.total,
                         " (band ", total_band, "), visible ", exact.visible, " -> ", lod.visible, " (band ",
                         visible_band, ")");
                    CHECK(d_total <= total_band);
                    // Colour's visible pixels are those whose shade matches the target alone's; a
                    // coarser level shades differently (fewer normals), so where another figure of
                    // the same material hides the target, matches come and go away from any
                    // silhouette. Its error is measured (bench accuracy), not bounded here.
                    if (algorithm == Algorithm::FalseColor) CHECK(d_visible <= visible_band);
                    moved += d_total + d_visible;
                }
            MESSAGE(what, ": ", in_view, " pairs in view, counts moved by ", moved, " pixels in all");
            CHECK(in_view >= 8);
        }
    }
}

}  // TEST_SUITE
