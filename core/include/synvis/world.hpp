// A world a simulation steps: meshes, textures and materials uploaded once; entities that move,
// appear and disappear; observers with their own eye, view, resolution and sight range; and one
// call per frame that answers who sees whom.
// One world per session, context and thread: a call from a thread other than the world's own is
// refused (a BadInput error saying so; the accessors answer "none": nullopt, null, empty), never
// undefined behaviour.
#pragma once
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <synvis/algorithm.hpp>
#include <synvis/frame.hpp>
#include <synvis/observer.hpp>
#include <synvis/scene.hpp>
#include <synvis/status.hpp>

namespace synvis {

class Session;

using EntityId = std::size_t;
using ObserverId = std::size_t;

struct Entity {
    std::string name;
    int mesh = -1;      // index into the world's Scene::meshes
    int material = -1;  // index into the world's Scene::materials
    glm::dmat4 model{1.0};  // world coordinates in double, as Object::model
    bool target = false;
    bool visible = true;  // false: not drawn, not counted, as if absent
};

class World {
public:
    // The scene's meshes, textures and materials go to the session's device once; its objects
    // become entities (ids 0, 1, ... in file order) and its observers the world's (likewise). The
    // world is the session's scene from then on (Session::setScene elsewhere ends it: the world's
    // calls then say so).
    static Result<std::unique_ptr<World>> create(Session& session, Scene scene);
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    Result<EntityId> addEntity(const Entity& entity);
    Status removeEntity(EntityId id);
    Status setTransform(EntityId id, const glm::dmat4& model);
    Status setVisible(EntityId id, bool visible);
    Status setTarget(EntityId id, bool target);
    std::optional<EntityId> findEntity(const std::string& name) const;
    const Entity* entity(EntityId id) const;  // null when removed or never made

    Result<ObserverId> addObserver(const Observer& observer);
    Status setObserver(ObserverId id, const Observer& observer);
    Status removeObserver(ObserverId id);
    std::vector<ObserverId> observerIds() const;  // the live ones, in the order frames evaluate them

    // Every observer against every target in its range: one QueryResult per live observer.
    // FrameResult::observers[i].targets lists the targets in entity order; targetIds() says which.
    Result<FrameResult> evaluate(Algorithm algorithm, const FrameOptions& options = {});
    // The same for the given observers only (ids from addObserver).
    Result<FrameResult> evaluate(const std::vector<ObserverId>& observers, Algorithm algorithm,
                                 const FrameOptions& options = {});
    std::vector<EntityId> targetIds() const;  // live, visible targets in entity order

    // The frame's passes (pages, tiles, atlas) and what was left out (`synvis run --explain`).
    std::string explain(Algorithm algorithm, const FrameOptions& options = {});

    // The world now, as a scene: visible entities as objects, live observers.
    const Scene& scene();

private:
    World() = default;
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace synvis
