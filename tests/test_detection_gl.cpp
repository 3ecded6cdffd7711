// Apparent contrast and detection levels measured on a context: a flat-lit square against a plain
// background, whose colours are known, so the expected contrast comes from the colours alone;
// camouflage (the target's colour as the background) lowers contrast and p_detect; a target behind
// a wall is invisible whatever the seed; the world refuses calls from another thread.
#include <doctest/doctest.h>

#include <future>
#include <memory>
#include <sstream>
#include <string>

#include <synvis/synvis.hpp>

#include "tests/support/every_combination.hpp"
#include "tests/support/gl_test_fixtures.hpp"

using namespace synvis;

namespace {

// A 2 x 2 square target at the origin under full ambient light only (its pixels are its material's
// colour), the eye 20 m away; optionally a wall 5 m in front of it that hides it wholly.
Scene squareScene(double target_grey, double background_grey, bool wall) {
    std::ostringstream json;
    json << R"({"synvis_scene": 1, "meshes": {"square": {"quad": [2, 2]}, "wall": {"quad": [6, 6]}},
      "materials": {"target": {"color": [)" << target_grey << "," << target_grey << "," << target_grey
         << R"(]}, "wall": {"color": [0.3, 0.3, 0.3]}},
      "objects": [{"name": "square", "mesh": "square", "material": "target", "target": true})";
    if (wall) json << R"(, {"name": "wall", "mesh": "wall", "material": "wall", "transform": {"translate": [0, 0, 5]}})";
    json << R"(], "lights": [{"type": "ambient", "color": [1, 1, 1]}],
      "background": [)" << background_grey << "," << background_grey << "," << background_grey << R"(],
      "observers": [{"name": "eye", "eye": [0, 0, 20], "look_at": [0, 0, 0], "fov_y_deg": 20,
                     "width": 128, "height": 128}]})";
    Result<Scene> scene = parseSceneJson(json.str(), "", "<square scene>");
    REQUIRE_MESSAGE(scene.ok(), scene.error().message);
    return std::move(*scene);
}

TargetResult evaluateOne(Session& session, const Scene& scene, Algorithm algorithm, bool batch = true) {
    REQUIRE(session.setScene(scene).ok());
    FrameOptions options;
    options.batch = batch;
    Result<FrameResult> frame = session.evaluateFrame(scene.observers, algorithm, options);
    REQUIRE_MESSAGE(frame.ok(), frame.error().message);
    REQUIRE(frame->observers.size() == 1);
    REQUIRE(frame->observers[0].targets.size() == 1);
    return frame->observers[0].targets[0];
}

bool says(const Error& error, const std::string& part) { return error.message.find(part) != std::string::npos; }

}  // namespace

TEST_SUITE("detection-gl") {
    TEST_CASE("contrast of a flat square against its background is the modulation of their grey levels") {
        SKIP_WITHOUT_GL();
        std::unique_ptr<Session> session = synvis::testing::requireSession("auto", "auto");
        // Hazy on this scene compares as false-color (nothing makes a pixel hazy): no shaded scene.
        for (Algorithm algorithm : {Algorithm::Color}) {
            INFO(std::string(algorithmName(algorithm)));
            const TargetResult t = evaluateOne(*session, squareScene(0.2, 0.8, false), algorithm);
            REQUIRE_MESSAGE(t.contrast, t.contrast_absent_reason);
            // Grey g renders as round(255 g) / 255 in every channel: 51 and 204, modulation 153 / 255.
            CHECK(t.contrast->target_luminance == doctest::Approx(51.0 / 255.0).epsilon(0.01));
            CHECK(t.contrast->background_luminance == doctest::Approx(204.0 / 255.0).epsilon(0.01));
            CHECK(t.contrast->contrast == doctest::Approx(0.6).epsilon(0.01));
            CHECK(t.contrast->target_pixels == t.visible);
            CHECK(t.contrast->ring_pixels > 0);
            REQUIRE(t.detection);
            CHECK(t.detection->contrast_source == "measured");
            CHECK(*t.detection->p_detect > 0.9);
        }
    }

    TEST_CASE("contrast is measured on every path: hazy compared as false-colour keeps its shaded scene, one at a time equals batched") {
        SKIP_WITHOUT_GL();
        std::unique_ptr<Session> session = synvis::testing::requireSession("auto", "auto");
        const Scene scene = squareScene(0.2, 0.8, false);  // nothing translucent, no fog, no shadow
        const std::string plan = [&] {
            REQUIRE(session->setScene(scene).ok());
            return session->explain(scene.observers[0], Algorithm::Hazy);
        }();
        CHECK(plan.find("compared as false-colour") != std::string::npos);
        CHECK(plan.find("whole-scene colour: hazy compares as false-color") != std::string::npos);
        const TargetResult color = evaluateOne(*session, scene, Algorithm::Color);
        REQUIRE(color.contrast);
        for (Algorithm algorithm : {Algorithm::Color, Algorithm::Hazy}) {
            for (bool batch : {true, false}) {
                INFO(std::string(algorithmName(algorithm)), batch ? " batched" : " one at a time");
                const TargetResult t = evaluateOne(*session, scene, algorithm, batch);
                REQUIRE_MESSAGE(t.contrast, t.contrast_absent_reason);
                // The same pixels seen against the same ring: the same measure, to the bit.
                CHECK(t.contrast->contrast == color.contrast->contrast);
                CHECK(t.contrast->target_pixels == color.contrast->target_pixels);
                CHECK(t.contrast->ring_pixels == color.contrast->ring_pixels);
                REQUIRE(t.detection);
                CHECK(t.detection->contrast_source == "measured");
                REQUIRE(t.detection->p_detect);
                CHECK(*t.detection->p_detect == *color.detection->p_detect);
                CHECK(t.detection->level == color.detection->level);
            }
        }
    }

    TEST_CASE("camouflage, the target's own colour as the background, lowers contrast and p_detect") {
        SKIP_WITHOUT_GL();
        std::unique_ptr<Session> session = synvis::testing::requireSession("auto", "auto");
        const TargetResult plain = evaluateOne(*session, squareScene(0.2, 0.5, false), Algorithm::Color);
        const TargetResult hidden_in_plain_sight = evaluateOne(*session, squareScene(0.5, 0.5, false), Algorithm::Color);
        REQUIRE(plain.contrast);
        REQUIRE(hidden_in_plain_sight.contrast);
        CHECK(plain.visible == hidden_in_plain_sight.visible);  // the same pixels are seen...
        CHECK(hidden_in_plain_sight.contrast->contrast < 0.005);  // ...against nothing that tells them apart
        CHECK(plain.contrast->contrast > 0.3);
        CHECK(*hidden_in_plain_sight.detection->p_detect < *plain.detection->p_detect);
        CHECK(*hidden_in_plain_sight.detection->p_detect == 0.0);  // below the eye's 1% threshold
        CHECK(hidden_in_plain_sight.detection->level == DetectionLevel::Visible);
    }

    TEST_CASE("a target wholly behind a wall is invisible whatever the seed") {
        SKIP_WITHOUT_GL();
        std::unique_ptr<Session> session = synvis::testing::requireSession("auto", "auto");
        Scene scene = squareScene(0.2, 0.8, true);
        for (std::uint64_t seed : {0ull, 1ull, 42ull, 18446744073709551615ull}) {
            scene.detection.seed = seed;
            for (Algorithm algorithm : {Algorithm::Color, Algorithm::FalseColor, Algorithm::Hazy}) {
                const TargetResult t = evaluateOne(*session, scene, algorithm);
                CHECK(t.total > 0);
                CHECK(t.visible + t.hazy == 0);
                REQUIRE(t.detection);
                CHECK(t.detection->level == DetectionLevel::Invisible);
                CHECK(*t.detection->p_detect == 0.0);
            }
        }
    }

    TEST_CASE("where no shaded scene is drawn (false-colour) the contrast is absent and says why") {
        SKIP_WITHOUT_GL();
        std::unique_ptr<Session> session = synvis::testing::requireSession("auto", "auto");
        const Scene scene = squareScene(0.2, 0.8, false);
        const TargetResult false_color = evaluateOne(*session, scene, Algorithm::FalseColor);
        CHECK_FALSE(false_color.contrast);
        CHECK(false_color.contrast_absent_reason.find("false-color") != std::string::npos);
        CHECK_FALSE(false_color.detection->p_detect);
        CHECK_FALSE(false_color.detection->level);
        const TargetResult one_by_one = evaluateOne(*session, scene, Algorithm::FalseColor, false);
        CHECK_FALSE(one_by_one.contrast);
        CHECK(one_by_one.contrast_absent_reason == false_color.contrast_absent_reason);
        // An assumed contrast stands in where none is measured.
        Scene assumed = scene;
        assumed.detection.assumed_contrast = 0.6;
        const TargetResult stood_in = evaluateOne(*session, assumed, Algorithm::FalseColor);
        REQUIRE(stood_in.detection->p_detect);
        CHECK(stood_in.detection->contrast_source == "assumed");
        CHECK(stood_in.detection->level);
    }

    TEST_CASE("the same seed draws the same levels; the level follows the probabilities") {
        SKIP_WITHOUT_GL();
        std::unique_ptr<Session> session = synvis::testing::requireSession("auto", "auto");
        Scene scene = squareScene(0.2, 0.8, false);
        // A poor sensor, so that p_detect lies well inside (0, 1): about 0.6 cycles across the square.
        scene.detection.sensor = {{0.01, 0.006}};
        int detected = 0;
        const int seeds = 16;
        for (std::uint64_t seed = 0; seed < std::uint64_t(seeds); ++seed) {
            scene.detection.seed = seed;
            const TargetResult a = evaluateOne(*session, scene, Algorithm::Color);
            const TargetResult b = evaluateOne(*session, scene, Algorithm::Color);
            REQUIRE(a.detection->level);
            CHECK(a.detection->level == b.detection->level);
            CHECK(a.detection->draw == b.detection->draw);
            const double p = *a.detection->p_detect;
            CHECK(p > 0.1);
            CHECK(p < 0.7);
            CHECK((a.detection->draw < p) == (*a.detection->level >= DetectionLevel::Detected));
            detected += *a.detection->level >= DetectionLevel::Detected;
        }
        // Some seeds detect it and some do not (all alike would have odds below 1 in 1,000 here).
        CHECK(detected > 0);
        CHECK(detected < seeds);
        MESSAGE(detected, " of ", seeds, " seeds detected the square");
    }

    TEST_CASE("a world called from another thread refuses with a hint, and still answers on its own") {
        SKIP_WITHOUT_GL();
        std::unique_ptr<Session> session = synvis::testing::requireSession("auto", "auto");
        auto made = World::create(*session, squareScene(0.2, 0.8, false));
        REQUIRE_MESSAGE(made.ok(), made.error().message);
        World& world = **made;
        const EntityId square = *world.findEntity("square");
        const auto elsewhere = [&](auto call) { return std::async(std::launch::async, call).get(); };
        const Status moved = elsewhere([&] { return world.setTransform(square, glm::mat4(1.0f)); });
        REQUIRE_FALSE(moved.ok());
        CHECK(moved.error().kind == ErrorKind::BadInput);
        CHECK(says(moved.error(), "World::setTransform"));
        CHECK(says(moved.error(), "thread"));
        const auto evaluated = elsewhere([&] { return world.evaluate(Algorithm::Color); });
        REQUIRE_FALSE(evaluated.ok());
        CHECK(says(evaluated.error(), "World::evaluate"));
        const auto added = elsewhere([&] { return world.addObserver(Observer{}); });
        REQUIRE_FALSE(added.ok());
        CHECK(says(added.error(), "World::addObserver"));
        CHECK(says(elsewhere([&] { return world.setVisible(square, false); }).error(), "World::setVisible"));
        CHECK(says(elsewhere([&] { return world.removeEntity(square); }).error(), "World::removeEntity"));
        CHECK(elsewhere([&] { return world.explain(Algorithm::Color); }).find("thread") != std::string::npos);
        CHECK_FALSE(elsewhere([&] { return world.findEntity("square"); }));
        CHECK(elsewhere([&] { return world.entity(square); }) == nullptr);
        CHECK(elsewhere([&] { return world.observerIds(); }).empty());
        CHECK(elsewhere([&] { return world.scene().objects.size(); }) == 0);

        // The refusals changed nothing.
        CHECK(world.entity(square)->visible);
        const auto here = world.evaluate(Algorithm::Color);
        REQUIRE_MESSAGE(here.ok(), here.error().message);
        REQUIRE(here->observers.size() == 1);
        CHECK(here->observers[0].targets[0].visible > 0);
    }
}
