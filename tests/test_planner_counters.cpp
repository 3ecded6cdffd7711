// The planner seen from the device's counters: a 32-target view where 28 targets cannot be seen
// costs the work of 4, and gives the same counts as the unplanned run that draws everything.
#include <doctest/doctest.h>

#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/scene/mesh_primitives.hpp"
#include "core/rhi/rhi.hpp"
#include <synvis/session.hpp>
#include "core/query/session_access.hpp"
#include "tests/support/every_combination.hpp"

using namespace synvis;

namespace {

void addBox(Scene& scene, const std::string& name, glm::vec3 at, float size) {
    Object o;
    o.name = name;
    o.mesh = int(scene.meshes.size());
    o.material = 0;
    o.target = true;
    o.model = glm::translate(glm::mat4(1.0f), at);
    scene.meshes.push_back(makeBox(glm::vec3(size)));
    scene.objects.push_back(o);
}

// 4 boxes in view; 10 beside, above, below or past far; 9 behind the eye; 9 tiny and far away,
// between pixel centres (a 0.002-unit box 4000 units away projects to a few thousandths of a pixel).
Scene thirtyTwoTargets() {
    Scene scene;
    scene.source = "<32 targets>";
    Material m;
    m.name = "grey";
    scene.materials.push_back(m);
    Observer eye;
    eye.width = 256;
    eye.height = 256;
    scene.observers.push_back(eye);
    for (int i = 0; i < 4; ++i) addBox(scene, "seen " + std::to_string(i), {float(i) * 12.0f - 18.0f, 0.0f, 0.0f}, 6.1f);
    for (int i = 0; i < 10; ++i) {
        const float s = float(i + 1);
        const glm::vec3 at[] = {{300.0f * s, 0, 0}, {-300.0f * s, 0, 0}, {0, 200.0f * s, 0}, {0, -200.0f * s, 0},
                                {0, 0, 6000.0f * s}};
        addBox(scene, "off-screen " + std::to_string(i), at[i % 5], 5.0f);
    }
    for (int i = 0; i < 9; ++i)
        addBox(scene, "behind " + std::to_string(i), {float(i - 4) * 10.0f, 0.0f, -130.0f - float(i) * 20.0f}, 5.0f);
    for (int i = 0; i < 9; ++i)
        addBox(scene, "speck " + std::to_string(i), {float(i - 4) * 9.37f + 0.41f, 13.3f, 4000.0f}, 0.002f);
    return scene;
}

}  // namespace

TEST_SUITE("backends") {
    TEST_CASE("a 32-target view where 28 cannot be seen costs the work of 4, with the unplanned counts") {
        SKIP_WITHOUT_GL();
        const Scene scene = thirtyTwoTargets();
        REQUIRE(scene.targetIndices().size() == 32);
        for (const std::string backend : {"fbo-mrt", "cpu-readback"}) {
            CAPTURE(backend);
            const std::unique_ptr<Session> session = synvis::testing::requireSession("egl", backend);
            REQUIRE(session->setScene(scene));
            rhi::Device& device = synvis::SessionAccess::device(*session);
            for (Algorithm algorithm : allAlgorithms()) {
                CAPTURE(algorithmName(algorithm));
                QueryOptions planned, unplanned;
                unplanned.plan = false;
                REQUIRE(session->evaluate(scene.observers[0], algorithm, planned));  // warm-up: allocations
                device.resetCounters();
                auto a = session->evaluate(scene.observers[0], algorithm, planned);
                REQUIRE(a);
                const rhi::Counters with_plan = device.counters();
                device.resetCounters();
                auto b = session->evaluate(scene.observers[0], algorithm, unplanned);
                REQUIRE(b);
                const rhi::Counters without_plan = device.counters();

                int seen = 0;
                for (std::size_t i = 0; i < 32; ++i) {
                    CAPTURE(a->targets[i].name);
                    CHECK(a->targets[i].total == b->targets[i].total);
                    CHECK(a->targets[i].visible == b->targets[i].visible);
                    CHECK(a->targets[i].hazy == b->targets[i].hazy);
                    seen += a->targets[i].total > 0;
                    CHECK((a->targets[i].status == synvis::TargetStatus::Ok) == (i < 4));
                }
                CHECK(seen == 4);
                // The scene pass draws only the 4 boxes in view, once per attachment (cpu-readback
                // emulates MRT): colour for color, IDs for false-color, and both for hazy (nothing here
                // is translucent, fogged or shadowed, so hazy compares as false-colour, by IDs, and keeps
                // the shaded colour for its contrast). Each box is then drawn alone once per attachment:
                // colour + ID for color, ID only for false-color and hazy.
                const long long scene_passes = algorithm == Algorithm::Hazy ? 2 : 1;
                const long long per_target_passes = algorithm == Algorithm::Color ? 2 : 1;
                if (backend == "cpu-readback") {
                    CHECK(with_plan.draw_calls == 4 * scene_passes + 4 * per_target_passes);
                    CHECK(with_plan.passes == scene_passes + 4 * per_target_passes);
                } else {
                    // Scene and target draws, plus at least the full-screen compare of 4 targets.
                    CHECK(with_plan.draw_calls >= 4 + 4);
                    CHECK(with_plan.passes >= 1 + 4 * 2);
                }
                CHECK(with_plan.draw_calls * 4 < without_plan.draw_calls);
                CHECK(with_plan.pixels_touched * 8 < without_plan.pixels_touched);
            }
        }
    }
}
