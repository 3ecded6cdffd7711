"""Every error kind arrives as its synvis.Error subclass; nothing aborts the interpreter; another
thread is refused; the GIL is released while the library works; the log reaches Python."""
import threading
import time

import numpy as np
import pytest

import synvis
from conftest import CONTEXT, SOURCE_DIR

KINDS = {
    "bad_input": (synvis.BadInputError, ValueError, 2),
    "unavailable": (synvis.UnavailableError, RuntimeError, 3),
    "gl": (synvis.GLError, RuntimeError, 1),
    "internal": (synvis.InternalError, RuntimeError, 1),
}


def test_the_classes():
    for kind, (cls, builtin, code) in KINDS.items():
        assert issubclass(cls, synvis.Error) and issubclass(cls, builtin)
        assert cls.kind == kind and cls.exit_code == code
        assert cls.__module__ == "synvis"


@pytest.mark.parametrize("kind", sorted(KINDS))
def test_each_kind_through_the_translator(kind):
    # The path every library error takes (C++ Error -> exception -> synvis.Error subclass); gl and
    # internal cannot be provoked on purpose, so each kind is also raised through it directly.
    cls, _, code = KINDS[kind]
    with pytest.raises(cls) as raised:
        synvis._synvis._raise(kind, f"a {kind} error")
    assert raised.value.kind == kind and raised.value.message == f"a {kind} error"
    assert str(raised.value) == f"a {kind} error" and raised.value.exit_code == code


def test_bad_input_from_the_library(session, tmp_path):
    with pytest.raises(synvis.BadInputError, match="expected a readable scene file"):
        synvis.load_scene(tmp_path / "missing.json")
    with pytest.raises(synvis.BadInputError, match=r"objects\[0\]"):
        synvis.parse_scene({"synvis_scene": 1, "objects": [{"name": "x", "mesh": "nothing"}]})
    with pytest.raises(synvis.BadInputError, match="algorithm 'sonar'"):
        session.evaluate(synvis.Observer(), "sonar")
    with pytest.raises(synvis.BadInputError, match="reduction"):
        session.evaluate(synvis.Observer(), "color", reduction="abacus")
    fresh = synvis.Session(context=CONTEXT)
    with pytest.raises(synvis.BadInputError, match="no scene"):
        fresh.evaluate(synvis.Observer(), "color")
    fresh.set_scene(synvis.default_scene())
    with pytest.raises(synvis.BadInputError, match="samples"):
        fresh.evaluate("eye", "color", samples=3)
    with pytest.raises(synvis.BadInputError, match="size"):
        fresh.evaluate(synvis.Observer(width=0, height=10), "color")
    with pytest.raises(synvis.BadInputError, match="lod_error"):
        fresh.evaluate("eye", "color", lod_error=-1.0)
    with pytest.raises(synvis.BadInputError, match="no observer called 'nobody'"):
        fresh.evaluate("nobody", "color")
    fresh.close()


def test_unavailable_from_the_library():
    with pytest.raises(synvis.UnavailableError) as raised:
        synvis.Session(context=CONTEXT, disable=["framebuffer_object"])
    assert raised.value.kind == "unavailable" and raised.value.exit_code == 3
    with pytest.raises(synvis.Error):
        synvis.Session(context="no-such-context")


def test_scenes_built_wrong_are_refused_not_drawn(session):
    scene = synvis.Scene()
    scene.add_mesh(synvis.MeshData("tri", positions=[[0, 0, 0], [1, 0, 0], [0, 1, 0]], indices=[0, 1, 7]))
    scene.add_material(synvis.Material("m"))
    scene.add_object(synvis.Object("o", mesh=0, material=0, target=True))
    with pytest.raises(synvis.BadInputError, match="past its 3 vertices"):
        session.set_scene(scene)
    with pytest.raises(synvis.BadInputError, match="past its 3 vertices"):
        synvis.World(session, scene)
    scene.meshes = [synvis.MeshData("tri", positions=[[0, 0, 0], [1, 0, 0], [0, 1, 0]], indices=[0, 1, 2])]
    scene.materials = [synvis.Material("m", texture=4)]
    with pytest.raises(synvis.BadInputError, match="texture 4"):
        session.set_scene(scene)
    with pytest.raises(synvis.BadInputError, match="three per triangle"):
        synvis.MeshData("bad", positions=np.zeros((3, 3)), indices=[0, 1])
    with pytest.raises(synvis.BadInputError, match="whole numbers"):
        synvis.MeshData("bad", positions=np.zeros((3, 3)), indices=[0.0, 1.0, 2.0])
    with pytest.raises(synvis.BadInputError, match=r"\(n, 3\)"):
        synvis.MeshData("bad", positions=np.zeros((3, 2)), indices=[0, 1, 2])
    with pytest.raises(synvis.BadInputError, match="vertex index"):
        synvis.MeshData("bad", positions=np.zeros((3, 3)), indices=[0, 1, -1])


def test_another_thread_is_refused(session):
    scene = synvis.load_scene(SOURCE_DIR / "docs" / "scenes" / "patrol.json")
    session.set_scene(scene)
    world = synvis.World(session, scene)
    caught = {}

    def elsewhere():
        calls = {
            "evaluate": lambda: session.evaluate("tower", "color"),
            "evaluate_frame": lambda: session.evaluate_frame(None, "color"),
            "set_scene": lambda: session.set_scene(scene),
            "explain": lambda: session.explain("tower", "color"),
            "close": lambda: session.close(),
            "world.evaluate": lambda: world.evaluate("color"),
            "world.set_visible": lambda: world.set_visible(0, False),
            "world.find_entity": lambda: world.find_entity("runner"),
            "world.explain": lambda: world.explain("color"),
            "World()": lambda: synvis.World(session, scene),
        }
        for name, call in calls.items():
            try:
                call()
                caught[name] = None
            except synvis.Error as e:
                caught[name] = e

    thread = threading.Thread(target=elsewhere)
    thread.start()
    thread.join()
    for name, error in caught.items():
        assert isinstance(error, synvis.BadInputError), name
        assert "thread" in str(error), (name, str(error))
    assert not session.closed
    # Still whole on its own thread.
    assert world.evaluate("color").observers[0].targets
    assert session.evaluate("tower", "color").targets


def test_the_gil_is_released_while_evaluating(session):
    session.set_scene(synvis.default_scene())
    big = synvis.Observer(name="big", eye=(0, 0, -100), width=2048, height=2048)
    session.evaluate(big, "hazy")  # warm: shaders compiled, targets allocated
    ticks = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks[0] += 1

    counter = threading.Thread(target=count)
    counter.start()
    try:
        # The counter's pace while this thread sleeps (the GIL free), then during evaluate(): were the
        # GIL held there, the counter would get only the odd switch interval (5 ms) around the call.
        before, t0 = ticks[0], time.perf_counter()
        time.sleep(0.3)
        idle = (ticks[0] - before) / (time.perf_counter() - t0)
        before, t0 = ticks[0], time.perf_counter()
        session.evaluate(big, "hazy", reduction="cpu")
        elapsed = time.perf_counter() - t0
        inside = (ticks[0] - before) / elapsed
    finally:
        stop.set()
        counter.join()
    assert elapsed > 0.05, f"evaluate() took {elapsed:.3f} s: too short to tell"
    assert inside > 0.1 * idle, f"the counter ran at {inside:.0f}/s during evaluate(), {idle:.0f}/s idle"


def test_the_log_reaches_python_and_its_errors_do_not_escape():
    messages = []
    with synvis.Session(context=CONTEXT, log=lambda level, message: messages.append((level, message))) as s:
        assert any(level == "info" and s.backend_name in message for level, message in messages), messages
        assert {level for level, _ in messages} <= {"debug", "info", "warning"}

    unraisable = []
    import sys

    old_hook = sys.unraisablehook
    sys.unraisablehook = lambda u: unraisable.append(u)
    try:
        def broken(level, message):
            raise RuntimeError("from the log")

        with synvis.Session(context=CONTEXT, log=broken) as s:
            s.set_scene(synvis.default_scene())
            assert s.evaluate("eye", "color").targets
    finally:
        sys.unraisablehook = old_hook
    assert unraisable and "from the log" in str(unraisable[0].exc_value)


def test_log_to_logger(caplog):
    import logging

    with caplog.at_level(logging.DEBUG, logger="synvis"):
        with synvis.Session(context=CONTEXT, log=synvis.log_to_logger()):
            pass
    assert any(r.name == "synvis" and r.levelno == logging.INFO for r in caplog.records)
