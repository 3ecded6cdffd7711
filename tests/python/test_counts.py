"""Counts from Python equal the command line's on every docs scene and every algorithm."""
import pytest

import synvis
from conftest import CONTEXT, DOCS_SCENES, cli_json, without_timing

CASES = [(scene, algorithm) for scene in DOCS_SCENES for algorithm in synvis.ALGORITHMS]


def counts(target: dict) -> tuple:
    return (target["name"], target["total"], target["visible"], target["hazy"], target["hidden"], target["status"])


def test_there_are_docs_scenes():
    assert len(DOCS_SCENES) >= 3, DOCS_SCENES


@pytest.mark.parametrize("scene_path,algorithm", CASES, ids=[f"{s.stem}-{a}" for s, a in CASES])
def test_frame_equals_cli(session, cli, scene_path, algorithm):
    expected = cli_json(cli, "run", str(scene_path), "--json", "--algorithm", algorithm, "--context", CONTEXT)
    scene = synvis.load_scene(scene_path)
    session.set_scene(scene)
    frame = session.evaluate_frame(None, algorithm)
    assert len(frame.observers) == len(expected) == len(scene.observers)
    for got, want in zip(frame.observers, expected):
        assert got.observer == want["observer"]
        assert [counts(t.to_dict()) for t in got.targets] == [counts(t) for t in want["targets"]]
        # Attributes and to_dict() agree, and to_dict() is the command line's JSON, timing aside.
        assert [(t.name, t.total, t.visible, t.hazy, t.hidden, t.status) for t in got.targets] == [
            counts(t) for t in want["targets"]
        ]
        assert without_timing(got.to_dict()) == without_timing(want)


@pytest.mark.parametrize("scene_path,algorithm", CASES, ids=[f"{s.stem}-{a}" for s, a in CASES])
def test_one_at_a_time_equals_cli(session, cli, scene_path, algorithm):
    expected = cli_json(cli, "run", str(scene_path), "--json", "--algorithm", algorithm, "--context", CONTEXT,
                        "--no-batch")
    scene = synvis.load_scene(scene_path)
    session.set_scene(scene)
    for observer, want in zip(scene.observers, expected):
        got = session.evaluate(observer, algorithm)
        assert [counts(t.to_dict()) for t in got.targets] == [counts(t) for t in want["targets"]]
        by_name = session.evaluate(observer.name, algorithm)  # an observer of the scene, by name
        assert [counts(t.to_dict()) for t in by_name.targets] == [counts(t) for t in want["targets"]]


def test_samples_and_lod_equal_cli(session, cli):
    scene_path = DOCS_SCENES[0]
    for extra, kwargs in (
        (["--samples", "4"], {"samples": 4}),
        (["--samples", "4", "--sampling", "grid"], {"samples": 4, "sampling": "grid"}),
        (["--lod-error", "2"], {"lod_error": 2.0}),
    ):
        expected = cli_json(cli, "run", str(scene_path), "--json", "--algorithm", "hazy", "--context", CONTEXT, *extra)
        session.set_scene(synvis.load_scene(scene_path))
        frame = session.evaluate_frame(None, "hazy", **kwargs)
        assert [without_timing(r.to_dict()) for r in frame.observers] == without_timing(expected), extra


def test_first_query_numbers(session):
    scene = synvis.default_scene(eye_x=5.0)
    session.set_scene(scene)
    figure = session.evaluate(scene.observers[0], "false-color").target("figure")
    assert (figure.visible, figure.total, figure.status) == (661, 1322, "ok")
