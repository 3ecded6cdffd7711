// The built-in default scene (docs/design.md's thesis scene) against one Embree ray per pixel centre,
// through the same observer. Pixels allowed to differ from the truth: those whose five rays (centre
// and +-0.02 px in x and y) disagree, i.e. centres on an edge that GL's tie-breaking decides.
#include <doctest/doctest.h>

#if SYNVIS_WITH_EMBREE

#include <synvis/default_scene.hpp>
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_test_fixtures.hpp"
#include "tests/truth/embree_truth.hpp"

using namespace synvis;
using synvis::testing::Evaluation;

TEST_SUITE("backends") {

TEST_CASE("default scene: the figure's counts match ray-cast truth at eye_x 0, 5 and 20") {
    SKIP_WITHOUT_GL();
    const std::vector<float> eye_positions = {0.0f, 5.0f, 20.0f};
    const std::vector<Scene> scenes = synvis::testing::defaultScenesAt(eye_positions);
    const std::vector<std::vector<Evaluation>> evaluations =
        synvis::testing::evaluateEveryCombination(synvis::testing::scenePointers(scenes));

    for (std::size_t i = 0; i < scenes.size(); ++i) {
        const float eye_x = eye_positions[i];
        INFO("default scene at eye_x = ", eye_x);
        Result<truth::TruthCounts> rays = truth::embreeTruth(scenes[i], scenes[i].observers.front());
        REQUIRE_MESSAGE(rays.ok(), (rays.ok() ? std::string() : rays.error().message));
        const truth::TargetTruth* figure = rays->find("figure");
        REQUIRE(figure != nullptr);
        REQUIRE_FALSE(evaluations[i].empty());
        const TargetResult* measured = synvis::testing::findTarget(evaluations[i].front().result, "figure");
        REQUIRE(measured != nullptr);
        MESSAGE("eye_x ", eye_x, ": truth total ", figure->total, " (+-", figure->total_ambiguous, ") visible ",
                figure->visible, " (+-", figure->visible_ambiguous, "); ", evaluations[i].front().combination.label(),
                " total ", measured->total, " visible ", measured->visible, " hidden ", measured->hidden,
                " visible_fraction ", measured->visible_fraction);

        synvis::testing::checkAgainstTruth(evaluations[i], *rays);
        synvis::testing::checkIdenticalAcrossCombinations(evaluations[i]);

        // The scene's stated intent (default_scene.hpp): on the truth, and where the brief of the scene
        // is a fraction, on every combination too.
        CHECK(figure->total > 1000);
        for (const Evaluation& e : evaluations[i]) {
            INFO(e.combination.label());
            const TargetResult* t = synvis::testing::findTarget(e.result, "figure");
            REQUIRE(t != nullptr);
            if (eye_x == 5.0f) {
                CHECK(t->visible_fraction > 0.3);
                CHECK(t->visible_fraction < 0.7);
            }
            if (eye_x == 20.0f) CHECK(t->visible <= figure->visible_ambiguous);
        }
        if (eye_x == 0.0f) CHECK(figure->visible == figure->total);
        if (eye_x == 20.0f) CHECK(figure->visible == 0);
    }
}

}  // TEST_SUITE("backends")

#endif  // SYNVIS_WITH_EMBREE
