"""Every option through Python gives the same bytes as the CLI.

The walk goes over shadelab.parameters(): for every row with a flag it picks valid values that are
not the default from the row's type, choices and rule, renders once with `shadelab render ...
--flag TEXT -o cli.png` and twice from Python (the CLI's text form, and the natural Python value:
a tuple, a bool, a list of names, a dict or a shadelab.Light), saves each with
shadelab.save_image and compares the files byte for byte. The values go over several meshes and
the demo scene. A row that cannot be compared this way is in NOT_COMPARED_HERE with the reason;
a row that is neither compared nor listed fails test_the_walk_covers_every_flag, so a new row of
the table cannot slip past.
"""

import math
import re

import numpy as np
import pytest

import shadelab
from conftest import ASSIMP_MODELS, DATA_DIR, GALLERY_DIR, MESHES, cli_error_message, run_cli

SIZE = (64, 48)
SIZE_TEXT = "64x48"

# Rows of the table whose value is not a picture that render() returns, compared another way.
COMPARED_ELSEWHERE = {
    # The data images come back as files from both sides (and as arrays: test_data_images.py).
    "--depth": "a file path: the written files are compared in test_data_image_paths",
    "--normal": "a file path: the written files are compared in test_data_image_paths",
    "--object-id": "a file path: the written files are compared in test_data_image_paths",
    # How the image file is encoded: save_image(format=, jpeg_quality=) is the Python side.
    "--format": "the file's encoding: compared with save_image(format=) in test_file_formats",
    "--quality": "JPEG quality: compared with save_image(jpeg_quality=) in test_file_formats",
}
# Rows that this walk cannot compare at all, with the reason.
NOT_COMPARED_HERE = {}

# Rows whose values give the same pixels by design; their bytes are still compared.
SAME_PICTURE_BY_DESIGN = {
    "--threads": "the image does not depend on the number of threads",
    "--rasterizer": "the tiled rasterizer is tested to give the reference's pixels",
}

# Options some rows need beside them on the CLI: the camera's own rows need an explicit camera.
NEEDS_CAMERA = {"eye": "0.5,1,3"}
# The rows of the explicit camera that --eye or --target makes (the CLI refuses them without).
CAMERA_OWN_ROWS = ("up", "near", "far")


def _rows():
    try:
        return [row for row in shadelab.parameters() if row.flag]
    except AttributeError:  # before the package has parameters(): the walk test fails instead
        return []


ROWS = _rows()
WALKED = [r for r in ROWS if r.flag not in COMPARED_ELSEWHERE and r.flag not in NOT_COMPARED_HERE]


def _type(row):
    return str(row.type).rsplit(".", 1)[-1].lower().replace("_", "")


def _name(row):
    return row.flag[2:].replace("-", "_")


def _numbers(row):
    """Two values within the row's rule, neither the default, as floats."""
    low = row.min if row.min is not None and math.isfinite(row.min) else None
    high = row.max if row.max is not None and math.isfinite(row.max) else None
    if low is not None and high is not None:
        picks = [low + 0.25 * (high - low), low + 0.7 * (high - low)]
    elif low is not None:
        picks = [low + 0.5, low + 3.25]
    else:
        picks = [0.5, 3.25]
    default = row.default
    return [p for p in picks if not isinstance(default, (int, float)) or p != default]


def values_of(row):
    """[(cli_text, python_value), ...] for a row: valid, non-default values in both forms."""
    kind = _type(row)
    if kind == "number":
        out = [(repr(v), v) for v in _numbers(row)]
        whole = int(_numbers(row)[-1])  # an int is a fine number too
        if row.min is None or whole > row.min:
            out.append((str(whole), whole))
        return out
    if kind == "wholenumber":
        picks = {"--ssaa": [2, 3], "--threads": [1, 3]}.get(row.flag)
        if picks is None:
            low = int(row.min) if row.min is not None else 0
            picks = [low + 1, low + 7]
        return [(str(v), v) for v in picks if v != row.default]
    if kind == "choice":
        return [(c, c) for c in row.choices if c != row.default]
    if kind == "onoff":
        return [("on", True), ("off", False)]
    if kind in ("colour", "colouralpha"):
        out = [("0.8,0.3,0.1", (0.8, 0.3, 0.1)), ("0.25,1,0.5", [0.25, 1, 0.5])]
        out.append(("0.1,0.2,0.9", np.array([0.1, 0.2, 0.9])))
        out.append(("0.5", "0.5"))  # one grey number, only as text
        if kind == "colouralpha":
            out.append(("0.1,0.2,0.3,0.5", (0.1, 0.2, 0.3, 0.5)))
        return out
    if kind in ("vector", "direction"):
        picks = {
            "--eye": [(0.5, 1.0, 3.0), (-2, 0.5, 1.5)],
            "--target": [(0.1, 0.2, 0.0), (0, -0.25, 0.5)],
            "--up": [(0.3, 1.0, 0.0), (1, 1, 0)],
        }.get(row.flag, [(0.5, 1.0, 3.0)])
        return [(",".join(repr(float(c)) if isinstance(c, float) else str(c) for c in v), v)
                for v in picks]
    if kind == "size":
        return [("40x30", (40, 30)), ("33x17", [33, 17])]
    if kind == "terms":
        return [("ambient,diffuse", ["ambient", "diffuse"]), ("specular", ["specular"]),
                ("diffuse,specular,emission", ("diffuse", "specular", "emission"))]
    if kind == "light":
        return [
            ("position=1,2,3 diffuse=1,0,0",
             {"position": (1, 2, 3), "diffuse": (1, 0, 0)}),
            ("type=directional direction=0,-1,-1 intensity=0.9,0.8,0.2",
             shadelab.Light(type="directional", direction=(0, -1, -1), intensity=(0.9, 0.8, 0.2))),
            ("type=spot position=0,2,2 direction=0,-1,-1 cutoff=30 exponent=4 "
             "attenuation=1,0.05,0",
             {"type": "spot", "position": (0, 2, 2), "direction": (0, -1, -1), "cutoff": 30,
              "exponent": 4, "attenuation": (1, 0.05, 0)}),
        ]
    raise AssertionError(f"{row.flag}: type {row.type} has no values in this walk")


# Where each value is rendered: the demo scene (None) and one of the meshes, in turn, so that the
# whole walk touches every mesh and stays within seconds.
def _scenes(row, index):
    if row.flag == "--file-colors":
        # Files with colours of their own: OBJ materials, OBJ vertex colours, PLY colours.
        return [MESHES[2], str(ASSIMP_MODELS / "OBJ" / "cube_with_vertexcolors.obj"),
                str(ASSIMP_MODELS / "PLY" / "float-color.ply")]
    return [None, MESHES[index % len(MESHES)]]


def _companions(row):
    """Options the row needs beside it, as {name: cli_text}."""
    out = {}
    if row.key in CAMERA_OWN_ROWS:
        out.update(NEEDS_CAMERA)
    if row.flag == "--ortho-height":
        out["projection"] = "orthographic"
    if row.flag != "--size":
        out["size"] = SIZE_TEXT
    return out


def _cli_args(mesh, companions, flag, text):
    args = [] if mesh is None else [mesh]
    for name, value in companions.items():
        args += ["--" + name.replace("_", "-"), value]
    if flag is not None:
        args += [flag, text]
    return args


SHARED = shadelab.Renderer() if hasattr(shadelab, "Renderer") else None

# The CLI's image without the row's option, by argument list (shared by the rows).
_WITHOUT = {}


def _compare(cli_render, save_bytes, mesh, row, text, natural):
    """Asserts that the CLI and both Python forms agree. Returns None when the CLI refused the
    value, else whether the image differs from the one without the option."""
    companions = _companions(row)
    run, expected = cli_render(_cli_args(mesh, companions, row.flag, text))
    base = tuple(map(str, _cli_args(mesh, companions, None, None)))
    if base not in _WITHOUT:
        _WITHOUT[base] = cli_render(list(base))[1]
    without = _WITHOUT[base]
    name = _name(row)
    # The text form through shadelab.render, the Python value through one Renderer that the
    # whole walk shares: a setting left over from an earlier call would show in its bytes.
    for render, value in ((shadelab.render, text), (SHARED.render, natural)):
        kwargs = dict(companions, **{name: value})
        where = f"{render.__qualname__}({mesh!r}, {kwargs!r})"
        if run.code != 0:
            with pytest.raises(shadelab.Error) as caught:
                render(mesh, **kwargs)
            assert str(caught.value) == cli_error_message(run.stderr), where
            continue
        image = render(mesh, **kwargs)
        assert isinstance(image, np.ndarray) and image.dtype == np.uint8, where
        assert save_bytes(image) == expected, f"{where} differs from the CLI's image"
    return None if run.code != 0 else expected != without


@pytest.mark.parametrize("row", WALKED, ids=[r.flag for r in WALKED])
def test_every_flag_gives_the_clis_bytes(row, cli_render, save_bytes):
    values = values_of(row)
    assert values, f"{row.flag}: no value to compare"
    outcomes = []
    for i, (text, natural) in enumerate(values):
        for mesh in _scenes(row, i + ROWS.index(row)):
            outcomes.append(_compare(cli_render, save_bytes, mesh, row, text, natural))
    # A row whose every value is refused has not been compared at all, and one whose values
    # never change the picture would agree however the option were passed.
    assert any(o is not None for o in outcomes), f"{row.flag}: the CLI refused every value"
    if row.flag not in SAME_PICTURE_BY_DESIGN:
        assert any(outcomes), f"{row.flag}: no value the walk picked changes the image"


def test_the_walk_covers_every_flag():
    assert ROWS, "shadelab.parameters() lists no rows with a flag"
    for row in WALKED:
        values_of(row)  # raises for a type the walk does not know
    listed = set(COMPARED_ELSEWHERE) | set(NOT_COMPARED_HERE)
    assert listed <= {r.flag for r in ROWS}, "a listed flag is no longer in the table"


# The options of `shadelab render` that are the command's own, not scene parameters.
COMMAND_OPTIONS = {"--scene", "--output", "--stats", "--show-tjunctions", "--frames"}


def test_every_option_of_the_cli_is_a_keyword():
    # What `shadelab render --help` lists, less the command's own options, is the table's flags.
    run = run_cli("render", "--help")
    assert run.code == 0, run.stderr
    listed = set(re.findall(r"^\s+(?:-o, )?(--[a-z][a-z-]*)", run.stdout.decode(), re.M))
    assert COMMAND_OPTIONS <= listed
    assert listed - COMMAND_OPTIONS == {r.flag for r in ROWS}
    # And every one is a keyword that render takes (an unknown one says "unknown option").
    for row in ROWS:
        with pytest.raises(shadelab.Error) as caught:
            shadelab.render("cube", **{_name(row): "\x01not a value"})
        assert "unknown option" not in str(caught.value), row.flag


def test_numpy_scalars_and_arrays_are_natural_values(cli_render, save_bytes):
    # What a sweep over numpy.linspace hands in: NumPy scalars, float32 included, and arrays.
    run, expected = cli_render(["torus:1:0.3", "--size", SIZE_TEXT, "--ks", "0.3", "--ssaa", "2",
                                "--shininess", "12.5", "--two-sided", "off", "--color",
                                "0.1,0.5,0.9", "--azimuth", "-30", "--light",
                                "position=1,2,3 diffuse=0.5,0.25,1"])
    assert run.code == 0, run.stderr
    image = shadelab.render(
        "torus:1:0.3", size=np.array([64, 48]), ks=np.float32(0.3), ssaa=np.int64(2),
        shininess=np.float64(12.5), two_sided=np.bool_(False),
        color=np.array([0.1, 0.5, 0.9], np.float32), azimuth=np.int32(-30),
        light={"position": np.arange(1, 4), "diffuse": np.array([0.5, 0.25, 1.0])})
    assert save_bytes(image) == expected
    # A Fortran-ordered or strided array is as good as a tuple.
    colour = np.array([[0.1, 0.7], [0.5, 0.7], [0.9, 0.7]], order="F")[:, 0]
    assert save_bytes(shadelab.render(
        "torus:1:0.3", size=(64, 48), ks=0.3, ssaa=2, shininess=12.5, two_sided=False,
        color=colour, azimuth=-30, light="position=1,2,3 diffuse=0.5,0.25,1")) == expected


def test_floats_whose_repr_has_an_exponent(cli_render, save_bytes):
    # repr() writes 1e-07 and 1e+20: the CLI's parser must read them as the floats they are.
    run, expected = cli_render(["sphere:12:24", "--size", SIZE_TEXT, "--ka", "1e-07",
                                "--shininess", "1e+20", "--ks", "0.30000000000000004"])
    assert run.code == 0, run.stderr
    image = shadelab.render("sphere:12:24", size=SIZE, ka=1e-7, shininess=1e20, ks=0.1 + 0.2)
    assert save_bytes(image) == expected


def test_several_lights_in_order(cli_render, save_bytes):
    texts = ["position=1,2,3 diffuse=1,0,0", "type=directional direction=-1,0,-1 diffuse=0,0,1"]
    run, expected = cli_render(["torus:1:0.3", "--size", SIZE_TEXT,
                                "--light", texts[0], "--light", texts[1]])
    assert run.code == 0, run.stderr
    for lights in (
        texts,
        [{"position": (1, 2, 3), "diffuse": (1, 0, 0)},
         shadelab.Light(type="directional", direction=(-1, 0, -1), diffuse=(0, 0, 1))],
        [texts[0], {"type": "directional", "direction": [-1, 0, -1], "diffuse": [0, 0, 1]}],
    ):
        assert save_bytes(shadelab.render("torus:1:0.3", size=SIZE, light=lights)) == expected


def test_many_options_at_once_on_every_mesh(cli_render, save_bytes):
    cli = ["--size", SIZE_TEXT, "--shading", "phong", "--specular", "blinn", "--ks", "0.7",
           "--shininess", "40", "--color", "0.8,0.2,0.2", "--two-sided", "on", "--ssaa", "2",
           "--background", "0.1,0.1,0.2", "--srgb", "--fov", "30"]
    py = dict(size=SIZE, shading="phong", specular="blinn", ks=0.7, shininess=40,
              color=(0.8, 0.2, 0.2), two_sided=True, ssaa=2, background=(0.1, 0.1, 0.2),
              srgb=True, fov=30)
    for mesh in [None, *MESHES]:
        # The demo scene has a camera of its own; the meshes get the automatic one, placed.
        camera = [] if mesh is None else ["--azimuth", "30", "--elevation", "-20.5"]
        run, expected = cli_render(([] if mesh is None else [mesh]) + cli + camera)
        assert run.code == 0, run.stderr
        placed = {} if mesh is None else dict(azimuth=30, elevation=-20.5)
        assert save_bytes(shadelab.render(mesh, **py, **placed)) == expected, mesh


# The scene files, not the figures' sweeps (NAME.sheet.toml, docs/batch.md).
SCENES = sorted(p for p in GALLERY_DIR.glob("*.toml") if not p.name.endswith(".sheet.toml"))


@pytest.mark.parametrize("scene", SCENES, ids=[s.stem for s in SCENES])
def test_scene_files_with_and_without_options(scene, cli_render, save_bytes):
    run, expected = cli_render(["--scene", scene, "--size", SIZE_TEXT])
    assert run.code == 0, run.stderr
    assert save_bytes(shadelab.render(str(scene), size=SIZE)) == expected
    assert save_bytes(shadelab.render(scene, size=SIZE_TEXT)) == expected  # a Path too
    run, expected = cli_render(["--scene", scene, "--size", SIZE_TEXT, "--shading", "flat",
                                "--kd", "0.5", "--light", "position=0,3,3"])
    assert run.code == 0, run.stderr
    image = shadelab.render(str(scene), size=SIZE, shading="flat", kd=0.5,
                            light={"position": (0, 3, 3)})
    assert save_bytes(image) == expected


@pytest.mark.parametrize("scene_path", SCENES, ids=[s.stem for s in SCENES])
def test_a_scene_object_takes_options_like_flags(scene_path, cli_render, save_bytes, tmp_path,
                                                  monkeypatch):
    # From another folder: the scene's relative mesh paths are the scene file's, not the cwd's.
    monkeypatch.chdir(tmp_path)
    scene = shadelab.Scene.load(str(scene_path))
    run, expected = cli_render(["--scene", scene_path, "--size", SIZE_TEXT, "--ks", "0.9"])
    assert run.code == 0, run.stderr
    assert save_bytes(shadelab.render(scene, size=SIZE, ks=0.9)) == expected
    # The same Scene again (the options did not change it), and written out then read by the CLI.
    run, expected = cli_render(["--scene", scene_path, "--size", SIZE_TEXT])
    assert save_bytes(shadelab.render(scene, size=SIZE)) == expected
    (tmp_path / "elsewhere").mkdir()
    saved = tmp_path / "elsewhere" / "saved.toml"
    scene.save(str(saved))
    run, again = cli_render(["--scene", saved, "--size", SIZE_TEXT])
    assert run.code == 0, run.stderr
    assert again == expected


def test_mesh_warnings_are_the_clis(cli_render, save_bytes):
    mesh = str(DATA_DIR / "good" / "cube_mixed_forms.obj")  # names a .mtl that is not there
    run, expected = cli_render([mesh, "--size", SIZE_TEXT])
    assert run.code == 0, run.stderr
    lines = run.stderr.splitlines()
    assert lines and all(line.startswith("warning: ") for line in lines), run.stderr
    with pytest.warns(shadelab.MeshWarning) as caught:
        image = shadelab.render(mesh, size=SIZE)
    assert [str(w.message) for w in caught] == [line[len("warning: "):] for line in lines]
    assert save_bytes(image) == expected


def test_transparent_background_is_rgba(cli_render, save_bytes):
    run, expected = cli_render(["cube", "--size", SIZE_TEXT, "--background", "0,0,0,0"])
    assert run.code == 0, run.stderr
    image = shadelab.render("cube", size=SIZE, background=(0, 0, 0, 0))
    assert image.shape == (SIZE[1], SIZE[0], 4)
    assert save_bytes(image) == expected


def test_image_pixels_are_the_pngs(cli_render):
    # The array itself, not only its PNG, holds the CLI's pixels (decoded here, not by shadelab).
    from conftest import decode_png

    run, expected = cli_render(["sphere:12:24", "--size", SIZE_TEXT, "--color", "0.2,0.6,0.9"])
    image = shadelab.render("sphere:12:24", size=SIZE, color=(0.2, 0.6, 0.9))
    assert image.shape == (SIZE[1], SIZE[0], 3)
    np.testing.assert_array_equal(np.asarray(image), decode_png(expected))


@pytest.mark.parametrize("suffix", [".npy", ".png"])
def test_data_image_paths(suffix, tmp_path, cli_render):
    cli_files = {k: tmp_path / f"cli_{k}{suffix}" for k in ("depth", "normal", "object_id")}
    py_files = {k: tmp_path / f"py_{k}{suffix}" for k in ("depth", "normal", "object_id")}
    args = ["torus:1:0.3", "--size", SIZE_TEXT]
    for key, path in cli_files.items():
        args += ["--" + key.replace("_", "-"), path]
    run, expected = cli_render(args)
    assert run.code == 0, run.stderr
    image = shadelab.render("torus:1:0.3", size=SIZE, **{k: str(p) for k, p in py_files.items()})
    # A path writes the file like the CLI and the result stays a plain image.
    assert isinstance(image, np.ndarray) and image.shape == (SIZE[1], SIZE[0], 3)
    for key in cli_files:
        assert py_files[key].read_bytes() == cli_files[key].read_bytes(), key


def test_format_and_quality_change_nothing_in_the_array():
    # docs/python.md: they are how the CLI writes its file; save_image takes them instead.
    plain = shadelab.render("sphere:12:24", size=SIZE)
    for options in (dict(format="jpeg"), dict(quality=10), dict(format="ppm", quality=100)):
        np.testing.assert_array_equal(shadelab.render("sphere:12:24", size=SIZE, **options),
                                      plain)


@pytest.mark.parametrize("fmt,suffix", [("png", ".png"), ("ppm", ".ppm"), ("jpeg", ".jpg")])
def test_file_formats(fmt, suffix, cli_render, save_bytes):
    for quality in ([None, 40, 95] if fmt == "jpeg" else [None]):
        args = ["sphere:12:24", "--size", SIZE_TEXT]
        extra = {}
        if quality is not None:
            args += ["--quality", str(quality)]
            extra["jpeg_quality"] = quality
        # By extension, and by --format onto a file of another name.
        run, expected = cli_render(args, name=f"cli_{quality}{suffix}")
        assert run.code == 0, run.stderr
        image = shadelab.render("sphere:12:24", size=SIZE)
        assert save_bytes(image, name=f"py_{quality}{suffix}", **extra) == expected
        run, expected = cli_render(args + ["--format", fmt], name=f"cli_{quality}.img")
        assert run.code == 0, run.stderr
        assert save_bytes(image, name=f"py_{quality}.img", format=fmt, **extra) == expected
