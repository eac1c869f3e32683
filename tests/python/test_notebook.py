"""The teaching notebook (notebooks/illumination.ipynb) runs headless from top to bottom, every
cell that should show a picture shows one, the numbers it reports say what its text says, and
every slider draws a new picture when it moves."""

import base64
import json
import os
import re
import struct
import sys
from pathlib import Path

import nbclient
import nbformat
import pytest

import shadelab

NOTEBOOK = Path(__file__).resolve().parents[2] / "notebooks" / "illumination.ipynb"

# Appended to the executed copy: moves each control of every live widget from the first picture's
# setting (to its maximum, or to its minimum when it is already there; a checkbox flips), reports
# whether the picture changed, and moves it back.
MOVE_EVERY_CONTROL = r"""
import json
import ipywidgets
import lecture_helpers

def _moved(control):
    if isinstance(control, ipywidgets.Checkbox):
        return not control.value
    return control.max if control.value != control.max else control.min

_boxes = [(f"live {i}", box.controls, box.view) for i, box in enumerate(lecture_helpers.LIVE)]
_boxes.append(("ambient", {"ka": ka_slider, "ia": ia_slider}, ambient_view))
_report = []
for _label, _controls, _view in _boxes:
    for _name, _control in _controls.items():
        _before = _view.value
        _original = _control.value
        _control.value = _moved(_control)
        _report.append({"widget": _label, "control": _name, "changed": _view.value != _before,
                        "png": _view.value[:8] == b"\x89PNG\r\n\x1a\n"})
        _control.value = _original
print("MOVES " + json.dumps(_report))
"""


def _kernel_environment(tmp_path, monkeypatch):
    """A kernel spec that runs this very Python, importing the shadelab this test imports (the
    kernel runs in notebooks/, where a relative PYTHONPATH would miss it), with Jupyter's and
    IPython's own files kept in tmp_path."""
    package_parent = str(Path(shadelab.__file__).resolve().parents[1])
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(
        [package_parent] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]))
    spec = tmp_path / "jupyter" / "kernels" / "python3"
    spec.mkdir(parents=True)
    (spec / "kernel.json").write_text(json.dumps({
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "Python 3", "language": "python"}))
    monkeypatch.setenv("JUPYTER_PATH", str(tmp_path / "jupyter"))
    monkeypatch.setenv("JUPYTER_RUNTIME_DIR", str(tmp_path / "runtime"))
    monkeypatch.setenv("IPYTHONDIR", str(tmp_path / "ipython"))
    monkeypatch.setenv("PYDEVD_DISABLE_FILE_VALIDATION", "1")  # debugpy's frozen-module notice
    monkeypatch.setenv("PYTHONDONTWRITEBYTECODE", "1")  # no __pycache__ in notebooks/


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    tmp_path = tmp_path_factory.mktemp("notebook")
    monkeypatch = pytest.MonkeyPatch()
    _kernel_environment(tmp_path, monkeypatch)
    notebook = nbformat.read(NOTEBOOK, as_version=4)
    notebook.cells.append(nbformat.v4.new_code_cell(MOVE_EVERY_CONTROL))
    client = nbclient.NotebookClient(
        notebook, timeout=120, kernel_name="python3",
        resources={"metadata": {"path": str(NOTEBOOK.parent)}})
    # Debian 12's nbclient (0.7) reads widget messages of the ipywidgets 7 protocol and fails
    # with KeyError 'state' on Debian's ipywidgets 6; without this handler it records the
    # widgets' display data and leaves their messages alone, as a notebook without widget
    # support would.
    client.comm_open_handlers.pop("jupyter.widget", None)
    try:
        client.execute()  # raises CellExecutionError on the first cell that fails
    finally:
        monkeypatch.undo()
    return notebook


def _tagged(notebook, tag):
    return [cell for cell in notebook.cells
            if cell.cell_type == "code" and tag in cell.metadata.get("tags", [])]


def _stdout(cell):
    return "".join(output["text"] for output in cell.outputs
                   if output["output_type"] == "stream" and output["name"] == "stdout")


def _printed(notebook, pattern):
    """The groups of the one printed line that matches pattern, as floats."""
    found = [re.search(pattern, _stdout(cell)) for cell in _tagged(notebook, "check")]
    found = [match for match in found if match]
    assert len(found) == 1, pattern
    return [float(group) for group in found[0].groups()]


def test_committed_notebook_is_valid_and_has_no_outputs():
    notebook = nbformat.read(NOTEBOOK, as_version=4)
    nbformat.validate(notebook)
    code = [cell for cell in notebook.cells if cell.cell_type == "code"]
    assert code
    assert all(not cell.outputs and cell.execution_count is None for cell in code)


def test_every_figure_cell_shows_a_png(executed):
    figures = _tagged(executed, "figure")
    assert len(figures) >= 15
    for cell in figures:
        pngs = [base64.b64decode(output["data"]["image/png"]) for output in cell.outputs
                if "data" in output and "image/png" in output["data"]]
        assert len(pngs) == 1, cell.source[:80]
        assert pngs[0][:8] == b"\x89PNG\r\n\x1a\n"
        width, height = struct.unpack(">II", pngs[0][16:24])
        assert width >= 100 and height >= 100, cell.source[:80]


def test_every_live_cell_shows_a_widget(executed):
    live = _tagged(executed, "live")
    assert len(live) >= 10
    for cell in live:
        assert any("application/vnd.jupyter.widget-view+json" in output.get("data", {})
                   for output in cell.outputs), cell.source[:80]


def test_every_control_draws_a_new_picture(executed):
    line = next(line for line in _stdout(executed.cells[-1]).splitlines()
                if line.startswith("MOVES "))
    moves = json.loads(line[len("MOVES "):])
    assert len(moves) >= 20
    assert [move for move in moves if not (move["changed"] and move["png"])] == []


def test_lambert_pixels_are_kd_times_n_dot_l(executed):
    pixels, difference = _printed(executed, r"Lambert check: (\d+) pixels, largest difference "
                                            r"([\d.]+) levels")
    assert pixels > 5000
    assert difference <= 1.0


def test_lights_add_up(executed):
    (difference,) = _printed(executed, r"the image with every light: (\d+) levels")
    assert difference <= 2


def test_gouraud_misses_the_highlight_phong_shows(executed):
    phong, gouraud, missed = _printed(
        executed, r"Phong (\d+), Gouraud (\d+); highlight Gouraud misses: (-?\d+) levels")
    assert phong >= 200
    assert missed >= 100


def test_screen_space_differs_only_under_perspective(executed):
    floor, square = _printed(executed, r"floor: largest difference (\d+) levels; "
                                       r"facing square: (\d+) levels")
    assert floor >= 20
    assert square == 0

