"""The package imports from the build tree and reads a mesh."""

import shadelab


def test_version_is_the_projects():
    assert shadelab.__version__.count(".") == 2


def test_load_mesh_reads_a_primitive():
    mesh = shadelab.load_mesh("sphere:8:16")
    assert len(mesh) == 2 * 16 * (8 - 1)
    assert mesh.source == "sphere:8:16"
