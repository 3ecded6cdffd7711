// The one set of combinations the end-to-end tests cover: every context x back end x reduction (and
// the algorithms a suite asks for), the sessions they open, and the checks every such test makes:
// counts against a ground truth, and the same counts from every combination. Header-only: the build compiles tests/*.cpp and tests/truth/*.cpp only.
#pragma once
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/query/pixel_compare.hpp"
#include <synvis/reduction.hpp>
#include <synvis/results.hpp>
#include <synvis/scene.hpp>
#include <synvis/session.hpp>
#include "tests/support/gl_skips.hpp"
#include "tests/truth/truth_counts.hpp"

namespace synvis::testing {

struct Combination {
    std::string context, backend;
    Algorithm algorithm = Algorithm::Color;
    std::string reduction;

    std::string label() const {
        return context + "/" + backend + "/" + algorithmName(algorithm) + "/" + reduction;
    }
};

struct Evaluation {
    Combination combination;
    QueryResult result;
};

// egl and osmesa always (Mesa gives both on any machine, so they must work); glfw where there is
// an X display to open a window on.
inline std::vector<std::string> contextsUnderTest() {
    std::vector<std::string> contexts = {"egl"};
#if SYNVIS_WITH_OSMESA
    contexts.push_back("osmesa");
#else
    MESSAGE("osmesa not tested: the library was built without SYNVIS_WITH_OSMESA");
#endif
#if SYNVIS_WITH_GLFW
    if (std::getenv("DISPLAY"))
        contexts.push_back("glfw");
    else
        MESSAGE("glfw not tested: DISPLAY is not set (run under xvfb-run to cover it)");
#else
    MESSAGE("glfw not tested: the library was built without SYNVIS_WITH_GLFW");
#endif
    return contexts;
}

inline bool contextMustWork(const std::string& context) { return context == "egl" || context == "osmesa"; }

inline const std::vector<std::string>& backendsUnderTest() {
    static const std::vector<std::string> names = {"fbo-mrt", "rtt-copy", "cpu-readback"};
    return names;
}

// rtt-copy draws into the context's drawable, which EGL surfaceless has not.
inline bool runsOn(const std::string& backend, const std::string& context) {
    return backend != "rtt-copy" || context != "egl";
}

// Each back end's reductions: full GPU reduction, pure CPU, part-way, and the GPU-only kinds it has
// (ping-pong, compute and mipmap are fbo-mrt's; copy-reduce is rtt-copy's; cpu-readback counts on the CPU).
inline std::vector<std::string> reductionsFor(const std::string& backend) {
    if (backend == "fbo-mrt") return {"pingpong:1", "cpu", "pingpong:8", "occlusion", "compute", "mipmap"};
    if (backend == "rtt-copy") return {"copy-reduce:1", "cpu", "copy-reduce:8", "occlusion"};
    return {"cpu"};
}

inline SessionOptions sessionOptions(const std::string& context, const std::string& backend, int width,
                                     int height) {
    SessionOptions options;
    options.context = context;
    options.backend = backend;
    options.width = width;
    options.height = height;
    return options;
}

// A session as `options` ask, or the test case stops, naming the context, back end and error.
inline std::unique_ptr<Session> requireSession(const SessionOptions& options) {
    Result<std::unique_ptr<Session>> session = Session::create(options);
    REQUIRE_MESSAGE(session.ok(), options.context, "/", options.backend,
                    (options.disable.empty() ? std::string() : " --disable " + options.disable),
                    ": Session::create failed: ", (session.ok() ? std::string() : session.error().message));
    return std::move(*session);
}

inline std::unique_ptr<Session> requireSession(const std::string& context, const std::string& backend,
                                               int width = 512, int height = 512, const std::string& disable = {}) {
    SessionOptions options = sessionOptions(context, backend, width, height);
    options.disable = disable;
    return requireSession(options);
}

// Pointers to `scenes`, in order, for evaluateEveryCombination and the like.
inline std::vector<const Scene*> scenePointers(const std::vector<Scene>& scenes) {
    std::vector<const Scene*> pointers;
    for (const Scene& s : scenes) pointers.push_back(&s);
    return pointers;
}

// The largest first-observer width and height among `scenes`: one session's drawable fits them all.
inline std::pair<int, int> largestView(const std::vector<const Scene*>& scenes) {
    int width = 1, height = 1;
    for (const Scene* scene : scenes) {
        REQUIRE_FALSE(scene->observers.empty());
        width = std::max(width, scene->observers.front().width);
        height = std::max(height, scene->observers.front().height);
    }
    return {width, height};
}

// One session per (context, back end), one at a time (contexts of different providers are never
// current in turn within one session's life); each scene through its first observer, in each of
// `algorithms` and every reduction of the back end. Results: one list per scene, in the order of `scenes`.
inline std::vector<std::vector<Evaluation>> evaluateEveryCombination(
    const std::vector<const Scene*>& scenes,
    const std::vector<Algorithm>& algorithms = {Algorithm::Color, Algorithm::FalseColor}) {
    std::vector<std::vector<Evaluation>> out(scenes.size());
    const auto [width, height] = largestView(scenes);
    for (const std::string& context : contextsUnderTest()) {
        for (const std::string& backend : backendsUnderTest()) {
            if (!runsOn(backend, context)) continue;
            Result<std::unique_ptr<Session>> session =
                Session::create(sessionOptions(context, backend, width, height));
            if (!session) {
                const Error& e = session.error();
                const std::string what = context + "/" + backend + ": " + e.message;
                if (contextMustWork(context))
                    FAIL_CHECK("must work on any machine with Mesa, but Session::create failed: ", what);
                else if (e.kind == ErrorKind::Unavailable)
                    MESSAGE("not tested, unavailable here: ", what);
                else
                    FAIL_CHECK("Session::create failed with an error other than Unavailable: ", what);
                continue;
            }
            for (std::size_t s = 0; s < scenes.size(); ++s) {
                const Status uploaded = (*session)->setScene(*scenes[s]);
                if (!uploaded) {
                    FAIL_CHECK(context, "/", backend, ": setScene(", scenes[s]->source, ") failed: ",
                               uploaded.error().message);
                    continue;
                }
                for (Algorithm algorithm : algorithms) {
                    for (const std::string& reduction : reductionsFor(backend)) {
                        const Combination combination{context, backend, algorithm, reduction};
                        QueryOptions query;
                        query.reduction = *parseReduction(reduction);
                        Result<QueryResult> result =
                            (*session)->evaluate(scenes[s]->observers.front(), algorithm, query);
                        if (!result) {
                            FAIL_CHECK(combination.label(), ": evaluate on ", scenes[s]->source, " failed: ",
                                       result.error().message);
                            continue;
                        }
                        out[s].push_back({combination, std::move(*result)});
                    }
                }
            }
        }
    }
    return out;
}

// The evaluations of one algorithm, in order.
inline std::vector<Evaluation> ofAlgorithm(const std::vector<Evaluation>& all, Algorithm algorithm) {
    std::vector<Evaluation> out;
    for (const Evaluation& e : all)
        if (e.combination.algorithm == algorithm) out.push_back(e);
    return out;
}

inline const TargetResult* findTarget(const QueryResult& result, const std::string& name) {
    for (const TargetResult& t : result.targets)
        if (t.name == name) return &t;
    return nullptr;
}

// Counts that hold for any result: the classes add up, the status says whether the target is in
// view, and neither algorithm has a hazy class.
inline void checkConsistent(const TargetResult& t) {
    CHECK(t.visible + t.hazy + t.hidden == t.total);
    CHECK((t.status == synvis::TargetStatus::NotInView) == (t.total == 0));
    if (t.total > 0) CHECK(t.status == synvis::TargetStatus::Ok);
    CHECK(t.hazy == 0);
}

// Every combination against the truth: equal except for the truth's ambiguous pixels.
inline void checkAgainstTruth(const std::vector<Evaluation>& evaluations, const truth::TruthCounts& truth) {
    REQUIRE_FALSE(evaluations.empty());
    for (const Evaluation& e : evaluations) {
        INFO(e.combination.label());
        CHECK(e.result.width == truth.width);
        CHECK(e.result.height == truth.height);
        CHECK(e.result.targets.size() == truth.targets.size());
        for (const truth::TargetTruth& expected : truth.targets) {
            const TargetResult* got = findTarget(e.result, expected.name);
            INFO("target ", expected.name, ": truth total ", expected.total, " (+-", expected.total_ambiguous,
                 "), visible ", expected.visible, " (+-", expected.visible_ambiguous, ")");
            REQUIRE(got != nullptr);
            INFO("library total ", got->total, ", visible ", got->visible, ", hazy ", got->hazy, ", hidden ",
                 got->hidden, ", status ", synvis::to_string(got->status));
            CHECK(truth::withinAmbiguity(got->total, expected.total, expected.total_ambiguous));
            CHECK(truth::withinAmbiguity(got->visible, expected.visible, expected.visible_ambiguous));
            checkConsistent(*got);
        }
    }
}

// Every combination gives the very same counts as the first: they rasterise the same triangles with
// the same matrices, so even the pixels the truth cannot decide must come out the same.
inline void checkIdenticalAcrossCombinations(const std::vector<Evaluation>& evaluations) {
    if (evaluations.size() < 2) return;
    const Evaluation& reference = evaluations.front();
    for (std::size_t i = 1; i < evaluations.size(); ++i) {
        const Evaluation& e = evaluations[i];
        INFO(e.combination.label(), " vs ", reference.combination.label());
        REQUIRE(e.result.targets.size() == reference.result.targets.size());
        for (std::size_t k = 0; k < e.result.targets.size(); ++k) {
            const TargetResult& a = e.result.targets[k];
            const TargetResult& b = reference.result.targets[k];
            INFO("target ", a.name, ": ", a.total, "/", a.visible, "/", a.hazy, "/", a.hidden, " vs ", b.total, "/",
                 b.visible, "/", b.hazy, "/", b.hidden, " (total/visible/hazy/hidden)");
            CHECK(a.name == b.name);
            CHECK(a.total == b.total);
            CHECK(a.visible == b.visible);
            CHECK(a.hazy == b.hazy);
            CHECK(a.hidden == b.hidden);
            // Integer sums underneath: the same mean colour difference, to the last few bits.
            INFO("mean colour difference ", a.mean_color_difference, " vs ", b.mean_color_difference);
            CHECK(std::abs(a.mean_color_difference - b.mean_color_difference) <=
                  1e-9 * std::max(std::abs(b.mean_color_difference), 1e-300));
        }
    }
}

}  // namespace synvis::testing
