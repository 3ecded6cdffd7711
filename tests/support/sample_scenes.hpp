// The sub-pixel scenes of the --samples tests (tests/test_samples.cpp, tests/test_multisample.cpp):
// a box whose edges sit at chosen sub-pixel positions, with its truth worked out from the projection
// alone for a regular grid or any sample positions, and a framed scene of several observers for
// the batched frame; with what those tests share to run and compare them.
#pragma once
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <synvis/frame.hpp>
#include <synvis/results.hpp>
#include <synvis/session.hpp>

#include "tests/support/every_combination.hpp"
#include "tests/support/mixed_scale_scene.hpp"
#include "tests/truth/analytic_truth.hpp"

namespace synvis::testing {

inline constexpr int kSampleCounts[] = {1, 2, 4, 8, 16};

// ---- the truth: grid points inside window-space intervals ----------------------------------------

// Sample centres along one axis lie at (k + 0.5) / per_pixel window pixels, k = 0, 1, ...: how many
// of them fall strictly between lo and hi (which the test keeps well away from every centre).
inline std::uint64_t centresBetween(double lo, double hi, int per_pixel) {
    const double first = std::ceil(lo * per_pixel - 0.5), last = std::floor(hi * per_pixel - 0.5);
    return last < first ? 0 : std::uint64_t(last - first + 1.0);
}

// The grid of N samples per pixel, as issue 11 names them (not read from the library).
struct Grid {
    int columns, rows;
};
inline Grid gridOf(int samples) {
    switch (samples) {
        case 2: return {2, 1};
        case 4: return {2, 2};
        case 8: return {4, 2};
        case 16: return {4, 4};
        default: return {1, 1};
    }
}

// A box straddling the view axis (so its front face is its silhouette) whose front face projects to
// window x in (22.3, 57.85), y in (12.6, 41.1) of an 80 x 60 view; an opaque wall nearer the eye
// hides everything left of window x = 31.7. Every edge lies at least 0.025 px from a sample centre of
// every grid (fractions .125 .25 .375 .5 .625 .75 .875), far beyond float rounding.
struct BoxView {
    static constexpr int kWidth = 80, kHeight = 60;
    static constexpr double kFovDeg = 50.0, kFront = 10.0, kWallDepth = 5.0;
    static constexpr double kX0 = 22.3, kX1 = 57.85, kY0 = 12.6, kY1 = 41.1, kWallEdge = 31.7;

    // Window pixel to eye space at depth d, by docs/design.md's projection written out:
    // x_window = W/2 (1 + x / (d aspect tan(fov/2))), y likewise with H and without the aspect.
    static double eyeX(double window_x, double depth) {
        const double aspect = double(kWidth) / double(kHeight);
        return (2.0 * window_x / kWidth - 1.0) * depth * aspect * std::tan(kFovDeg * M_PI / 360.0);
    }
    static double eyeY(double window_y, double depth) {
        return (2.0 * window_y / kHeight - 1.0) * depth * std::tan(kFovDeg * M_PI / 360.0);
    }

    static Scene scene() {
        truth::PlanarScene planar;
        const double x0 = eyeX(kX0, kFront), x1 = eyeX(kX1, kFront), y0 = eyeY(kY0, kFront), y1 = eyeY(kY1, kFront);
        const double half_depth = 1.0;
        planar.shapes.push_back(truth::box("box", {0.5 * (x0 + x1), 0.5 * (y0 + y1), -kFront - half_depth},
                                           {0.5 * (x1 - x0), 0.5 * (y1 - y0), half_depth}, true));
        // The wall: from far left of the view to its edge, taller than the view at its depth.
        const double edge = eyeX(kWallEdge, kWallDepth), left = edge - 20.0;
        planar.shapes.push_back(truth::rectangle("wall", {0.5 * (left + edge), 0.0, -kWallDepth},
                                                 {0.5 * (edge - left), 20.0}, false));
        Observer& o = planar.observer;
        o.name = "eye";
        o.eye = {0.0f, 0.0f, 0.0f};
        o.look_at = {0.0f, 0.0f, -1.0f};
        o.up = {0.0f, 1.0f, 0.0f};
        o.fov_y_deg = float(kFovDeg);
        o.width = kWidth;
        o.height = kHeight;
        o.near_plane = 0.5f;
        o.far_plane = 100.0f;
        return truth::toSynvisScene(planar);
    }

    static std::uint64_t total(int samples) {
        const Grid g = gridOf(samples);
        return centresBetween(kX0, kX1, g.columns) * centresBetween(kY0, kY1, g.rows);
    }
    static std::uint64_t visible(int samples) {
        const Grid g = gridOf(samples);
        return centresBetween(kWallEdge, kX1, g.columns) * centresBetween(kY0, kY1, g.rows);
    }

    // The same at sample positions anywhere in the pixel (multisampled: where the context puts
    // them, from its lower left corner): sample s of pixel (px, py) lies at (px + s.x, py + s.y).
    static std::uint64_t total(const std::vector<std::array<float, 2>>& positions) {
        return countAt(positions, kX0);
    }
    static std::uint64_t visible(const std::vector<std::array<float, 2>>& positions) {
        return countAt(positions, kWallEdge);
    }

private:
    // Whole pixels k with lo < k + offset < hi (the edges lie away from every sample).
    static std::uint64_t pixelsBetween(double lo, double hi, double offset) {
        const double first = std::floor(lo - offset) + 1.0, last = std::ceil(hi - offset) - 1.0;
        return last < first ? 0 : std::uint64_t(last - first + 1.0);
    }
    static std::uint64_t countAt(const std::vector<std::array<float, 2>>& positions, double left) {
        std::uint64_t n = 0;
        for (const auto& p : positions) n += pixelsBetween(left, kX1, p[0]) * pixelsBetween(kY0, kY1, p[1]);
        return n;
    }
};

// The first context each back end runs on here (rtt-copy needs a drawable: osmesa or glfw).
inline std::vector<std::pair<std::string, std::string>> backendsHere() {
    std::vector<std::pair<std::string, std::string>> out;
    for (const std::string& backend : backendsUnderTest())
        for (const std::string& context : contextsUnderTest())
            if (runsOn(backend, context)) {
                out.emplace_back(context, backend);
                break;
            }
    return out;
}

inline QueryResult requireEvaluate(Session& session, const Observer& observer, Algorithm algorithm, const QueryOptions& options,
                            const std::string& what) {
    Result<QueryResult> result = session.evaluate(observer, algorithm, options);
    REQUIRE_MESSAGE(result.ok(), what, ": ", (result.ok() ? "" : result.error().message));
    return *result;
}

// Observers of several sizes (one not square) among walls, boxes as targets, translucent walls and
// shadows for hazy: the batched frame's tiles and atlas at 4 samples per pixel.
inline Scene framedScene() {
    MixedSceneOptions options;
    options.walls = 10;
    options.seed = 11;
    options.sizes = {{96, 72}, {64, 96}, {80, 80}};
    return mixedScaleScene(options);
}

inline void checkSameTargets(const QueryResult& a, const QueryResult& b, const std::string& what) {
    CHECK(a.samples_per_pixel == b.samples_per_pixel);
    CHECK(a.width == b.width);
    CHECK(a.height == b.height);
    REQUIRE(a.targets.size() == b.targets.size());
    for (std::size_t t = 0; t < a.targets.size(); ++t) {
        const TargetResult& x = a.targets[t];
        const TargetResult& y = b.targets[t];
        INFO(what, ": ", a.observer, " / ", x.name, ": ", x.total, "/", x.visible, "/", x.hazy, " vs ", y.total, "/",
             y.visible, "/", y.hazy);
        CHECK(x.total == y.total);
        CHECK(x.visible == y.visible);
        CHECK(x.hazy == y.hazy);
        CHECK(x.hidden == y.hidden);
        CHECK(x.status == y.status);
        CHECK(x.screen_rect == y.screen_rect);
        CHECK(x.visible_fraction == y.visible_fraction);
    }
}

// `observers` at 4 samples per pixel where `pattern` puts them, as one batched frame and as one query
// at a time: every observer's targets the same both ways. The batched frame, for further checks.
inline FrameResult checkBatchedAsOneByOne(Session& session, const std::vector<Observer>& observers, Algorithm algorithm,
                                          SamplePattern pattern, const std::string& what) {
    FrameOptions batched;
    batched.samples = 4;
    batched.sample_pattern = pattern;
    FrameOptions one_by_one = batched;
    one_by_one.batch = false;
    Result<FrameResult> a = session.evaluateFrame(observers, algorithm, batched);
    Result<FrameResult> b = session.evaluateFrame(observers, algorithm, one_by_one);
    REQUIRE_MESSAGE(a.ok(), what, ": ", (a.ok() ? "" : a.error().message));
    REQUIRE_MESSAGE(b.ok(), what, ": ", (b.ok() ? "" : b.error().message));
    CHECK(a->batched);
    CHECK_FALSE(b->batched);
    REQUIRE(a->observers.size() == b->observers.size());
    for (std::size_t o = 0; o < a->observers.size(); ++o) checkSameTargets(a->observers[o], b->observers[o], what);
    return std::move(*a);
}

}  // namespace synvis::testing
