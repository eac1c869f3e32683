"""Small helpers of the illumination notebook: lay images side by side and wire widgets to a
render function. Everything that renders is a plain shadelab call in the notebook itself."""

from pathlib import Path

import ipywidgets as widgets
import numpy as np

import shadelab


def _find_gallery():
    # The notebook runs with its own folder as the working directory; look upwards so that it
    # also works when started from the checkout's root.
    for folder in [Path.cwd(), *Path.cwd().parents]:
        candidate = folder / "scenes" / "gallery"
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError("scenes/gallery not found above " + str(Path.cwd()))


GALLERY = _find_gallery()

# The live widgets made by live(), in order, so that a test can move their controls.
LIVE = []


def row(*images, gap=6, shade=96):
    """The images side by side, top-aligned, with a grey gap between them (a shadelab.Image)."""
    images = [np.asarray(image)[..., :3] for image in images]
    height = max(image.shape[0] for image in images)
    pieces = []
    for i, image in enumerate(images):
        if i:
            pieces.append(np.full((height, gap, 3), shade, np.uint8))
        padded = np.full((height, image.shape[1], 3), shade, np.uint8)
        padded[: image.shape[0]] = image
        pieces.append(padded)
    return np.ascontiguousarray(np.hstack(pieces)).view(shadelab.Image)


def grid(*rows, gap=6, shade=96):
    """Rows of images (each a list) stacked, left-aligned (a shadelab.Image)."""
    lines = [row(*images, gap=gap, shade=shade) for images in rows]
    width = max(line.shape[1] for line in lines)
    pieces = []
    for i, line in enumerate(lines):
        if i:
            pieces.append(np.full((gap, width, 3), shade, np.uint8))
        padded = np.full((line.shape[0], width, 3), shade, np.uint8)
        padded[:, : line.shape[1]] = line
        pieces.append(padded)
    return np.ascontiguousarray(np.vstack(pieces)).view(shadelab.Image)


def png(image):
    """PNG bytes of a uint8 (H, W, 3) array, by shadelab's own encoder."""
    return np.ascontiguousarray(image).view(shadelab.Image)._repr_png_()


def live(draw, **controls):
    """A widget that shows draw(**values) and draws it again whenever a control moves.

    controls are ipywidgets (FloatSlider, IntSlider, Checkbox, ...) keyed by draw's argument
    names; draw returns one image or a list of images (shown side by side)."""
    view = widgets.Image(format="png")

    def redraw(change=None):
        result = draw(**{name: control.value for name, control in controls.items()})
        if isinstance(result, (list, tuple)):
            result = row(*result)
        view.value = png(result)

    for control in controls.values():
        control.observe(redraw, names="value")
    redraw()
    box = widgets.VBox([widgets.VBox(list(controls.values())), view])
    box.controls, box.view = controls, view
    LIVE.append(box)
    return box
