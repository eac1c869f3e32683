"""Writes the type stubs python/shadelab/__init__.pyi from the parameter table.

    python -m shadelab._stubgen > python/shadelab/__init__.pyi

(PYTHONPATH=build/release/python from the checkout.) tests/python/test_packaging.py fails when
the committed file differs from what this prints.
"""

from __future__ import annotations

import sys
from typing import List

from . import _options

_HEADER = '''"""Type stubs of shadelab, generated from the parameter table by
`python -m shadelab._stubgen`; do not edit by hand."""

import os
from typing import (Any, Dict, Iterable, List, Literal, Mapping, NamedTuple, Optional, Sequence,
                    Tuple, Union, overload)

import numpy as np
import numpy.typing as npt

__version__: str

class Error(Exception): ...
class InputError(Error): ...
class UsageError(Error, ValueError): ...
class LimitError(Error): ...
class OutputError(Error, OSError): ...
class MeshWarning(UserWarning): ...

_Path = Union[str, os.PathLike[str]]

class Mesh:
    def __init__(
        self,
        vertices: npt.ArrayLike,
        faces: npt.ArrayLike,
        normals: Optional[npt.ArrayLike] = None,
        colors: Optional[npt.ArrayLike] = None,
    ) -> None: ...
    @property
    def vertices(self) -> npt.NDArray[np.float32]: ...
    @property
    def faces(self) -> npt.NDArray[np.uint32]: ...
    @property
    def normals(self) -> Optional[npt.NDArray[np.float32]]: ...
    @property
    def normal_faces(self) -> Optional[npt.NDArray[np.uint32]]: ...
    @property
    def colors(self) -> Optional[npt.NDArray[np.float32]]: ...
    @property
    def color_faces(self) -> Optional[npt.NDArray[np.uint32]]: ...
    @property
    def bounds(self) -> Optional[npt.NDArray[np.float32]]: ...
    @property
    def source(self) -> str: ...
    @property
    def warnings(self) -> Tuple[str, ...]: ...
    def __len__(self) -> int: ...

def load_mesh(path: Union[_Path, bytes]) -> Mesh: ...

class Scene:
    def __init__(self) -> None: ...
    @staticmethod
    def load(path: _Path) -> Scene: ...
    @staticmethod
    def demo() -> Scene: ...
    def save(self, path: _Path) -> None: ...
    def to_toml(self) -> str: ...
    @property
    def objects(self) -> List[str]: ...
    @property
    def light_count(self) -> int: ...

class Image(np.ndarray):
    def save(
        self, path: _Path, *, format: Optional[str] = None, jpeg_quality: Optional[int] = None
    ) -> None: ...
    def _repr_png_(self) -> Optional[bytes]: ...

class Frame(NamedTuple):
    image: Image
    depth: Optional[npt.NDArray[np.float32]]
    normal: Optional[npt.NDArray[np.float32]]
    object_id: Optional[npt.NDArray[np.int32]]

class Light:
    keys: dict[str, Any]
    def __init__(self, **keys: Any) -> None: ...
    def text(self) -> str: ...

class Parameter(NamedTuple):
    name: str
    flag: str
    key: str
    table: str
    type: str
    hint: str
    help: str
    default: str
    choices: Tuple[str, ...]
    min: Optional[float]
    max: Optional[float]

def parameters() -> List[Parameter]: ...
def save_image(
    array: npt.ArrayLike,
    path: _Path,
    *,
    format: Optional[str] = None,
    jpeg_quality: Optional[int] = None,
) -> None: ...

def batch(
    jobs: Union[_Path, Iterable[Mapping[str, Any]]],
    out_dir: _Path,
    /,
    *,
    client: Any = None,
    force: bool = False,
    shard: Union[None, Tuple[int, int], str] = None,
    workers: Optional[int] = None,
    mesh_cache_mb: Optional[float] = None,
    stats: bool = False,
) -> List[Dict[str, Any]]: ...

_LightLike = Union[str, Mapping[str, Any], Light]
_MeshLike = Union[None, _Path, Mesh, Scene]
'''

_TYPES = {
    "number": "Union[float, str]",
    "whole_number": "Union[int, str]",
    "on_off": "Union[bool, str]",
    "colour": "Union[float, Sequence[float], str]",
    "colour_alpha": "Union[float, Sequence[float], str]",
    "path": "_Path",
    "vector": "Union[Sequence[float], str]",
    "direction": "Union[Sequence[float], str]",
    "attenuation": "Union[Sequence[float], str]",
    "size": "Union[Tuple[int, int], Sequence[int], str]",
    "terms": "Union[Sequence[str], str]",
    "light": "Union[_LightLike, Sequence[_LightLike]]",
}


def _annotation(p: _options.Parameter) -> str:
    if p.type == "choice":
        kind = "Literal[" + ", ".join(f'"{c}"' for c in p.choices) + "]"
    else:
        kind = _TYPES[p.type]
    if p.name in _options.DATA_IMAGES:
        kind = f"Union[bool, {kind}]"
    return f"Optional[{kind}]"


def _options_signature(indent: str) -> List[str]:
    return [
        f"{indent}{p.name}: {_annotation(p)} = None,"
        for p in _options.PARAMETERS
        if p.flag
    ]


def generate() -> str:
    """The stub file's text."""
    lines = [_HEADER.rstrip("\n"), ""]
    # Two overloads each: without output= the image comes back, with it the file is written.
    for output, result in (("output: None = None", "Union[Image, Frame]"), ("output: _Path", "None")):
        lines += ["@overload", "def render(", "    mesh: _MeshLike = None,", "    /,",
                  "    *,", f"    {output},"]
        lines += _options_signature("    ")
        lines += [f") -> {result}: ...", ""]
    # explain(): the same options, the pixel's explanation as a dict (docs/explain.md).
    lines += ["def explain(", "    mesh: _MeshLike = None,", "    /,", "    *,",
              "    pixel: Tuple[int, int],"]
    lines += _options_signature("    ")
    lines += [") -> Dict[str, Any]: ...", ""]
    lines += ["class Renderer:", "    def __init__(self) -> None: ..."]
    for output, result in (("output: None = None", "Union[Image, Frame]"), ("output: _Path", "None")):
        lines += ["    @overload", "    def render(", "        self,", "        mesh: _MeshLike = None,",
                  "        /,", "        *,", f"        {output},"]
        lines += _options_signature("        ")
        lines += [f"    ) -> {result}: ..."]
    lines += ["    def forget(self) -> None: ..."]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.stdout.write(generate())
