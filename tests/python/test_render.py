"""shadelab.render gives the CLI's bytes: the same scene through both front ends, saved by the
same encoder, is the same file."""

import os
import pydoc
import subprocess

import numpy as np
import pytest

import shadelab

CLI = os.environ.get("SHADELAB_CLI", "shadelab")
SOURCE = os.environ.get("SHADELAB_SOURCE_DIR", ".")


def cli_png(tmp_path, *args):
    out = tmp_path / "cli.png"
    subprocess.run([CLI, "render", *args, "-o", str(out)], check=True)
    return out.read_bytes()


def python_png(tmp_path, image):
    out = tmp_path / "py.png"
    shadelab.save_image(image, out)
    return out.read_bytes()


def test_no_mesh_renders_the_demo_scene_as_the_cli(tmp_path):
    image = shadelab.render()
    assert isinstance(image, shadelab.Image)
    assert image.dtype == np.uint8 and image.shape == (600, 800, 3)
    assert python_png(tmp_path, image) == cli_png(tmp_path)


@pytest.mark.parametrize(
    "mesh, options, flags",
    [
        ("sphere:16:32", dict(shading="gouraud", size=(320, 240)),
         ["--shading", "gouraud", "--size", "320x240"]),
        ("torus:1:0.3", dict(shading="flat", ks=0.8, shininess=64.0, color=(0.8, 0.2, 0.2)),
         ["--shading", "flat", "--ks", "0.8", "--shininess", "64", "--color", "0.8,0.2,0.2"]),
        ("cube", dict(eye=(2, 1.5, 3), target="0,0,0", two_sided=False, size="200x150",
                      specular="blinn", ssaa=2.0),
         ["--eye", "2,1.5,3", "--target", "0,0,0", "--two-sided", "off", "--size", "200x150",
          "--specular", "blinn", "--ssaa", "2"]),
        ("sphere:8:16", dict(light=[{"position": (1, 2, 3), "diffuse": (1, 0, 0)},
                                    shadelab.Light(type="directional", direction=(0, -1, -1))],
                             terms=["ambient", "diffuse"], size=(100, 80)),
         ["--light", "position=1,2,3 diffuse=1,0,0", "--light",
          "type=directional direction=0,-1,-1", "--terms", "ambient,diffuse",
          "--size", "100x80"]),
    ],
)
def test_meshes_and_options_give_the_cli_bytes(tmp_path, mesh, options, flags):
    image = shadelab.render(mesh, **options)
    assert python_png(tmp_path, image) == cli_png(tmp_path, mesh, *flags)


def test_a_mesh_file_and_its_loaded_mesh_render_alike(tmp_path):
    # An STL: its crease default depends on the mesh's name, which the loaded Mesh keeps.
    path = os.path.join(SOURCE, "tests", "data", "good", "cube_binary.stl")
    image = shadelab.render(path, size=(160, 120))
    assert python_png(tmp_path, image) == cli_png(tmp_path, path, "--size", "160x120")
    mesh = shadelab.load_mesh(path)
    assert np.array_equal(shadelab.render(mesh, size=(160, 120)), image)


def test_a_transparent_background_is_rgba_as_the_cli_writes_it(tmp_path):
    image = shadelab.render("sphere:16:32", background=(0, 0, 0, 0), size=(64, 48))
    assert image.shape == (48, 64, 4)
    assert python_png(tmp_path, image) == cli_png(
        tmp_path, "sphere:16:32", "--background", "0,0,0,0", "--size", "64x48")


def test_a_scene_file_as_mesh_is_the_cli_scene(tmp_path):
    scenes = os.path.join(SOURCE, "scenes")
    toml = next(os.path.join(d, f) for d, _, fs in sorted(os.walk(scenes)) for f in sorted(fs)
                # sweeps and exercises (scenes/exercises) are TOML files but not scene files
                if f.endswith(".toml") and not f.endswith((".sheet.toml", ".exercise.toml")))
    image = shadelab.render(toml, size=(120, 90))
    assert python_png(tmp_path, image) == cli_png(tmp_path, "--scene", toml, "--size", "120x90")


def test_save_image_takes_any_strides(tmp_path):
    image = shadelab.render("torus:1:0.3", size=(64, 48))
    flipped = image[::-1, ::2]
    shadelab.save_image(flipped, tmp_path / "f.png")
    shadelab.save_image(np.ascontiguousarray(flipped), tmp_path / "c.png")
    assert (tmp_path / "f.png").read_bytes() == (tmp_path / "c.png").read_bytes()
    fortran = np.asfortranarray(image)
    shadelab.save_image(fortran, tmp_path / "fortran.png")
    assert (tmp_path / "fortran.png").read_bytes() == python_png(tmp_path, image)


def test_repr_png_is_a_png_of_the_same_pixels(tmp_path):
    image = shadelab.render("sphere:8:16", size=(40, 30))
    data = image._repr_png_()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert data == python_png(tmp_path, image)
    assert not isinstance(image[0], shadelab.Image)
    assert not isinstance(image.astype(np.float32), shadelab.Image)
    assert not isinstance(image[:, :, 0], shadelab.Image)
    assert isinstance(image.mean(), float)


def test_help_lists_every_option_with_its_default_and_help():
    for function in (shadelab.render, shadelab.Renderer.render):
        text = pydoc.render_doc(function, renderer=pydoc.plaintext)
        for p in shadelab.parameters():
            if p.flag:
                default = f" (default {p.default})" if p.default else ""
                assert f"{p.name} [{p.flag}]: " in text and f"{default}\n" in text
                assert p.help in text
    assert "shading [--shading]: flat|gouraud|phong (default phong)" in pydoc.render_doc(
        shadelab.render, renderer=pydoc.plaintext)
