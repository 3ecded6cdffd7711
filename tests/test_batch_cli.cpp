// `synvis batch`: shards that merge into the unsharded output, steps that equal `synvis run` on the
// scene as it stands at that step, bad lines that stop with exit 2 naming line and key while keeping
// what was written, and --shard's parsing (the scheduler's environment included).
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "examples/synvis/batch_shard.hpp"
#include "tests/support/gl_skips.hpp"
#include "tests/support/gl_test_fixtures.hpp"

using namespace synvis;
using nlohmann::json;
using synvis::testing::CliRun;
using synvis::testing::runCli;
using synvis::testing::shellQuoted;

namespace {

const std::string kPatrol = SYNVIS_SOURCE_DIR "/docs/scenes/patrol.json";

std::string writeScratch(const std::string& name, const std::string& text) {
    const std::filesystem::path path = testing::scratchDir() / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
}

// The patrol scene with eight observers (its three and five more on a ring), so that 7 shards
// leave some with one observer and some with two.
json patrolWithEightObservers() {
    json scene = json::parse(testing::readFile(kPatrol));
    for (int k = 0; k < 5; ++k) {
        const double a = 0.6 + 1.1 * k;
        scene["observers"].push_back({{"name", "ring " + std::to_string(k)},
                                      {"eye", {18 * std::cos(a), 2.0, 18 * std::sin(a)}},
                                      {"look_at", {0, 1, 0}},
                                      {"fov_y_deg", 50},
                                      {"width", 160},
                                      {"height", 120}});
    }
    return scene;
}

// The runner crosses the yard; the tower steps back at step 2.
struct Step {
    double runner_x, runner_z, tower_z;
};
const std::vector<Step> kSteps = {{-5, -5, -12}, {-3, -4, -12}, {-1, -3, -14}, {1, -2, -14}};

std::string framesText() {
    std::ostringstream text;
    for (const Step& s : kSteps)
        text << json{{"dt", 0.5},
                     {"entities", {{"runner", {{"transform", {{"translate", {s.runner_x, 0.9, s.runner_z}}, {"rotate_deg", {0, 30, 0}}}}}}}},
                     {"observers", {{"tower", {{"eye", {12, 8, s.tower_z}}}}}}}
                    .dump()
             << "\n";
    return text.str();
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) out.push_back(line);
    return out;
}

CliRun batch(const std::string& scene, const std::string& frames, const std::string& extra,
             const std::string& env_prefix = "") {
    return runCli("batch " + shellQuoted(scene) + " --frames " + shellQuoted(frames) + " --context egl --no-timing " + extra,
                  env_prefix);
}

}  // namespace

TEST_SUITE("batch") {
    TEST_CASE("--shard i/N, auto from Slurm's or a Kubernetes indexed Job's environment, and its mistakes") {
        using cli::parseShard;
        const auto env = [](std::map<std::string, std::string> vars) {
            return [vars](const char* name) -> std::optional<std::string> {
                const auto it = vars.find(name);
                return it == vars.end() ? std::nullopt : std::optional<std::string>(it->second);
            };
        };
        std::string problem;
        auto whole = parseShard("", std::nullopt, env({}), problem);
        REQUIRE(whole);
        CHECK(whole->count == 1);
        auto third = parseShard("2/3", std::nullopt, env({}), problem);
        REQUIRE(third);
        CHECK(third->index == 2);
        CHECK(third->count == 3);
        CHECK(third->takes(5));
        CHECK_FALSE(third->takes(4));
        auto slurm = parseShard("auto", std::nullopt, env({{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_COUNT", "7"}}), problem);
        REQUIRE(slurm);
        CHECK(slurm->index == 4);
        CHECK(slurm->count == 7);
        auto k8s = parseShard("auto", 5, env({{"JOB_COMPLETION_INDEX", "3"}}), problem);
        REQUIRE(k8s);
        CHECK(k8s->index == 3);
        CHECK(k8s->count == 5);
        auto k8s_env = parseShard("auto", std::nullopt, env({{"JOB_COMPLETION_INDEX", "0"}, {"SYNVIS_SHARD_COUNT", "2"}}), problem);
        REQUIRE(k8s_env);
        CHECK(k8s_env->count == 2);

        const auto fails = [&](const std::string& text, std::optional<std::size_t> count,
                               std::map<std::string, std::string> vars, const std::string& says) {
            INFO(text, ": ", problem);
            CHECK_FALSE(parseShard(text, count, env(vars), problem));
            CHECK(problem.find(says) != std::string::npos);
        };
        fails("3/3", std::nullopt, {}, "index 3 must be below the count 3");
        fails("0/0", std::nullopt, {}, "at least 1");
        fails("a/3", std::nullopt, {}, "expected i/N");
        fails("1", std::nullopt, {}, "expected i/N");
        fails("-1/3", std::nullopt, {}, "expected i/N");
        fails("auto", std::nullopt, {}, "neither SLURM_ARRAY_TASK_ID");
        fails("auto", std::nullopt, {{"SLURM_ARRAY_TASK_ID", "1"}}, "SLURM_ARRAY_TASK_COUNT is not");
        fails("auto", std::nullopt, {{"SLURM_ARRAY_TASK_ID", "x"}}, "SLURM_ARRAY_TASK_ID=x is not a whole number");
        fails("auto", std::nullopt, {{"JOB_COMPLETION_INDEX", "1"}}, "--shard-count");
        fails("auto", 1, {{"JOB_COMPLETION_INDEX", "1"}}, "must be below the count 1");
    }
}

TEST_SUITE("batch-cli") {
    TEST_CASE("the concatenated, sorted outputs of N shards equal the unsharded output, N = 1, 2, 3, 7") {
        SKIP_WITHOUT_CONTEXT("egl");
        const std::string scene = writeScratch("eight.json", patrolWithEightObservers().dump(2));
        const std::string frames = writeScratch("frames.jsonl", framesText());
        const CliRun whole = batch(scene, frames, "--seed 11");
        INFO(whole.err);
        REQUIRE(whole.exit_code == 0);
        std::vector<std::string> expected = lines(whole.out);
        REQUIRE(expected.size() == kSteps.size() * 8);
        std::sort(expected.begin(), expected.end());
        for (int n : {1, 2, 3, 7}) {
            std::vector<std::string> merged;
            for (int i = 0; i < n; ++i) {
                const CliRun part = batch(scene, frames, "--seed 11 --shard " + std::to_string(i) + "/" + std::to_string(n));
                INFO(part.err);
                REQUIRE(part.exit_code == 0);
                for (const std::string& line : lines(part.out)) merged.push_back(line);
            }
            std::sort(merged.begin(), merged.end());
            INFO("N = ", n);
            CHECK(merged == expected);
        }
        // --shard auto under a Slurm job array takes the same share as --shard i/N.
        const CliRun explicit_share = batch(scene, frames, "--seed 11 --shard 1/3");
        const CliRun slurm = batch(scene, frames, "--seed 11 --shard auto", "env SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=3 ");
        REQUIRE(slurm.exit_code == 0);
        CHECK(slurm.out == explicit_share.out);
        const CliRun k8s = batch(scene, frames, "--seed 11 --shard auto --shard-count 3", "env JOB_COMPLETION_INDEX=1 ");
        REQUIRE(k8s.exit_code == 0);
        CHECK(k8s.out == explicit_share.out);
    }

    TEST_CASE("each step of a batch equals `synvis run` on the scene as it stands at that step") {
        SKIP_WITHOUT_CONTEXT("egl");
        const json base = json::parse(testing::readFile(kPatrol));
        const std::string frames = writeScratch("frames-run.jsonl", framesText());
        const CliRun batched = batch(kPatrol, frames, "--seed 5");
        INFO(batched.err);
        REQUIRE(batched.exit_code == 0);
        const std::vector<std::string> out = lines(batched.out);
        REQUIRE(out.size() == kSteps.size() * 3);
        int compared = 0, with_contrast = 0;
        for (std::size_t s = 0; s < kSteps.size(); ++s) {
            // The scene file as it stands at step s, written independently of the batch's World.
            json scene = base;
            scene["detection"] = {{"seed", 5}};
            for (json& object : scene["objects"])
                if (object["name"] == "runner")
                    object["transform"] = {{"translate", {kSteps[s].runner_x, 0.9, kSteps[s].runner_z}}, {"rotate_deg", {0, 30, 0}}};
            for (json& observer : scene["observers"])
                if (observer["name"] == "tower") observer["eye"] = {12, 8, kSteps[s].tower_z};
            const std::string path = writeScratch("step-" + std::to_string(s) + ".json", scene.dump(2));
            const CliRun run = runCli("run " + shellQuoted(path) + " --context egl --algorithm color --json");
            INFO(run.err);
            REQUIRE(run.exit_code == 0);
            const json reference = json::parse(run.out);
            REQUIRE(reference.size() == 3);
            for (std::size_t o = 0; o < 3; ++o) {
                const json line = json::parse(out[s * 3 + o]);
                CHECK(line["step"] == s);
                CHECK(line["time_s"].get<double>() == doctest::Approx(0.5 * double(s)));
                REQUIRE(line["observer"] == reference[o]["observer"]);
                REQUIRE(line["targets"].size() == reference[o]["targets"].size());
                for (std::size_t t = 0; t < line["targets"].size(); ++t) {
                    const json& a = line["targets"][t];
                    const json& b = reference[o]["targets"][t];
                    INFO("step ", s, ", ", line["observer"], " / ", a["name"]);
                    for (const char* key : {"name", "total", "visible", "hazy", "hidden", "status", "apparent_contrast",
                                            "p_detect", "p_recognize", "p_identify", "detection_inputs"})
                        CHECK(a.value(key, json()) == b.value(key, json()));
                    CHECK(a.contains("time_seen_s"));
                    CHECK_FALSE(b.contains("time_seen_s"));
                    with_contrast += !a["apparent_contrast"].is_null();
                    ++compared;
                }
            }
        }
        CHECK(compared == int(kSteps.size()) * 3 * 5);
        CHECK(with_contrast >= 12);
    }

    TEST_CASE("time seen accumulates over the steps a target is presented, and p_detect_t with it") {
        SKIP_WITHOUT_CONTEXT("egl");
        const std::string frames = writeScratch("frames-time.jsonl", framesText());
        const CliRun batched = batch(kPatrol, frames, "");
        REQUIRE(batched.exit_code == 0);
        std::map<std::string, double> seen;
        for (const std::string& text : lines(batched.out)) {
            const json line = json::parse(text);
            for (const json& t : line["targets"]) {
                const std::string key = line["observer"].get<std::string>() + "/" + t["name"].get<std::string>();
                if (t["visible"].get<int>() + t["hazy"].get<int>() > 0) seen[key] += 0.5;
                CHECK(t["time_seen_s"].get<double>() == doctest::Approx(seen[key]));
                if (!t["p_detect"].is_number()) continue;
                // P(t) = P_inf (1 - exp(-t P_inf / 3.4)), restated from the NVESD search model.
                const double p = t["p_detect"].get<double>(), time = seen[key];
                CHECK(t["p_detect_t"].get<double>() == doctest::Approx(p * (1.0 - std::exp(-time * p / 3.4))));
            }
        }
    }

    TEST_CASE("a bad line stops the batch with exit 2 naming the line and key, keeping the steps before it") {
        SKIP_WITHOUT_CONTEXT("egl");
        const std::string output = (testing::scratchDir() / "partial.jsonl").string();
        const auto stops = [&](const std::string& bad_line, const std::string& says) {
            const std::string frames = writeScratch("bad.jsonl", lines(framesText())[0] + "\n\n" + lines(framesText())[1] +
                                                                   "\n" + bad_line + "\n" + lines(framesText())[2] + "\n");
            const CliRun run = batch(kPatrol, frames, "--output " + shellQuoted(output));
            INFO(bad_line, " -> ", run.err);
            CHECK(run.exit_code == 2);
            CHECK(run.err.find("bad.jsonl:4: " + says) != std::string::npos);
            const std::vector<std::string> kept = lines(testing::readFile(output));
            REQUIRE(kept.size() == 6);  // two whole steps of three observers
            CHECK(json::parse(kept.back())["step"] == 1);
        };
        stops(R"({"entities": {"runner": {"transfrom": {}}}})", "entities.runner.transfrom: unknown key");
        stops(R"({"entities": {"nobody": {"visible": false}}})", "entities.nobody: expected the name of an object");
        stops(R"({"observers": {"tower": {"eye": [1, 2]}}})", "observers.tower.eye: expected [x, y, z]");
        stops(R"({"observers": {"nobody": {}}})", "observers.nobody: expected the name of an observer");
        stops(R"({"entities": {"runner": {"visible": "yes"}}})", "entities.runner.visible: expected true or false");
        stops(R"({"dt": -1})", "dt: expected a number of seconds >= 0");
        stops(R"({"step": 1.5})", "step: expected a whole number >= 0");
        stops(R"({"entities": )", "entities: expected valid JSON");
        stops(R"({"dt": 1, "dt": 2})", "dt: duplicate key");
        stops(R"({"observers": {"tower": {"near": 1e-50}}})", "observers.tower.near: expected a positive finite number");
        // Nesting past the bound is refused before anything recurses into it (it crashed the reader).
        stops("{\"entities\": " + std::string(100000, '[') + std::string(100000, ']') + "}",
              "(line): arrays and objects nest 100001 deep; a frames line nests at most 64 deep");
        stops(R"({"speed": 3})", "speed: unknown key");
    }

}

TEST_SUITE("batch") {
    TEST_CASE("batch options: a bad shard or a missing frames file is exit 2 before any work") {
        const CliRun shard = runCli("batch " + shellQuoted(kPatrol) + " --frames x.jsonl --shard 3/2");
        CHECK(shard.exit_code == 2);
        CHECK(shard.err.find("--shard 3/2") != std::string::npos);
        const CliRun missing = runCli("batch " + shellQuoted(kPatrol) + " --frames /nonexistent/frames.jsonl");
        CHECK(missing.exit_code == 2);
        CHECK(missing.err.find("/nonexistent/frames.jsonl: cannot be read") != std::string::npos);
        const CliRun no_frames = runCli("batch " + shellQuoted(kPatrol));
        CHECK(no_frames.exit_code == 2);
        CHECK(no_frames.err.find("--frames") != std::string::npos);
    }
}
