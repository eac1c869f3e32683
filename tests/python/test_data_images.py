"""depth=True, normal=True and object_id=True return the data images of issue 8 as arrays.

The result is then a Frame (image, depth, normal, object_id; None for those not asked for) whose
arrays hold exactly what the CLI writes to .npy files for the same render, read back here with
numpy.load.
"""

import numpy as np
import pytest

import shadelab
from conftest import BUNNY, GALLERY_DIR, MESHES, run_cli

SIZE = (72, 54)
KINDS = {"depth": (np.float32, ()), "normal": (np.float32, (3,)), "object_id": (np.int32, ())}

SCENE_FILE = GALLERY_DIR / "07_shading_methods.toml"
# Several objects, so that the object ids are not all one value (the demo scene has four).
MULTI_OBJECT_SCENE = """
[[object]]
mesh = "sphere:12:24"
translate = [-1.2, 0, 0]
[[object]]
mesh = "cube"
translate = [1.2, 0, 0]
rotate = [20, 30, 0]
[[object]]
mesh = "torus:0.6:0.2"
translate = [0, 1.1, -0.5]
"""


def cli_data(tmp_path, args):
    """The CLI's image (PNG bytes) and .npy data images for args."""
    files = {k: tmp_path / f"cli_{k}.npy" for k in KINDS}
    flags = []
    for key, path in files.items():
        flags += ["--" + key.replace("_", "-"), path]
    run = run_cli("render", *args, *flags, "-o", tmp_path / "cli.png")
    assert run.code == 0, run.stderr
    return (tmp_path / "cli.png").read_bytes(), {k: np.load(p) for k, p in files.items()}


CASES = [
    ("torus", ["torus:1:0.3"], dict(mesh="torus:1:0.3")),
    ("bunny-ssaa", [str(BUNNY), "--ssaa", "2", "--shading", "flat"],
     dict(mesh=str(BUNNY), ssaa=2, shading="flat")),
    ("obj-ortho", [MESHES[2], "--projection", "orthographic", "--azimuth", "30"],
     dict(mesh=MESHES[2], projection="orthographic", azimuth=30)),
    ("scene", ["--scene", SCENE_FILE], dict(mesh=str(SCENE_FILE))),
    ("several", ["--scene", "SCENE"], dict(mesh="SCENE")),
    ("demo", [], dict(mesh=None)),
]


@pytest.mark.parametrize("args,options", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_arrays_equal_the_clis_npy_files(args, options, tmp_path, save_bytes):
    options = dict(options)
    mesh = options.pop("mesh")
    if mesh == "SCENE":
        scene = tmp_path / "several.toml"
        scene.write_text(MULTI_OBJECT_SCENE)
        mesh, args = str(scene), ["--scene", scene]
    png, expected = cli_data(tmp_path, args + ["--size", f"{SIZE[0]}x{SIZE[1]}"])
    frame = shadelab.render(mesh, size=SIZE, depth=True, normal=True, object_id=True, **options)
    assert isinstance(frame, shadelab.Frame) and isinstance(frame, tuple)
    assert frame._fields == ("image", "depth", "normal", "object_id")
    assert save_bytes(frame.image) == png
    for key, (dtype, tail) in KINDS.items():
        got = getattr(frame, key)
        assert isinstance(got, np.ndarray), key
        assert got.dtype == dtype and got.shape == (SIZE[1], SIZE[0], *tail), (key, got.dtype,
                                                                                got.shape)
        assert expected[key].dtype == got.dtype and expected[key].shape == got.shape, key
        np.testing.assert_array_equal(got, expected[key], err_msg=key)
    if mesh is None or mesh.endswith("several.toml"):
        # The background (-1, as in the .npy) and every object.
        assert set(np.unique(frame.object_id)) >= {-1, 0, 1, 2}


def test_only_the_asked_ones_are_made(tmp_path):
    _, expected = cli_data(tmp_path, ["sphere:12:24", "--size", f"{SIZE[0]}x{SIZE[1]}"])
    for asked in KINDS:
        frame = shadelab.render("sphere:12:24", size=SIZE, **{asked: True})
        assert isinstance(frame, shadelab.Frame)
        for key in KINDS:
            if key == asked:
                np.testing.assert_array_equal(getattr(frame, key), expected[key])
            else:
                assert getattr(frame, key) is None, key
    # All off is a plain image, as without them.
    image = shadelab.render("sphere:12:24", size=SIZE, depth=False, normal=False,
                            object_id=False)
    assert not isinstance(image, tuple) and image.shape == (SIZE[1], SIZE[0], 3)


def test_an_array_and_a_file_in_one_render(tmp_path):
    _, expected = cli_data(tmp_path, ["sphere:12:24", "--size", f"{SIZE[0]}x{SIZE[1]}"])
    path = tmp_path / "py_normal.npy"
    frame = shadelab.render("sphere:12:24", size=SIZE, depth=True, normal=str(path))
    np.testing.assert_array_equal(frame.depth, expected["depth"])
    assert frame.normal is None and frame.object_id is None
    assert path.read_bytes() == (tmp_path / "cli_normal.npy").read_bytes()


def test_renderer_returns_frames_too_and_they_stay_valid(tmp_path):
    _, expected = cli_data(tmp_path, ["torus:1:0.3", "--size", f"{SIZE[0]}x{SIZE[1]}"])
    renderer = shadelab.Renderer()
    frames = [renderer.render("torus:1:0.3", size=SIZE, depth=True, normal=True, object_id=True)
              for _ in range(3)]
    # A frame rendered later does not overwrite the arrays of one still held.
    renderer.render("torus:1:0.3", size=SIZE, depth=True, azimuth=90)
    for frame in frames:
        for key in KINDS:
            np.testing.assert_array_equal(getattr(frame, key), expected[key], err_msg=key)


def test_background_values_are_the_documented_ones():
    # docs/data-images.md: where nothing is drawn, depth +inf and object id -1.
    frame = shadelab.render("sphere:12:24", size=SIZE, depth=True, normal=True, object_id=True)
    assert frame.depth[0, 0] == np.inf and frame.object_id[0, 0] == -1
    centre = (SIZE[1] // 2, SIZE[0] // 2)
    assert frame.object_id[centre] == 0
    assert 0 < frame.depth[centre] < np.inf
    # A unit normal where the sphere is, facing the camera (eye space: +z towards the eye).
    normal = frame.normal[centre]
    assert abs(np.linalg.norm(normal) - 1) < 1e-3 and normal[2] > 0.9
