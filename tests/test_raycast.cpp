// The ray-casting peer (raycast/): line of sight on planar scenes whose answers follow from their
// geometry, rays per pixel against the analytic and hazy truths (independent code: exact
// pixel-centre tests in double precision, no Embree), its treatment of panes and cut-outs, and
// `synvis bench accuracy --quick` run as a user would.
#include <doctest/doctest.h>

#if SYNVIS_WITH_EMBREE

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "examples/synvis/accuracy_suite.hpp"
#include "raycast/embree_scene.hpp"
#include "raycast/line_of_sight.hpp"
#include "raycast/pixel_rays.hpp"
#include "tests/support/gl_test_fixtures.hpp"
#include "tests/truth/analytic_truth.hpp"
#include "tests/truth/hazy_truth.hpp"

using namespace synvis;
using namespace synvis::truth;

namespace {

Observer eyeAt(glm::vec3 eye, int width, int height) {
    return synvis::testing::observerLookingAt(eye, {0.0f, 0.0f, 0.0f}, 40.0f, width, height, 0.5f, 500.0f);
}

// A 4 x 6 x 1 target at the origin seen from (0, 0, -50) at 320 x 240 (about 40 pixels tall), and
// whatever stands in front of it.
PlanarScene targetWith(std::vector<PlanarShape> occluders) {
    PlanarScene s;
    s.shapes.push_back(box("target", {0, 0, 0}, {2, 3, 0.5}, true));
    for (PlanarShape& o : occluders) s.shapes.push_back(std::move(o));
    s.observer = eyeAt({0, 0, -50}, 320, 240);
    return s;
}

std::unique_ptr<raycast::EmbreeScene> built(const Scene& scene) {
    Result<std::unique_ptr<raycast::EmbreeScene>> rays = raycast::EmbreeScene::build(scene);
    REQUIRE_MESSAGE(rays.ok(), (rays.ok() ? std::string() : rays.error().message));
    return std::move(*rays);
}

struct Verdicts {
    int passing[3] = {0, 0, 0};  // 1, 5, 12 rays
    bool visible[3] = {false, false, false};
};

Verdicts lineOfSightOf(const Scene& scene) {
    const std::unique_ptr<raycast::EmbreeScene> rays = built(scene);
    Verdicts v;
    for (int i = 0; i < 3; ++i) {
        const std::vector<raycast::LineOfSightTarget> r =
            raycast::lineOfSight(*rays, scene.observers.front(), raycast::classicLineOfSightTests()[std::size_t(i)]);
        REQUIRE(r.size() == 1);
        CHECK(r[0].cast == raycast::classicLineOfSightTests()[std::size_t(i)].rays);
        v.passing[i] = r[0].passing;
        v.visible[i] = r[0].visible;
    }
    return v;
}

// Counts of the one target of `scene`.
raycast::PixelRayTarget pixelRays(const Scene& scene, const Observer& observer, int supersampling, bool whole_view,
                                  int packet) {
    const std::unique_ptr<raycast::EmbreeScene> rays = built(scene);
    raycast::PixelRayOptions options;
    options.supersampling = supersampling;
    options.whole_view = whole_view;
    options.packet = packet;
    Result<raycast::PixelRayResult> result = raycast::castPixelRays(*rays, observer, options);
    REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().message));
    REQUIRE(result->targets.size() == 1);
    return result->targets[0];
}

// A net texture, 8 x 8, opaque (255) in columns 1 and 5, cut away elsewhere: two vertical cords,
// each about 5 pixels wide where the net hangs.
CutOutTexture cordTexture() {
    const int n = 8;
    std::vector<std::uint8_t> alpha(std::size_t(n * n));
    for (int row = 0; row < n; ++row)
        for (int column = 0; column < n; ++column) alpha[std::size_t(row * n + column)] = column % 4 == 1 ? 255 : 0;
    return {alphaTexture(n, n, alpha), 0.5};
}


// The target of targetWith() behind a translucent pane over its left half (as the eye sees it) and
// a cut-out net over its right half.
HazyScene paneAndNet() {
    HazyScene s;
    s.shapes.push_back(hazyShape(box("target", {0, 0, 0}, {2, 3, 0.5}, true), {0.9, 0.25, 0.05}));
    s.shapes.push_back(hazyShape(rectangle("pane", {2.5, 0, -10}, {2.5, 4}, false), {0.8, 0.9, 1.0},
                                 Surface::Translucent, 0.5));
    s.shapes.push_back(hazyShape(rectangle("net", {-2.5, 0, -10}, {2.5, 4}, false), {0.3, 0.25, 0.2}, Surface::CutOut));
    s.net = cordTexture();
    s.lights = plainLights();
    s.observer = eyeAt({0, 0, -50}, 320, 240);
    return s;
}

std::vector<std::string> csvLine(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    return cells;
}

}  // namespace

TEST_SUITE("raycast") {

TEST_CASE("line of sight: a target in the open passes every ray, behind a wall none") {
    const Verdicts open = lineOfSightOf(toSynvisScene(targetWith({})));
    CHECK(open.passing[0] == 1);
    CHECK(open.passing[1] == 5);
    CHECK(open.passing[2] == 12);
    CHECK((open.visible[0] && open.visible[1] && open.visible[2]));

    const Verdicts walled = lineOfSightOf(toSynvisScene(targetWith({rectangle("wall", {0, 0, -20}, {10, 10}, false)})));
    CHECK(walled.passing[0] == 0);
    CHECK(walled.passing[1] == 0);
    CHECK(walled.passing[2] == 0);
    CHECK_FALSE((walled.visible[0] || walled.visible[1] || walled.visible[2]));
}

TEST_CASE("line of sight: a target half behind a wall passes the rays the geometry says") {
    // The wall covers x >= 0.5 at depth 30 (z = -20). The target's box spans x in [-2, 2] with its
    // near corners at depth 49.5, so its angular half-width is a = 2 / 49.5 = 0.0404 (x per unit of
    // depth). A ray at angle a crosses the wall's plane at x = 30 a: blocked when a > 0.5 / 30 = 0.0167.
    //   12 rays: 3 columns (the box is taller than wide) at a = -2/3, 0, +2/3 of 0.0404 = -0.027, 0,
    //            +0.027: the +0.027 column (4 rays) is blocked, 8 of 12 pass: visible at 8-of-12.
    //   5 rays:  centre and up/down at a = 0, left at -0.0202, right at +0.0202 > 0.0167: 4 of 5.
    //   1 ray:   the centre, a = 0: passes.
    const Verdicts half = lineOfSightOf(toSynvisScene(targetWith({rectangle("wall", {5.5, 0, -20}, {5, 10}, false)})));
    CHECK(half.passing[0] == 1);
    CHECK(half.passing[1] == 4);
    CHECK(half.passing[2] == 8);
    CHECK(half.visible[2]);
    // Moved to cover x >= -0.5 it blocks the centre column as well: 4 of 12, and the verdict flips.
    const Verdicts most = lineOfSightOf(toSynvisScene(targetWith({rectangle("wall", {4.5, 0, -20}, {5, 10}, false)})));
    CHECK(most.passing[0] == 0);
    CHECK(most.passing[1] == 1);
    CHECK(most.passing[2] == 4);
    CHECK_FALSE(most.visible[2]);
}

TEST_CASE("rays per pixel match the analytic truth, supersampled or not, in every packet width") {
    // Tilted so that edges cross pixels at odd angles; the wall covers part of it.
    PlanarScene planar = targetWith({rectangle("wall", {3.2, 0.7, -15}, {3, 2}, false, {0, 0, 12})});
    planar.shapes[0].rotation_deg = {15, 30, 5};
    const Scene scene = toSynvisScene(planar);

    const TruthCounts exact = analyticTruth(planar);
    const TargetTruth& t = exact.targets.at(0);
    REQUIRE(t.total > 500);
    REQUIRE(t.visible > 100);
    REQUIRE(t.visible + 100 < t.total);
    for (int packet : {1, 4, 8, 16}) {
        for (bool whole_view : {true, false}) {
            INFO("packet ", packet, ", whole view ", whole_view);
            const raycast::PixelRayTarget r = pixelRays(scene, planar.observer, 1, whole_view, packet);
            CHECK(withinAmbiguity(r.total, t.total, t.total_ambiguous));
            CHECK(withinAmbiguity(r.clear, t.visible, t.visible_ambiguous));
            CHECK(r.reached == r.clear);  // nothing translucent here
        }
    }

    // 4 x 4 samples per pixel at 80 x 60 are the pixel centres of the same view at 320 x 240.
    Observer coarse = planar.observer;
    coarse.width = 80;
    coarse.height = 60;
    const raycast::PixelRayTarget s = pixelRays(scene, coarse, 4, true, 8);
    CHECK(withinAmbiguity(s.total, t.total, t.total_ambiguous));
    CHECK(withinAmbiguity(s.clear, t.visible, t.visible_ambiguous));
}

TEST_CASE("panes are looked through and cut-away texels are not there, as the hazy truth says") {
    const HazyScene hazy = paneAndNet();
    const HazyTruthCounts truth = hazyTruth(hazy);
    const HazyTargetTruth& t = truth.targets.at(0);
    REQUIRE(t.hazy > 200);               // the pane's half
    REQUIRE(t.hidden > 100);             // the net's cords
    REQUIRE(t.visible > 100);            // between the cords
    const raycast::PixelRayTarget r = pixelRays(toSynvisScene(hazy), hazy.observer, 1, true, 8);
    CHECK(withinAmbiguity(r.total, t.total, t.total_ambiguous));
    // First surface of any kind is the target: false-colour's visible, the truth's "unobstructed".
    CHECK(withinAmbiguity(r.clear, t.unobstructed, t.unobstructed_ambiguous));
    // First opaque surface is the target: everything not hidden.
    CHECK(withinAmbiguity(r.total - r.reached, t.hidden, t.hidden_ambiguous + t.total_ambiguous));
}

TEST_CASE("line of sight through a pane passes and says so; a net blocks only where its texels are") {
    HazyScene pane = paneAndNet();
    pane.shapes.resize(1);
    pane.shapes.push_back(hazyShape(rectangle("pane", {0, 0, -10}, {5, 5}, false), {0.8, 0.9, 1.0},
                                    Surface::Translucent, 0.5));
    const Scene through_glass = toSynvisScene(pane);
    const std::unique_ptr<raycast::EmbreeScene> rays = built(through_glass);
    CHECK(rays->hasTranslucency());
    const auto twelve = raycast::lineOfSight(*rays, through_glass.observers.front(), raycast::classicLineOfSightTests()[2]);
    CHECK(twelve.at(0).passing == 12);
    CHECK(twelve.at(0).through_translucent == 12);

    // A net whose texture is all cut away hides nothing; one that is all opaque hides everything.
    for (std::uint8_t alpha : {std::uint8_t(0), std::uint8_t(255)}) {
        HazyScene netted = paneAndNet();
        netted.shapes.resize(1);
        netted.shapes.push_back(hazyShape(rectangle("net", {0, 0, -10}, {5, 5}, false), {0.3, 0.25, 0.2}, Surface::CutOut));
        netted.net = {alphaTexture(8, 8, std::vector<std::uint8_t>(64, alpha)), 0.5};
        const Scene scene = toSynvisScene(netted);
        const std::unique_ptr<raycast::EmbreeScene> net_rays = built(scene);
        const auto r = raycast::lineOfSight(*net_rays, scene.observers.front(), raycast::classicLineOfSightTests()[2]);
        CHECK(r.at(0).passing == (alpha == 0 ? 12 : 0));
        CHECK(r.at(0).through_translucent == 0);
    }
}

TEST_CASE("errors are returned, never an abort") {
    Scene empty;
    empty.source = "<empty>";
    Result<std::unique_ptr<raycast::EmbreeScene>> none = raycast::EmbreeScene::build(empty);
    REQUIRE_FALSE(none.ok());
    CHECK(none.error().kind == ErrorKind::BadInput);
    CHECK(none.error().message.find("no triangle") != std::string::npos);

    const Scene scene = toSynvisScene(targetWith({}));
    const std::unique_ptr<raycast::EmbreeScene> rays = built(scene);
    raycast::PixelRayOptions bad;
    bad.packet = 3;
    Result<raycast::PixelRayResult> r = raycast::castPixelRays(*rays, scene.observers.front(), bad);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message.find("packet size 3") != std::string::npos);
}

TEST_CASE("synvis bench accuracy: bad lists are exit 2 with a message") {
    using synvis::testing::runCli;
    const synvis::testing::CliRun bad_sizes = runCli("bench accuracy --quick --sizes 64,100");
    CHECK(bad_sizes.exit_code == 2);
    CHECK(bad_sizes.err.find("'100' is not a power of two") != std::string::npos);
    const synvis::testing::CliRun bad_backend = runCli("bench accuracy --quick --backends fbo-mrt,vulkan");
    CHECK(bad_backend.exit_code == 2);
    CHECK(bad_backend.err.find("'vulkan' is not a back end") != std::string::npos);
}

TEST_CASE("rays through a scene moved by a geocentric offset count what they count at the origin; in world float they do not") {
    // The bench's far figures (150 to 1800 units out, two half behind walls): moved by 3.4e7 m on each
    // axis (whole metres, exact in double); float's steps there are 4 m, coarser than the figures.
    std::vector<std::string> skipped;
    std::vector<synvis::cli::AccuracyScene> suite = synvis::cli::accuracySuite({}, skipped);
    const synvis::Scene* far = nullptr;
    for (const synvis::cli::AccuracyScene& s : suite)
        if (s.name == "far") far = &s.scene;
    REQUIRE(far != nullptr);
    const glm::dvec3 offset(3.4e7, -3.4e7, 3.4e7);
    synvis::Scene moved = *far;
    for (synvis::Object& o : moved.objects) o.model[3] += glm::dvec4(offset, 0.0);
    for (synvis::Observer& o : moved.observers) o.eye += offset, o.look_at += offset;
    synvis::Observer view = far->observers.front(), moved_view = moved.observers.front();
    view.width = view.height = moved_view.width = moved_view.height = 256;
    raycast::PixelRayOptions options;
    options.supersampling = 2;
    const auto count = [&](const synvis::Scene& scene, const synvis::Observer& observer,
                           const raycast::EmbreeSceneOptions& scene_options) {
        auto built = raycast::EmbreeScene::build(scene, scene_options);
        REQUIRE_MESSAGE(built.ok(), (built.ok() ? "" : built.error().message));
        auto counted = raycast::castPixelRays(**built, observer, options);
        REQUIRE_MESSAGE(counted.ok(), (counted.ok() ? "" : counted.error().message));
        return counted->targets;
    };
    const auto at_origin = count(*far, view, {});
    const auto there = count(moved, moved_view, {});
    raycast::EmbreeSceneOptions world_float;
    world_float.origin = glm::dvec3(0.0);  // the world itself in float: what the peer did before
    const auto in_float = count(moved, moved_view, world_float);
    REQUIRE(at_origin.size() == 4);
    REQUIRE(there.size() == at_origin.size());
    int differ_in_float = 0;
    for (std::size_t k = 0; k < at_origin.size(); ++k) {
        INFO(at_origin[k].name, ": origin ", at_origin[k].total, "/", at_origin[k].clear, ", moved ", there[k].total, "/",
             there[k].clear, ", moved in world float ", in_float[k].total, "/", in_float[k].clear);
        CHECK(at_origin[k].total > 0);
        CHECK(there[k].total == at_origin[k].total);
        CHECK(there[k].clear == at_origin[k].clear);
        CHECK(there[k].reached == at_origin[k].reached);
        differ_in_float += in_float[k].total != at_origin[k].total || in_float[k].clear != at_origin[k].clear;
    }
    CHECK(differ_in_float > 0);  // the control: float's 4 m steps out there move the faces
}

}  // TEST_SUITE("raycast")

TEST_SUITE("raycast-gl") {

TEST_CASE("synvis bench accuracy --quick writes its CSV, and synthetic vision agrees with the truth") {
    using synvis::testing::runCli;
    using synvis::testing::shellQuoted;
    SKIP_WITHOUT_GL();
    const std::filesystem::path out = synvis::testing::scratchDir() / "accuracy";
    const synvis::testing::CliRun run =
        runCli("bench accuracy --quick --sizes 64,512 --backends fbo-mrt,cpu-readback --lod-errors 1 --out " +
               shellQuoted(out.string()));
    INFO("stderr: ", run.err);
    REQUIRE(run.exit_code == 0);
    CHECK(run.out.find("bar: at equal resolution") != std::string::npos);

    std::ifstream csv(out / "accuracy_rows.csv");
    REQUIRE(csv.good());
    std::string header;
    std::getline(csv, header);
    CHECK(header == "scene,target,method,variant,backend,reduction,size,width,height,samples,measured_fraction,"
                    "truth_fraction,error_pp,time_ms,full_detail_fraction,vs_full_detail_pp,lod_error_px,"
                    "samples_per_pixel");
    std::map<std::string, double> measured;  // "method/variant/backend/size" on the default scene
    int synthetic_rows = 0, lod_rows = 0;
    for (std::string line; std::getline(csv, line);) {
        const std::vector<std::string> c = csvLine(line);
        REQUIRE(c.size() == 18);
        CHECK(c[17] == "1");  // --quick measures one sample per pixel only
        if (c[0] != "default") continue;
        if (c[3].find(" lod 1px") != std::string::npos) {
            // The default scene's meshes are boxes and quads, too small to simplify: a bound draws them
            // at full detail, so the row is full detail's to the last digit.
            ++lod_rows;
            CHECK(c[16] == "1");
            CHECK(c[14] == c[10]);
            CHECK(std::stod(c[15]) == 0.0);
            continue;
        }
        CHECK(c[16] == "0");
        CHECK(c[14].empty());
        const double error = std::stod(c[12]);
        measured[c[2] + "/" + c[3] + "/" + c[4] + "/" + c[6]] = std::stod(c[10]);
        if (c[2] == "synthetic-vision") {
            ++synthetic_rows;
            // The figure, half behind the wall, at 512 x 512: within a percentage point of the truth.
            if (c[6] == "512") CHECK_MESSAGE(error < 1.0, line);
        }
    }
    CHECK(synthetic_rows == 2 * 3 * 2);  // 2 back ends x 3 algorithms x 2 sizes
    CHECK(lod_rows == 2 * 3 * 2);        // the same with the bound, one reduction each
    // Synthetic vision and one ray per pixel sample the same pixel centres: the same fraction.
    for (const char* size : {"64", "512"}) {
        const std::string key = std::string("/") + size;
        REQUIRE(measured.count("pixel-rays/1 ray/pixel/embree" + key));
        CHECK(measured["synthetic-vision/false-color/fbo-mrt" + key] ==
              doctest::Approx(measured["pixel-rays/1 ray/pixel/embree" + key]).epsilon(1e-9));
    }
    CHECK(std::filesystem::exists(out / "accuracy_summary.csv"));
}

}  // TEST_SUITE("raycast-gl")

#endif  // SYNVIS_WITH_EMBREE
