"""The batch path: `import shadelab` does not import NumPy, and render(..., output=) writes the
CLI's file (the same bytes, checks and messages) without making a NumPy array."""

import os
import subprocess
import sys

import pytest

import shadelab

CLI = os.environ.get("SHADELAB_CLI", "shadelab")
BUNNY = "/usr/share/glmark2/models/bunny.obj"
needs_bunny = pytest.mark.skipif(not os.path.exists(BUNNY),
                                 reason="the bunny is Debian's glmark2-data")


def python_in_fresh_process(code):
    """Runs code in a new interpreter (with this one's sys.path) and returns its stdout."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
    done = subprocess.run([sys.executable, "-c", code], env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout


def cli(tmp_path, args, out):
    return subprocess.run([CLI, "render", *args, "-o", str(out)], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True)


def test_import_shadelab_does_not_import_numpy():
    out = python_in_fresh_process(
        "import sys, shadelab\n"
        "print('numpy' in sys.modules, 'shadelab._image' in sys.modules)\n"
        "shadelab.Image\n"  # the first use of an array type imports NumPy
        "print('numpy' in sys.modules, shadelab.Image.__mro__[1].__module__)\n")
    assert out.split("\n")[:2] == ["False False", "True numpy"]


@needs_bunny
def test_render_to_a_file_never_imports_numpy(tmp_path):
    png, depth = tmp_path / "bunny.png", tmp_path / "depth.npy"
    out = python_in_fresh_process(
        "import sys, shadelab\n"
        f"mesh = shadelab.load_mesh({BUNNY!r})\n"
        f"result = shadelab.render(mesh, output={str(png)!r}, size=(320, 240), "
        f"shading='phong', depth={str(depth)!r})\n"
        f"shadelab.Renderer().render({BUNNY!r}, output={str(png) + '.jpg'!r}, quality=60)\n"
        "print(result, sorted(m for m in sys.modules if m.split('.')[0] == 'numpy'))\n")
    assert out == "None []\n"
    cli_png, cli_depth = tmp_path / "cli.png", tmp_path / "cli-depth.npy"
    cli(tmp_path, [BUNNY, "--size", "320x240", "--shading", "phong", "--depth", str(cli_depth)],
        cli_png)
    assert png.read_bytes() == cli_png.read_bytes()
    assert depth.read_bytes() == cli_depth.read_bytes()
    cli(tmp_path, [BUNNY, "--quality", "60"], tmp_path / "cli.jpg")
    assert (tmp_path / "bunny.png.jpg").read_bytes() == (tmp_path / "cli.jpg").read_bytes()


OPTION_SETS = [
    ("sphere:24:48", {}, []),
    ("sphere:24:48", {"shading": "gouraud", "ks": 0.8, "shininess": 64, "size": (200, 150)},
     ["--shading", "gouraud", "--ks", "0.8", "--shininess", "64", "--size", "200x150"]),
    ("torus:1:0.3", {"shading": "flat", "light": [{"position": (1, 2, 3), "diffuse": (1, 0, 0)}],
                     "size": "160x120"},
     ["--shading", "flat", "--light", "position=1,2,3 diffuse=1,0,0", "--size", "160x120"]),
    ("cube", {"background": (0.2, 0.3, 0.4, 0.0), "size": (96, 64)},
     ["--background", "0.2,0.3,0.4,0", "--size", "96x64"]),
    ("sphere:16:32", {"format": "ppm", "size": (64, 48)},
     ["--format", "ppm", "--size", "64x48"]),
    ("sphere:16:32", {"quality": 35, "size": (64, 48), "two_sided": True},
     ["--quality", "35", "--size", "64x48", "--two-sided", "on"]),
]


@pytest.mark.parametrize("mesh, options, flags", OPTION_SETS)
@pytest.mark.parametrize("use_renderer", [False, True])
def test_render_output_writes_the_clis_bytes(tmp_path, mesh, options, flags, use_renderer):
    ext = ".jpg" if "quality" in options else ".png"
    out, expected = tmp_path / ("py" + ext), tmp_path / ("cli" + ext)
    if use_renderer:
        result = shadelab.Renderer().render(mesh, output=out, **options)
    else:
        result = shadelab.render(mesh, output=str(out), **options)
    assert result is None
    done = cli(tmp_path, [mesh, *flags], expected)
    assert done.returncode == 0, done.stderr
    assert out.read_bytes() == expected.read_bytes()
    if "format" in options:
        assert out.read_bytes().startswith(b"P6")  # format= wins over the extension
    if "quality" in options:
        assert out.read_bytes().startswith(b"\xff\xd8")


def test_output_refuses_to_write_over_the_mesh_as_the_cli_does(tmp_path):
    mesh = tmp_path / "m.obj"
    mesh.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    before = mesh.read_bytes()
    with pytest.raises(shadelab.UsageError) as caught:
        shadelab.render(str(mesh), output=mesh)
    assert str(caught.value) == f"{mesh}: refusing to write the image over an input file"
    done = cli(tmp_path, [str(mesh)], mesh)
    assert done.returncode == 2
    assert f"error: {caught.value}\n" in done.stderr
    with pytest.raises(shadelab.UsageError, match="would be the same file"):
        shadelab.render("cube", output=tmp_path / "a.png", depth=str(tmp_path / "a.png"))
    assert mesh.read_bytes() == before
    assert not (tmp_path / "a.png").exists()


def test_output_errors(tmp_path):
    with pytest.raises(shadelab.UsageError, match=r"unknown option 'shadng' \(did you mean "
                                                  r"'shading'\?\)"):
        shadelab.render("cube", output=tmp_path / "x.png", shadng="flat")
    with pytest.raises(shadelab.UsageError, match=r"x\.bmp: cannot write '\.bmp' images"):
        shadelab.render("cube", output=tmp_path / "x.bmp")
    with pytest.raises(shadelab.UsageError, match="depth=True returns an array"):
        shadelab.render("cube", output=tmp_path / "x.png", depth=True)
    with pytest.raises(shadelab.UsageError, match="output: expected a str path"):
        shadelab.render("cube", output=b"x.png")
    with pytest.raises(shadelab.UsageError, match="PNG"):
        shadelab.render("cube", output=tmp_path / "x.jpg", background=(0, 0, 0, 0))
    with pytest.raises(shadelab.OutputError, match="cannot write"):
        shadelab.render("cube", output=tmp_path / "no" / "x.png")
    with pytest.raises(shadelab.InputError):
        shadelab.render(tmp_path / "missing.obj", output=tmp_path / "x.png")
    assert sorted(os.listdir(tmp_path)) == []


def test_parameters_are_still_records():
    p = next(p for p in shadelab.parameters() if p.name == "shading")
    assert (p.flag, p.key, p.type) == ("--shading", "shading", "choice")
    assert "phong" in p.choices
    assert p == tuple(p) and p._asdict()["name"] == "shading"
    assert repr(p).startswith("Parameter(name='shading', flag='--shading'")
    with pytest.raises(AttributeError):
        p.name = "x"
