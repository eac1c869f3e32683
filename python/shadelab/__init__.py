"""Shadelab: the classic local illumination model (flat, Gouraud and Phong shading) on the CPU."""

from ._shadelab import Mesh, __version__, load_mesh


# STAND-IN until the package's own error classes are merged: the classes the spec names, which
# mesh_bindings.cpp raises by name.
class Error(Exception):
    """A failure with the command line's message."""


class InputError(Error):
    """Bad input: a mesh, scene or image file, or arrays, that cannot be used."""


class UsageError(Error, ValueError):
    """Bad options or arguments."""


class LimitError(Error):
    """A request beyond a stated limit (image size, mesh counts)."""


class OutputError(Error, OSError):
    """The output could not be written."""


__all__ = ["Error", "InputError", "LimitError", "Mesh", "OutputError", "UsageError",
           "__version__", "load_mesh"]
