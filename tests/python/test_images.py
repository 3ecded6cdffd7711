"""Pass pictures as numpy arrays equal the PNG files `synvis run --dump-images` writes."""
import numpy as np
import pytest
from PIL import Image as PILImage

import synvis
from conftest import CONTEXT, SOURCE_DIR, run_cli

PATROL = SOURCE_DIR / "docs" / "scenes" / "patrol.json"
SHADOWS = SOURCE_DIR / "docs" / "scenes" / "shadows.json"


def png(path):
    with PILImage.open(path) as image:
        return np.asarray(image.convert("RGBA"))


@pytest.mark.parametrize("scene_path,observer,algorithm", [
    (PATROL, "tower", "color"),
    (PATROL, "south post", "false-color"),
    (PATROL, "west post", "hazy"),
    (SHADOWS, None, "hazy"),
])
def test_pictures_equal_dump_images(session, cli, work_dir, scene_path, observer, algorithm):
    scene = synvis.load_scene(scene_path)
    observer = observer or scene.observers[0].name
    dump = work_dir / f"dump-{scene_path.stem}-{observer.replace(' ', '_')}-{algorithm}"
    if dump.exists():
        for f in dump.iterdir():
            f.unlink()
    run_cli(cli, "run", str(scene_path), "--observer", observer, "--algorithm", algorithm, "--context", CONTEXT,
            "--dump-images", str(dump))
    files = sorted(p.name for p in dump.glob("*.png"))
    assert files, "the command line dumped no pictures"

    session.set_scene(scene)
    pictures = []
    session.evaluate(observer, algorithm, pass_images=pictures.append)
    assert sorted(p.file_name for p in pictures) == files
    for picture in pictures:
        assert picture.observer == observer and picture.algorithm == algorithm
        array = picture.rgba
        assert array.dtype == np.uint8 and array.shape == (picture.height, picture.width, 4)
        np.testing.assert_array_equal(array, png(dump / picture.file_name), err_msg=picture.file_name)

    # dump_images from Python writes the same files.
    mine = work_dir / (dump.name + "-python")
    session.evaluate(observer, algorithm, dump_images=mine)
    assert sorted(p.name for p in mine.glob("*.png")) == files
    for name in files:
        np.testing.assert_array_equal(png(mine / name), png(dump / name), err_msg=name)


def test_pictures_are_views(session):
    session.set_scene(synvis.default_scene(eye_x=5.0))
    pictures = []
    session.evaluate("eye", "false-color", pass_images=pictures.append)
    ids_picture = next(p for p in pictures if p.what == "false-color")
    a, b = ids_picture.rgba, ids_picture.rgba
    assert np.shares_memory(a, b)  # one buffer, however often it is asked for
    assert a.strides[0] < 0  # rows top-down over the bottom-up buffer, without a copy
    ids = a
    figure_colour = synvis.pass_image_id_color(0)
    assert (ids[:, :, :3] == figure_colour).all(axis=2).any()
    assert (ids[:, :, 3] == 255).all()


def test_pass_images_callback_errors_are_raised(session):
    session.set_scene(synvis.default_scene())

    def broken(picture):
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        session.evaluate("eye", "color", pass_images=broken)
    # The session is still usable.
    assert session.evaluate("eye", "color").targets[0].total > 0


def test_frame_pictures(session):
    scene = synvis.load_scene(PATROL)
    world = synvis.World(session, scene)
    pictures = []
    frame = world.evaluate("color", pass_images=pictures.append)
    assert frame.batched
    names = {}
    for p in pictures:
        names.setdefault(p.observer, set()).add(p.what)
        assert p.rgba.shape == (p.height, p.width, 4)
    assert sorted(names) == sorted(o.name for o in scene.observers)
    for observer in scene.observers:
        own = []
        session.evaluate(observer, "color", pass_images=own.append)
        assert names[observer.name] == {p.what for p in own}, observer.name
