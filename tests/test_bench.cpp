// `--reduction auto` (the default table, a calibration written by `synvis calibrate`, a malformed
// calibration), the many-target benchmark scene, and the benchmark commands run as a user would
// (`synvis bench crossover --quick`, `synvis bench bars --quick`). Counts are checked against the
// analytic truth and against an explicit strategy; no test asserts a duration.
// Every case points SYNVIS_CALIBRATION at a scratch file (and puts it back after), so the user's own
// cache is never read or written; the ctest entry sets it to a scratch path as well.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <set>
#include <string>
#include <vector>

#include "core/scene/bench_scenes.hpp"
#include "core/counting/reduction_choice.hpp"
#include <synvis/session.hpp>
#include "tests/support/every_combination.hpp"
#include "tests/support/gl_test_fixtures.hpp"
#include "tests/truth/analytic_truth.hpp"
#include "core/query/session_access.hpp"
#include "examples/synvis/bench_lists.hpp"

using namespace synvis;
using namespace synvis::testing;
namespace fs = std::filesystem;

namespace {

// Sets SYNVIS_CALIBRATION for the life of the scope, then restores what was there.
class CalibrationPathScope {
public:
    explicit CalibrationPathScope(const fs::path& path) {
        if (const char* old = std::getenv("SYNVIS_CALIBRATION")) old_ = old, had_ = true;
        ::setenv("SYNVIS_CALIBRATION", path.c_str(), 1);
    }
    ~CalibrationPathScope() {
        if (had_) ::setenv("SYNVIS_CALIBRATION", old_.c_str(), 1);
        else ::unsetenv("SYNVIS_CALIBRATION");
    }

private:
    std::string old_;
    bool had_ = false;
};


// The planar "half behind a wall" case at a given size: analytic truth, edges decided by GL only.
PlanarCase halfBehindWall(int width, int height) {
    return makePlanarCase("half behind a wall " + std::to_string(width) + "x" + std::to_string(height),
                          {{tiltedCrate("crate", {0, 0, 0}, true), rightHalfWall()}, frontObserver(width, height)});
}

struct BackendUnderTest {
    std::string context, backend;
};

// rtt-copy needs a drawable: osmesa has one on any machine with Mesa.
std::vector<BackendUnderTest> backendsWithContexts() {
    return {{"egl", "fbo-mrt"}, {"osmesa", "rtt-copy"}, {"egl", "cpu-readback"}};
}

std::unique_ptr<Session> openSession(const BackendUnderTest& b, int width, int height) {
    return requireSession(b.context, b.backend, width, height);
}

Evaluation evaluateWith(Session& session, const BackendUnderTest& b, const Observer& observer, Algorithm algorithm,
                        const std::string& reduction) {
    QueryOptions query;
    query.reduction = *parseReduction(reduction);
    Result<QueryResult> r = session.evaluate(observer, algorithm, query);
    REQUIRE_MESSAGE(r.ok(), b.backend, " ", reduction, ": ", (r ? std::string() : r.error().message));
    return {{b.context, b.backend, algorithm, reduction}, std::move(*r)};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

// The scene and the commands' bad input, no GL: suite "bench". The rest: suite "bench-gl".
TEST_SUITE("bench") {

TEST_CASE("the many-target scene: 16 figures, as many targets as asked") {
    const Scene sixteen = manyTargetScene(16), one = manyTargetScene(1);
    CHECK(sixteen.targetIndices().size() == 16);
    CHECK(one.targetIndices().size() == 1);
    CHECK(sixteen.objects.size() == one.objects.size());
}

TEST_CASE("synvis bench crossover: bad lists are exit 2 with a message") {
    for (const std::string& args : {std::string("--sizes 64,0"), std::string("--sizes 64,,128"),
                                    std::string("--backends fbo-mrt,vulkan"), std::string("--algorithms magic"),
                                    std::string("--scenes moon")}) {
        const CliRun run = runCli("bench crossover --quick --out " + shellQuoted((scratchDir() / "bad").string()) + " " + args);
        INFO(args, ": ", run.err);
        CHECK(run.exit_code == 2);
        CHECK(contains(run.err, "synvis: "));
    }
    CHECK(runCli("calibrate --sizes x12").exit_code == 2);
}

TEST_CASE("synvis bench scale: bad options and a models folder with no models are exit 2") {
    const std::string csv = shellQuoted((scratchDir() / "scale-bad.csv").string());
    for (const std::string& args : {std::string("--frames 0"), std::string("--targets-mesh spheres"),
                                    std::string("--algorithm magic"),
                                    std::string("--targets-mesh models --models ") +
                                        shellQuoted((scratchDir() / "no-models-here").string())}) {
        const CliRun run = runCli("bench scale --quick --csv " + csv + " " + args);
        INFO(args, ": ", run.err);
        CHECK(run.exit_code == 2);
        CHECK(contains(run.err, "synvis: "));
    }
}

}  // TEST_SUITE("bench")

TEST_SUITE("bench-gl") {

TEST_CASE("the many-target scene: some figures hidden and some in part") {
    SKIP_WITHOUT_GL();
    const Scene sixteen = manyTargetScene(16);
    const BackendUnderTest b{"egl", "cpu-readback"};
    auto session = openSession(b, 256, 256);
    REQUIRE(session->setScene(sixteen).ok());
    Observer observer = sixteen.observers.front();
    observer.width = observer.height = 256;
    const Evaluation e = evaluateWith(*session, b, observer, Algorithm::FalseColor, "cpu");
    int in_view = 0, hidden = 0, partly = 0;
    for (const TargetResult& t : e.result.targets) {
        checkConsistent(t);
        if (t.total == 0) continue;
        ++in_view;
        hidden += t.visible == 0;
        partly += t.visible > 0 && t.visible < t.total;
    }
    CHECK(in_view == 16);
    CHECK(hidden >= 2);  // behind the wall
    CHECK(partly >= 2);  // half behind the wall, behind another figure
}

TEST_CASE("auto without a calibration takes the default table's choice, valid on each back end") {
    SKIP_WITHOUT_GL();
    const CalibrationPathScope scope(scratchDir() / "no-calibration-here.json");
    // One size per default-table row: up to 256, up to 1024, and above.
    const std::vector<PlanarCase> cases = {halfBehindWall(128, 96), halfBehindWall(640, 360),
                                           halfBehindWall(1280, 720)};
    for (const BackendUnderTest& b : backendsWithContexts()) {
        auto session = openSession(b, 1280, 720);
        for (const PlanarCase& c : cases) {
            REQUIRE(session->setScene(c.scene).ok());
            const Observer& observer = c.scene.observers.front();
            for (Algorithm algorithm : {Algorithm::FalseColor, Algorithm::Color}) {
                INFO(b.backend, " ", c.name, " ", algorithmName(algorithm));
                const rhi::Device& device = synvis::SessionAccess::device(*session);
                const ReductionChoice expected = defaultTableChoice(device.caps(), device.declaration(), algorithm,
                                                                    observer.width, observer.height);
                std::vector<Evaluation> runs = {evaluateWith(*session, b, observer, algorithm, "auto"),
                                                evaluateWith(*session, b, observer, algorithm, "cpu")};
                CHECK(runs[0].result.reduction == expected.reduction.name());
                CHECK(runs[0].result.warnings.empty());
                CHECK(contains(session->explain(observer, algorithm), "default table"));
                checkAgainstTruth(runs, c.truth);
                checkIdenticalAcrossCombinations(runs);
            }
        }
    }
}

TEST_CASE("synvis calibrate writes a calibration that round-trips and that auto then follows") {
    SKIP_WITHOUT_GL();
    const fs::path file = scratchDir() / "calibration-roundtrip.json";
    const CliRun run = runCli("calibrate --backend fbo-mrt --context egl --sizes 32,64 --algorithms false-color "
                              "--runs 1 --warmup 0",
                              "env SYNVIS_CALIBRATION=" + shellQuoted(file.string()) + " ");
    INFO("stderr: ", run.err, "\nstdout: ", run.out);
    REQUIRE(run.exit_code == 0);
    REQUIRE(fs::exists(file));

    Result<CalibrationFile> read = readCalibrationFile(file.string());
    REQUIRE(read.ok());
    CHECK(calibrationToJson(*read) == readFile(file));  // what was written is what is read
    REQUIRE(read->calibrations.size() == 1);
    Calibration& calibration = read->calibrations.front();
    CHECK(calibration.key.backend == "fbo-mrt");
    REQUIRE(calibration.entries.size() == 2);
    for (const CalibrationEntry& e : calibration.entries) {
        CHECK(e.algorithm == "false-color");
        CHECK(parseReduction(e.reduction).has_value());
        CHECK_FALSE(e.candidates.empty());
    }

    // Auto must follow the calibration, nearest size first: mark the two entries with strategies the
    // default table never picks, so that only the calibration can have chosen them.
    for (CalibrationEntry& e : calibration.entries) e.reduction = e.width == 32 ? "occlusion" : "pingpong:2";
    const fs::path edited = scratchDir() / "calibration-edited.json";
    REQUIRE(writeCalibrationFile(edited.string(), *read).ok());
    const CalibrationPathScope scope(edited);
    const BackendUnderTest b{"egl", "fbo-mrt"};
    auto session = openSession(b, 64, 64);
    CHECK(calibrationKey(synvis::SessionAccess::device(*session).caps(), session->backendName()) == calibration.key);
    for (const auto& [size, expected] : std::vector<std::pair<int, std::string>>{{64, "pingpong:2"}, {40, "occlusion"}}) {
        const PlanarCase c = halfBehindWall(size, size);
        REQUIRE(session->setScene(c.scene).ok());
        const int side = size;  // clang 14 cannot capture structured bindings (INFO's lambda)
        INFO("size ", side);
        std::vector<Evaluation> runs = {evaluateWith(*session, b, c.scene.observers.front(), Algorithm::FalseColor, "auto"),
                                        evaluateWith(*session, b, c.scene.observers.front(), Algorithm::FalseColor, "cpu")};
        CHECK(runs[0].result.reduction == expected);
        CHECK(runs[0].result.warnings.empty());
        CHECK(contains(session->explain(c.scene.observers.front(), Algorithm::FalseColor), "calibrated"));
        checkAgainstTruth(runs, c.truth);
        checkIdenticalAcrossCombinations(runs);
    }
}

TEST_CASE("a malformed calibration file is a warning, and the default table counts correctly") {
    SKIP_WITHOUT_GL();
    const PlanarCase c = halfBehindWall(128, 96);
    const std::vector<std::pair<std::string, std::string>> files = {
        {"not JSON", "{ this is not json"},
        {"wrong version", R"({"synvis_calibration": 99, "calibrations": []})"},
        {"wrong type", R"({"synvis_calibration": 1, "calibrations": [{"renderer": 5}]})"},
        {"unknown strategy", R"({"synvis_calibration": 1, "calibrations": [{"renderer": "r", "version": "v",
            "backend": "fbo-mrt", "disabled": "", "entries": [{"algorithm": "false-color", "width": 8, "height": 8,
            "reduction": "teleport", "count_ms": 1}]}]})"}};
    for (const auto& [what, text] : files) {
        const std::string what_case = what;  // clang 14 cannot capture structured bindings (INFO's lambda)
        INFO(what_case);
        const fs::path path = scratchDir() / "calibration-malformed.json";
        std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
        CHECK_FALSE(readCalibrationFile(path.string()).ok());
        const CalibrationPathScope scope(path);
        const BackendUnderTest b{"egl", "fbo-mrt"};
        auto session = openSession(b, 128, 96);
        REQUIRE(session->setScene(c.scene).ok());
        const Observer& observer = c.scene.observers.front();
        std::vector<Evaluation> runs = {evaluateWith(*session, b, observer, Algorithm::FalseColor, "auto"),
                                        evaluateWith(*session, b, observer, Algorithm::FalseColor, "cpu")};
        REQUIRE(runs[0].result.warnings.size() == 1);
        CHECK(contains(runs[0].result.warnings[0], path.string()));
        CHECK(contains(runs[0].result.warnings[0], "default table"));
        CHECK(runs[0].result.reduction ==
              defaultTableChoice(synvis::SessionAccess::device(*session).caps(),
                                 synvis::SessionAccess::device(*session).declaration(), Algorithm::FalseColor, 128, 96)
                  .reduction.name());
        checkAgainstTruth(runs, c.truth);
        checkIdenticalAcrossCombinations(runs);
    }
}

TEST_CASE("synvis bench crossover --quick writes the CSV, every strategy counting alike") {
    SKIP_WITHOUT_GL();
    const fs::path dir = scratchDir() / "crossover";
    const CalibrationPathScope scope(scratchDir() / "no-calibration-here.json");
    const CliRun run = runCli("bench crossover --quick --out " + shellQuoted(dir.string()));
    INFO("stderr: ", run.err);
    REQUIRE(run.exit_code == 0);
    CHECK(contains(run.err, "counts check: every strategy counted what the first strategy counted"));
    CHECK(contains(run.out, "crossover: count time"));

    std::ifstream csv(dir / "crossover.csv");
    std::string line;
    REQUIRE(std::getline(csv, line));
    const std::vector<std::string> header = cli::splitCommas(line);
    const std::vector<std::string> expected = {
        "scene", "backend", "context", "algorithm", "width", "height", "strategy", "k", "runs",
        "total_ms_median", "total_ms_min", "total_ms_max", "render_ms_median", "compare_ms_median",
        "reduce_ms_median", "count_ms_median", "gpu_ms_median", "counts_checksum", "counts_match",
        "count_encoding", "note"};
    REQUIRE(header == expected);
    const auto col = [&](const char* name) { return std::size_t(std::find(header.begin(), header.end(), name) - header.begin()); };

    std::map<std::string, std::set<std::string>> strategies;  // per backend/algorithm/size
    std::map<std::string, std::set<std::string>> checksums;
    int rows = 0;
    while (std::getline(csv, line)) {
        const std::vector<std::string> f = cli::splitCommas(line);
        REQUIRE(f.size() == header.size());
        ++rows;
        CHECK(f[col("scene")] == "default");
        CHECK(f[col("runs")] == "2");
        CHECK(f[col("counts_match")] == "1");
        CHECK(f[col("width")] == f[col("height")]);
        const std::string config = f[col("backend")] + "/" + f[col("algorithm")] + "/" + f[col("width")];
        strategies[config].insert(f[col("strategy")]);
        checksums[config].insert(f[col("counts_checksum")]);
    }
    // 3 back ends x 3 algorithms x 2 sizes (64, 100).
    CHECK(strategies.size() == 18);
    for (const auto& [config, names] : strategies) {
        const auto config_case = config;  // clang 14 cannot capture structured bindings (INFO's lambda)
        INFO(config_case);
        CHECK(checksums[config].size() == 1);
        CHECK(names.count("cpu") == 1);
        if (contains(config, "fbo-mrt/")) {
            CHECK(names.count("pingpong:1") == 1);
            CHECK(names.count("occlusion") == 1);
            CHECK(names.count("copy-reduce:1") == 0);
        } else if (contains(config, "rtt-copy/")) {
            CHECK(names.count("copy-reduce:1") == 1);
            CHECK(names.count("pingpong:1") == 0);
        } else {
            CHECK(names.size() == 1);
        }
    }
    CHECK(rows > 18);
}

TEST_CASE("synvis bench bars --quick prints every bar") {
    SKIP_WITHOUT_GL();
    const CalibrationPathScope scope(scratchDir() / "no-calibration-here.json");
    const CliRun run = runCli("bench bars --quick");
    INFO("stdout: ", run.out, "\nstderr: ", run.err);
    REQUIRE(run.exit_code == 0);
    int bars = 0;
    std::istringstream lines(run.out);
    std::string line;
    while (std::getline(lines, line))
        if (line.rfind("bar: ", 0) == 0) {
            ++bars;
            CHECK((contains(line, " PASS") || contains(line, " MISS")));
            CHECK(contains(line, "measured "));
        }
#if SYNVIS_WITH_EMBREE
    CHECK(bars == 5);
#else
    CHECK(bars == 4);
#endif
}

// Only the shape of the run and that batched and one-by-one counted alike (the command exits 1 when
// they differ); the figures themselves are not tested.
TEST_CASE("synvis bench scale --quick writes a row per configuration, batched and one-by-one counting alike") {
    SKIP_WITHOUT_GL();
    const CalibrationPathScope scope(scratchDir() / "no-calibration-here.json");
    const fs::path csv_path = scratchDir() / "bench-scale.csv";
    const fs::path plot_path = scratchDir() / "bench-scale.png";
    fs::remove(csv_path);
    const CliRun run = runCli("bench scale --quick --csv " + shellQuoted(csv_path.string()) + " --plot " +
                              shellQuoted(plot_path.string()));
    INFO("stdout: ", run.out, "\nstderr: ", run.err);
    REQUIRE(run.exit_code == 0);
    CHECK(contains(run.out, "| observers | targets |"));
    CHECK(contains(run.out, "F2: 16 observers x 16 box targets at 256x256: not measured"));
    CHECK(contains(run.err, "[4/4, "));

    std::ifstream csv(csv_path);
    std::string line;
    REQUIRE(std::getline(csv, line));
    const std::vector<std::string> header = cli::splitCommas(line);
    const std::vector<std::string> expected = {
        "observers", "targets", "width", "height", "pairs", "pairs_drawn", "scene_pages", "atlas_pages", "batched",
        "frames", "batched_ms", "batched_pairs_per_s", "one_by_one_ms", "one_by_one_pairs_per_s", "speedup",
        "counts_match", "embree_view_ms", "embree_view_pairs_per_s", "embree_rect_ms", "embree_rect_pairs_per_s",
        "embree_los12_ms", "embree_los12_pairs_per_s", "backend", "context", "algorithm", "targets_mesh", "note",
        "lod_error_px", "lod_batched_ms", "lod_batched_pairs_per_s", "lod_one_by_one_ms", "lod_speedup_vs_full_batched",
        "lod_batched_vs_embree_view", "lod_mean_error_pp", "lod_worst_error_pp", "lod_build_ms"};
    REQUIRE(header == expected);
    const auto col = [&](const char* name) { return std::size_t(std::find(header.begin(), header.end(), name) - header.begin()); };
    const auto number = [](const std::string& text) { return !text.empty() && text.find_first_not_of("0123456789.") == std::string::npos; };

    std::set<std::pair<int, int>> configs;
    while (std::getline(csv, line)) {
        const std::vector<std::string> f = cli::splitCommas(line);
        REQUIRE(f.size() == header.size());
        INFO(line);
        const int observers = std::stoi(f[col("observers")]), targets = std::stoi(f[col("targets")]);
        configs.insert({observers, targets});
        CHECK(f[col("width")] == "128");
        CHECK(f[col("height")] == "128");
        CHECK(std::stoi(f[col("pairs")]) == observers * targets);
        CHECK(std::stoi(f[col("pairs_drawn")]) <= observers * targets);
        CHECK(f[col("frames")] == "1");
        CHECK(f[col("counts_match")] == "1");
        CHECK(f[col("algorithm")] == "false-color");
        CHECK(f[col("targets_mesh")] == "box");
        for (const char* c : {"batched_ms", "batched_pairs_per_s", "one_by_one_ms", "one_by_one_pairs_per_s", "speedup",
                              "lod_batched_ms", "lod_one_by_one_ms", "lod_build_ms"})
            CHECK_MESSAGE(number(f[col(c)]), c);
        // The default bound, 0.5 px, on 12-triangle boxes: nothing to simplify, so not a pixel moves.
        CHECK(f[col("lod_error_px")] == "0.50");
        CHECK(f[col("lod_mean_error_pp")] == "0.0000");
        CHECK(f[col("lod_worst_error_pp")] == "0.0000");
        for (const char* c : {"embree_view_ms", "embree_view_pairs_per_s", "embree_rect_ms", "embree_rect_pairs_per_s",
                              "embree_los12_ms", "embree_los12_pairs_per_s"})
#if SYNVIS_WITH_EMBREE
            CHECK_MESSAGE(number(f[col(c)]), c);
#else
            CHECK_MESSAGE(f[col(c)] == "n/a", c);
#endif
    }
    CHECK(configs == std::set<std::pair<int, int>>{{1, 1}, {1, 16}, {4, 1}, {4, 16}});
}

}  // TEST_SUITE("bench-gl")
