// The library's front door: a GL context, a back end on it, a scene, and visibility queries.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include <vector>

#include <synvis/algorithm.hpp>
#include <synvis/evaluation_options.hpp>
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
