"""Shadelab: the classic local illumination model (flat, Gouraud and Phong shading) on the CPU."""

from ._shadelab import Mesh, __version__, load_mesh

__all__ = ["Mesh", "__version__", "load_mesh"]
