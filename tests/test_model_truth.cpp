// Real meshes (the Stanford bunny, Keenan Crane's textured Spot) partly behind obstacles, against
// one Embree ray per pixel centre. Pixels allowed to differ from the truth: those whose five rays
// (centre, +-0.02 px in x and y) disagree, i.e. centres on a silhouette or obstacle edge that GL's
// tie-breaking decides. A mesh has thousands of silhouette edges, so the tolerance is larger here
// than in the planar tests, but it is still only pixels the truth itself cannot decide.
#include <doctest/doctest.h>

#if SYNVIS_WITH_EMBREE

#include <sys/stat.h>

#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/scene/image_io.hpp"
#include "core/scene/mesh_primitives.hpp"
#include "core/scene/obj_loader.hpp"
#include "examples/synvis/accuracy_suite.hpp"
#include "tests/support/every_combination.hpp"
#include "tests/support/observers.hpp"
#include "tests/truth/embree_truth.hpp"

using namespace synvis;
using synvis::testing::Evaluation;

namespace {

const std::string kModelDir = SYNVIS_SOURCE_DIR "/data/models";

bool fileExists(const std::string& path) {
    struct stat info;
    return ::stat(path.c_str(), &info) == 0;
}

void addLightsAndObserver(Scene& scene) {
    cli::addLights(scene);
    scene.observers.push_back(
        synvis::testing::observerLookingAt({0.0f, 6.0f, -60.0f}, {0.0f, 0.0f, 0.0f}, 30.0f, 256, 256, 0.5f, 1000.0f));
}

// The bunny, 20 units across, with a crate in front of its right-hand part.
Result<Scene> bunnyScene() {
    Result<MeshData> bunny = loadObjMesh(kModelDir + "/stanford-bunny.obj");
    if (!bunny) return bunny.error();
    Scene scene;
    scene.source = "<bunny behind a crate>";
    const glm::mat4 place = cli::placeMesh(*bunny, {0, 0, 0}, 20.0f, 200.0f);
    cli::addObject(scene, "bunny", std::move(*bunny), cli::addMaterial(scene, "fur", {0.80f, 0.62f, 0.40f}), true, place);
    cli::addObject(scene, "crate", makeBox({10, 14, 4}), cli::addMaterial(scene, "crate", {0.20f, 0.30f, 0.75f}), false,
              glm::translate(glm::mat4(1.0f), glm::vec3(-7.0f, -4.0f, -18.0f)));
    addLightsAndObserver(scene);
    return scene;
}

// Spot, textured with its own texture, 20 units long, half behind a quad.
Result<Scene> spotScene() {
    Result<MeshData> spot = loadObjMesh(kModelDir + "/spot.obj");
    if (!spot) return spot.error();
    Result<Image> texture = loadImageRgba8(kModelDir + "/spot_texture.png");
    if (!texture) return texture.error();
    Scene scene;
    scene.source = "<textured spot behind a quad>";
    scene.images.push_back(std::move(*texture));
    const glm::mat4 place = cli::placeMesh(*spot, {0, 0, 0}, 20.0f, 100.0f);
    cli::addObject(scene, "spot", std::move(*spot), cli::addMaterial(scene, "spot", glm::vec3(1.0f), 0), true, place);
    // Saturated magenta: no shade of the texture comes within 2/255 of it in every channel.
    cli::addObject(scene, "fence", makeQuad(9.0f, 30.0f), cli::addMaterial(scene, "fence", {1.0f, 0.0f, 1.0f}), false,
              glm::translate(glm::mat4(1.0f), glm::vec3(-6.0f, 0.0f, -15.0f)));
    addLightsAndObserver(scene);
    return scene;
}

}  // namespace

TEST_SUITE("backends") {

TEST_CASE("real meshes partly behind obstacles match ray-cast truth in every combination") {
    if (!fileExists(kModelDir + "/stanford-bunny.obj") || !fileExists(kModelDir + "/spot.obj"))
        SYNVIS_SKIP("the test meshes stanford-bunny.obj and spot.obj are not in " + kModelDir);
    SKIP_WITHOUT_GL();
    Result<Scene> bunny = bunnyScene();
    REQUIRE_MESSAGE(bunny.ok(), (bunny.ok() ? std::string() : bunny.error().message));
    Result<Scene> spot = spotScene();
    REQUIRE_MESSAGE(spot.ok(), (spot.ok() ? std::string() : spot.error().message));

    const std::vector<const Scene*> scenes = {&*bunny, &*spot};
    const std::vector<std::vector<Evaluation>> evaluations = synvis::testing::evaluateEveryCombination(scenes);
    const char* target_names[] = {"bunny", "spot"};
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        INFO("scene: ", scenes[i]->source);
        Result<truth::TruthCounts> rays = truth::embreeTruth(*scenes[i], scenes[i]->observers.front());
        REQUIRE_MESSAGE(rays.ok(), (rays.ok() ? std::string() : rays.error().message));
        const truth::TargetTruth* t = rays->find(target_names[i]);
        REQUIRE(t != nullptr);
        REQUIRE_FALSE(evaluations[i].empty());
        const TargetResult* measured = synvis::testing::findTarget(evaluations[i].front().result, target_names[i]);
        REQUIRE(measured != nullptr);
        MESSAGE(std::string(target_names[i]), ": truth total ", t->total, " (+-", t->total_ambiguous, ") visible ", t->visible,
                " (+-", t->visible_ambiguous, "); ", evaluations[i].front().combination.label(), " total ",
                measured->total, " visible ", measured->visible);
        // The scenes are what they say: a large target, partly but not mostly hidden.
        CHECK(t->total > 5000);
        CHECK(t->visible > 0.3 * t->total);
        CHECK(t->visible < 0.9 * t->total);
        // The truth undecided on a small share only, or the comparison would prove little.
        CHECK(t->total_ambiguous < t->total / 20);
        CHECK(t->visible_ambiguous < t->total / 20);

        synvis::testing::checkAgainstTruth(evaluations[i], *rays);
        synvis::testing::checkIdenticalAcrossCombinations(evaluations[i]);
    }
}

}  // TEST_SUITE("backends")

#endif  // SYNVIS_WITH_EMBREE
