// Pass pictures from a batched frame: every observer's pictures are those one query at a time hands
// out, bit for bit (the whole scene, its IDs, its depth, each target alone, the visible surfaces),
// without the frame falling back to one at a time; the depth picture shows nothing where the scene's
// IDs show nothing, two attachments written by different means.
#include <doctest/doctest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <synvis/scene_file.hpp>
#include <synvis/session.hpp>

#include "tests/support/every_combination.hpp"
#include "tests/support/gl_skips.hpp"
#include "tests/support/gl_test_fixtures.hpp"

namespace {

using Pictures = std::map<std::pair<std::string, std::string>, synvis::PassImage>;  // (observer, what)

Pictures framePictures(synvis::Session& session, const std::vector<synvis::Observer>& observers,
                       synvis::Algorithm algorithm, bool batch, synvis::FrameResult& frame) {
    Pictures pictures;
    synvis::FrameOptions options;
    options.batch = batch;
    options.pass_images = [&](const synvis::PassImage& image) { pictures[{image.observer, image.what}] = image; };
    auto evaluated = session.evaluateFrame(observers, algorithm, options);
    REQUIRE_MESSAGE(evaluated.ok(), (evaluated.ok() ? "" : evaluated.error().message));
    frame = std::move(*evaluated);
    return pictures;
}

}  // namespace

TEST_SUITE("library-gl") {
    TEST_CASE("a batched frame hands out the pictures one query at a time does, depth included, bit for bit") {
        SKIP_WITHOUT_GL();
        auto loaded = synvis::loadSceneFile(SYNVIS_SOURCE_DIR "/docs/scenes/patrol.json");
        REQUIRE(loaded.ok());
        const synvis::Scene scene = *loaded;
        REQUIRE(scene.observers.size() >= 3);
        int combinations = 0;
        for (const auto& [context, backend] : std::vector<std::pair<std::string, std::string>>{
                 {"egl", "fbo-mrt"}, {"egl", "cpu-readback"}, {"osmesa", "rtt-copy"}}) {
            if (!synvis::testing::probeContext(context).works) continue;
            auto session = synvis::testing::requireSession(context, backend, 64, 64);
            REQUIRE(session->setScene(scene).ok());
            ++combinations;
            for (synvis::Algorithm algorithm :
                 {synvis::Algorithm::FalseColor, synvis::Algorithm::Color, synvis::Algorithm::Hazy}) {
                const std::string label = context + "/" + backend + " " + synvis::algorithmName(algorithm);
                CAPTURE(label);
                synvis::FrameResult batched, one_by_one;
                const Pictures from_frame = framePictures(*session, scene.observers, algorithm, true, batched);
                const Pictures reference = framePictures(*session, scene.observers, algorithm, false, one_by_one);
                CHECK(batched.batched);  // pictures no longer send a frame one at a time
                CHECK_FALSE(one_by_one.batched);
                REQUIRE(batched.observers.size() == one_by_one.observers.size());
                for (std::size_t o = 0; o < batched.observers.size(); ++o)
                    for (std::size_t t = 0; t < batched.observers[o].targets.size(); ++t) {
                        CHECK(batched.observers[o].targets[t].visible == one_by_one.observers[o].targets[t].visible);
                        CHECK(batched.observers[o].targets[t].total == one_by_one.observers[o].targets[t].total);
                    }
                // The same pictures, each the same to the byte.
                std::vector<std::string> names, reference_names;
                for (const auto& entry : from_frame) names.push_back(entry.first.first + "/" + entry.first.second);
                for (const auto& entry : reference) reference_names.push_back(entry.first.first + "/" + entry.first.second);
                CHECK(names == reference_names);
                for (const auto& entry : reference) {
                    const std::string what = entry.first.first + "/" + entry.first.second;
                    CAPTURE(what);
                    const auto found = from_frame.find(entry.first);
                    REQUIRE(found != from_frame.end());
                    CHECK(found->second.width == entry.second.width);
                    CHECK(found->second.height == entry.second.height);
                    CHECK(found->second.rgba == entry.second.rgba);
                }
                for (const synvis::Observer& observer : scene.observers) {
                    CAPTURE(observer.name);
                    REQUIRE(reference.count({observer.name, "depth"}) == 1);
                    if (algorithm != synvis::Algorithm::FalseColor) continue;
                    // Depth is drawn only where the ID picture shows something drawn (translucent
                    // surfaces write IDs but no depth, so the converse does not hold).
                    const auto& depth = reference.at({observer.name, "depth"}).rgba;
                    const auto& ids = reference.at({observer.name, "false-color"}).rgba;
                    REQUIRE(depth.size() == ids.size());
                    std::size_t drawn = 0, depth_only = 0;
                    for (std::size_t i = 0; i < depth.size(); i += 4) {
                        const bool empty_depth = depth[i] == 0;
                        const bool empty_id = ids[i] == 0 && ids[i + 1] == 0 && ids[i + 2] == 0;
                        depth_only += !empty_depth && empty_id;
                        drawn += !empty_depth;
                    }
                    CHECK(drawn > 0);
                    CHECK(depth_only == 0);
                }
            }
        }
        if (combinations == 0) SYNVIS_SKIP("neither egl nor osmesa gives a context here");
    }
}
