// QueryOptions::pass_images: the pictures a host gets in memory are those --dump-images writes, they
// come without a dump folder too, and they show what the counts say.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>

#include <synvis/default_scene.hpp>
#include <synvis/pass_image.hpp>
#include <synvis/session.hpp>
#include "core/scene/image_io.hpp"
#include "tests/support/gl_test_fixtures.hpp"

namespace {

namespace fs = std::filesystem;

std::map<std::string, synvis::PassImage> evaluateWithSink(synvis::Session& session, const synvis::Observer& observer,
                                                          synvis::Algorithm algorithm, const std::string& dir,
                                                          synvis::QueryResult& result) {
    std::map<std::string, synvis::PassImage> pictures;
    synvis::QueryOptions options;
    options.dump_images_dir = dir;
    options.pass_images = [&](const synvis::PassImage& image) { pictures[image.what] = image; };
    auto evaluated = session.evaluate(observer, algorithm, options);
    REQUIRE_MESSAGE(evaluated.ok(), (evaluated.ok() ? "" : evaluated.error().message));
    result = *evaluated;
    return pictures;
}

}  // namespace

TEST_SUITE("library-gl") {
    TEST_CASE("QueryOptions::pass_images hands over the pictures --dump-images writes, and they match the counts") {
        SKIP_WITHOUT_GL();
        auto session = synvis::Session::create({});
        REQUIRE(session.ok());
        const synvis::Scene scene = synvis::defaultScene(5.0f);  // the figure about half behind the wall
        REQUIRE((*session)->setScene(scene).ok());
        const synvis::Observer& observer = scene.observers.at(0);
        const fs::path dir = synvis::testing::scratchDir() / "pass-images";
        fs::create_directories(dir);

        for (synvis::Algorithm algorithm : {synvis::Algorithm::Color, synvis::Algorithm::FalseColor}) {
            const std::string name = synvis::algorithmName(algorithm);
            CAPTURE(name);
            synvis::QueryResult with_files, sink_only, plain;
            const auto pictures = evaluateWithSink(**session, observer, algorithm, dir.string(), with_files);
            const auto again = evaluateWithSink(**session, observer, algorithm, "", sink_only);
            auto evaluated = (*session)->evaluate(observer, algorithm);
            REQUIRE(evaluated.ok());
            plain = *evaluated;
            REQUIRE(plain.targets.size() == 1);
            const synvis::TargetResult& figure = plain.targets[0];
            REQUIRE(figure.hidden > 0);
            // Asking for pictures changes no count.
            CHECK(with_files.targets[0].visible == figure.visible);
            CHECK(sink_only.targets[0].visible == figure.visible);
            CHECK(sink_only.targets[0].total == figure.total);

            CHECK(pictures.count("visible") == 1);
            CHECK(pictures.count("figure-target-only") == 1);
            CHECK(pictures.count(algorithm == synvis::Algorithm::Color ? "scene" : "false-color") == 1);
            CHECK(again.size() == pictures.size());
            for (const auto& entry : pictures) {
                const std::string& what = entry.first;  // named: clang's CAPTURE cannot take a structured binding
                const auto& picture = entry.second;
                CAPTURE(what);
                CHECK(picture.observer == observer.name);
                CHECK(picture.algorithm == name);
                REQUIRE(picture.width == observer.width);
                REQUIRE(picture.height == observer.height);
                REQUIRE(picture.rgba.size() == std::size_t(picture.width) * std::size_t(picture.height) * 4);
                // The file --dump-images wrote is the same picture, upright (the sink's rows are bottom-up).
                auto file = synvis::loadImageRgba8((dir / (observer.name + "-" + name + "-" + what + ".png")).string());
                REQUIRE_MESSAGE(file.ok(), (file.ok() ? "" : file.error().message));
                const std::size_t row = std::size_t(picture.width) * 4;
                std::size_t differing_rows = 0;
                for (int y = 0; y < picture.height; ++y) {
                    const std::uint8_t* sunk = &picture.rgba[std::size_t(y) * row];
                    differing_rows += !std::equal(sunk, sunk + row, &file->rgba[std::size_t(picture.height - 1 - y) * row]);
                }
                CHECK(differing_rows == 0);
                REQUIRE(again.count(what) == 1);
                CHECK(again.at(what).rgba == picture.rgba);
            }
            // The visible surface: green where visible, red where covered but hidden.
            std::uint64_t green = 0, red = 0;
            const std::vector<std::uint8_t>& classes = pictures.at("visible").rgba;
            for (std::size_t i = 0; i < classes.size(); i += 4) {
                green += classes[i] == 0 && classes[i + 1] == 220 && classes[i + 2] == 0;
                red += classes[i] == 200 && classes[i + 1] == 0 && classes[i + 2] == 0;
            }
            CHECK(green == figure.visible);
            CHECK(red == figure.hidden);
        }
    }
}
