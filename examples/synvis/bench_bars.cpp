// `synvis bench bars`: the performance bars, each a ratio of medians measured in this one run
// (llvmpipe drifts by up to 2x over minutes, so only ratios from one run compare). A benchmark: a
// missed bar is reported, not an error; the exit code is 0 unless something failed to run.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include <synvis/observer.hpp>
#include <synvis/session.hpp>

#include "core/scene/bench_scenes.hpp"
#include "core/rhi/context.hpp"
#include "core/rhi/rhi.hpp"
#include "examples/synvis/bench_commands.hpp"
#include "examples/synvis/command_storage.hpp"
#include "examples/synvis/cli_options.hpp"
#include "examples/synvis/bench_lists.hpp"
#include "examples/synvis/bench_sweep.hpp"
#include "examples/synvis/bench_timing.hpp"
#include "examples/synvis/cli_report.hpp"
#include "examples/synvis/cli_output.hpp"
#if SYNVIS_WITH_EMBREE
#include "raycast/embree_scene.hpp"
#include "raycast/pixel_rays.hpp"
#include "core/query/session_access.hpp"
#include "core/util/clock.hpp"
#endif

namespace synvis::cli {

struct BarsOptions {
    std::string context = "auto";
    int runs = 10;
    int warmup = 1;
    bool quick = false;
};

namespace {

struct Bar {
    std::string text;
    double measured = 0;
    double limit = 0;
    bool at_most = true;  // pass when measured <= limit; else when measured >= limit
    std::string detail;
};

void printBar(const Bar& bar) {
    const bool pass = bar.at_most ? bar.measured <= bar.limit : bar.measured >= bar.limit;
    char line[512];
    std::snprintf(line, sizeof line, "bar: %s \u2014 measured %.2f (limit %s %.2f) %s", bar.text.c_str(), bar.measured,
                  bar.at_most ? "at most" : "at least", bar.limit, pass ? "PASS" : "MISS");
    resultOutput() << line << "\n";
    if (!bar.detail.empty()) resultOutput() << "     " << bar.detail << "\n";
    resultOutput().flush();
}

std::string ms(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f ms", v);
    return text;
}

Result<std::unique_ptr<Session>> openSession(const BarsOptions& o, const std::string& backend, int side) {
    SessionOptions s;
    s.context = o.context;
    s.backend = backend;
    s.width = s.height = side;
    return Session::create(s);
}

Observer sized(const Scene& scene, int side) {
    Observer o = scene.observers.front();
    o.width = o.height = side;
    return o;
}

Result<QueryResult> evaluateAuto(Session& session, const Observer& observer, Algorithm algorithm) {
    return session.evaluate(observer, algorithm, QueryOptions{});
}

// Bar 1: the whole false-colour query against a bare render of the same scene at the same size, drawn
// as the query draws it (flat IDs and depth, every object), straight through the session's device.
Result<Bar> queryAgainstBareRender(const BarsOptions& o, int side) {
    auto session = openSession(o, "auto", side);
    if (!session) return session.error();
    Session& s = **session;
    const Scene scene = benchScene("default");
    SYNVIS_TRY(s.setScene(scene));
    const Observer observer = sized(scene, side);
    auto first = evaluateAuto(s, observer, Algorithm::FalseColor);  // also makes the context current
    if (!first) return first.error();

    rhi::Device& device = synvis::SessionAccess::device(s);
    rhi::RenderTargetDesc desc{"bare render", side, side, {{rhi::TextureFormat::RGBA8, rhi::AttachmentRole::ObjectId}},
                               true, false};
    auto target = device.createRenderTarget(desc);
    if (!target) return target.error();
    rhi::ScenePassDesc pass;
    pass.label = "bare render";
    pass.clear_color = glm::vec4(scene.background, 1.0f);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        rhi::ObjectDraw& draw = pass.draws.emplace_back(
            rhi::ObjectDraw{int(i), kOtherId, modelViewProjection(observer, scene.objects[i].model)});
        draw.eye_model = glm::mat4(eyeRelativeModel(scene.objects[i].model, observer.eye));
    }

    std::vector<double> query_ms, render_ms;
    for (int run = -o.warmup; run < o.runs; ++run) {
        auto r = evaluateAuto(s, observer, Algorithm::FalseColor);
        if (!r) return r.error();
        const auto t0 = Clock::now();
        const Status drawn = device.drawScene(*target, pass);
        device.finish();
        const double bare = msSince(t0);
        if (!drawn) return drawn.error();
        if (run >= 0) query_ms.push_back(r->timing_ms.total), render_ms.push_back(bare);
    }
    device.destroyRenderTarget(*target);
    const double q = medianOf(query_ms), b = medianOf(render_ms);
    return Bar{"full false-colour query (render + compare + count) vs a bare render, default scene " +
                   std::to_string(side) + "x" + std::to_string(side),
               q / std::max(b, 1e-6), 1.3, true,
               "query " + ms(q) + " (" + s.backendName() + ", reduction " + first->reduction + ") vs bare drawScene " +
                   ms(b) + ", medians of " + std::to_string(o.runs)};
}

// Count time (compare + reduce) of the fastest strategy on the GPU back ends against the thesis's
// copy-reduce to 2x2 on rtt-copy. cpu-readback is left out: it reads pixels back in its render, so its
// count time is no reduction.
struct ReductionRatio {
    double ratio = 0;
    std::string detail;
};

Result<ReductionRatio> bestAgainstThesis(const BarsOptions& o, int side) {
    const Scene scene = benchScene("default");
    const Observer observer = sized(scene, side);
    double thesis = -1, best = -1;
    std::string best_name, notes;
    for (const std::string& backend : std::vector<std::string>{"rtt-copy", "fbo-mrt"}) {
        auto session = openSession(o, backend, side);
        if (!session) {
            if (session.error().kind == ErrorKind::Unavailable && backend != "rtt-copy") continue;
            return session.error();
        }
        SYNVIS_TRY((*session)->setScene(scene));
        auto rect = largestTargetSide(**session, observer, Algorithm::FalseColor);
        if (!rect) return rect.error();
        MeasureOptions m;
        m.warmup = o.warmup;
        m.runs = o.runs;
        auto measured = measureStrategies(**session, observer, Algorithm::FalseColor,
                                          strategiesToTry(side, *rect, false), m);
        if (!measured) return Error{measured.error().kind, backend + ": " + measured.error().message};
        if (!measured->mismatches.empty()) return internalError(backend + ": counts differ: " + measured->mismatches[0]);
        for (const StrategyResult& r : measured->strategies) {
            if (backend == "rtt-copy" && r.name == "copy-reduce:2") thesis = r.count();
            if (best < 0 || r.count() < best) best = r.count(), best_name = backend + " " + r.name;
        }
    }
    if (thesis <= 0) return unavailable("rtt-copy measured no copy-reduce:2 at " + std::to_string(side));
    return ReductionRatio{thesis / std::max(best, 1e-6),
                          "count time (compare + reduce, median): rtt-copy copy-reduce:2 " + ms(thesis) + " vs best " +
                              best_name + " " + ms(best)};
}

// Bar 3: the many-target scene with all 16 figures targets against the same scene with one target.
Result<Bar> manyTargetsAgainstOneOn(const BarsOptions& o, int side, const std::string& backend) {
    auto session = openSession(o, backend, side);
    if (!session) return session.error();
    Session& s = **session;
    const Scene sixteen = manyTargetScene(kManyTargetFigures), one = manyTargetScene(1);
    const Observer observer = sized(sixteen, side);
    std::vector<double> many_ms, one_ms;
    std::string reduction;
    // Alternating scenes run by run, so drift falls on both alike.
    for (int run = -o.warmup; run < o.runs; ++run) {
        for (const Scene* scene : {&sixteen, &one}) {
            SYNVIS_TRY(s.setScene(*scene));
            // The frame a simulation runs: batched (all targets' passes, then one read-back per page).
            auto frame = s.evaluateFrame({observer}, Algorithm::FalseColor);
            if (!frame) return frame.error();
            reduction = frame->observers.front().reduction;
            if (run >= 0) (scene == &sixteen ? many_ms : one_ms).push_back(frame->timing_ms.total);
        }
    }
    const double m = medianOf(many_ms), n = medianOf(one_ms);
    return Bar{"false-colour with 16 targets vs 1 target (same 16 figures), " + std::to_string(side) + "x" +
                   std::to_string(side),
               m / std::max(n, 1e-6), 1.2, true,
               "16 targets " + ms(m) + " vs 1 target " + ms(n) + " (" + s.backendName() + ", batched frame, " + reduction +
                   ")"};
}

// On each shader back end that runs here, and cpu-readback; the best ratio is the bar, all are shown.
Result<Bar> manyTargetsAgainstOne(const BarsOptions& o, int side) {
    Result<Bar> best = unavailable("no back end ran");
    std::string others;
    for (const std::string backend : {"fbo-mrt", "cpu-readback"}) {
        Result<Bar> bar = manyTargetsAgainstOneOn(o, side, backend);
        if (!bar && bar.error().kind == ErrorKind::Unavailable) continue;
        if (!bar) return bar;
        char ratio[32];
        std::snprintf(ratio, sizeof ratio, "%.2f", bar->measured);
        others += "\n     " + backend + ": " + ratio + " (" + bar->detail + ")";
        if (!best || bar->measured < best->measured) best = std::move(bar);
    }
    if (best) best->detail = "best of:" + others;
    return best;
}

#if SYNVIS_WITH_EMBREE
// Bar 4: synthetic vision against casting one Embree ray per pixel of the same view, on the back end
// that runs the query fastest here (on llvmpipe cpu-readback, on a GPU fbo-mrt).
Result<Bar> againstPixelRaysOn(const BarsOptions& o, int side, const std::string& backend) {
    auto session = openSession(o, backend, side);
    if (!session) return session.error();
    Session& s = **session;
    const Scene scene = benchScene("default");
    SYNVIS_TRY(s.setScene(scene));
    const Observer observer = sized(scene, side);
    auto embree = raycast::EmbreeScene::build(scene);
    if (!embree) return embree.error();
    std::vector<double> query_ms, ray_ms;
    for (int run = -o.warmup; run < o.runs; ++run) {
        auto r = evaluateAuto(s, observer, Algorithm::FalseColor);
        if (!r) return r.error();
        auto rays = raycast::castPixelRays(**embree, observer);
        if (!rays) return rays.error();
        if (run >= 0) query_ms.push_back(r->timing_ms.total), ray_ms.push_back(rays->time_ms);
    }
    const double q = medianOf(query_ms), c = medianOf(ray_ms);
    return Bar{"false-colour query vs one Embree ray per pixel (2 threads, whole view), default scene " +
                   std::to_string(side) + "x" + std::to_string(side),
               q / std::max(c, 1e-6), 1.0, true,
               "query " + ms(q) + " (" + s.backendName() + ") vs rays " + ms(c) + ", medians of " + std::to_string(o.runs)};
}

Result<Bar> againstPixelRays(const BarsOptions& o, int side) {
    Result<Bar> best = unavailable("no back end ran");
    for (const std::string backend : {"fbo-mrt", "cpu-readback"}) {
        Result<Bar> bar = againstPixelRaysOn(o, side, backend);
        if (!bar && bar.error().kind == ErrorKind::Unavailable) continue;
        if (!bar) return bar;
        if (!best || bar->measured < best->measured) best = std::move(bar);
    }
    return best;
}
#endif

}  // namespace

CLI::App* addBarsCommand(CLI::App& parent, BarsOptions*& options) {
    CLI::App* c = addCommandWithStorage(
        parent, options, "bars",
        "The performance bars, each a ratio of medians from this one run: the false-colour query vs a bare render "
        "(512x512), the best reduction vs the thesis's copy-reduce:2 (512x512 and 2048x2048), 16 targets vs 1, and "
        "synthetic vision vs one Embree ray per pixel. Exit 0 whether bars pass or miss.");
    BarsOptions& storage = *options;
    addContextOption(*c, storage.context, "Context provider");
    c->add_option("--runs", storage.runs, "Timed runs per measurement")
        ->type_name("N")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    c->add_option("--warmup", storage.warmup, "Untimed runs first")
        ->type_name("N")
        ->check(CLI::Range(0, 1000))
        ->capture_default_str();
    c->add_flag("--quick", storage.quick, "Tiny sizes (64 and 128) and 2 runs, for tests: the ratios mean nothing");
    return c;
}

int barsCommand(const BarsOptions& given) {
    BarsOptions o = given;
    if (o.quick) o.runs = std::min(o.runs, 2);
    const int small = o.quick ? 64 : 512, large = o.quick ? 128 : 2048;
    bool failed = false;
    const auto report = [&](const Result<Bar>& bar, const char* what) {
        if (bar) return printBar(*bar);
        printMessage(std::string("error: ") + what + ": " + bar.error().message);
        failed = true;
    };

    report(queryAgainstBareRender(o, small), "bar 1");

    auto at_small = bestAgainstThesis(o, small);
    auto at_large = at_small ? bestAgainstThesis(o, large) : at_small;
    if (at_small && at_large) {
        const std::string reduction = "best reduction vs the thesis's copy-reduce:2 on rtt-copy, count time, ";
        printBar({reduction + std::to_string(small) + "x" + std::to_string(small), at_small->ratio, 5.0, false,
                  at_small->detail});
        printBar({reduction + std::to_string(large) + "x" + std::to_string(large) + " (more than at " +
                      std::to_string(small) + ")",
                  at_large->ratio, std::max(5.0, at_small->ratio), false, at_large->detail});
    } else {
        printMessage("error: bar 2: " + (at_small ? at_large : at_small).error().message);
        failed = true;
    }

    report(manyTargetsAgainstOne(o, small), "bar 3");

#if SYNVIS_WITH_EMBREE
    report(againstPixelRays(o, small), "bar 4");
#else
    resultOutput() << "bar 4 (synthetic vision vs one Embree ray per pixel): this build has no Embree "
                 "(SYNVIS_WITH_EMBREE off); `synvis bench accuracy` prints it where Embree is built in\n";
#endif
    return failed ? 1 : 0;
}

}  // namespace synvis::cli
