"""Shadelab: the classic local illumination model (flat, Gouraud and Phong shading) on the CPU.

    import shadelab
    image = shadelab.render("sphere:32:64", shading="gouraud", ks=0.8, shininess=64)
    image.save("sphere.png")

render() takes every option of ``shadelab render`` as a keyword argument (see
help(shadelab.render)) and returns the image as a NumPy array, or with output="x.png" writes
it as the CLI does without making one (`import shadelab` imports NumPy only when it is needed);
Renderer keeps its buffers between frames for loops and sweeps; batch() renders many jobs
(dicts, or a .jsonl or .toml file as `shadelab batch` takes) here or on a Dask cluster.
"""

from __future__ import annotations

import os
import warnings

from . import _options
from ._batch import batch
from ._options import Light, Parameter
from ._shadelab import (
    Error,
    InputError,
    LimitError,
    Mesh,
    OutputError,
    Scene,
    UsageError,
    __version__,
    load_mesh,
)
from . import _shadelab

# NumPy is imported on first use, not by `import shadelab`: a batch job that writes its images
# with render(..., output=) never pays for it. Image and Frame (which need it) are made on first
# access (__getattr__); the extension creates no NumPy object until it returns an array.
_LAZY = ("Frame", "Image")


def __getattr__(name: str):
    if name in _LAZY:
        from . import _image

        value = getattr(_image, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'shadelab' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))


__all__ = [
    "Error",
    "Frame",
    "Image",
    "InputError",
    "Light",
    "LimitError",
    "Mesh",
    "MeshWarning",
    "OutputError",
    "Parameter",
    "Renderer",
    "Scene",
    "UsageError",
    "__version__",
    "batch",
    "explain",
    "load_mesh",
    "parameters",
    "render",
    "save_image",
]


class MeshWarning(UserWarning):
    """What the CLI prints as "warning:" for a mesh (a reader's warning)."""


def parameters() -> list[Parameter]:
    """Every row of the parameter table: what the options, docstrings and stubs are made of."""
    return list(_options.PARAMETERS)


def save_image(array, path, *, format=None, jpeg_quality=None) -> None:
    """Writes a uint8 (H, W, 3) or (H, W, 4) array (any strides) as an image file.

    The format is the extension's (.png, .ppm, .jpg or .jpeg, matched case-insensitively) or
    format= ("png", "ppm", "jpeg"); RGBA is PNG only; jpeg_quality is 1 to 100 (default 90).
    Written as the CLI writes: atomically (a failed write leaves an earlier file intact).
    Raises UsageError for a bad array or name, OutputError when the file cannot be written.
    """
    from ._image import save_array

    save_array(array, path, format=format, jpeg_quality=jpeg_quality)


def _render(renderer, mesh, options: dict, output):
    mesh_args, base = _options.mesh_args(mesh)
    args, wanted = _options.to_args(options)
    if output is not None:
        path = os.fspath(output)
        if not isinstance(path, str):
            raise UsageError(f"output: expected a str path, got {output!r}")
        _options.no_nul("output", path)
        asked = [name for name, value in wanted.items() if value]
        if asked:
            raise UsageError(
                f"{asked[0]}=True returns an array, and render(output=) returns none: give "
                f"{asked[0]} a file path (as {asked[0]}=\"{asked[0]}.npy\") to write it too"
            )
        notes = renderer.write(args + mesh_args, base, path)
        for note in notes:
            warnings.warn(note, MeshWarning, stacklevel=3)
        return None
    image, depth, normal, object_id, notes = renderer.render(
        args + mesh_args, base, wanted["depth"], wanted["normal"], wanted["object_id"]
    )
    for note in notes:
        warnings.warn(note, MeshWarning, stacklevel=3)
    from ._image import Frame, Image

    image = image.view(Image)
    if any(wanted.values()):
        return Frame(image, depth, normal, object_id)
    return image


def render(mesh: MeshLike = None, /, *, output: _Path | None = None, **options: Any):
    """Renders mesh (or the demo scene) with the options, as ``shadelab render`` does."""
    return _render(_shadelab._Renderer(), mesh, options, output)


def explain(mesh: MeshLike = None, /, *, pixel, **options: Any) -> dict:
    """Explains pixel (x, y) of the image render(mesh, **options) makes, as ``shadelab explain
    --json`` does: the surface point seen there, the model's terms per light and channel adding
    up to "total" (the linear value before clamping, sRGB and rounding), and "pixel", the 8-bit
    RGBA value written. Returns the JSON object as a dict (docs/explain.md lists its keys)."""
    import json

    if (
        not _options._is_sequence(pixel)
        or len(pixel) != 2
        or not all(isinstance(v, int) and not isinstance(v, bool) for v in pixel)
    ):
        raise UsageError(f"pixel: expected (x, y), two integers, got {pixel!r}")
    for name in _options.DATA_IMAGES:
        if options.get(name) is not None:
            raise UsageError(f"{name}: explain writes no data images (render() does)")
    mesh_args, base = _options.mesh_args(mesh)
    args, _ = _options.to_args(options)
    text, notes = _shadelab._explain(args + mesh_args, base, int(pixel[0]), int(pixel[1]))
    for note in notes:
        warnings.warn(note, MeshWarning, stacklevel=2)
    return json.loads(text)


class Renderer:
    """A renderer that keeps its buffers, shading meshes and the meshes it read between frames.

    ``Renderer().render(mesh, **options)`` gives the image render() gives; in a loop (a sweep
    over shininess) each call costs the frame, not the set-up. The meshes read from paths are
    kept (by path, size and modification time) until forget(). Images come from a small pool
    that a freed image returns to. Calls from several threads are serialised.
    """

    def __init__(self) -> None:
        self._renderer = _shadelab._Renderer()

    def render(self, mesh: MeshLike = None, /, *, output: _Path | None = None,
               **options: Any):
        """Renders mesh (or the demo scene) with the options, as shadelab.render does."""
        return _render(self._renderer, mesh, options, output)

    def forget(self) -> None:
        """Drops the kept meshes and buffers (after a mesh file changed within a second, say)."""
        self._renderer.forget()

    def __repr__(self) -> str:
        return "<shadelab.Renderer>"


def _options_doc() -> str:
    lines = [
        "",
        "mesh: None (the demo scene), a mesh file (.obj .ply .stl .off), a primitive spec",
        '("sphere:32:64", "cube", "plane:8", "torus:1:0.3"), a scene file (.toml, as --scene),',
        "a shadelab.Mesh, or a shadelab.Scene (the options apply over it as flags over --scene).",
        "",
        "Returns an Image (uint8 (H, W, 3), or (H, W, 4) with a transparent background), or a",
        "Frame (image, depth, normal, object_id) when a data image is asked for with True.",
        "Raises UsageError for a bad option (its message is the CLI's), InputError for a bad",
        "file, LimitError for a request over a limit.",
        "",
        "output: a path: writes the image there as `shadelab render -o` does (the same bytes;",
        "format= and quality= apply; never over an input) and returns None, making no NumPy",
        "array (nor importing NumPy).",
        "",
        "Every option of `shadelab render` (the text form of the CLI is always accepted too):",
        "",
    ]
    for p in _options.PARAMETERS:
        if not p.flag:
            continue
        default = f" (default {p.default})" if p.default else ""
        lines.append(f"{p.name} [{p.flag}]: {_options.value_form(p)}{default}")
        lines.append(f"    {p.help}")
    return "\n".join(lines)


for _public in (Light, Parameter, save_image, MeshWarning, batch):
    _public.__module__ = "shadelab"
del _public

render.__doc__ = (render.__doc__ or "") + "\n" + _options_doc()
Renderer.render.__doc__ = (Renderer.render.__doc__ or "") + "\n" + _options_doc()
explain.__doc__ = (explain.__doc__ or "") + "\n" + _options_doc()
