"""Image (a NumPy array that shows itself in Jupyter), Frame and save_image."""

from __future__ import annotations

import os
from collections import namedtuple  # NumPy imports collections anyway; typing it does not

import numpy as np

from . import _options, _shadelab


def _is_image_shape(array: np.ndarray) -> bool:
    return array.dtype == np.uint8 and array.ndim == 3 and array.shape[2] in (3, 4)


def _demote(result: Any) -> Any:
    """result as a plain ndarray when it is no longer an image (another shape or dtype)."""
    if isinstance(result, Image) and not _is_image_shape(result):
        result = result.view(np.ndarray)
        # A reduction (image.mean()) gives the scalar, as for a plain array.
        return result[()] if result.ndim == 0 else result
    return result


class Image(np.ndarray):
    """A rendered image: uint8 (H, W, 3), or (H, W, 4) with a transparent background.

    An ordinary NumPy array (the renderer's own buffer, not a copy) that Jupyter shows as a
    PNG (_repr_png_) and that saves itself (.save). Arrays derived from it with another shape
    or dtype are plain arrays.
    """

    def __array_wrap__(self, obj, context=None, return_scalar=False):  # noqa: D105
        result = super().__array_wrap__(obj, context)
        return _demote(result)

    def __getitem__(self, key):  # noqa: D105
        return _demote(super().__getitem__(key))

    def astype(self, *args, **kwargs):  # noqa: D102
        return _demote(super().astype(*args, **kwargs))

    def reshape(self, *args, **kwargs):  # noqa: D102
        return _demote(super().reshape(*args, **kwargs))

    def save(self, path: "str | os.PathLike[str]", *, format: Optional[str] = None,
             jpeg_quality: Optional[int] = None) -> None:
        """Writes the image (.png .ppm .jpg by extension, or format=), as save_image does."""
        save_array(self, path, format=format, jpeg_quality=jpeg_quality)

    def _repr_png_(self) -> Optional[bytes]:
        """The image as PNG bytes (the project's encoder), for Jupyter."""
        if not _is_image_shape(self) or self.shape[0] == 0 or self.shape[1] == 0:
            return None
        import tempfile  # only here: it costs the import of every script a few milliseconds

        with tempfile.TemporaryDirectory(prefix="shadelab-") as folder:
            path = os.path.join(folder, "image.png")
            save_array(self, path)
            with open(path, "rb") as file:
                return file.read()


class Frame(namedtuple("Frame", ("image", "depth", "normal", "object_id"),
                       defaults=(None, None, None))):
    """An image with the data images asked for (depth=True, normal=True, object_id=True).

    depth: float32 (H, W), planar eye-space depth, +inf for the background.
    normal: float32 (H, W, 3), the unit shading normal in eye space, 0 for the background.
    object_id: int32 (H, W), the scene object's index, -1 for the background.
    The ones not asked for are None.
    """

    __slots__ = ()


def save_array(array: Any, path: "str | os.PathLike[str]", *, format: Optional[str] = None,
               jpeg_quality: Optional[int] = None) -> None:
    """shadelab.save_image (see there): defined here, where NumPy is imported."""
    if not isinstance(array, np.ndarray):
        array = np.asarray(array)
    path = os.fspath(path)
    if isinstance(path, str):
        _options.no_nul("path", path)
    _shadelab.save_image(array, path, format=format, jpeg_quality=jpeg_quality)


for _public in (Image, Frame):
    _public.__module__ = "shadelab"
del _public
