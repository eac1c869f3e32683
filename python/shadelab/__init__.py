"""Shadelab: the classic local illumination model (flat, Gouraud and Phong shading) on the CPU."""

from ._shadelab import Mesh, __version__, load_mesh
# The error classes (a stand-in in mesh_bindings.cpp until the package's own are merged).
from ._shadelab import Error, InputError, LimitError, OutputError, UsageError

__all__ = ["Error", "InputError", "LimitError", "Mesh", "OutputError", "UsageError",
           "__version__", "load_mesh"]
