// Samples against rays through the same points: for the accuracy bench's scenes of box figures (the
// default scene's figure half behind its wall; figures from 150 to 1800 units away, two half behind
// walls; docs/scenes/effects.json's figures behind glass, a cut-out net, a wall and a screen), every
// target's count in samples equals Embree's rays cast through those very points of every pixel, on
// the regular grid (1, 4, 16 samples) and multisampled at the context's positions. So what
// `synvis bench accuracy` measures against its denser truth is the pattern's sampling error alone,
// not a difference between raster and rays.
#include <doctest/doctest.h>

#if SYNVIS_WITH_EMBREE
#include <algorithm>
#include <cstdint>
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

// effects.json puts figure edges exactly through rows of sample points (whole and half units seen
// from a round distance): there the rasteriser's tie rule and the ray's float arithmetic may settle
// them either way, a few samples per edge: at most 1 in 2000 here. The other scenes' edges do not,
// and count exactly alike.
std::uint64_t tiesAllowed(const cli::AccuracyScene& scene, std::uint64_t total) {
    return scene.name == "effects" ? std::max<std::uint64_t>(3, total / 2000) : 0;
}

std::uint64_t apart(std::uint64_t a, std::uint64_t b) { return a > b ? a - b : b - a; }

void checkAgainstRays(Session& session, const cli::AccuracyScene& scene, const Sampling& sampling, int size) {
    Observer observer = scene.scene.observers.front();
    observer.width = observer.height = size;
    auto built = raycast::EmbreeScene::build(scene.scene);
    REQUIRE_MESSAGE(built.ok(), (built.ok() ? "" : built.error().message));
    raycast::PixelRayOptions options = sampling.rays;
    options.whole_view = false;
    auto rays = raycast::castPixelRays(**built, observer, options);
    REQUIRE_MESSAGE(rays.ok(), (rays.ok() ? "" : rays.error().message));
    REQUIRE(session.setScene(scene.scene).ok());
    for (Algorithm algorithm : {Algorithm::FalseColor, Algorithm::Hazy}) {
        const std::string algorithm_name = algorithmName(algorithm);  // INFO keeps a reference
        QueryOptions query;
        query.samples = sampling.samples;
        query.sample_pattern = sampling.pattern;
        Result<QueryResult> counted = session.evaluate(observer, algorithm, query);
        REQUIRE_MESSAGE(counted.ok(), (counted.ok() ? "" : counted.error().message));
        REQUIRE(counted->targets.size() == rays->targets.size());
        for (std::size_t k = 0; k < rays->targets.size(); ++k) {
            const raycast::PixelRayTarget& truth = rays->targets[k];
            const TargetResult& t = counted->targets[k];
            INFO(scene.name, " / ", truth.name, ", ", sampling.name, ", ", algorithm_name, " at ", size,
                 ": rays ", truth.total, " total, ", truth.clear, " clear, ", truth.reached, " reached; counted ",
                 t.total, " / ", t.visible, " / ", t.hazy);
            const std::uint64_t ties = tiesAllowed(scene, truth.total);
            CHECK(apart(t.total, truth.total) <= ties);
            if (algorithm == Algorithm::FalseColor) CHECK(apart(t.visible, truth.clear) <= ties);
            // Hazy's visible and hazy together are the samples whose first opaque surface is the
            // target: behind the glass pane and the net's kept texels too (per sample, multisampled:
            // cut-out surfaces are shaded per sample where the context has sample shading).
            if (algorithm == Algorithm::Hazy) CHECK(apart(t.visible + t.hazy, truth.reached) <= ties);
        }
    }
}

}  // namespace

TEST_SUITE("samples-gl") {
    TEST_CASE("counts in samples equal rays through the same points: the regular grid and the context's multisample positions") {
        SKIP_WITHOUT_GL();
        std::vector<std::string> skipped;
        std::vector<cli::AccuracyScene> scenes;
        cli::SuiteOptions suite;
        suite.scenes_dir = SYNVIS_SOURCE_DIR "/docs/scenes";
        for (cli::AccuracyScene& scene : cli::accuracySuite(suite, skipped))
            if (scene.name == "default" || scene.name == "far" || scene.name == "effects") scenes.push_back(std::move(scene));
        REQUIRE(scenes.size() == 3);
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
