// The library's front door: a context, a back end on it, and visibility queries.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/algorithm.hpp"
#include "core/reduction.hpp"
#include "core/results.hpp"
#include "core/scene.hpp"
#include "core/status.hpp"

namespace synvis {

class Context;
namespace rhi { class Device; }

struct SessionOptions {
    std::string context = "auto";  // egl | egl-device | osmesa | glfw | auto
    std::string backend = "auto";  // fbo-mrt | cpu-readback | auto
    std::string disable;           // capability mask, "a,b"; SYNVIS_DISABLE is added to it
    int width = 512, height = 512; // initial drawable size
    bool verbose = false;
};

struct QueryOptions {
    Reduction reduction;
    bool plan = true;             // false: the unplanned run (everything drawn), for comparison
    std::string dump_images_dir;  // non-empty: write a PNG of every pass there
};

class Session {
public:
    static Result<std::unique_ptr<Session>> create(const SessionOptions& options);
    ~Session();

    // Uploads the scene's meshes and textures; queries then refer to it. The scene must outlive them.
    Status setScene(const Scene& scene);

    Result<QueryResult> evaluate(const Observer& observer, Algorithm algorithm, const QueryOptions& options = {});

    // What evaluate() would run, and what it leaves out and why (`synvis run --explain`).
    std::string explain(const Observer& observer, Algorithm algorithm, const QueryOptions& options = {}) const;

    const Caps& caps() const;
    std::string backendName() const;
    std::string contextName() const;
    std::string contextDescription() const;
    const std::string& selectionReason() const;  // why this back end (auto) / that it was asked for
    rhi::Device& device();

private:
    Session() = default;
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace synvis
