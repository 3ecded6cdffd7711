// The reductions of issue 5 beside the ones before them: compute (atomics into a per-target
// histogram, read once per frame), mipmap (glGenerateMipmap of a zero-padded power-of-two RGBA32F
// texture, after a self-test), cpu through pixel buffer objects and without them, and occlusion
// queries answered once per frame. Every one against independent truth (analytic for planar scenes,
// the hazy truth for panes and fog) and against pingpong:1; odd and NPOT sizes; many targets in one
// frame; a 4096x4096 whole-view target (2^24 pixels); and the refusals where a capability is missing.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/counting/compute_counting.hpp"
#include "core/counting/mipmap_counting.hpp"
#include "core/counting/readback_counting.hpp"
#include "core/rhi/rhi.hpp"
#include <synvis/session.hpp>
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_test_fixtures.hpp"
#include "tests/truth/analytic_truth.hpp"
#include "tests/truth/hazy_truth.hpp"
#include "core/query/session_access.hpp"

using namespace synvis;
using namespace synvis::truth;
using namespace synvis::testing;

namespace {

// A reduction and the capability mask it runs under ("cpu" with and without PBOs).
struct Strategy {
    std::string reduction, disable;
    std::string label() const { return disable.empty() ? reduction : reduction + " --disable " + disable; }
};

const std::vector<Strategy> kStrategies = {{"pingpong:1", ""}, {"compute", ""}, {"mipmap", ""}, {"cpu", ""},
                                           {"cpu", "pixel_buffer_object"},  {"occlusion", ""}};
const Algorithm kAllAlgorithms[] = {Algorithm::Color, Algorithm::FalseColor, Algorithm::Hazy};

// Every strategy (one session per capability mask) on `scene` in `algorithms`, with the encoding
// each is documented to use.
std::vector<Evaluation> evaluateStrategies(const Scene& scene, const std::vector<Algorithm>& algorithms) {
    const Observer& observer = scene.observers.front();
    std::vector<Evaluation> out;
    for (const std::string& disable : {std::string(), std::string("pixel_buffer_object")}) {
        std::unique_ptr<Session> session = requireSession("egl", "fbo-mrt", observer.width, observer.height, disable);
        REQUIRE(session->setScene(scene).ok());
        const std::string choices = synvis::SessionAccess::device(*session).choices();
        if (disable.empty())
            CHECK(choices.find("into pixel buffer objects") != std::string::npos);
        else
            CHECK(choices.find("no pixel buffer objects") != std::string::npos);
        for (const Strategy& strategy : kStrategies) {
            if (strategy.disable != disable) continue;
            for (Algorithm algorithm : algorithms) {
                const Combination combination{"egl", "fbo-mrt", algorithm, strategy.label()};
                INFO(combination.label(), " on ", scene.source);
                QueryOptions query;
                query.reduction = *parseReduction(strategy.reduction);
                synvis::SessionAccess::device(*session).resetCounters();
                Result<QueryResult> result = session->evaluate(observer, algorithm, query);
                REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().message));
                CHECK(result->reduction == query.reduction.name());
                // Histograms and query answers come back without a single pixel read back. What a
                // colour or hazy query reads is the apparent contrast's: in each target's rectangle, the
                // scene's colour and the classes of one compare more (outside the strategy; a class
                // texel of the integer encoding counts as up to two pixels), never the view.
                if (strategy.reduction == "compute" || strategy.reduction == "occlusion") {
                    const std::uint64_t read = synvis::SessionAccess::device(*session).counters().pixels_read_back;
                    std::uint64_t rectangles = 0;
                    for (const TargetResult& t : result->targets) rectangles += std::uint64_t(t.screen_rect.area());
                    if (algorithm != Algorithm::FalseColor) {  // colour and hazy draw a shaded scene
                        CHECK(read > 0);
                        CHECK(read <= 3 * rectangles);
                    } else {
                        CHECK(read == 0);
                    }
                }
                if (strategy.reduction == "compute") CHECK(result->count_encoding == "atomic-uint64");
                if (strategy.reduction == "mipmap") CHECK(result->count_encoding == "float32-mipmap");
                out.push_back({combination, std::move(*result)});
            }
        }
    }
    return out;
}

// The same counts and (integer sums underneath) the same mean colour difference as the first.
void checkSameAsFirst(const std::vector<Evaluation>& evaluations) {
    REQUIRE(evaluations.size() > 1);
    checkIdenticalAcrossCombinations(evaluations);
    const Evaluation& reference = evaluations.front();
    for (const Evaluation& e : evaluations)
        for (std::size_t k = 0; k < e.result.targets.size(); ++k) {
            INFO(e.combination.label(), " vs ", reference.combination.label(), ", target ", e.result.targets[k].name);
            CHECK(e.result.targets[k].mean_color_difference == reference.result.targets[k].mean_color_difference);
        }
}

// Planar scenes with analytic truth, in every strategy: colour and false-colour.
void checkPlanarCase(const PlanarCase& c) {
    INFO("scene: ", c.name, " (", c.planar.observer.width, "x", c.planar.observer.height, ")");
    const std::vector<Evaluation> all = evaluateStrategies(c.scene, {Algorithm::Color, Algorithm::FalseColor});
    for (Algorithm algorithm : {Algorithm::Color, Algorithm::FalseColor}) {
        const std::vector<Evaluation> one = ofAlgorithm(all, algorithm);
        checkAgainstTruth(one, c.truth);
        checkSameAsFirst(one);
    }
}

PlanarCase planarCase(std::string name, std::vector<PlanarShape> shapes, int w, int h) {
    return makePlanarCase(std::move(name), {std::move(shapes), frontObserver(w, h)}, "reductions");
}

// ---- the hazy algorithm: panes and fog make hazy pixels with colour differences -----------------

HazyScene hazyScene(std::vector<HazyShape> shapes, int w, int h) {
    HazyScene s;
    s.shapes = std::move(shapes);
    s.lights = plainLights();
    s.observer = frontObserver(w, h);
    return s;
}

void checkHazyCase(const std::string& name, const HazyScene& hazy) {
    INFO("hazy scene: ", name);
    Scene scene = toSynvisScene(hazy);
    scene.source = "<reductions, hazy: " + name + ">";
    const HazyTruthCounts truth = hazyTruth(hazy);
    const std::vector<Evaluation> all = evaluateStrategies(scene, {Algorithm::Hazy});
    for (const Evaluation& e : all) {
        INFO(e.combination.label());
        REQUIRE(e.result.targets.size() == truth.targets.size());
        for (const HazyTargetTruth& expected : truth.targets) {
            const TargetResult* got = findTarget(e.result, expected.name);
            REQUIRE(got != nullptr);
            INFO("target ", expected.name, ": truth ", expected.total, "/", expected.visible, "/", expected.hazy,
                 "/", expected.hidden, ", library ", got->total, "/", got->visible, "/", got->hazy, "/",
                 got->hidden, " (total/visible/hazy/hidden), mean colour difference ", got->mean_color_difference,
                 " in [", expected.min_color_difference, ", ", expected.max_color_difference, "]");
            CHECK(withinAmbiguity(got->total, expected.total, expected.total_ambiguous));
            CHECK(withinAmbiguity(got->visible, expected.visible, expected.visible_ambiguous));
            CHECK(withinAmbiguity(got->hazy, expected.hazy, expected.hazy_ambiguous));
            CHECK(withinAmbiguity(got->hidden, expected.hidden, expected.hidden_ambiguous));
            if (got->hazy > 0) {
                CHECK(got->mean_color_difference >= expected.min_color_difference);
                CHECK(got->mean_color_difference <= expected.max_color_difference);
            }
        }
    }
    checkSameAsFirst(all);
}

const glm::dvec3 kTargetColor{0.90, 0.25, 0.05};
const glm::dvec3 kGlass{0.80, 0.90, 1.00};
const glm::dvec3 kWall{0.20, 0.30, 0.75};

// A pixel's worth of words: low words of covered, visible, hazy, difference, then high words.
std::vector<std::uint32_t> histogramWords(std::initializer_list<std::uint64_t> counts) {
    std::vector<std::uint32_t> words(kHistogramWordsPerTarget, 0);
    int c = 0;
    for (std::uint64_t v : counts) {
        words[std::size_t(c)] = std::uint32_t(v & 0xFFFFFFFFu);
        words[std::size_t(c) + 4] = std::uint32_t(v >> 32);
        ++c;
    }
    return words;
}

}  // namespace

// The counting arithmetic, no GL: suite "reductions". Every strategy on a context: "reductions-gl".
TEST_SUITE("reductions") {

TEST_CASE("mipmap plan: power-of-two padding and the level where fp32 stops being exact") {
    // Classes only (1 per pixel): every footprint up to 2^24 pixels is exact, so the top level.
    MipmapPlan p = planMipmap(511, 509, 1);
    CHECK(p.width == 512);
    CHECK(p.height == 512);
    CHECK(p.level == 9);
    CHECK(p.level_width == 1);
    CHECK(p.level_height == 1);
    CHECK(p.footprint == 512u * 512u);
    // With the colour difference (up to 255 per pixel) a footprint may hold 65536 pixels at most.
    p = planMipmap(511, 509, 255);
    CHECK(p.footprint == 65536u);
    CHECK(p.level == 8);
    CHECK(p.level_width == 2);
    CHECK(p.level_height == 2);
    // Thin NPOT rectangles pad one side only; levels stop halving the short side at 1.
    p = planMipmap(1000, 3, 1);
    CHECK(p.width == 1024);
    CHECK(p.height == 4);
    CHECK(p.level_width == 1);
    CHECK(p.level_height == 1);
    CHECK(p.footprint == 4096u);
    p = planMipmap(3, 1000, 255);
    CHECK(p.width == 4);
    CHECK(p.height == 1024);
    CHECK(p.footprint == 4096u);
    p = planMipmap(1, 1, 255);
    CHECK(p.level == 0);
    CHECK(p.footprint == 1u);
    // 4096 x 4096 is exactly 2^24: still one texel; 8192 x 8192 stops at 2 x 2.
    p = planMipmap(4096, 4096, 1);
    CHECK(p.level_width == 1);
    CHECK(p.footprint == 16777216u);
    p = planMipmap(8192, 8192, 1);
    CHECK(p.level_width == 2);
    CHECK(p.level_height == 2);
}

TEST_CASE("mipmap sums: whole counts are added, a fraction means the driver's averaging was not exact") {
    const MipmapPlan plan = planMipmap(4, 4, 1);  // one texel, footprint 16
    float texel[4] = {1.0f, 0.5f, 0.25f, 0.0f};   // 16, 8, 4, 0 pixels
    std::uint64_t sums[4] = {0, 0, 0, 0};
    REQUIRE(sumMipmapTexels(plan, reinterpret_cast<const std::uint8_t*>(texel), 16, sums).ok());
    CHECK(sums[0] == 16);
    CHECK(sums[1] == 8);
    CHECK(sums[2] == 4);
    CHECK(sums[3] == 0);
    texel[1] = 0.53f;  // 8.48 pixels: no whole count
    const Status inexact = sumMipmapTexels(plan, reinterpret_cast<const std::uint8_t*>(texel), 16, sums);
    REQUIRE_FALSE(inexact.ok());
    CHECK(inexact.error().message.find("not exact") != std::string::npos);
}

TEST_CASE("compute histogram: a carry out of a low word lands in its high word (64-bit counts)") {
    const std::uint64_t big = (std::uint64_t(1) << 32) + 7;  // past uint32
    std::vector<std::uint32_t> words = histogramWords({5, 4, 3, 2});
    const std::vector<std::uint32_t> second = histogramWords({big, 1, 0, 255ull * 70000ull * 70000ull});
    words.insert(words.end(), second.begin(), second.end());
    const ClassCounts a = histogramSlotCounts(words, 0);
    CHECK(a.covered == 5);
    CHECK(a.visible == 4);
    CHECK(a.hazy == 3);
    CHECK(a.difference_sum == 2);
    const ClassCounts b = histogramSlotCounts(words, 1);
    CHECK(b.covered == big);
    CHECK(b.difference_sum == 255ull * 70000ull * 70000ull);
}

TEST_CASE("cpu sum loop: channel sums of RGBA32UI texels in 64 bits") {
    std::vector<std::uint32_t> texels;
    std::uint64_t expected[4] = {0, 0, 0, 0};
    for (std::uint32_t i = 0; i < 1000; ++i)  // more than one block of the loop
        for (std::uint32_t c = 0; c < 4; ++c) {
            const std::uint32_t v = c == 3 ? 0xFFFFFFF0u - i : (i * 7 + c) % 2;
            texels.push_back(v);
            expected[c] += v;
        }
    std::uint64_t sums[4] = {0, 0, 0, 0};
    sumUint32Texels(reinterpret_cast<const std::uint8_t*>(texels.data()), texels.size() * 4, sums);
    for (int c = 0; c < 4; ++c) CHECK(sums[c] == expected[c]);
}

}  // TEST_SUITE("reductions")

TEST_SUITE("reductions-gl") {

TEST_CASE("every strategy equals the analytic truth and pingpong, colour and false-colour") {
    SKIP_WITHOUT_GL();
    SUBCASE("half behind a wall, 160x120") {
        checkPlanarCase(planarCase("half behind a wall", {tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall()}, 160, 120));
    }
    SUBCASE("NPOT 511x509") {
        checkPlanarCase(planarCase("NPOT 511x509", {tiltedCrate("crate", {0.3, 0.2, 0}, true), rightHalfWall()}, 511, 509));
    }
    SUBCASE("odd sizes: 1000x3, 3x1000 and 1x1 whole-view targets") {
        for (const auto& size : {std::pair<int, int>{1000, 3}, {3, 1000}, {1, 1}}) {
            checkPlanarCase(planarCase("a whole-view target " + std::to_string(size.first) + "x" + std::to_string(size.second),
                                       {rectangle("backdrop", {0, 0, 0}, {100, 100}, true),
                                        rectangle("strip", {3, 0, 2}, {1, 100}, false)},
                                       size.first, size.second));
        }
    }
}

TEST_CASE("cpu-readback reads back through a PBO and without one: the same counts, equal to the truth") {
    SKIP_WITHOUT_GL();
    const PlanarCase c = planarCase("NPOT 203x151", {tiltedCrate("crate", {0.3, 0.2, 0}, true), rightHalfWall()}, 203, 151);
    std::vector<Evaluation> results;
    for (const std::string& disable : {std::string(), std::string("pixel_buffer_object")}) {
        std::unique_ptr<Session> session = requireSession("egl", "cpu-readback", 203, 151, disable);
        const std::string choices = synvis::SessionAccess::device(*session).choices();
        INFO(choices);
        CHECK(choices.find(disable.empty() ? "into a pixel buffer object" : "no pixel buffer objects") != std::string::npos);
        REQUIRE(session->setScene(c.scene).ok());
        for (Algorithm algorithm : {Algorithm::Color, Algorithm::FalseColor}) {
            Result<QueryResult> result = session->evaluate(c.scene.observers.front(), algorithm);
            REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().message));
            results.push_back({{"egl", "cpu-readback", algorithm, "cpu " + disable}, std::move(*result)});
        }
    }
    checkAgainstTruth(results, c.truth);
    checkSameAsFirst({results[0], results[2]});
    checkSameAsFirst({results[1], results[3]});
}

TEST_CASE("many targets in one frame: one batched answer serves them all") {
    SKIP_WITHOUT_GL();
    // 5 x 4 crates, every other one half behind its own small wall: 20 targets of different sizes.
    std::vector<PlanarShape> shapes;
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 5; ++column) {
            const double x = -6.0 + 3.0 * column, y = -4.2 + 2.8 * row;
            const std::string name = "crate " + std::to_string(row) + "," + std::to_string(column);
            shapes.push_back(box(name, {x, y, -4.0 - 0.5 * column}, {0.8 + 0.1 * row, 0.6, 0.5}, true,
                                 {20.0 + 5 * row, 30.0 + 7 * column, 0}));
            if ((row + column) % 2 == 0)
                shapes.push_back(rectangle("wall " + name, {x + 0.6, y, 1.0}, {0.5, 0.9}, false));
        }
    const PlanarCase c = planarCase("twenty targets", shapes, 320, 240);
    REQUIRE(c.truth.targets.size() == 20);
    for (const TargetTruth& t : c.truth.targets) CHECK(t.total > 50);
    checkPlanarCase(c);
}

TEST_CASE("hazy: panes and fog through every strategy, with the colour difference") {
    SKIP_WITHOUT_GL();
    checkHazyCase("behind a translucent pane",
                  hazyScene({hazyShape(tiltedCrate("crate", {0, 0, 0}, true), kTargetColor),
                             hazyShape(rectangle("pane", {-2.5, 0, 5}, {2.5, 4}, false), kGlass, Surface::Translucent, 0.5)},
                            201, 157));
    HazyScene fog = hazyScene({hazyShape(tiltedCrate("crate", {0, 0, 0}, true), kTargetColor),
                               hazyShape(box("post", {1.6, 0, 2}, {0.3, 0.3, 0.3}, true), {0.10, 0.85, 0.15}),
                               hazyShape(rectangle("wall", {2.5, 0, 5}, {2.5, 4}, false), kWall)},
                              160, 120);
    fog.fog.color = {0.6f, 0.7f, 0.8f};
    fog.fog.density = 0.02f;
    checkHazyCase("light fog, a wall and a second target", fog);
}

TEST_CASE("a 4096x4096 whole-view target counts 16777216 through compute and mipmap") {
    SKIP_WITHOUT_GL();
    constexpr int kSide = 4096;
    const PlanarCase c = planarCase("filling the whole view", {rectangle("hangar", {0, 0, 0}, {100, 100}, true)}, kSide, kSide);
    REQUIRE(c.truth.targets.front().total == std::uint64_t(kSide) * kSide);
    REQUIRE(c.truth.targets.front().total_ambiguous == 0);
    std::unique_ptr<Session> session = requireSession("egl", "fbo-mrt", kSide, kSide);
    REQUIRE(synvis::SessionAccess::caps(*session).maxTargetWidth() >= kSide);
    REQUIRE(session->setScene(c.scene).ok());
    std::vector<Evaluation> results;
    for (const char* reduction : {"compute", "mipmap"}) {
        INFO(reduction);
        QueryOptions query;
        query.reduction = *parseReduction(reduction);
        Result<QueryResult> result = session->evaluate(c.scene.observers.front(), Algorithm::FalseColor, query);
        REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().message));
        CHECK(result->targets.front().total == 16777216u);
        CHECK(result->targets.front().visible == 16777216u);
        results.push_back({{"egl", "fbo-mrt", Algorithm::FalseColor, reduction}, std::move(*result)});
    }
    checkAgainstTruth(results, c.truth);
}

TEST_CASE("refusals name what is missing and what to use instead") {
    SKIP_WITHOUT_GL();
    const PlanarCase c = planarCase("half behind a wall", {tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall()}, 64, 48);
    const auto refusal = [&](const std::string& context, const std::string& backend, const std::string& disable,
                             const std::string& reduction) {
        std::unique_ptr<Session> session = requireSession(context, backend, 64, 48, disable);
        REQUIRE(session->setScene(c.scene).ok());
        QueryOptions query;
        query.reduction = *parseReduction(reduction);
        Result<QueryResult> result = session->evaluate(c.scene.observers.front(), Algorithm::FalseColor, query);
        REQUIRE_FALSE(result.ok());
        CHECK(result.error().kind == ErrorKind::Unavailable);
        MESSAGE(context, "/", backend, " --disable '", disable, "' --reduction ", reduction, ": ", result.error().message);
        return result.error().message;
    };
    SUBCASE("compute without compute shaders") {
        const std::string m = refusal("egl", "fbo-mrt", "compute_shader", "compute");
        CHECK(m.find("compute shaders (GL 4.3") != std::string::npos);
        CHECK(m.find("use reduction pingpong:K") != std::string::npos);
    }
    SUBCASE("mipmap without float textures") {
        const std::string m = refusal("egl", "fbo-mrt", "texture_float", "mipmap");
        CHECK(m.find("float textures") != std::string::npos);
        CHECK(m.find("use reduction pingpong:K") != std::string::npos);
    }
#if SYNVIS_WITH_OSMESA
    SUBCASE("compute and mipmap on rtt-copy, which has neither") {
        CHECK(refusal("osmesa", "rtt-copy", "", "compute").find("runs no compute shaders") != std::string::npos);
        // rtt-copy draws without framebuffer objects, which mipmap's class texture needs.
        CHECK(refusal("osmesa", "rtt-copy", "", "mipmap").find("needs framebuffer objects") != std::string::npos);
    }
#endif
    SUBCASE("cpu-readback has no shaders: only cpu") {
        CHECK(refusal("egl", "cpu-readback", "", "compute").find("needs shaders") != std::string::npos);
    }
}

TEST_CASE("--dump-images works with every strategy, also those that never see a pixel's class") {
    SKIP_WITHOUT_GL();
    const PlanarCase c = planarCase("half behind a wall", {tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall()}, 96, 72);
    std::unique_ptr<Session> session = requireSession("egl", "fbo-mrt", 96, 72);
    REQUIRE(session->setScene(c.scene).ok());
    std::vector<Evaluation> results;
    for (const char* reduction : {"pingpong:1", "compute", "mipmap", "occlusion"}) {
        const std::filesystem::path dir =
            std::filesystem::temp_directory_path() / ("synvis-reductions-dump-" + std::string(reduction).substr(0, 7));
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);  // as the command line does
        QueryOptions query;
        query.reduction = *parseReduction(reduction);
        query.dump_images_dir = dir.string();
        Result<QueryResult> result = session->evaluate(c.scene.observers.front(), Algorithm::FalseColor, query);
        REQUIRE_MESSAGE(result.ok(), std::string(reduction), ": ", (result.ok() ? std::string() : result.error().message));
        CHECK(std::filesystem::exists(dir / "front-false-color-crate-visible.png"));
        results.push_back({{"egl", "fbo-mrt", Algorithm::FalseColor, reduction}, std::move(*result)});
        std::filesystem::remove_all(dir);
    }
    checkAgainstTruth(results, c.truth);
    checkIdenticalAcrossCombinations(results);
}

TEST_CASE("the mipmap self-test passes here and is remembered; the reduction then stays exact frame after frame") {
    SKIP_WITHOUT_GL();
    // llvmpipe's own glGenerateMipmap moves a texture to new storage when it first makes levels, which
    // the framebuffer it is attached to does not follow: the self-test (a second pattern into the same
    // texture) caught that, and the device allocates every level first. Several frames prove it holds.
    const PlanarCase c = planarCase("half behind a wall", {tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall()}, 160, 120);
    std::unique_ptr<Session> session = requireSession("egl", "fbo-mrt", 160, 120);
    REQUIRE(session->setScene(c.scene).ok());
    std::vector<Evaluation> frames;
    for (int frame = 0; frame < 3; ++frame)
        for (const char* reduction : {"mipmap", "pingpong:1"}) {
            QueryOptions query;
            query.reduction = *parseReduction(reduction);
            Result<QueryResult> result = session->evaluate(c.scene.observers.front(), Algorithm::FalseColor, query);
            REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().message));
            frames.push_back({{"egl", "fbo-mrt", Algorithm::FalseColor, std::string(reduction) + " frame " + std::to_string(frame)},
                              std::move(*result)});
        }
    checkAgainstTruth(frames, c.truth);
    checkIdenticalAcrossCombinations(frames);
}

}  // TEST_SUITE("reductions-gl")
