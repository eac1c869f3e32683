"""The teaching notebook (notebooks/illumination.ipynb) runs headless from top to bottom, every
cell that should show a picture shows one, the numbers it reports say what its text says, and
every slider draws a new picture when it moves."""

import base64
import json
import os
import re
import struct
import sys
import zlib
from pathlib import Path

import nbclient
import nbformat
import numpy as np
import pytest

import shadelab

NOTEBOOK = Path(__file__).resolve().parents[2] / "notebooks" / "illumination.ipynb"

# Appended to the executed copy: reports every live widget's first picture, then moves each of its
# controls from that setting (to its maximum, or to its minimum when it is already there; a
# checkbox flips), reports whether the picture changed, and moves it back.
MOVE_EVERY_CONTROL = r"""
import base64
import json
import ipywidgets
import lecture_helpers

def _moved(control):
    if isinstance(control, ipywidgets.Checkbox):
        return not control.value
    return control.max if control.value != control.max else control.min

_boxes = [(f"live {i}", box.controls, box.view) for i, box in enumerate(lecture_helpers.LIVE)]
_boxes.append(("ambient", {"ka": ka_slider, "ia": ia_slider}, ambient_view))
_report, _first = [], {}
for _label, _controls, _view in _boxes:
    _first[_label] = base64.b64encode(_view.value).decode()
    for _name, _control in _controls.items():
        _before = _view.value
        _original = _control.value
        _control.value = _moved(_control)
        _report.append({"widget": _label, "control": _name, "changed": _view.value != _before,
                        "png": _view.value[:8] == b"\x89PNG\r\n\x1a\n"})
        _control.value = _original
print("MOVES " + json.dumps(_report))
print("FIRST " + json.dumps(_first))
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
    # iopub_timeout: outputs that arrive after a cell's reply (a loaded machine) are waited for
    # and never dropped silently.
    client = nbclient.NotebookClient(
        notebook, timeout=120, iopub_timeout=30, raise_on_iopub_timeout=True,
        kernel_name="python3", resources={"metadata": {"path": str(NOTEBOOK.parent)}})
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


def _decode_png(data):
    """The pixels of an 8-bit RGB or RGBA PNG, as a (H, W, C) array (enough for the figures)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    chunks, at = {}, 8
    while at < len(data):
        (length,), kind = struct.unpack(">I", data[at:at + 4]), data[at + 4:at + 8]
        chunks.setdefault(kind, []).append(data[at + 8:at + 8 + length])
        at += 12 + length
    width, height, depth, colour = struct.unpack(">IIBB", chunks[b"IHDR"][0][:10])
    assert depth == 8 and colour in (2, 6)
    channels = 3 if colour == 2 else 4
    raw = np.frombuffer(zlib.decompress(b"".join(chunks[b"IDAT"])), np.uint8)
    rows = raw.reshape(height, 1 + width * channels)
    out = np.zeros((height, width * channels), np.int32)
    for y in range(height):
        kind, line = rows[y, 0], rows[y, 1:].astype(np.int32)
        up = out[y - 1] if y else np.zeros_like(line)
        if kind in (0, 2):
            out[y] = line + up if kind == 2 else line
            out[y] &= 255
            continue
        for x in range(len(line)):  # Sub, Average, Paeth: each byte needs the decoded left one
            left = out[y, x - channels] if x >= channels else 0
            corner = up[x - channels] if x >= channels else 0
            if kind == 1:
                predictor = left
            elif kind == 3:
                predictor = (left + up[x]) // 2
            else:
                estimate = left + up[x] - corner
                pa, pb, pc = abs(estimate - left), abs(estimate - up[x]), abs(estimate - corner)
                predictor = left if pa <= pb and pa <= pc else up[x] if pb <= pc else corner
            out[y, x] = (line[x] + predictor) & 255
    return out.reshape(height, width, channels).astype(np.uint8)


def _panels(image, shade=96):
    """The pictures of a row() or grid(), split at the grey gaps between them."""
    gap = np.all(image[..., :3] == shade, axis=2)
    def spans(is_gap):
        edges = np.flatnonzero(np.diff(np.concatenate([[1], is_gap.astype(int), [1]])))
        return list(zip(edges[::2], edges[1::2]))
    return [image[top:bottom, left:right]
            for top, bottom in spans(gap.all(axis=1)) for left, right in spans(gap.all(axis=0))]


def test_every_figure_cell_shows_pictures(executed):
    figures = _tagged(executed, "figure")
    assert len(figures) >= 15
    for cell in figures:
        pngs = [base64.b64decode(output["data"]["image/png"]) for output in cell.outputs
                if "data" in output and "image/png" in output["data"]]
        assert len(pngs) == 1, cell.source[:80]
        _assert_pictures(pngs[0], cell.source[:80])


def test_every_live_cell_shows_a_widget(executed):
    live = _tagged(executed, "live")
    assert len(live) >= 10
    for cell in live:
        assert any("application/vnd.jupyter.widget-view+json" in output.get("data", {})
                   for output in cell.outputs), cell.source[:80]


def _reported(notebook, key):
    line = next(line for line in _stdout(notebook.cells[-1]).splitlines()
                if line.startswith(key + " "))
    return json.loads(line[len(key) + 1:])


def _assert_pictures(png, label):
    image = _decode_png(png)
    assert image.shape[0] >= 100 and image.shape[1] >= 100, label
    # Each picture shows something: not one flat colour, and lit (the farthest attenuated light
    # of section 4 is dim on purpose).
    for panel in _panels(image):
        assert panel.max() >= 10 and panel.min() != panel.max(), label


def test_every_live_widget_shows_pictures(executed):
    first = _reported(executed, "FIRST")
    assert len(first) >= 10
    for label, png in first.items():
        _assert_pictures(base64.b64decode(png), label)


def test_every_control_draws_a_new_picture(executed):
    moves = _reported(executed, "MOVES")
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



def test_the_computed_sphere_corners_are_the_meshes(executed):
    found = [re.search(r"has these corners: (True|False)", _stdout(cell))
             for cell in _tagged(executed, "check")]
    assert [match.group(1) for match in found if match] == ["True"]


def test_numpy_vertex_normals_match_the_renderers(executed):
    (difference,) = _printed(executed, r"normals='mean': (\d+) levels apart")
    assert difference <= 1


def test_the_weightings_differ_on_the_irregular_cap(executed):
    errors = {method: _printed(executed, method + r"\s*: error against the true normal, mean "
                                         r"([\d.]+), max ([\d.]+) degrees")
              for method in ("mean", "area", "angle")}
    assert all(0 < mean < 5 and mean < largest < 20 for mean, largest in errors.values())
    assert len({mean for mean, _ in errors.values()}) == 3
