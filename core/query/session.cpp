#include <synvis/session.hpp>

#include "backends/backend_registry.hpp"
#include "backends/context/no_gl_context.hpp"
#include "core/rhi/backend.hpp"
#include "core/rhi/context.hpp"
#include "core/query/frame_resources.hpp"
#include "core/query/pass_planner.hpp"
#include "core/counting/reduction_choice.hpp"
#include "core/query/visibility_query.hpp"
#include "core/frame/batched_frame.hpp"
#include "core/frame/frame_layout.hpp"
#include "core/lod/mesh_levels.hpp"
#include "core/query/query_passes.hpp"
#include "core/query/sample_grid.hpp"
#include "core/util/clock.hpp"

#include <cmath>
#include <optional>
#include <set>
#include <thread>

#include "core/query/session_access.hpp"
#include "core/rhi/device_declaration.hpp"

namespace synvis {
namespace {

// "fbo-mrt on egl \u2014 llvmpipe, GL 4.5": what was chosen, in one line (the why is logged at Debug).
std::string selectionLine(const std::string& backend, const std::string& provider, const Caps& caps) {
    if (caps.gl_major == 0) return backend + " on " + provider + " \u2014 " + caps.renderer;  // no GL
    std::string renderer = caps.renderer.substr(0, caps.renderer.find(" ("));
    if (renderer.empty()) renderer = "unknown renderer";
    return backend + " on " + provider + " \u2014 " + renderer + ", GL " + std::to_string(caps.gl_major) + "." +
           std::to_string(caps.gl_minor);
}

// Why a frame runs one observer and target at a time.
std::string oneByOneReason(const FrameOptions&) {
    return "no batching asked for: each observer and target its own passes";
}

// The reference path as a frame: Session::evaluate for each observer in turn.
Result<FrameResult> evaluateOneByOne(Session& session, const std::vector<Observer>& observers, Algorithm algorithm,
                                     const FrameOptions& options) {
    const auto t_start = Clock::now();
    FrameResult frame;
    frame.not_batched_reason = oneByOneReason(options);
    const QueryOptions& query = options;  // a frame's options are a query's and its layout
    for (const Observer& observer : observers) {
        auto result = session.evaluate(observer, algorithm, query);
        if (!result) {
            Error error = result.error();
            error.message = "observer " + observer.name + ": " + error.message;
            return error;
        }
        frame.timing_ms.render += result->timing_ms.render;
        frame.timing_ms.compare += result->timing_ms.compare;
        frame.timing_ms.reduce += result->timing_ms.reduce;
        for (const TargetResult& target : result->targets) frame.pairs_drawn += target.screen_rect.empty() ? 0 : 1;
        frame.observers.push_back(std::move(*result));
    }
    frame.timing_ms.total = msSince(t_start);
    return frame;
}

// A query's options in sample space: the level-of-detail bound is in pixels, and a pixel is `rows`
// samples tall there (the levels chosen are those of one sample per pixel).
double lodBoundInSamples(double lod_error_px, const SampleGrid& grid) { return lod_error_px * grid.rows; }

// A result drawn in sample space, told in the observer's pixels, with its detection assessed again
// there: detection converts counts to pixels (visible / samples_per_pixel) and reads the pixel
// observer's angle per pixel, so a critical dimension does not grow with the samples.
void backToPixels(QueryResult& result, const Observer& observer, const SampleGrid& grid, const Scene& scene) {
    if (grid.samples() == 1) return;
    toPixelSpace(result, observer, grid);
    assessDetections(result, observer, scene.detection);
}

}  // namespace

struct Session::State {
    std::unique_ptr<Context> context;
    std::unique_ptr<rhi::Device> device;  // its caps() are the context's, after the mask: the session's one Caps
    std::string reason;
    std::unique_ptr<FrameResources> resources;
    std::shared_ptr<const Scene> scene;
    LogCallback log;
    // `--reduction auto`: the calibration file, read on the first auto query (a malformed one is a
    // warning on every auto result, and the default table serves).
    std::optional<CalibrationFile> calibration;
    std::string calibration_warning;
    std::set<std::string> said;  // each choice and warning is logged once
    bool levels_uploaded = false;  // the scene's levels of detail are on the device
    // A GL context is current on one thread at a time, and the session's was made current where it
    // was created: a call from another thread would fail inside EGL, or worse inside GLX or OSMesa.
    std::thread::id owner = std::this_thread::get_id();

    Status onOwnerThread(const char* call) const {
        if (std::this_thread::get_id() == owner) return {};
        return badInput(std::string("Session::") + call +
                        ": called from a thread other than the one that created the session; its GL context "
                        "belongs to that thread: call it from there, or create a session on each thread");
    }

    // N samples as `pattern` asks, on this device (core/query/sample_grid.hpp).
    Result<SampleGrid> sampleGrid(int samples, SamplePattern pattern) const {
        return sampleGridFor(samples, pattern, device->declaration(), device->name(), device->caps());
    }

    void say(LogLevel level, const std::string& message) {
        if (log && said.insert(message).second) log(level, message);
    }

    // Levels of detail are built the first time they are asked for: most queries never need them,
    // and simplifying a 69,000-triangle mesh costs a noticeable fraction of a second.
    Status ensureLevels(double lod_error_px) {
        if (!std::isfinite(lod_error_px) || lod_error_px < 0.0)
            return badInput("lod_error_px must be a finite number of pixels, 0 or more (0: full detail); got " +
                            std::to_string(lod_error_px));
        if (lod_error_px == 0.0 || levels_uploaded) return {};
        const auto t_start = Clock::now();
        std::vector<MeshLevels> levels;
        levels.reserve(scene->meshes.size());
        std::size_t simplified = 0;
        for (const MeshData& mesh : scene->meshes) {
            levels.push_back(buildMeshLevels(mesh));
            simplified += levels.back().coarser.empty() ? 0 : 1;
        }
        SYNVIS_TRY(device->uploadScene(*scene, levels));
        levels_uploaded = true;
        say(LogLevel::Debug, "levels of detail: " + std::to_string(simplified) + " of " +
                                 std::to_string(scene->meshes.size()) + " meshes simplified in " +
                                 std::to_string(int(msSince(t_start))) + " ms");
        return {};
    }

    ReductionChoice chooseAuto(const Observer& observer, Algorithm algorithm) {
        if (!calibration) {
            Result<CalibrationFile> read = readCalibrationFile(calibrationPath());
            if (!read) calibration_warning = read.error().message + "; using the default table";
            calibration = read ? *read : CalibrationFile{};
        }
        return chooseReduction(*calibration, device->caps(), device->declaration(), device->name(), algorithm,
                               observer.width, observer.height);
    }

    ~State() {
        // GL objects go before the context that owns them.
        resources.reset();
        device.reset();
        context.reset();
    }
};

Session::~Session() = default;

namespace {

struct ContextAndDevice {
    std::unique_ptr<Context> context;
    CreatedDevice device;
};

// A back end that draws with no GL (raycast): no context is made, its caps are its own.
Result<ContextAndDevice> withoutGl(const std::string& backend, const SessionOptions& options, std::string reason) {
    if (options.context != "auto" && options.context != "none")
        return badInput("back end " + backend + " draws with no GL context; context '" + options.context +
                        "' does not apply to it (leave it auto, or say none)");
    ContextAndDevice made;
    made.context = createNoGlContext();
    auto caps = capsWithoutContext(backend, options.disable);
    if (!caps) return caps.error();
    auto created = createDevice(backend, *made.context, *caps);
    if (!created) return created.error();
    made.device = std::move(*created);
    if (!reason.empty()) made.device.reason = std::move(reason);
    return made;
}

Result<ContextAndDevice> makeContextAndDevice(const SessionOptions& options) {
    if (backendNeedsNoContext(options.backend)) return withoutGl(options.backend, options, {});
    const std::string gpu_free = autoBackendWithoutGpu();
    if (options.backend == "auto" && options.context == "none") {
        if (gpu_free.empty()) return unavailable("context none: no back end that draws without GL is built here");
        return withoutGl(gpu_free, options, "auto: " + gpu_free + ", context none asked for");
    }
    const bool prefer_gpu_free = options.backend == "auto" && autoPrefersBackendWithoutGpu();
    ContextOptions context_options;
    context_options.width = options.width;
    context_options.height = options.height;
    context_options.log = options.log;
    // auto walks the providers until one has a back end that can run (say, a drawable for
    // rtt-copy once FBOs are masked away); a back end that needs no GL says nothing of a context.
    context_options.reject_for_auto = [&](Context& candidate) -> std::string {
        auto caps = queryCaps(candidate, options.disable);
        if (!caps) return caps.error().message;
        if (options.backend != "auto") return whyBackendCannotRun(options.backend, *caps);
        std::string why;
        for (const BackendInfo& b : backends()) {
            if (backendNeedsNoContext(b.name)) continue;
            const std::string missing = whyBackendCannotRun(b.name, *caps);
            if (missing.empty()) return {};
            why += (why.empty() ? "" : "; ") + missing;
        }
        return "no back end can run: " + why;
    };
    auto context = createContext(options.context, context_options);
    if (!context) {
        if (!prefer_gpu_free) return context.error();
        return withoutGl(gpu_free, options, "auto: " + gpu_free + ", as no GL context could be made (" +
                                                context.error().message + ")");
    }
    auto caps = queryCaps(**context, options.disable);
    if (!caps) return caps.error();
    if (prefer_gpu_free && isSoftwareRenderer(*caps)) {
        const std::string renderer = caps->renderer;
        (*context).reset();  // its GL is not needed: rays on the CPU beat a rasteriser on the CPU
        return withoutGl(gpu_free, options, "auto: " + gpu_free + ", as the only GL here is a software rasteriser (" +
                                                renderer + "); the GL back ends are auto's on a hardware GPU");
    }
    auto created = createDevice(options.backend, **context, *caps);
    if (!created) return created.error();
    ContextAndDevice made;
    made.context = std::move(*context);
    made.device = std::move(*created);
    if (options.backend == "auto" && !gpu_free.empty() && !prefer_gpu_free && isSoftwareRenderer(*caps))
        made.device.reason += "; " + gpu_free + " would be auto's on this software rasteriser with SYNVIS_AUTO_RAYCAST=1";
    return made;
}

}  // namespace

Result<std::unique_ptr<Session>> Session::create(const SessionOptions& options) {
    Result<ContextAndDevice> made = makeContextAndDevice(options);
    if (!made) return made.error();

    std::unique_ptr<Session> session(new Session());
    session->state_ = std::make_unique<State>();
    State& s = *session->state_;
    s.context = std::move(made->context);
    s.device = std::move(made->device.device);
    s.reason = std::move(made->device.reason);
    s.resources = std::make_unique<FrameResources>(*s.device);
    s.log = options.log;
    s.say(LogLevel::Info, selectionLine(s.device->name(), s.context->provider(), s.device->caps()));
    s.say(LogLevel::Debug, "context: " + s.context->description());
    s.say(LogLevel::Debug, "back end " + std::string(s.device->name()) + ": " + s.reason);
    s.say(LogLevel::Debug, s.device->caps().versionLine());
    s.say(LogLevel::Debug, "back end choices: " + s.device->choices());
    return session;
}

Status Session::setScene(Scene scene) { return setScene(std::make_shared<const Scene>(std::move(scene))); }

Status Session::setScene(std::shared_ptr<const Scene> scene) {
    State& s = *state_;
    SYNVIS_TRY(s.onOwnerThread("setScene"));
    if (!scene) return badInput("Session::setScene: no scene (a null pointer)");
    SYNVIS_TRY(s.context->makeCurrent());
    for (const Object& o : scene->objects)
        if (o.mesh < 0 || o.mesh >= int(scene->meshes.size()) || o.material < 0 ||
            o.material >= int(scene->materials.size()))
            return badInput(scene->source + ": object '" + o.name + "' names a mesh or material that does not exist");
    // A failed upload leaves no scene: evaluate then says so instead of drawing half of one.
    s.scene.reset();
    s.levels_uploaded = false;
    SYNVIS_TRY(s.device->uploadScene(*scene));
    s.scene = std::move(scene);
    return {};
}

const Scene* Session::scene() const { return state_->scene.get(); }

Status Session::prepareLevelsOfDetail() {
    State& s = *state_;
    SYNVIS_TRY(s.onOwnerThread("prepareLevelsOfDetail"));
    if (!s.scene) return badInput("no scene: call Session::setScene before prepareLevelsOfDetail");
    SYNVIS_TRY(s.context->makeCurrent());
    return s.ensureLevels(1.0);
}

Result<QueryResult> Session::evaluate(const Observer& observer, Algorithm algorithm, const QueryOptions& options) {
    State& s = *state_;
    SYNVIS_TRY(s.onOwnerThread("evaluate"));
    if (!s.scene) return badInput("no scene: call Session::setScene before evaluate");
    SYNVIS_TRY(s.context->makeCurrent());
    SYNVIS_TRY(s.ensureLevels(options.lod_error_px));
    // Supersampled: every pass runs on the observer drawn at its samples, so the planner, the
    // reductions and their encodings see the real sample count.
    auto grid = s.sampleGrid(options.samples, options.sample_pattern);
    if (!grid) return grid.error();
    SYNVIS_TRY(checkSampleSpace(observer, *grid, s.device->declaration()));
    const Observer drawn = sampleSpaceObserver(observer, *grid);
    // Auto is resolved here, from the calibration or the default table (core/reduction_choice.hpp).
    QueryOptions chosen = options;
    chosen.lod_error_px = lodBoundInSamples(options.lod_error_px, *grid);
    chosen.sample_pattern = samplePatternOf(*grid);
    std::optional<ReductionChoice> choice;
    if (options.reduction.kind == Reduction::Kind::Auto) {
        choice = s.chooseAuto(drawn, algorithm);
        chosen.reduction = choice->reduction;
        s.say(LogLevel::Debug, "reduction auto: " + choice->reason);
    }
    // Auto chooses only what resolveReduction lets run on this device: nothing to retry.
    auto result = runVisibilityQuery(*s.device, *s.resources, *s.scene, drawn, algorithm, chosen);
    if (!result) return result.error();
    backToPixels(*result, observer, *grid, *s.scene);
    if (choice && !s.calibration_warning.empty()) result->warnings.push_back(s.calibration_warning);
    result->context = s.context->provider();
    result->backend_reason = s.reason;
    for (const std::string& warning : result->warnings)
        s.say(LogLevel::Warning, "observer " + observer.name + ", " + algorithmName(algorithm) + ": " + warning);
    return result;
}

std::string Session::explain(const Observer& observer, Algorithm algorithm, const QueryOptions& options) const {
    if (Status thread = state_->onOwnerThread("explain"); !thread) return thread.error().message;
    if (!state_->scene) return "no scene: call Session::setScene first";
    const auto grid = state_->sampleGrid(options.samples, options.sample_pattern);
    if (!grid) return grid.error().message + "\n";
    const Observer drawn = sampleSpaceObserver(observer, *grid);
    QueryOptions in_samples = options;
    in_samples.lod_error_px = lodBoundInSamples(options.lod_error_px, *grid);
    in_samples.sample_pattern = samplePatternOf(*grid);
    const PassPlan plan = planPasses(*state_->scene, drawn, algorithm, planOptions(*state_->device, in_samples));
    std::string text = grid->samples() > 1
                           ? describeSampleGrid(observer, *grid, state_->device->declaration()) + "\n"
                           : std::string();
    text += explainPlan(plan, *state_->scene, drawn, algorithm);
    if (options.reduction.kind == Reduction::Kind::Auto) {
        const ReductionChoice choice = state_->chooseAuto(drawn, algorithm);
        text += "reduction auto: " + choice.reduction.name() + " (" + choice.reason + ")\n";
    }
    return text;
}

Result<FrameResult> Session::evaluateFrame(const std::vector<Observer>& observers, Algorithm algorithm,
                                          const FrameOptions& options) {
    State& s = *state_;
    SYNVIS_TRY(s.onOwnerThread("evaluateFrame"));
    if (!s.scene) return badInput("no scene: call Session::setScene before evaluateFrame");
    SYNVIS_TRY(s.context->makeCurrent());
    SYNVIS_TRY(s.ensureLevels(options.lod_error_px));
    if (!options.batch) return evaluateOneByOne(*this, observers, algorithm, options);
    // Supersampled: the frame lays out and draws every observer at its samples (see evaluate).
    auto grid = s.sampleGrid(options.samples, options.sample_pattern);
    if (!grid) return grid.error();
    for (const Observer& observer : observers) SYNVIS_TRY(checkSampleSpace(observer, *grid, s.device->declaration()));
    const std::vector<Observer> drawn = sampleSpaceObservers(observers, *grid);
    FrameOptions in_samples = options;
    in_samples.lod_error_px = lodBoundInSamples(options.lod_error_px, *grid);
    in_samples.sample_pattern = samplePatternOf(*grid);
    auto frame = runBatchedFrame(*s.device, *s.resources, *s.scene, drawn, algorithm, in_samples);
    if (!frame) return frame.error();
    for (std::size_t o = 0; o < frame->observers.size() && o < observers.size(); ++o)
        backToPixels(frame->observers[o], observers[o], *grid, *s.scene);
    for (QueryResult& result : frame->observers) {
        result.context = s.context->provider();
        result.backend_reason = s.reason;
        for (const std::string& warning : result.warnings)
            s.say(LogLevel::Warning, "observer " + result.observer + ", " + algorithmName(algorithm) + ": " + warning);
    }
    return frame;
}

std::string Session::explainFrame(const std::vector<Observer>& observers, Algorithm algorithm,
                                  const FrameOptions& options) const {
    if (Status thread = state_->onOwnerThread("explainFrame"); !thread) return thread.error().message;
    if (!state_->scene) return "no scene: call Session::setScene first";
    if (!options.batch) {
        std::string text = "one at a time: " + oneByOneReason(options) + "\n";
        for (const Observer& observer : observers) text += explain(observer, algorithm, options);
        return text;
    }
    const auto grid = state_->sampleGrid(options.samples, options.sample_pattern);
    if (!grid) return grid.error().message + "\n";
    FrameOptions in_samples = options;
    in_samples.lod_error_px = lodBoundInSamples(options.lod_error_px, *grid);
    in_samples.sample_pattern = samplePatternOf(*grid);
    auto layout = batchedFrameLayout(*state_->device, *state_->scene, sampleSpaceObservers(observers, *grid), algorithm,
                                     in_samples);
    if (!layout) return "no batched frame: " + layout.error().message + "\n";
    std::string text;
    for (const Observer& observer : observers)
        if (grid->samples() > 1)
            text += observer.name + ": " + describeSampleGrid(observer, *grid, state_->device->declaration()) + "\n";
    return text + explainLayout(*layout, *state_->scene, algorithm);
}

std::string Session::backendName() const { return state_->device->name(); }
std::string Session::contextName() const { return state_->context->provider(); }
std::string Session::contextDescription() const { return state_->context->description(); }
const std::string& Session::selectionReason() const { return state_->reason; }
std::string Session::glVersion() const { return state_->device->caps().versionLine(); }
std::string Session::implementationChoices() const { return state_->device->choices(); }
// The back end's own limit: rtt-copy draws into no renderbuffer, so only the texture size binds it.
int Session::maxViewWidth() const { return state_->device->declaration().max_target_width; }
int Session::maxViewHeight() const { return state_->device->declaration().max_target_height; }

rhi::Device& SessionAccess::device(Session& session) { return *session.state_->device; }
const Caps& SessionAccess::caps(const Session& session) { return session.state_->device->caps(); }

}  // namespace synvis
