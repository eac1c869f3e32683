"""shadelab.explain: the same data as `shadelab explain --json`, parsed; its terms add up to
"total" and "pixel" is the pixel render() makes with the same options."""

import json
import os
import subprocess

import numpy as np
import pytest

import shadelab

CLI = os.environ.get("SHADELAB_CLI", "shadelab")


def terms_sum(point):
    """The point's terms summed in float32 in the renderer's order."""
    c = np.float32(point["emission"]) + np.float32(point["ambient"])
    for light in point["lights"]:
        c = (c + np.float32(light["diffuse"])) + np.float32(light["specular"])
    return c


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
@pytest.mark.parametrize("specular", ["phong", "blinn"])
def test_terms_add_up_and_the_pixel_is_the_rendered_one(shading, specular):
    options = dict(size=(64, 48), shading=shading, specular=specular, srgb=True,
                   light=[dict(type="point", position=(2, 2, 3), attenuation=(1, 0.1, 0)),
                          dict(type="spot", position=(0, 0, 4), direction=(0, 0, -1),
                               cutoff=10, exponent=1),
                          dict(type="directional", direction=(-1, 0, -1), intensity=0.3)])
    image = np.asarray(shadelab.render("sphere:12:24", **options))
    hits = 0
    for y in range(2, 48, 5):
        for x in range(3, 64, 6):
            e = shadelab.explain("sphere:12:24", pixel=(x, y), **options)
            assert e["x"] == x and e["y"] == y
            assert e["pixel"][:3] == image[y, x].tolist(), (x, y)
            if not e["hit"]:
                continue
            hits += 1
            assert e["evaluated_at"] == {"flat": "centroid", "gouraud": "vertices",
                                         "phong": "pixel"}[shading]
            assert len(e["lights"]) == 3
            for point in e["points"]:
                assert terms_sum(point).tolist() == np.float32(point["sum"]).tolist()
            if shading != "gouraud":
                assert np.float32(e["total"]).tolist() == np.float32(e["points"][0]["sum"]).tolist()
    assert hits > 20


def test_explain_equals_the_cli_json_for_a_mesh_in_memory_and_a_scene(tmp_path):
    mesh = shadelab.load_mesh("torus")
    e = shadelab.explain(mesh, pixel=(40, 30), size="80x60", shading="gouraud")
    out = subprocess.run([CLI, "explain", "torus", "--size", "80x60", "--shading", "gouraud",
                          "--pixel", "40,30", "--json"], check=True, capture_output=True,
                         text=True).stdout
    assert e == json.loads(out)
    scene = tmp_path / "s.toml"
    scene.write_text('[[object]]\nmesh = "cube"\n[output]\nsize = [50, 40]\n')
    from_path = shadelab.explain(str(scene), pixel=(25, 20))
    from_scene = shadelab.explain(shadelab.Scene.load(scene), pixel=(25, 20))
    assert from_path == from_scene
    assert from_path["width"] == 50 and from_path["hit"]


def test_a_pixel_outside_the_image_and_bad_arguments_are_usage_errors():
    with pytest.raises(shadelab.UsageError, match=r"outside the 64x48 image"):
        shadelab.explain("sphere", pixel=(64, 0), size=(64, 48))
    with pytest.raises(shadelab.UsageError, match=r"pixel: expected \(x, y\)"):
        shadelab.explain("sphere", pixel=(1.5, 2))
    with pytest.raises(shadelab.UsageError, match="explain writes no data images"):
        shadelab.explain("sphere", pixel=(1, 2), depth=True)
    with pytest.raises(shadelab.UsageError, match="unknown option 'shadng'"):
        shadelab.explain("sphere", pixel=(1, 2), shadng="flat")
