"""World edits from Python: entities moved, hidden, added, removed, made targets; observers added,
changed, removed; every frame's counts equal the same scene evaluated as a session's own."""
import numpy as np
import pytest

import synvis
from conftest import SOURCE_DIR

PATROL = SOURCE_DIR / "docs" / "scenes" / "patrol.json"


def counts(result):
    return [(t.name, t.total, t.visible, t.hazy, t.status) for t in result.targets]


def reference(session_owner_scene, algorithm="false-color"):
    """The frame of a fresh session on the world's scene as it is now."""
    with synvis.Session(context="egl") as other:
        other.set_scene(session_owner_scene)
        return [counts(r) for r in other.evaluate_frame(None, algorithm).observers]


@pytest.fixture
def world(session):
    return synvis.World(session, synvis.load_scene(PATROL))


def test_entities_and_observers_start_from_the_scene(world):
    scene = synvis.load_scene(PATROL)
    assert [world.entity(i).name for i in range(len(scene.objects))] == [o.name for o in scene.objects]
    assert world.observer_ids() == list(range(len(scene.observers)))
    assert world.target_ids() == scene.target_indices()
    assert world.find_entity("runner") == [o.name for o in scene.objects].index("runner")
    assert world.find_entity("nobody") is None
    assert world.entity(999) is None
    np.testing.assert_array_equal(world.entity("runner").model, scene.objects[world.find_entity("runner")].model)


def test_edits_match_a_fresh_session(world):
    first = [counts(r) for r in world.evaluate("false-color").observers]
    assert first == reference(world.scene)

    runner = world.find_entity("runner")
    world.set_transform(runner, synvis.model_matrix(translate=(1, 0.9, -2), rotate_deg=(0, 30, 0)))
    world.set_visible("medic", False)
    world.set_target("north wall", True)
    moved = [counts(r) for r in world.evaluate("false-color").observers]
    assert moved != first
    assert moved == reference(world.scene)
    assert "medic" not in [t.name for t in world.evaluate("false-color").observers[0].targets]
    assert world.entity("medic").visible is False
    assert world.entity("north wall").target is True

    scene = world.scene
    extra = world.add_entity(synvis.Entity(name="crate", mesh=0, material=0, target=True,
                                           model=synvis.model_matrix(translate=(0, 0.9, 3))))
    assert world.find_entity("crate") == extra
    assert extra in world.target_ids()
    added = [counts(r) for r in world.evaluate("false-color").observers]
    assert added == reference(world.scene)
    world.remove_entity(extra)
    assert world.entity(extra) is None
    assert [counts(r) for r in world.evaluate("false-color").observers] == reference(scene)


def test_observer_edits(world):
    ids = world.observer_ids()
    tower = world.scene.find_observer("tower")
    closer = synvis.Observer(name="tower", eye=(6, 4, -6), look_at=tower.look_at, up=tower.up,
                             fov_y_deg=tower.fov_y_deg, width=tower.width, height=tower.height)
    world.set_observer("tower", closer)
    assert world.scene.find_observer("tower") == closer
    extra = world.add_observer(synvis.Observer(name="drone", eye=(0, 30, -1), look_at=(0, 0, 0), width=200, height=150))
    assert world.observer_ids() == ids + [extra]
    frame = world.evaluate("hazy")
    assert [r.observer for r in frame.observers] == ["south post", "west post", "tower", "drone"]
    assert [counts(r) for r in frame.observers] == reference(world.scene, "hazy")
    only = world.evaluate("hazy", ["drone", ids[0]])
    assert [r.observer for r in only.observers] == ["drone", "south post"]
    assert counts(only.observers[0]) == counts(frame.observer("drone"))
    world.remove_observer(extra)
    assert world.observer_ids() == ids
    with pytest.raises(synvis.BadInputError, match="no observer"):
        world.evaluate("hazy", [extra])


def test_results_are_the_frames_own(world):
    frame = world.evaluate("color")
    result = frame.observers[0]
    target = result.targets[0]
    assert target.detection is not None  # the library assessed it
    again = synvis.assess_detection(target, world.scene.observers[0], world.scene.detection, 2.5)
    target.detection = again
    assert frame.observers[0].targets[0].detection.time_seen_s == 2.5
    assert frame.observers[0].to_dict()["targets"][0]["time_seen_s"] == 2.5
    del frame, result
    assert target.name  # the target keeps its frame alive
    rect = target.screen_rect
    assert isinstance(rect, synvis.PixelRect) and len(tuple(rect)) == 4


def test_world_edits_refused(world):
    with pytest.raises(synvis.BadInputError):
        world.set_transform("runner", np.full((4, 4), np.nan))
    with pytest.raises(synvis.BadInputError, match="mesh"):
        world.add_entity(synvis.Entity(name="ghost", mesh=99, material=0))
    with pytest.raises(synvis.BadInputError, match="no entity"):
        world.set_visible("nobody", False)
    with pytest.raises(synvis.BadInputError):
        world.remove_entity(12345)
    with pytest.raises(TypeError):
        world.set_transform("runner", "not a matrix")


def test_set_scene_ends_the_world(session, world):
    session.set_scene(synvis.default_scene())
    with pytest.raises(synvis.BadInputError, match="make a new World"):
        world.evaluate("color")


def test_closing_the_session_closes_its_worlds():
    s = synvis.Session(context="egl")
    w = synvis.World(s, synvis.default_scene())
    s.close()
    assert s.closed and w.closed
    with pytest.raises(synvis.BadInputError, match="closed"):
        w.evaluate("color")
    with pytest.raises(synvis.BadInputError, match="closed"):
        s.evaluate("eye", "color")
