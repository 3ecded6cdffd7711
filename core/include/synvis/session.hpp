// The library's front door: a GL context, a back end on it, a scene, and visibility queries.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include <vector>

#include <synvis/algorithm.hpp>
#include <synvis/frame.hpp>
#include <synvis/log.hpp>
#include <synvis/pass_image.hpp>
#include <synvis/reduction.hpp>
#include <synvis/results.hpp>
#include <synvis/sampling.hpp>
#include <synvis/scene.hpp>
#include <synvis/status.hpp>

namespace synvis {

struct SessionOptions {
    std::string context = "auto";  // egl | egl-device | egl-pbuffer | osmesa | glx | glfw | auto
    std::string backend = "auto";  // fbo-mrt | rtt-copy | cpu-readback | auto
    std::string disable;           // capability mask, "a,b"; SYNVIS_DISABLE is added to it
    int width = 512, height = 512; // initial drawable size
    LogCallback log;               // where diagnostics go; none: the library stays silent
};

struct QueryOptions {
    Reduction reduction;
    bool plan = true;             // false: the unplanned run (everything drawn), for comparison
    std::string dump_images_dir;  // non-empty: write a PNG of every pass there
    // Set: every pass's picture is handed here as well (in memory, on the calling thread, during
    // evaluate()); with or without dump_images_dir. Costs a read-back per pass: off by default.
    std::function<void(const PassImage&)> pass_images;
    // Level of detail (`--lod-error PX`): > 0 draws each object at the coarsest simplified level
    // whose measured geometric error projects to at most this many pixels at its distance, the
    // same level in the scene pass and alone. Counts then differ from full detail's near
    // silhouettes (bench accuracy measures by how much). 0, the default: full detail, exact.
    double lod_error_px = 0.0;
    // Samples per pixel (`--samples N`): 1, 2, 4, 8 or 16. Counts are then in samples and
    // QueryResult::samples_per_pixel says N; any other N is BadInput, and so is a view whose samples
    // are more than the context renders (they are held width*sx by height*sy, a 2x1, 2x2, 4x2 or 4x4
    // block per pixel, however they were drawn).
    int samples = 1;
    // Where they lie (`--sampling`): multisampled attachments where the back end has them for N,
    // else a supersampled regular grid (Auto); or one of the two, asked for (see <synvis/sampling.hpp>).
    // QueryResult::sample_pattern says which ran.
    SamplePattern sample_pattern = SamplePattern::Auto;
};

// A session belongs to the thread that created it (its GL context is current there): setScene,
// evaluate, evaluateFrame, explain and explainFrame from any other thread are refused with BadInput;
// destroy it there too.
class Session {
public:
    static Result<std::unique_ptr<Session>> create(const SessionOptions& options);
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    // Uploads the scene's meshes and textures; queries then refer to it. The session keeps the scene
    // (a copy, or the shared one), so nothing the caller frees can dangle.
    Status setScene(Scene scene);
    Status setScene(std::shared_ptr<const Scene> scene);
    const Scene* scene() const;  // the scene set last; null before the first setScene

    // Simplifies every mesh of the scene (once per mesh, however many objects use it) and uploads
    // the levels. The first query with lod_error_px > 0 does it if this was not called; a host calls
    // it at set-up so no frame pays for it. Kept until the next setScene.
    Status prepareLevelsOfDetail();

    Result<QueryResult> evaluate(const Observer& observer, Algorithm algorithm, const QueryOptions& options = {});

    // What evaluate() would run, and what it leaves out and why (`synvis run --explain`).
    std::string explain(const Observer& observer, Algorithm algorithm, const QueryOptions& options = {}) const;

    // Every given observer against every target of the scene as one frame (batched unless the
    // options say otherwise; <synvis/frame.hpp>). Same counts as evaluate() per observer.
    Result<FrameResult> evaluateFrame(const std::vector<Observer>& observers, Algorithm algorithm,
                                      const FrameOptions& options = {});
    // The frame's passes: pages, tiles, atlas pages, read-backs, and what was left out.
    std::string explainFrame(const std::vector<Observer>& observers, Algorithm algorithm,
                             const FrameOptions& options = {}) const;

    std::string backendName() const;         // "fbo-mrt"
    std::string contextName() const;         // "egl"
    std::string contextDescription() const;  // "EGL 1.5 (Mesa Project), surfaceless platform; OpenGL 4.5 ..."
    std::string glVersion() const;           // "GL 4.5 (compat), GLSL 4.50, llvmpipe ..."
    std::string implementationChoices() const;  // "MRT: native; read-back: PBO" (chosen once, at creation)
    const std::string& selectionReason() const;  // why this back end (auto) / that it was asked for
    int maxViewWidth() const;                // the largest observer width and height this context renders
    int maxViewHeight() const;

private:
    friend struct SessionAccess;  // the library's own tools reach the machinery through core/query
    Session() = default;
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace synvis
