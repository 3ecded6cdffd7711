"""The module's surface: version, contexts and back ends, the stubs, scenes built in code from numpy
arrays, observers and matrices."""
import ast
import copy
import json
import re
from pathlib import Path

import numpy as np
import pytest

import synvis
from conftest import CONTEXT, SOURCE_DIR, cli_json, without_timing

PACKAGE = Path(synvis.__file__).resolve().parent


def test_version_is_the_projects():
    text = (SOURCE_DIR / "CMakeLists.txt").read_text()
    version = re.search(r"project\(\s*synvis\s+VERSION\s+([0-9.]+)", text).group(1)
    assert synvis.__version__ == version
    assert ".".join(map(str, synvis.version_info)) == version


def test_version_matches_the_command_line(cli):
    from conftest import run_cli

    assert synvis.__version__ in run_cli(cli, "--version").stdout


def test_contexts_and_backends_are_the_command_lines(cli):
    document = cli_json(cli, "info", "--json")
    assert [c["name"] for c in synvis.contexts()] == [c["name"] for c in document["contexts"]]
    assert [c["summary"] for c in synvis.contexts()] == [c["summary"] for c in document["contexts"]]
    assert synvis.backends() == document["backends"]
    # info() builds `synvis info --json`'s document from the same calls; where the command line
    # lists more (a back end that needs no context, on its own), the shared part must agree.
    info = synvis.info()
    assert info["synvis_version"] == document["synvis_version"]
    assert info["backends"] == document["backends"]
    assert len(info["contexts"]) == len(document["contexts"])
    for mine, theirs in zip(info["contexts"], document["contexts"]):
        assert {k: v for k, v in mine.items() if k != "backends"} == {k: v for k, v in theirs.items() if k != "backends"}
        theirs_by_name = {b["name"]: b for b in theirs.get("backends", [])}
        for backend in mine.get("backends", []):
            if backend["name"] in theirs_by_name:
                assert backend == theirs_by_name[backend["name"]], (mine["name"], backend["name"])


def test_stubs_name_everything_public():
    stub = ast.parse((PACKAGE / "_synvis.pyi").read_text())
    declared = {node.name for node in stub.body if isinstance(node, (ast.ClassDef, ast.FunctionDef))}
    declared |= {t.id for node in stub.body if isinstance(node, ast.AnnAssign) for t in [node.target]}
    public = {name for name in dir(synvis._synvis) if not name.startswith("__")}
    assert public - declared == set()
    assert (PACKAGE / "py.typed").exists()
    classes = {node.name: node for node in stub.body if isinstance(node, ast.ClassDef)}

    def members_of(node):
        members = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        members |= {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
        for base in node.bases:
            if isinstance(base, ast.Name) and base.id in classes:
                members |= members_of(classes[base.id])
        return members

    for name, node in classes.items():
        members = members_of(node)
        real = {m for m in dir(getattr(synvis, name)) if not m.startswith("_")} - {"args", "with_traceback", "add_note"}
        assert real - members == set(), name


def test_observer_values_and_copies():
    o = synvis.Observer(name="a", eye=np.array([1, 2, 3]), look_at=[0, 0, 0], width=64, height=32)
    assert o.eye == (1.0, 2.0, 3.0) and o.aspect_ratio() == 2.0
    p = copy.copy(o)
    p.eye = (0, 0, -5)
    assert o.eye == (1.0, 2.0, 3.0) and p != o
    assert o.view().shape == (4, 4) and o.projection().dtype == np.float64
    with pytest.raises(TypeError):
        o.eye = (1, 2)


def test_model_matrix_is_row_major():
    m = synvis.model_matrix(translate=(1, 2, 3), scale=2)
    np.testing.assert_array_equal(m[:3, 3], [1, 2, 3])
    np.testing.assert_array_equal(np.diag(m), [2, 2, 2, 1])
    r = synvis.model_matrix(rotate_deg=(0, 90, 0))
    np.testing.assert_array_equal(r @ [1, 0, 0, 1], [0, 0, -1, 1])


def test_scene_from_numpy_counts_as_the_file(session):
    """Every mesh of a docs scene copied out to numpy and back in gives the very same counts."""
    path = SOURCE_DIR / "docs" / "scenes" / "patrol.json"
    loaded = synvis.load_scene(path)
    rebuilt = synvis.Scene(source="rebuilt")
    for mesh in loaded.meshes:
        rebuilt.add_mesh(synvis.MeshData(mesh.name, positions=np.array(mesh.positions), indices=mesh.indices.reshape(-1, 3),
                                         normals=mesh.normals, uvs=mesh.uvs))
    for material in loaded.materials:
        rebuilt.add_material(synvis.Material(material.name, color=material.color, alpha=material.alpha))
    for o in loaded.objects:
        rebuilt.add_object(synvis.Object(o.name, mesh=o.mesh, material=o.material, target=o.target, model=o.model))
    rebuilt.lights = loaded.lights
    rebuilt.background = loaded.background
    rebuilt.observers = loaded.observers
    rebuilt.detection = loaded.detection
    for algorithm in synvis.ALGORITHMS:
        session.set_scene(loaded)
        want = [without_timing(r.to_dict()) for r in session.evaluate_frame(None, algorithm).observers]
        session.set_scene(rebuilt)
        got = [without_timing(r.to_dict()) for r in session.evaluate_frame(None, algorithm).observers]
        assert got == want, algorithm


def test_a_scene_from_scratch(session):
    quad = synvis.MeshData("quad", positions=[[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]],
                           indices=[[0, 1, 2], [0, 2, 3]])
    np.testing.assert_allclose(quad.normals, [[0, 0, 1]] * 4)
    assert quad.triangle_count() == 2 and quad.indices.dtype == np.uint32
    scene = synvis.Scene()
    m = scene.add_mesh(quad)
    red = scene.add_material(synvis.Material("red", color=(1, 0, 0)))
    grey = scene.add_material(synvis.Material("grey"))
    scene.add_object(synvis.Object("target", mesh=m, material=red, target=True))
    scene.add_object(synvis.Object("cover", mesh=m, material=grey,
                                   model=synvis.model_matrix(translate=(1, 0, -1))))
    scene.add_light(synvis.Light("ambient", color=(1, 1, 1)))
    scene.add_observer(synvis.Observer("cam", eye=(0, 0, -10), look_at=(0, 0, 0), width=64, height=64))
    assert scene.target_indices() == [0]
    session.set_scene(scene)
    t = session.evaluate("cam", "false-color").target("target")
    assert t.total > 0 and t.status == "ok"
    assert 0 < t.visible < t.total  # the cover hides part of it: the right half
    assert t.hidden == t.total - t.visible - t.hazy
    assert session.scene.objects[1].name == "cover"


def test_parse_scene_and_limits(tmp_path):
    text = json.dumps({"synvis_scene": 1, "meshes": {"b": {"box": [1, 1, 1]}}, "materials": {"m": {}},
                       "objects": [{"name": "t", "mesh": "b", "material": "m", "target": True}],
                       "observers": [{"name": "o", "eye": [0, 0, -5], "look_at": [0, 0, 0]}]})
    scene = synvis.parse_scene(text, source="inline")
    assert scene.source == "inline" and scene.objects[0].target
    with pytest.raises(synvis.BadInputError, match="SceneLimits::max_vertices"):
        synvis.parse_scene(text, limits=synvis.SceneLimits(max_vertices=3))
    with pytest.raises(synvis.BadInputError, match="no limit"):
        synvis.SceneLimits(max_everything=1)


def test_image_round_trip():
    pixels = np.zeros((2, 3, 4), np.uint8)
    pixels[0, 0] = (255, 0, 0, 255)
    image = synvis.Image(pixels, path="mem")
    assert (image.width, image.height) == (3, 2)
    np.testing.assert_array_equal(image.rgba, pixels)


def test_explain(session):
    scene = synvis.default_scene(eye_x=5.0)
    session.set_scene(scene)
    assert "figure" in session.explain("eye", "false-color")
    assert "batched frame" in session.explain_frame(None, "false-color")


def test_session_properties(session):
    assert session.context_name == CONTEXT
    assert session.backend_name in [b["name"] for b in synvis.backends()]
    assert session.max_view_width > 0 and session.gl_version
    assert repr(session).startswith("Session(")


def test_matrices_of_an_observer():
    o = synvis.Observer(eye=(3, 4, -10), look_at=(0, 0, 0))
    rotation = o.view_rotation()
    np.testing.assert_allclose(rotation[:3, 3], 0, atol=1e-12)
    model = synvis.model_matrix(translate=(1, 2, 3))
    np.testing.assert_array_equal(synvis.eye_relative_model(model, o.eye)[:3, 3], [-2, -2, 13])
    mvp = synvis.model_view_projection(o, model)
    np.testing.assert_allclose(mvp, o.projection() @ rotation @ synvis.eye_relative_model(model, o.eye), rtol=1e-6)
    assert synvis.depth_range_problem(0.1, 5000) == ""
    assert synvis.depth_range_problem(1e-6, 1e6) != ""
    assert synvis.MAX_FAR_OVER_NEAR == 2.0 ** 24
