// The world keeps one Scene that the session's device drew its meshes and textures from; entities
// change only that scene's objects (the device reads an object's mesh, material and model at each
// draw), so a frame re-uploads nothing.
#include <synvis/world.hpp>

#include <cmath>
#include <limits>
#include <thread>
#include <utility>

#include <synvis/session.hpp>

namespace synvis {

struct World::State {
    Session* session = nullptr;
    // Its session's GL context is current on the thread that made the world, and the entities are
    // not guarded: every call from elsewhere is refused before it touches either.
    std::thread::id owner = std::this_thread::get_id();
    std::shared_ptr<Scene> scene;
    std::vector<std::optional<Entity>> entities;
    std::vector<std::optional<Observer>> observers;
    bool objects_dirty = true;

    std::string idText(const char* kind, std::size_t id) const { return std::string(kind) + " " + std::to_string(id); }

    Status onOwnerThread(const char* call) const {
        if (std::this_thread::get_id() == owner) return {};
        return badInput(std::string("World::") + call +
                        ": called from a thread other than the one that created the world; its session's GL "
                        "context belongs to that thread: call it from there, or make a session and a world on "
                        "each thread");
    }
    bool elsewhere() const { return std::this_thread::get_id() != owner; }

    Result<Entity*> live(EntityId id, const char* call) {
        SYNVIS_TRY(onOwnerThread(call));
        if (id >= entities.size() || !entities[id])
            return badInput(std::string("World::") + call + ": no entity " + std::to_string(id) +
                            " (removed, or never made: addEntity gives the ids)");
        return &*entities[id];
    }

    Status checkEntity(const Entity& e, const char* call) const {
        if (e.mesh < 0 || e.mesh >= int(scene->meshes.size()))
            return badInput(std::string("World::") + call + ": entity '" + e.name + "' names mesh " +
                            std::to_string(e.mesh) + "; the world has meshes 0.." +
                            std::to_string(int(scene->meshes.size()) - 1));
        if (e.material < 0 || e.material >= int(scene->materials.size()))
            return badInput(std::string("World::") + call + ": entity '" + e.name + "' names material " +
                            std::to_string(e.material) + "; the world has materials 0.." +
                            std::to_string(int(scene->materials.size()) - 1));
        return checkTransform(e.model, e.name, call);
    }

    static Status checkTransform(const glm::dmat4& m, const std::string& name, const char* call) {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) {
                if (!std::isfinite(m[c][r]))
                    return badInput(std::string("World::") + call + ": entity '" + name +
                                    "': the transform has a NaN or infinite element");
                // Each draw rounds its eye-relative matrix to float.
                if (!(std::abs(m[c][r]) <= double(std::numeric_limits<float>::max())))
                    return badInput(std::string("World::") + call + ": entity '" + name +
                                    "': the transform has an element beyond float's range");
            }
        return {};
    }

    // The session must still draw from this world's scene: another setScene ends the world.
    Status stillTheScene(const char* call) const {
        if (session->scene() != scene.get())
            return badInput(std::string("World::") + call +
                            ": the session's scene was replaced by Session::setScene; make a new World");
        return {};
    }

    void rebuildObjects() {
        if (!objects_dirty) return;
        scene->objects.clear();
        for (const std::optional<Entity>& e : entities)
            if (e && e->visible) scene->objects.push_back({e->name, e->mesh, e->material, e->target, e->model});
        scene->observers.clear();
        for (const std::optional<Observer>& o : observers)
            if (o) scene->observers.push_back(*o);
        objects_dirty = false;
    }

    std::vector<Observer> liveObservers(const std::vector<ObserverId>& ids, std::string& problem) const {
        std::vector<Observer> list;
        for (ObserverId id : ids) {
            if (id >= observers.size() || !observers[id]) {
                problem = "World::evaluate: no observer " + std::to_string(id) + " (removed, or never made)";
                return {};
            }
            list.push_back(*observers[id]);
        }
        return list;
    }
};

World::~World() = default;

Result<std::unique_ptr<World>> World::create(Session& session, Scene scene) {
    std::unique_ptr<World> world(new World());
    world->state_ = std::make_unique<State>();
    State& s = *world->state_;
    s.session = &session;
    for (const Object& o : scene.objects) s.entities.push_back(Entity{o.name, o.mesh, o.material, o.model, o.target, true});
    for (const Observer& o : scene.observers) s.observers.push_back(o);
    s.scene = std::make_shared<Scene>(std::move(scene));
    for (const std::optional<Entity>& e : s.entities) SYNVIS_TRY(s.checkEntity(*e, "create"));
    SYNVIS_TRY(session.setScene(std::shared_ptr<const Scene>(s.scene)));
    return world;
}

Result<EntityId> World::addEntity(const Entity& entity) {
    State& s = *state_;
    SYNVIS_TRY(s.onOwnerThread("addEntity"));
    SYNVIS_TRY(s.checkEntity(entity, "addEntity"));
    s.entities.push_back(entity);
    s.objects_dirty = true;
    return s.entities.size() - 1;
}

Status World::removeEntity(EntityId id) {
    auto e = state_->live(id, "removeEntity");
    if (!e) return e.error();
    state_->entities[id].reset();
    state_->objects_dirty = true;
    return {};
}

Status World::setTransform(EntityId id, const glm::dmat4& model) {
    auto e = state_->live(id, "setTransform");
    if (!e) return e.error();
    SYNVIS_TRY(State::checkTransform(model, (*e)->name, "setTransform"));
    (*e)->model = model;
    state_->objects_dirty = true;
    return {};
}

Status World::setVisible(EntityId id, bool visible) {
    auto e = state_->live(id, "setVisible");
    if (!e) return e.error();
    (*e)->visible = visible;
    state_->objects_dirty = true;
    return {};
}

Status World::setTarget(EntityId id, bool target) {
    auto e = state_->live(id, "setTarget");
    if (!e) return e.error();
    (*e)->target = target;
    state_->objects_dirty = true;
    return {};
}

std::optional<EntityId> World::findEntity(const std::string& name) const {
    if (state_->elsewhere()) return std::nullopt;  // the accessors answer "none" off the owner thread
    for (std::size_t i = 0; i < state_->entities.size(); ++i)
        if (state_->entities[i] && state_->entities[i]->name == name) return i;
    return std::nullopt;
}

const Entity* World::entity(EntityId id) const {
    if (state_->elsewhere()) return nullptr;
    return id < state_->entities.size() && state_->entities[id] ? &*state_->entities[id] : nullptr;
}

Result<ObserverId> World::addObserver(const Observer& observer) {
    SYNVIS_TRY(state_->onOwnerThread("addObserver"));
    state_->observers.push_back(observer);
    state_->objects_dirty = true;
    return state_->observers.size() - 1;
}

Status World::setObserver(ObserverId id, const Observer& observer) {
    SYNVIS_TRY(state_->onOwnerThread("setObserver"));
    if (id >= state_->observers.size() || !state_->observers[id])
        return badInput("World::setObserver: no observer " + std::to_string(id) + " (removed, or never made)");
    state_->observers[id] = observer;
    state_->objects_dirty = true;
    return {};
}

Status World::removeObserver(ObserverId id) {
    SYNVIS_TRY(state_->onOwnerThread("removeObserver"));
    if (id >= state_->observers.size() || !state_->observers[id])
        return badInput("World::removeObserver: no observer " + std::to_string(id) + " (removed, or never made)");
    state_->observers[id].reset();
    state_->objects_dirty = true;
    return {};
}

std::vector<ObserverId> World::observerIds() const {
    std::vector<ObserverId> ids;
    if (state_->elsewhere()) return ids;
    for (std::size_t i = 0; i < state_->observers.size(); ++i)
        if (state_->observers[i]) ids.push_back(i);
    return ids;
}

std::vector<EntityId> World::targetIds() const {
    std::vector<EntityId> ids;
    if (state_->elsewhere()) return ids;
    for (std::size_t i = 0; i < state_->entities.size(); ++i)
        if (state_->entities[i] && state_->entities[i]->visible && state_->entities[i]->target) ids.push_back(i);
    return ids;
}

Result<FrameResult> World::evaluate(Algorithm algorithm, const FrameOptions& options) {
    return evaluate(observerIds(), algorithm, options);
}

Result<FrameResult> World::evaluate(const std::vector<ObserverId>& ids, Algorithm algorithm,
                                    const FrameOptions& options) {
    State& s = *state_;
    SYNVIS_TRY(s.onOwnerThread("evaluate"));
    SYNVIS_TRY(s.stillTheScene("evaluate"));
    std::string problem;
    const std::vector<Observer> observers = s.liveObservers(ids, problem);
    if (!problem.empty()) return badInput(problem);
    s.rebuildObjects();
    return s.session->evaluateFrame(observers, algorithm, options);
}

std::string World::explain(Algorithm algorithm, const FrameOptions& options) {
    State& s = *state_;
    if (Status thread = s.onOwnerThread("explain"); !thread) return thread.error().message;
    if (Status same = s.stillTheScene("explain"); !same) return same.error().message;
    std::string problem;
    const std::vector<Observer> observers = s.liveObservers(observerIds(), problem);
    s.rebuildObjects();
    return s.session->explainFrame(observers, algorithm, options);
}

const Scene& World::scene() {
    static const Scene kNone{"<World::scene called from a thread other than the world's own: no scene>"};
    if (state_->elsewhere()) return kNone;
    state_->rebuildObjects();
    return *state_->scene;
}

}  // namespace synvis
