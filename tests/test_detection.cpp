// The detection model without GL: the target transfer probability function, the eye's sensor table
// against the contrast sensitivity function it was derived from, the time-dependent form, the
// seeded levels, apparent contrast over a synthetic rectangle, and the scene file's "detection".
// Expectations are worked out by hand from the published formulas, never by running this code.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <synvis/detection.hpp>
#include <synvis/results.hpp>
#include <synvis/scene_file.hpp>

#include "core/detection/apparent_contrast.hpp"

using namespace synvis;

namespace {

// A target the model sees: `visible` clear pixels, `hazy` hazy ones, at `contrast`.
TargetResult presented(std::uint64_t visible, std::uint64_t hazy, double contrast, const std::string& name = "tank") {
    TargetResult t;
    t.name = name;
    t.total = visible + hazy;
    t.visible = visible;
    t.hazy = hazy;
    ApparentContrast c;
    c.contrast = contrast;
    t.contrast = c;
    return t;
}

// A square view `size` pixels across, `fov_y_deg` high; what detection asks of an observer.
Observer squareView(const char* name, float fov_y_deg, int size) {
    Observer o;
    o.name = name;
    o.fov_y_deg = fov_y_deg;
    o.height = size;
    o.width = size;
    return o;
}

// A telescope's narrow view, fine enough per pixel that a few pixels sit around N50.
Observer scope() { return squareView("scope", 3.0f, 1024); }

Observer eye512() { return squareView("eye", 60.0f, 512); }

// Mannos & Sakrison's CSF, restated here from the 1974 paper's formula (cycles per degree).
double mannosSakrison(double f) { return 2.6 * (0.0192 + 0.114 * f) * std::exp(-std::pow(0.114 * f, 1.1)); }

const char* kSceneHead = R"({"synvis_scene": 1, "meshes": {"q": {"quad": [1, 1]}},
  "materials": {"m": {"color": [0.5, 0.5, 0.5]}},
  "objects": [{"name": "t", "mesh": "q", "material": "m", "target": true}],
  "observers": [{"name": "eye", "eye": [0, 0, 10], "look_at": [0, 0, 0])";

Result<Scene> sceneWith(const std::string& observer_extra, const std::string& top_extra) {
    return parseSceneJson(std::string(kSceneHead) + observer_extra + "}]" + top_extra + "}", "", "det.json");
}

}  // namespace

TEST_SUITE("detection") {
    TEST_CASE("TTPF: P(N50) = 0.5, 0 at no cycles, monotone in cycles, approaching 1") {
        for (double n50 : {0.75, 3.0, 6.0, 1.7})
            CHECK(targetTransferProbability(n50, n50) == doctest::Approx(0.5).epsilon(1e-12));
        CHECK(targetTransferProbability(0.0, 0.75) == 0.0);
        // N = 2 N50: E = 2.7 + 1.4 = 4.1, 2^4.1 = 17.1484, P = 17.1484 / 18.1484 = 0.94490.
        CHECK(targetTransferProbability(1.5, 0.75) == doctest::Approx(0.94490).epsilon(1e-4));
        // N = N50 / 2: E = 3.05, 0.5^3.05 = 0.120742, P = 0.120742 / 1.120742 = 0.107734.
        CHECK(targetTransferProbability(1.5, 3.0) == doctest::Approx(0.107734).epsilon(1e-4));
        double previous = 0.0;
        for (double n = 0.05; n < 40.0; n *= 1.1) {
            const double p = targetTransferProbability(n, 3.0);
            CHECK(p > previous);
            CHECK(p < 1.0 + 1e-12);
            previous = p;
        }
        CHECK(targetTransferProbability(60.0, 3.0) > 0.999999);
    }

    TEST_CASE("P(t) = P_inf (1 - exp(-t P_inf / 3.4)): 0 at t = 0, P_inf (1 - 1/e) at t = 3.4 / P_inf, P_inf in the limit") {
        CHECK(timeDependentDetection(0.8, 0.0) == 0.0);
        CHECK(timeDependentDetection(0.8, 3.4 / 0.8) == doctest::Approx(0.8 * (1.0 - std::exp(-1.0))));
        CHECK(timeDependentDetection(0.8, 1e6) == doctest::Approx(0.8));
        CHECK(timeDependentDetection(0.0, 100.0) == 0.0);
        CHECK(timeDependentDetection(0.5, 2.0) < timeDependentDetection(0.5, 4.0));
    }

    TEST_CASE("the angle a pixel spans: 2 tan(fov/2) / height") {
        // 60 degrees over 512 rows: 2 * 0.577350 / 512 = 2.25528 mrad.
        CHECK(milliradiansPerPixel(eye512()) == doctest::Approx(2.25528).epsilon(1e-5));
        Observer narrow = eye512();
        narrow.fov_y_deg = 5.0f;  // a telescope: 2 * tan(2.5 deg) / 512 = 0.170501 mrad
        CHECK(milliradiansPerPixel(narrow) == doctest::Approx(0.170501).epsilon(1e-4));
    }

    TEST_CASE("the unaided eye's table is the Mannos-Sakrison CSF at a peak sensitivity of 100, inverted") {
        const SensorTable& eye = unaidedEyeSensor();
        CHECK(sensorTableProblem(eye).empty());
        double peak = 0.0;
        for (double f = 1.0; f < 20.0; f += 0.001) peak = std::max(peak, mannosSakrison(f));
        for (const SensorPoint& p : eye) {
            const double cycles_per_degree = p.cycles_per_mrad * 1000.0 * 3.14159265358979 / 180.0;
            // At the table's frequency the CSF's threshold equals the table's contrast.
            const double threshold = peak / (100.0 * mannosSakrison(cycles_per_degree));
            INFO("contrast ", p.contrast, ", ", cycles_per_degree, " cycles/degree");
            CHECK(threshold == doctest::Approx(p.contrast).epsilon(0.01));
        }
        CHECK(resolvableCyclesPerMrad(eye, 0.005) == 0.0);  // below the 1% threshold: nothing resolved
        CHECK(resolvableCyclesPerMrad(eye, 0.0) == 0.0);
        double previous = 0.0;
        for (double c = 0.01; c <= 1.0; c *= 1.05) {
            const double cycles = resolvableCyclesPerMrad(eye, c);
            CHECK(cycles >= previous);
            previous = cycles;
        }
        // Between points, linear in log contrast: halfway (in log) from 0.1 to 0.15 is sqrt(0.015).
        CHECK(resolvableCyclesPerMrad(eye, std::sqrt(0.015)) == doctest::Approx(0.5 * (2.047 + 2.243)));
    }

    TEST_CASE("p_detect grows with the presented size and with contrast; recognise and identify need more") {
        const Observer o = scope();  // 0.0511 mrad a pixel: 1 pixel is far below N50, 60 above it
        const DetectionModel model;
        double previous = -1.0;
        for (std::uint64_t pixels : {1u, 2u, 4u, 9u, 16u, 30u, 60u}) {
            const DetectionResult d = assessDetection(presented(pixels, 0, 0.3), o, model);
            REQUIRE(d.p_detect);
            CHECK(*d.p_detect > previous);
            CHECK(*d.p_recognize <= *d.p_detect);
            CHECK(*d.p_identify <= *d.p_recognize);
            previous = *d.p_detect;
        }
        previous = -1.0;
        for (double contrast : {0.012, 0.02, 0.05, 0.1, 0.3, 0.9}) {
            const DetectionResult d = assessDetection(presented(16, 0, contrast), o, model);
            CHECK(*d.p_detect > previous);
            previous = *d.p_detect;
        }
        // Hazy pixels count hazy_weight each: 4 hazy at 0.5 present what 2 clear pixels do.
        const DetectionResult hazy = assessDetection(presented(0, 16, 0.3), o, model);
        const DetectionResult clear = assessDetection(presented(8, 0, 0.3), o, model);
        CHECK(hazy.presented_pixels == doctest::Approx(8.0));
        CHECK(*hazy.p_detect == doctest::Approx(*clear.p_detect));
        CHECK(*assessDetection(presented(1, 0, 0.3), o, model).p_detect < 0.05);
        CHECK(*assessDetection(presented(60, 0, 0.3), o, model).p_detect > 0.5);
        // The chain by hand: 100 pixels, 2.25528 mrad each, at contrast 1 (3.102 cycles/mrad).
        const DetectionResult big = assessDetection(presented(100, 0, 1.0), eye512(), model);
        CHECK(big.critical_dimension_mrad == doctest::Approx(22.5528).epsilon(1e-5));
        CHECK(big.cycles == doctest::Approx(22.5528 * 3.102).epsilon(1e-5));
    }

    TEST_CASE("a size at which the eye resolves exactly N50 cycles gives p = 0.5") {
        const Observer o = eye512();
        DetectionModel model;
        model.sensor = {{0.5, 1.0}};  // 1 cycle per milliradian at contrast >= 0.5
        // sqrt(pixels) * 2.25528 mrad * 1 cycle/mrad = 0.75 cycles: pixels = (0.75 / 2.25528)^2.
        TargetResult t = presented(0, 0, 0.6);
        const double pixels = std::pow(0.75 / milliradiansPerPixel(o), 2.0);
        // Counts are integers; present the fraction through a fractional hazy weight.
        t.hazy = 1;
        model.hazy_weight = pixels;
        const DetectionResult d = assessDetection(t, o, model);
        CHECK(d.cycles == doctest::Approx(0.75).epsilon(1e-9));
        CHECK(*d.p_detect == doctest::Approx(0.5).epsilon(1e-9));
    }

    TEST_CASE("nothing presented is invisible whatever the seed; contrast unknown leaves the probabilities unknown") {
        const Observer o = eye512();
        DetectionModel model;
        for (std::uint64_t seed = 0; seed < 200; ++seed) {
            model.seed = seed;
            TargetResult hidden = presented(0, 0, 0.9);
            hidden.total = 500;
            const DetectionResult d = assessDetection(hidden, o, model, 100.0);
            CHECK(d.level == DetectionLevel::Invisible);
            CHECK(*d.p_detect == 0.0);
            CHECK(*d.p_detect_t == 0.0);
        }
        TargetResult unmeasured = presented(50, 0, 0.0);
        unmeasured.contrast.reset();
        unmeasured.contrast_absent_reason = "false-color draws no shaded scene";
        const DetectionResult none = assessDetection(unmeasured, o, DetectionModel{});
        CHECK_FALSE(none.p_detect);
        CHECK_FALSE(none.level);
        CHECK(none.contrast_source == "false-color draws no shaded scene");
        DetectionModel assumed;
        assumed.assumed_contrast = 0.4;
        const DetectionResult with = assessDetection(unmeasured, o, assumed);
        REQUIRE(with.p_detect);
        CHECK(with.contrast_source == "assumed");
        CHECK(*with.contrast == 0.4);
    }

    TEST_CASE("levels: reproduced for a seed, uniform over seeds, nested, and fixed per pair across time") {
        CHECK(detectionDraw(7, "south post", "tank") == detectionDraw(7, "south post", "tank"));
        CHECK(detectionDraw(7, "south post", "tank") != detectionDraw(8, "south post", "tank"));
        CHECK(detectionDraw(7, "ab", "c") != detectionDraw(7, "a", "bc"));
        // Over many seeds the draws are uniform on [0, 1): mean 1/2 (sd of the mean 0.0029 at 10,000).
        double sum = 0.0;
        int below_quarter = 0;
        for (std::uint64_t seed = 0; seed < 10000; ++seed) {
            const double u = detectionDraw(seed, "eye", "tank");
            REQUIRE(u >= 0.0);
            REQUIRE(u < 1.0);
            sum += u;
            below_quarter += u < 0.25;
        }
        CHECK(sum / 10000.0 == doctest::Approx(0.5).epsilon(0.03));
        CHECK(below_quarter == doctest::Approx(2500).epsilon(0.08));

        CHECK(drawLevel(0.05, 0.9, 0.5, 0.1) == DetectionLevel::Identified);
        CHECK(drawLevel(0.3, 0.9, 0.5, 0.1) == DetectionLevel::Recognized);
        CHECK(drawLevel(0.7, 0.9, 0.5, 0.1) == DetectionLevel::Detected);
        CHECK(drawLevel(0.95, 0.9, 0.5, 0.1) == DetectionLevel::Visible);
        // Not detected yet (p_detect(t) small) means not recognised either.
        CHECK(drawLevel(0.3, 0.2, 0.5, 0.4) == DetectionLevel::Visible);

        // As time seen grows the level never falls, for every seed.
        const Observer o = scope();
        for (std::uint64_t seed = 0; seed < 50; ++seed) {
            DetectionModel model;
            model.seed = seed;
            int previous = -1;
            for (double t = 0.0; t < 30.0; t += 0.5) {
                const DetectionResult d = assessDetection(presented(20, 0, 0.2), o, model, t);
                CHECK(int(*d.level) >= previous);
                previous = int(*d.level);
            }
        }
    }

    TEST_CASE("apparent contrast: modulation of the mean luminances of the seen pixels and a ring around them") {
        // 7 x 7, the middle pixel the target: black in white; ring_px 2 takes the 5 x 5 around it.
        std::vector<std::uint8_t> shows(49, 0), rgba(49 * 4, 255);
        shows[24] = 1;
        rgba[24 * 4] = rgba[24 * 4 + 1] = rgba[24 * 4 + 2] = 0;
        ContrastMeasure m = measureApparentContrast(7, 7, shows, rgba, 2);
        REQUIRE(m.contrast);
        CHECK(m.contrast->target_pixels == 1);
        CHECK(m.contrast->ring_pixels == 24);
        CHECK(m.contrast->target_luminance == 0.0);
        CHECK(m.contrast->background_luminance == doctest::Approx(1.0));
        CHECK(m.contrast->contrast == doctest::Approx(1.0));
        // Ring 1: the 8 neighbours; paint the outer ring black, which only ring 2 would see.
        for (int i = 0; i < 49; ++i) {
            const int x = i % 7, y = i / 7;
            if (std::max(std::abs(x - 3), std::abs(y - 3)) == 2) rgba[std::size_t(i) * 4] = rgba[std::size_t(i) * 4 + 1] = rgba[std::size_t(i) * 4 + 2] = 0;
        }
        m = measureApparentContrast(7, 7, shows, rgba, 1);
        CHECK(m.contrast->ring_pixels == 8);
        CHECK(m.contrast->background_luminance == doctest::Approx(1.0));
        m = measureApparentContrast(7, 7, shows, rgba, 2);
        CHECK(m.contrast->background_luminance == doctest::Approx(8.0 / 24.0));
        // Camouflage: the target's colour all around it.
        std::vector<std::uint8_t> same(49 * 4, 90);
        m = measureApparentContrast(7, 7, shows, same, 2);
        CHECK(m.contrast->contrast == doctest::Approx(0.0));
        // Rec. 709 weights: pure green (0, 255, 0) has luminance 0.7152; against black-free grey 0.
        std::vector<std::uint8_t> green(49 * 4, 0);
        for (int i = 0; i < 49; ++i) green[std::size_t(i) * 4 + 1] = 255;
        green[24 * 4 + 1] = 0;
        green[24 * 4] = 255;  // the target pure red: 0.2126
        m = measureApparentContrast(7, 7, shows, green, 2);
        CHECK(m.contrast->contrast == doctest::Approx((0.7152 - 0.2126) / (0.7152 + 0.2126)));
        // Nothing seen, or nothing around: no contrast, and why.
        CHECK_FALSE(measureApparentContrast(7, 7, std::vector<std::uint8_t>(49, 0), rgba, 2).contrast);
        CHECK_FALSE(measureApparentContrast(7, 7, std::vector<std::uint8_t>(49, 1), rgba, 2).contrast);
        CHECK(measureApparentContrast(7, 7, std::vector<std::uint8_t>(49, 1), rgba, 2).absent_reason.find("surroundings") !=
              std::string::npos);
    }

    TEST_CASE("the scene file's detection object and an observer's sensor; bad values name file, path and what") {
        const Result<Scene> scene = sceneWith(R"(, "sensor": [[0.02, 0.5], [0.5, 4.0]])",
                                              R"(, "detection": {"hazy_weight": 0.25, "n50": {"detect": 1.0},
                                                 "seed": 18446744073709551615, "ring_px": 3, "assumed_contrast": 0.2,
                                                 "search_seconds": 6.8, "sensor": [[0.1, 1.0]]})");
        REQUIRE_MESSAGE(scene.ok(), scene.error().message);
        const DetectionModel& d = scene->detection;
        CHECK(d.hazy_weight == 0.25);
        CHECK(d.n50_detect == 1.0);
        CHECK(d.n50_recognize == 3.0);  // left at the default
        CHECK(d.seed == 18446744073709551615ull);
        CHECK(d.ring_px == 3);
        CHECK(*d.assumed_contrast == 0.2);
        CHECK(d.search_seconds == 6.8);
        REQUIRE(d.sensor.size() == 1);
        CHECK(d.sensorFor("eye").size() == 2);
        CHECK(d.sensorFor("eye")[1].cycles_per_mrad == 4.0);
        CHECK(d.sensorFor("someone else").size() == 1);
        CHECK(parseSceneJson(std::string(kSceneHead) + "}]}", "", "x.json")->detection.n50_identify == 6.0);

        const auto says = [](const Result<Scene>& r, const std::string& text) -> bool {
            INFO((r.ok() ? std::string("(loaded)") : r.error().message));
            return !r.ok() && r.error().kind == ErrorKind::BadInput && r.error().message.find(text) != std::string::npos;
        };
        CHECK(says(sceneWith("", R"(, "detection": {"hazy": 1})"), "det.json: detection.hazy: unknown key"));
        CHECK(says(sceneWith("", R"(, "detection": {"hazy_weight": 2})"), "det.json: detection.hazy_weight: expected a number in [0, 1], got 2"));
        CHECK(says(sceneWith("", R"(, "detection": {"n50": {"detect": 0}})"), "detection.n50.detect: expected a positive number of cycles"));
        CHECK(says(sceneWith("", R"(, "detection": {"n50": {"detect": 5}})"), "detection.n50: expected detect <= recognize <= identify"));
        CHECK(says(sceneWith("", R"(, "detection": {"seed": -1})"), "detection.seed: expected an integer in [0, 2^64)"));
        CHECK(says(sceneWith("", R"(, "detection": {"ring_px": 0})"), "detection.ring_px: expected an integer in [1, 64]"));
        CHECK(says(sceneWith("", R"(, "detection": [])"), "det.json: detection: expected an object"));
        CHECK(says(sceneWith(R"(, "sensor": [[0.5, 1], [0.2, 2]])", ""),
                   "observers[0].sensor[1][0]: expected a contrast greater than the point before's"));
        CHECK(says(sceneWith(R"(, "sensor": [[0.1, 3], [0.2, 2]])", ""),
                   "observers[0].sensor[1][1]: expected cycles per milliradian no fewer than"));
        CHECK(says(sceneWith(R"(, "sensor": [[1.5, 3]])", ""), "observers[0].sensor[0][0]: expected a contrast in (0, 1], got 1.5"));
        CHECK(says(sceneWith(R"(, "sensor": [])", ""), "observers[0].sensor: expected an array of [contrast, cycles_per_mrad]"));
        CHECK(says(sceneWith(R"(, "sensor": [[0.5]])", ""), "observers[0].sensor[0]: expected [contrast, cycles_per_mrad]"));
    }
}
