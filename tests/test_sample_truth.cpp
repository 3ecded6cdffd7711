// Samples against rays through the same points: for the accuracy bench's scenes of box figures (the
// default scene's figure half behind its wall, figures from 150 to 1800 units away, two half behind
// walls), every target's count in samples equals Embree's rays cast through those very points of
// every pixel, on the regular grid (1, 4, 16 samples) and multisampled at the context's positions.
// So what `synvis bench accuracy` measures against its denser truth is the pattern's sampling
// error alone, not a difference between raster and rays.
#include <doctest/doctest.h>

#if SYNVIS_WITH_EMBREE
#include <string>
#include <vector>

#include <synvis/session.hpp>

#include "core/query/session_access.hpp"
#include "core/rhi/device_declaration.hpp"
#include "examples/synvis/accuracy_suite.hpp"
#include "raycast/embree_scene.hpp"
#include "raycast/pixel_rays.hpp"
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_skips.hpp"

using namespace synvis;

namespace {

// How one configuration samples a pixel, for synvis and for the rays alike.
struct Sampling {
    std::string name;
    int samples = 1;
    SamplePattern pattern = SamplePattern::Grid;
    raycast::PixelRayOptions rays;
};

void checkAgainstRays(Session& session, const cli::AccuracyScene& scene, const Sampling& sampling, int size) {
    Observer observer = scene.scene.observers.front();
    observer.width = observer.height = size;
    auto built = raycast::EmbreeScene::build(scene.scene);
    REQUIRE_MESSAGE(built.ok(), built.error().message);
    raycast::PixelRayOptions options = sampling.rays;
    options.whole_view = false;
    auto rays = raycast::castPixelRays(**built, observer, options);
    REQUIRE_MESSAGE(rays.ok(), rays.error().message);
    REQUIRE(session.setScene(scene.scene).ok());
    for (Algorithm algorithm : {Algorithm::FalseColor, Algorithm::Hazy}) {
        QueryOptions query;
        query.samples = sampling.samples;
        query.sample_pattern = sampling.pattern;
        Result<QueryResult> counted = session.evaluate(observer, algorithm, query);
        REQUIRE_MESSAGE(counted.ok(), counted.error().message);
        REQUIRE(counted->targets.size() == rays->targets.size());
        for (std::size_t k = 0; k < rays->targets.size(); ++k) {
            const raycast::PixelRayTarget& truth = rays->targets[k];
            const TargetResult& t = counted->targets[k];
            INFO(scene.name, " / ", truth.name, ", ", sampling.name, ", ", algorithmName(algorithm), " at ", size,
                 ": rays ", truth.total, " total, ", truth.clear, " clear, ", truth.reached, " reached; counted ",
                 t.total, " / ", t.visible, " / ", t.hazy);
            CHECK(t.total == truth.total);
            if (algorithm == Algorithm::FalseColor) CHECK(t.visible == truth.clear);
            if (algorithm == Algorithm::Hazy) CHECK(t.visible + t.hazy == truth.reached);
        }
    }
}

}  // namespace

TEST_SUITE("samples-gl") {
    TEST_CASE("counts in samples equal rays through the same points: the regular grid and the context's multisample positions") {
        SKIP_WITHOUT_GL();
        std::vector<std::string> skipped;
        std::vector<cli::AccuracyScene> scenes;
        for (cli::AccuracyScene& scene : cli::accuracySuite({}, skipped))
            if (scene.name == "default" || scene.name == "far") scenes.push_back(std::move(scene));
        REQUIRE(scenes.size() == 2);
        auto session = testing::requireSession("egl", "fbo-mrt", 512, 512);
        std::vector<Sampling> samplings;
        for (int s : {1, 2, 4}) {
            Sampling grid{"grid " + std::to_string(s) + "x" + std::to_string(s), s * s, SamplePattern::Grid, {}};
            grid.rays.supersampling = s;
            samplings.push_back(grid);
        }
        for (const rhi::MultisamplePattern& p : SessionAccess::device(*session).declaration().multisample) {
            Sampling multisampled{std::to_string(p.samples) + " multisampled", p.samples, SamplePattern::Multisample, {}};
            for (const auto& at : p.positions) multisampled.rays.positions.push_back({at[0], at[1]});
            samplings.push_back(multisampled);
        }
        REQUIRE(samplings.size() > 3);  // llvmpipe multisamples 4
        for (const cli::AccuracyScene& scene : scenes)
            for (const Sampling& sampling : samplings)
                for (int size : {128, 256}) checkAgainstRays(*session, scene, sampling, size);
    }
}

#endif  // SYNVIS_WITH_EMBREE
