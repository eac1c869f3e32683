"""The package installs with pip (offline, into a fresh virtual environment, reusing the CTest
build folder so that nothing compiles) and renders there what it renders from the build tree;
the committed type stubs are the ones the table gives."""

import os
import subprocess
import sys

import shadelab
from shadelab import _stubgen

SOURCE = os.environ.get("SHADELAB_SOURCE_DIR", ".")
# The package imported here is the build tree's: <build>/python/shadelab/__init__.py.
BUILD_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(shadelab.__file__))))


def test_the_committed_stubs_are_current():
    with open(os.path.join(SOURCE, "python", "shadelab", "__init__.pyi"), encoding="utf-8") as f:
        committed = f.read()
    assert committed == _stubgen.generate(), (
        "python/shadelab/__init__.pyi is stale: regenerate it with "
        "PYTHONPATH=build/release/python python3 -m shadelab._stubgen > "
        "python/shadelab/__init__.pyi")


def test_the_stubs_name_every_option():
    stub = _stubgen.generate()
    for p in shadelab.parameters():
        if p.flag:
            assert f"    {p.name}: " in stub


def test_pip_installs_the_checkout_into_a_fresh_venv(tmp_path):
    assert os.path.isfile(os.path.join(BUILD_DIR, "CMakeCache.txt"))
    venv = tmp_path / "venv"
    subprocess.run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", str(venv)],
                   check=True)
    env = dict(os.environ, SHADELAB_CMAKE_BUILD_DIR=BUILD_DIR)
    env.pop("PYTHONPATH", None)
    subprocess.run([str(venv / "bin" / "pip"), "install", "--no-deps", "--no-build-isolation",
                    "--no-index", "--quiet", SOURCE], check=True, env=env, cwd=tmp_path)
    script = (
        "import os, shadelab\n"
        "folder = os.path.dirname(shadelab.__file__)\n"
        "print(folder)\n"
        "print(sorted(os.listdir(folder)))\n"
        "shadelab.render('torus:1:0.3', size=(90, 60), shading='gouraud').save('installed.png')\n"
    )
    completed = subprocess.run([str(venv / "bin" / "python"), "-c", script], check=True,
                               env=env, cwd=tmp_path, capture_output=True, text=True)
    folder, listing = completed.stdout.splitlines()[:2]
    assert folder.startswith(str(venv))
    assert "'__init__.pyi'" in listing and "'py.typed'" in listing
    shadelab.render("torus:1:0.3", size=(90, 60), shading="gouraud").save(tmp_path / "tree.png")
    assert (tmp_path / "installed.png").read_bytes() == (tmp_path / "tree.png").read_bytes()
