"""Every error class, with the CLI's message, for the inputs the CLI's own tests use.

Each exception is the Python side of one of the CLI's exit codes: 2 UsageError (a ValueError),
3 InputError, 4 OutputError (an OSError), 5 LimitError. Where the CLI can be given the same
input, the test runs it too and compares the class with the exit code and the message with the
`shadelab: error: ...` line. Hostile values are refused with a UsageError, never a crash: some are
tried in a child interpreter, which must live to print that it did.
"""

import math
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import shadelab
from conftest import ASSIMP_MODELS, DATA_DIR, cli_error_message, run_cli

CLASS_OF_EXIT_CODE = {
    2: shadelab.UsageError,
    3: shadelab.InputError,
    4: shadelab.OutputError,
    5: shadelab.LimitError,
}



def test_the_classes_and_their_bases():
    assert issubclass(shadelab.Error, Exception)
    for cls in CLASS_OF_EXIT_CODE.values():
        assert issubclass(cls, shadelab.Error)
    assert issubclass(shadelab.UsageError, ValueError)
    assert issubclass(shadelab.OutputError, OSError)
    assert not issubclass(shadelab.InputError, ValueError)
    assert not issubclass(shadelab.LimitError, shadelab.UsageError)


def same_error_as_cli(tmp_path, mesh, cli_args=(), **options):
    """Runs `shadelab render MESH CLI_ARGS` and render(MESH, **options); asserts the CLI fails
    and Python raises the class of its exit code with its message. Returns the exception."""
    out = tmp_path / "cli.png"
    args = ([] if mesh is None else [mesh]) + list(cli_args)
    run = run_cli("render", *args, "-o", out)
    assert run.code in CLASS_OF_EXIT_CODE, (args, run)
    with pytest.raises(shadelab.Error) as caught:
        shadelab.render(mesh, **options)
    assert type(caught.value) is CLASS_OF_EXIT_CODE[run.code], (args, caught.value, run.stderr)
    assert str(caught.value) == cli_error_message(run.stderr), args
    return caught.value


def test_missing_mesh_is_an_input_error_naming_the_file(tmp_path):
    missing = str(tmp_path / "no_such_mesh.obj")
    error = same_error_as_cli(tmp_path, missing, ["--size", "8x8"], size=(8, 8))
    assert isinstance(error, shadelab.InputError)
    assert missing in str(error)
    with pytest.raises(shadelab.InputError, match="no_such_mesh.obj"):
        shadelab.load_mesh(missing)
    with pytest.raises(shadelab.InputError, match="no_such_scene.toml"):
        shadelab.render(str(tmp_path / "no_such_scene.toml"))


def test_missing_mesh_of_a_scene_names_the_scene_file_and_line(tmp_path):
    scene = tmp_path / "s.toml"
    scene.write_text('[output]\nsize = [8, 8]\n[[object]]\nmesh = "gone.obj"\n')
    run = run_cli("render", "--scene", scene, "-o", tmp_path / "cli.png")
    assert run.code == 3, run
    with pytest.raises(shadelab.InputError) as caught:
        shadelab.render(str(scene))
    error = caught.value
    assert str(error) == cli_error_message(run.stderr)
    assert str(error).startswith(f"{scene}:4:8: mesh: {tmp_path / 'gone.obj'}: cannot open")
    # A Scene loaded first fails the same way when it is rendered.
    with pytest.raises(shadelab.InputError) as caught:
        shadelab.render(shadelab.Scene.load(str(scene)))
    assert str(caught.value) == str(error)


def test_unwritable_data_image_is_an_output_error(tmp_path):
    for key in ("depth", "normal", "object_id"):
        path = tmp_path / "no" / f"{key}.npy"
        error = same_error_as_cli(tmp_path, "cube", ["--size", "8x8",
                                                     "--" + key.replace("_", "-"), path],
                                  size=(8, 8), **{key: str(path)})
        assert isinstance(error, shadelab.OutputError) and isinstance(error, OSError)
        assert str(path) in str(error)


@pytest.mark.parametrize("spec", ["sphere:0:0", "sphere:99999999:9", "cube:x", "plane:0",
                                  "sphere:3:3:3", "teapot:3", ""])
def test_bad_primitive_spec_or_empty_mesh_as_on_the_cli(spec, tmp_path):
    same_error_as_cli(tmp_path, spec, ["--size", "8x8"], size=(8, 8))


@pytest.mark.parametrize("mesh", [3, 2.5, True, b"cube", object(), np.zeros(3), ["cube"],
                                  {"mesh": "cube"}], ids=repr)
def test_a_mesh_of_another_type_is_a_usage_error(mesh):
    for render in (shadelab.render, shadelab.Renderer().render):
        with pytest.raises(shadelab.UsageError, match="mesh"):
            render(mesh, size=(8, 8))
    if not isinstance(mesh, bytes):  # load_mesh takes a bytes path, as open() does
        with pytest.raises((shadelab.UsageError, TypeError)):
            shadelab.load_mesh(mesh)


NUL_PATH_CALLS = {
    "render-mesh": lambda: shadelab.render("cube\0.obj", size=(8, 8)),
    "render-depth": lambda: shadelab.render("cube", size=(8, 8), depth="d\0.npy"),
    "save_image": lambda: shadelab.save_image(np.zeros((2, 2, 3), np.uint8), "a\0.png"),
}


@pytest.mark.parametrize("call", list(NUL_PATH_CALLS), ids=list(NUL_PATH_CALLS))
def test_a_path_with_a_nul_is_a_usage_error(call):
    with pytest.raises(shadelab.UsageError) as caught:
        NUL_PATH_CALLS[call]()
    assert len(str(caught.value)) > 8  # says what is wrong, not only the path's first part


def test_a_path_with_a_nul_is_refused_when_loading():
    for call in (lambda: shadelab.load_mesh("cube\0.obj"),
                 lambda: shadelab.Scene.load("s\0.toml")):
        with pytest.raises((ValueError, TypeError)):
            call()


def test_broken_obj_names_the_file_and_line(tmp_path):
    mesh = tmp_path / "broken.obj"
    mesh.write_text("v 0 0 0\nv 1 0 0\nf 1 2 7\n")
    error = same_error_as_cli(tmp_path, str(mesh))
    assert str(error) == f"{mesh}:3: vertex index 7 is out of range (the file has 2)"
    with pytest.raises(shadelab.InputError) as caught:
        shadelab.load_mesh(str(mesh))
    assert str(caught.value) == str(error)


BAD_FILES = sorted(p for p in (DATA_DIR / "bad").iterdir() if p.suffix != ".py")


@pytest.mark.parametrize("path", BAD_FILES, ids=[p.name for p in BAD_FILES])
def test_every_bad_file_of_the_cli_tests(path, tmp_path):
    # The same files the C++ reader and exit-code tests use: the class of the CLI's exit code
    # and the CLI's message (with the file and line for a mesh).
    if path.suffix == ".toml":
        run = run_cli("render", "--scene", path, "-o", tmp_path / "cli.png")
        assert run.code in CLASS_OF_EXIT_CODE, run
        with pytest.raises(CLASS_OF_EXIT_CODE[run.code]) as caught:
            shadelab.render(str(path))
        assert str(caught.value) == cli_error_message(run.stderr)
        if run.code == 3:  # a file that cannot be read cannot be loaded either
            with pytest.raises(shadelab.InputError) as caught:
                shadelab.Scene.load(str(path))
            assert str(caught.value) == cli_error_message(run.stderr)
        return
    error = same_error_as_cli(tmp_path, str(path))
    assert str(path) in str(error)
    with pytest.raises(type(error)) as caught:
        shadelab.load_mesh(str(path))
    assert str(caught.value) == str(error)


# Debian's openscad-testing-data (setup.sh): STL and OFF files, broken ones among them
# (invalidvertex.stl, unparseable.stl, bad-stl-wing.stl).
OPENSCAD_DATA = Path("/usr/share/openscad")


def _model_files():
    files = []
    for folder in (ASSIMP_MODELS, OPENSCAD_DATA):
        files += [p for p in folder.rglob("*") if p.suffix.lower() in (".obj", ".stl", ".ply",
                                                                        ".off")]
    return sorted(p for p in files if p.stat().st_size < 300_000)


MODEL_FILES = _model_files()


@pytest.mark.filterwarnings("ignore::shadelab.MeshWarning")  # compared in test_cli_identity
def test_debian_test_models_fail_or_render_as_the_cli_does(tmp_path, save_bytes):
    # Debian's assimp-testmodels and openscad-testing-data: real-world files of every reader,
    # broken ones among them. Each either renders to the CLI's bytes or fails with the CLI's
    # class and message.
    assert any(ASSIMP_MODELS in p.parents for p in MODEL_FILES), "assimp-testmodels missing"
    assert any(OPENSCAD_DATA in p.parents for p in MODEL_FILES), "openscad-testing-data missing"
    failures = 0
    for path in MODEL_FILES:
        out = tmp_path / "cli.png"
        run = run_cli("render", path, "--size", "16x12", "-o", out)
        if run.code == 0:
            assert save_bytes(shadelab.render(str(path), size=(16, 12))) == out.read_bytes(), path
            continue
        failures += 1
        assert run.code in CLASS_OF_EXIT_CODE, (path, run)
        with pytest.raises(CLASS_OF_EXIT_CODE[run.code]) as caught:
            shadelab.render(str(path), size=(16, 12))
        assert str(caught.value) == cli_error_message(run.stderr), path
    assert failures > 0, "the broken files among them were all read"


# A bad value for each kind of row, as text: the CLI's message for `--flag TEXT` is the
# UsageError's. (Flag, text.)
BAD_VALUES = [
    ("--ks", "x"), ("--ks", "-1"), ("--ks", "nan"), ("--fov", "180"), ("--fov", "0"),
    ("--crease", "181"), ("--ssaa", "0"), ("--ssaa", "1.5"), ("--ssaa", "17"),
    ("--threads", "-1"), ("--quality", "101"), ("--shading", "phongg"), ("--shading", ""),
    ("--two-sided", "maybe"), ("--color", "1,2"), ("--color", "-1,0,0"), ("--color", "a,b,c"),
    ("--background", "0,0,0,2"), ("--eye", "1,2"), ("--target", "1,,2"), ("--size", "64"),
    ("--size", "0x10"), ("--size", "64x"), ("--terms", "ambient,sparkle"), ("--terms", ""),
    ("--light", "position=1,2"), ("--light", "colour=1,1,1"), ("--light", "type=spot"),
    ("--light", "type=point cutoff=10"), ("--light", ""), ("--azimuth", "400"),
    ("--elevation", "-91"), ("--zoom", "0"), ("--projection", "fisheye"),
]


@pytest.mark.parametrize("flag,text", BAD_VALUES, ids=[f"{f}={t}" for f, t in BAD_VALUES])
def test_bad_value_is_a_usage_error_with_the_clis_message(flag, text, tmp_path):
    name = flag[2:].replace("-", "_")
    size = [] if flag == "--size" else ["--size", "8x8"]
    options = {"size": (8, 8), name: text}  # the value tried wins over the small size
    error = same_error_as_cli(tmp_path, "cube", size + [flag, text], **options)
    assert isinstance(error, shadelab.UsageError) and isinstance(error, ValueError)


# A malformed text for each type of row, so that every flag's refusal is compared.
BAD_TEXT_OF_TYPE = {
    "number": "x1", "whole_number": "1.5", "choice": "nope", "on_off": "maybe",
    "colour": "1,2", "colour_alpha": "1,2", "vector": "1,2", "direction": "1,2",
    "size": "64", "terms": "sparkle", "light": "colour=1", "path": "",
}
FLAG_ROWS = [r for r in shadelab.parameters() if r.flag]


@pytest.mark.parametrize("row", FLAG_ROWS, ids=[r.flag for r in FLAG_ROWS])
def test_every_flag_refuses_a_malformed_value_as_the_cli_does(row, tmp_path):
    text = BAD_TEXT_OF_TYPE[row.type]
    size = [] if row.flag == "--size" else ["--size", "8x8"]
    run = run_cli("render", "cube", *size, f"{row.flag}={text}", "-o", tmp_path / "a.png")
    assert run.code == 2, run
    with pytest.raises(shadelab.UsageError) as caught:
        shadelab.render("cube", **{"size": (8, 8), row.name: text})
    assert str(caught.value) == cli_error_message(run.stderr)


@pytest.mark.parametrize(
    "keyword,suggested",
    [("shadng", "shading"), ("two_side", "two_sided"), ("specular_colour", "specular_color"),
     ("objectid", "object_id"), ("szie", "size")],
)
def test_misspelt_keyword_suggests_the_python_spelling(keyword, suggested):
    with pytest.raises(shadelab.UsageError) as caught:
        shadelab.render("cube", **{keyword: "x"})
    assert str(caught.value) == f"unknown option '{keyword}' (did you mean '{suggested}'?)"
    with pytest.raises(shadelab.UsageError, match=f"did you mean '{suggested}'"):
        shadelab.Renderer().render("cube", **{keyword: "x"})


def test_the_commands_own_options_are_not_keywords():
    # -o, --scene, --stats, --frames belong to the command; Python has the mesh argument,
    # output= and save_image.
    for keyword in ("scene", "o", "stats", "frames", "show_tjunctions", "help"):
        with pytest.raises(shadelab.UsageError, match=f"^unknown option '{keyword}'"):
            shadelab.render("cube", **{keyword: "x"})
    with pytest.raises(shadelab.UsageError, match="the mesh is the first argument"):
        shadelab.render(mesh="cube")


def test_a_keyword_far_from_any_has_no_suggestion():
    with pytest.raises(shadelab.UsageError) as caught:
        shadelab.render("cube", xyzzyq=1)
    assert str(caught.value).startswith("unknown option 'xyzzyq'")
    assert "--" not in str(caught.value)


def _child(code):
    """Runs code in a fresh interpreter with the same package; returns (exit code, output)."""
    proc = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                          text=True, timeout=120, env=dict(os.environ), check=False)
    return proc.returncode, proc.stdout + proc.stderr


@pytest.mark.parametrize("size,ssaa", [((100000, 100000), 1), ((16384, 16384), 1),
                                       ((8192, 8192), 4), ((10**21, 10), 1)])
def test_size_over_the_limit_before_any_allocation(size, ssaa, tmp_path):
    error = same_error_as_cli(tmp_path, "cube", ["--size", f"{size[0]}x{size[1]}",
                                                 "--ssaa", str(ssaa)], size=size, ssaa=ssaa)
    assert isinstance(error, shadelab.LimitError)
    # In a child, whose peak RSS is its own: refused before the image or samples exist.
    code, out = _child(f"""
        import resource, shadelab
        before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        for call in (shadelab.render, shadelab.Renderer().render):
            try:
                call("cube", size={size!r}, ssaa={ssaa})
            except shadelab.LimitError:
                pass
        print("grew", resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before)
        """)
    assert code == 0, out
    grew_kib = int(out.split("grew")[1].split()[0])
    assert grew_kib < 32 * 1024, out


def test_save_image_to_an_unwritable_path_is_an_output_error(tmp_path):
    image = shadelab.render("cube", size=(8, 8))
    for path in (tmp_path / "no" / "such" / "a.png", "/proc/a.png"):
        with pytest.raises(shadelab.OutputError) as caught:
            shadelab.save_image(image, str(path))
        assert isinstance(caught.value, OSError)
        assert str(path) in str(caught.value)
    folder = tmp_path / "folder.png"
    folder.mkdir()
    with pytest.raises(shadelab.OutputError):
        shadelab.save_image(image, str(folder))
    assert folder.is_dir()
    assert [p.name for p in tmp_path.iterdir()] == ["folder.png"]  # no temporary file left


def test_save_image_refuses_bad_arrays(tmp_path):
    out = str(tmp_path / "a.png")
    good = np.zeros((4, 5, 3), np.uint8)
    for bad in (good.astype(np.float32), good[..., :2], good[0], np.zeros((4, 5, 5), np.uint8),
                good.astype(np.int64), good.astype(bool), "not an array", None, np.uint8(3),
                [[[0, 0, 0]]], np.zeros((4, 5, 3), object)):
        with pytest.raises(shadelab.UsageError):
            shadelab.save_image(bad, out)
    with pytest.raises(shadelab.UsageError):  # RGBA is PNG only
        shadelab.save_image(np.zeros((4, 5, 4), np.uint8), str(tmp_path / "a.jpg"))
    with pytest.raises(shadelab.UsageError):
        shadelab.save_image(good, str(tmp_path / "a.bmp"))
    assert not os.path.exists(out)


def test_save_image_of_an_empty_array_is_a_usage_error(tmp_path):
    # As the CLI calls a side of 0 a usage error (--size 0x10), and one over 16384 a limit.
    for empty in (np.zeros((0, 5, 3), np.uint8), np.zeros((4, 0, 3), np.uint8)):
        with pytest.raises(shadelab.UsageError):
            shadelab.save_image(empty, str(tmp_path / "a.png"))


def test_data_image_over_an_input_is_refused_as_on_the_cli(tmp_path):
    mesh = tmp_path / "m.off"
    mesh.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    link = tmp_path / "link.png"
    link.symlink_to(mesh)
    error = same_error_as_cli(tmp_path, str(mesh), ["--size", "8x8", "--depth", link],
                              size=(8, 8), depth=str(link))
    assert "refusing to write the depth image over an input file" in str(error)
    assert mesh.read_text() == "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    same = str(tmp_path / "n.png")
    error = same_error_as_cli(tmp_path, "cube", ["--size", "8x8", "--normal", same,
                                                 "--object-id", same],
                              size=(8, 8), normal=same, object_id=same)
    assert "would be the same file" in str(error)


def test_unknown_data_image_extension_is_a_usage_error(tmp_path):
    same_error_as_cli(tmp_path, "cube", ["--size", "8x8", "--depth", tmp_path / "d.tiff"],
                      size=(8, 8), depth=str(tmp_path / "d.tiff"))


# Values no text stands for: refused with a UsageError naming the option, for every row's type.
HUGE = 10**400
HOSTILE = [
    math.nan, math.inf, -math.inf, HUGE, -(10**30), [[1, 2], [3]], [[[0.5]]], b"phong",
    bytearray(b"1,2,3"), object(), {"a": 1}, (1, 2, 3, 4, 5), [math.nan, 0, 0],
    np.array([[1.0, 2.0, 3.0]]), np.float64("nan"), 1 + 2j, "x" * 100000, "\0",
]
HOSTILE_OPTIONS = ["ks", "shininess", "ssaa", "threads", "shading", "two_sided", "color",
                   "background", "eye", "size", "terms", "light", "fov", "crease"]


def test_none_is_the_default_as_if_not_given(save_bytes):
    # None is how Python spells "not given" (a wrapper passing its own optional arguments on).
    expected = save_bytes(shadelab.render("cube", size=(8, 8)))
    for option in HOSTILE_OPTIONS:
        if option != "size":
            assert save_bytes(shadelab.render("cube", size=(8, 8), **{option: None})) == expected


@pytest.mark.parametrize("option", HOSTILE_OPTIONS)
def test_hostile_values_are_usage_errors(option, tmp_path):
    for value in HOSTILE:
        kwargs = {"size": (8, 8), option: value}
        try:
            shadelab.render("cube", **kwargs)
        except (shadelab.UsageError, shadelab.LimitError) as e:
            # A LimitError only for a number too big, never for a malformed value.
            assert str(e) and (isinstance(e, shadelab.UsageError) or value is HUGE), \
                (option, value, e)
        else:
            # Only a float whose text the CLI takes as well (inf for an unbounded number).
            assert isinstance(value, float), (option, value)
            run = run_cli("render", "cube", "--size", "8x8", "--" + option.replace("_", "-"),
                          repr(value), "-o", tmp_path / "a.png")
            assert run.code == 0, (option, value, run.stderr)


@pytest.mark.parametrize("option", ["color", "eye", "background"])
def test_an_unordered_set_is_not_a_vector(option):
    with pytest.raises(shadelab.UsageError):
        shadelab.render("cube", size=(8, 8), **{option: {3, 1, 2}})


def test_hostile_calls_leave_the_interpreter_alive():
    code, out = _child("""
        import math, numpy as np, shadelab
        bad = [math.nan, math.inf, 10**400, [[1, 2], [3]], b"x", object(), {1}, 1j,
               np.empty((2, 0)), "\\0", "x" * 1000000]
        n = 0
        for option in ("ks", "size", "eye", "light", "terms", "shading", "background"):
            for value in bad:
                for call in (shadelab.render, shadelab.Renderer().render):
                    try:
                        call("cube", **{option: value})
                    except (shadelab.Error, TypeError):
                        n += 1
        for mesh in (None, 3, b"cube", object(), "", "\\0", "sphere:0:0", "sphere:99999999:9",
                     "torus:1", np.zeros(3)):
            try:
                shadelab.render(mesh, size=(8, 8))
            except (shadelab.Error, TypeError):
                n += 1
        for arr in (None, np.zeros((0, 0, 3), np.uint8), np.zeros((3,), np.uint8), 5,
                    np.zeros((2, 2, 3), np.float64), np.zeros((2, 2, 3), np.uint8)[:, :, ::2]):
            try:
                shadelab.save_image(arr, "/nonexistent/x.png")
            except (shadelab.Error, TypeError):
                n += 1
        print("survived", n)
        """)
    assert code == 0, out
    assert "survived" in out, out
