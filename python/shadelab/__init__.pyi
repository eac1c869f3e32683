"""Type stubs of shadelab, generated from the parameter table by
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

@overload
def render(
    mesh: _MeshLike = None,
    /,
    *,
    output: None = None,
    ambient: Optional[Union[float, Sequence[float], str]] = None,
    light: Optional[Union[_LightLike, Sequence[_LightLike]]] = None,
    size: Optional[Union[Tuple[int, int], Sequence[int], str]] = None,
    ssaa: Optional[Union[int, str]] = None,
    srgb: Optional[Union[bool, str]] = None,
    background: Optional[Union[float, Sequence[float], str]] = None,
    depth: Optional[Union[bool, _Path]] = None,
    normal: Optional[Union[bool, _Path]] = None,
    object_id: Optional[Union[bool, _Path]] = None,
    format: Optional[Literal["auto", "png", "ppm", "jpeg"]] = None,
    quality: Optional[Union[int, str]] = None,
    shading: Optional[Literal["flat", "gouraud", "phong"]] = None,
    interpolation: Optional[Literal["perspective", "screen"]] = None,
    normals: Optional[Literal["auto", "mean", "area", "angle"]] = None,
    crease: Optional[Union[float, str]] = None,
    specular: Optional[Literal["phong", "blinn"]] = None,
    two_sided: Optional[Union[bool, str]] = None,
    cull: Optional[Literal["none", "back", "front"]] = None,
    rasterizer: Optional[Literal["tiled", "reference"]] = None,
    terms: Optional[Union[Sequence[str], str]] = None,
    threads: Optional[Union[int, str]] = None,
    file_colors: Optional[Union[bool, str]] = None,
    eye: Optional[Union[Sequence[float], str]] = None,
    target: Optional[Union[Sequence[float], str]] = None,
    up: Optional[Union[Sequence[float], str]] = None,
    fov: Optional[Union[float, str]] = None,
    near: Optional[Union[float, str]] = None,
    far: Optional[Union[float, str]] = None,
    projection: Optional[Literal["perspective", "orthographic"]] = None,
    ortho_height: Optional[Union[float, str]] = None,
    azimuth: Optional[Union[float, str]] = None,
    elevation: Optional[Union[float, str]] = None,
    distance: Optional[Union[float, str]] = None,
    zoom: Optional[Union[float, str]] = None,
    up_axis: Optional[Literal["x", "y", "z", "-x", "-y", "-z"]] = None,
    ka: Optional[Union[float, str]] = None,
    kd: Optional[Union[float, str]] = None,
    ks: Optional[Union[float, str]] = None,
    shininess: Optional[Union[float, str]] = None,
    color: Optional[Union[float, Sequence[float], str]] = None,
    specular_color: Optional[Union[float, Sequence[float], str]] = None,
    emission: Optional[Union[float, Sequence[float], str]] = None,
) -> Union[Image, Frame]: ...

@overload
def render(
    mesh: _MeshLike = None,
    /,
    *,
    output: _Path,
    ambient: Optional[Union[float, Sequence[float], str]] = None,
    light: Optional[Union[_LightLike, Sequence[_LightLike]]] = None,
    size: Optional[Union[Tuple[int, int], Sequence[int], str]] = None,
    ssaa: Optional[Union[int, str]] = None,
    srgb: Optional[Union[bool, str]] = None,
    background: Optional[Union[float, Sequence[float], str]] = None,
    depth: Optional[Union[bool, _Path]] = None,
    normal: Optional[Union[bool, _Path]] = None,
    object_id: Optional[Union[bool, _Path]] = None,
    format: Optional[Literal["auto", "png", "ppm", "jpeg"]] = None,
    quality: Optional[Union[int, str]] = None,
    shading: Optional[Literal["flat", "gouraud", "phong"]] = None,
    interpolation: Optional[Literal["perspective", "screen"]] = None,
    normals: Optional[Literal["auto", "mean", "area", "angle"]] = None,
    crease: Optional[Union[float, str]] = None,
    specular: Optional[Literal["phong", "blinn"]] = None,
    two_sided: Optional[Union[bool, str]] = None,
    cull: Optional[Literal["none", "back", "front"]] = None,
    rasterizer: Optional[Literal["tiled", "reference"]] = None,
    terms: Optional[Union[Sequence[str], str]] = None,
    threads: Optional[Union[int, str]] = None,
    file_colors: Optional[Union[bool, str]] = None,
    eye: Optional[Union[Sequence[float], str]] = None,
    target: Optional[Union[Sequence[float], str]] = None,
    up: Optional[Union[Sequence[float], str]] = None,
    fov: Optional[Union[float, str]] = None,
    near: Optional[Union[float, str]] = None,
    far: Optional[Union[float, str]] = None,
    projection: Optional[Literal["perspective", "orthographic"]] = None,
    ortho_height: Optional[Union[float, str]] = None,
    azimuth: Optional[Union[float, str]] = None,
    elevation: Optional[Union[float, str]] = None,
    distance: Optional[Union[float, str]] = None,
    zoom: Optional[Union[float, str]] = None,
    up_axis: Optional[Literal["x", "y", "z", "-x", "-y", "-z"]] = None,
    ka: Optional[Union[float, str]] = None,
    kd: Optional[Union[float, str]] = None,
    ks: Optional[Union[float, str]] = None,
    shininess: Optional[Union[float, str]] = None,
    color: Optional[Union[float, Sequence[float], str]] = None,
    specular_color: Optional[Union[float, Sequence[float], str]] = None,
    emission: Optional[Union[float, Sequence[float], str]] = None,
) -> None: ...

def explain(
    mesh: _MeshLike = None,
    /,
    *,
    pixel: Tuple[int, int],
    ambient: Optional[Union[float, Sequence[float], str]] = None,
    light: Optional[Union[_LightLike, Sequence[_LightLike]]] = None,
    size: Optional[Union[Tuple[int, int], Sequence[int], str]] = None,
    ssaa: Optional[Union[int, str]] = None,
    srgb: Optional[Union[bool, str]] = None,
    background: Optional[Union[float, Sequence[float], str]] = None,
    depth: Optional[Union[bool, _Path]] = None,
    normal: Optional[Union[bool, _Path]] = None,
    object_id: Optional[Union[bool, _Path]] = None,
    format: Optional[Literal["auto", "png", "ppm", "jpeg"]] = None,
    quality: Optional[Union[int, str]] = None,
    shading: Optional[Literal["flat", "gouraud", "phong"]] = None,
    interpolation: Optional[Literal["perspective", "screen"]] = None,
    normals: Optional[Literal["auto", "mean", "area", "angle"]] = None,
    crease: Optional[Union[float, str]] = None,
    specular: Optional[Literal["phong", "blinn"]] = None,
    two_sided: Optional[Union[bool, str]] = None,
    cull: Optional[Literal["none", "back", "front"]] = None,
    rasterizer: Optional[Literal["tiled", "reference"]] = None,
    terms: Optional[Union[Sequence[str], str]] = None,
    threads: Optional[Union[int, str]] = None,
    file_colors: Optional[Union[bool, str]] = None,
    eye: Optional[Union[Sequence[float], str]] = None,
    target: Optional[Union[Sequence[float], str]] = None,
    up: Optional[Union[Sequence[float], str]] = None,
    fov: Optional[Union[float, str]] = None,
    near: Optional[Union[float, str]] = None,
    far: Optional[Union[float, str]] = None,
    projection: Optional[Literal["perspective", "orthographic"]] = None,
    ortho_height: Optional[Union[float, str]] = None,
    azimuth: Optional[Union[float, str]] = None,
    elevation: Optional[Union[float, str]] = None,
    distance: Optional[Union[float, str]] = None,
    zoom: Optional[Union[float, str]] = None,
    up_axis: Optional[Literal["x", "y", "z", "-x", "-y", "-z"]] = None,
    ka: Optional[Union[float, str]] = None,
    kd: Optional[Union[float, str]] = None,
    ks: Optional[Union[float, str]] = None,
    shininess: Optional[Union[float, str]] = None,
    color: Optional[Union[float, Sequence[float], str]] = None,
    specular_color: Optional[Union[float, Sequence[float], str]] = None,
    emission: Optional[Union[float, Sequence[float], str]] = None,
) -> Dict[str, Any]: ...

class Renderer:
    def __init__(self) -> None: ...
    @overload
    def render(
        self,
        mesh: _MeshLike = None,
        /,
        *,
        output: None = None,
        ambient: Optional[Union[float, Sequence[float], str]] = None,
        light: Optional[Union[_LightLike, Sequence[_LightLike]]] = None,
        size: Optional[Union[Tuple[int, int], Sequence[int], str]] = None,
        ssaa: Optional[Union[int, str]] = None,
        srgb: Optional[Union[bool, str]] = None,
        background: Optional[Union[float, Sequence[float], str]] = None,
        depth: Optional[Union[bool, _Path]] = None,
        normal: Optional[Union[bool, _Path]] = None,
        object_id: Optional[Union[bool, _Path]] = None,
        format: Optional[Literal["auto", "png", "ppm", "jpeg"]] = None,
        quality: Optional[Union[int, str]] = None,
        shading: Optional[Literal["flat", "gouraud", "phong"]] = None,
        interpolation: Optional[Literal["perspective", "screen"]] = None,
        normals: Optional[Literal["auto", "mean", "area", "angle"]] = None,
        crease: Optional[Union[float, str]] = None,
        specular: Optional[Literal["phong", "blinn"]] = None,
        two_sided: Optional[Union[bool, str]] = None,
        cull: Optional[Literal["none", "back", "front"]] = None,
        rasterizer: Optional[Literal["tiled", "reference"]] = None,
        terms: Optional[Union[Sequence[str], str]] = None,
        threads: Optional[Union[int, str]] = None,
        file_colors: Optional[Union[bool, str]] = None,
        eye: Optional[Union[Sequence[float], str]] = None,
        target: Optional[Union[Sequence[float], str]] = None,
        up: Optional[Union[Sequence[float], str]] = None,
        fov: Optional[Union[float, str]] = None,
        near: Optional[Union[float, str]] = None,
        far: Optional[Union[float, str]] = None,
        projection: Optional[Literal["perspective", "orthographic"]] = None,
        ortho_height: Optional[Union[float, str]] = None,
        azimuth: Optional[Union[float, str]] = None,
        elevation: Optional[Union[float, str]] = None,
        distance: Optional[Union[float, str]] = None,
        zoom: Optional[Union[float, str]] = None,
        up_axis: Optional[Literal["x", "y", "z", "-x", "-y", "-z"]] = None,
        ka: Optional[Union[float, str]] = None,
        kd: Optional[Union[float, str]] = None,
        ks: Optional[Union[float, str]] = None,
        shininess: Optional[Union[float, str]] = None,
        color: Optional[Union[float, Sequence[float], str]] = None,
        specular_color: Optional[Union[float, Sequence[float], str]] = None,
        emission: Optional[Union[float, Sequence[float], str]] = None,
    ) -> Union[Image, Frame]: ...
    @overload
    def render(
        self,
        mesh: _MeshLike = None,
        /,
        *,
        output: _Path,
        ambient: Optional[Union[float, Sequence[float], str]] = None,
        light: Optional[Union[_LightLike, Sequence[_LightLike]]] = None,
        size: Optional[Union[Tuple[int, int], Sequence[int], str]] = None,
        ssaa: Optional[Union[int, str]] = None,
        srgb: Optional[Union[bool, str]] = None,
        background: Optional[Union[float, Sequence[float], str]] = None,
        depth: Optional[Union[bool, _Path]] = None,
        normal: Optional[Union[bool, _Path]] = None,
        object_id: Optional[Union[bool, _Path]] = None,
        format: Optional[Literal["auto", "png", "ppm", "jpeg"]] = None,
        quality: Optional[Union[int, str]] = None,
        shading: Optional[Literal["flat", "gouraud", "phong"]] = None,
        interpolation: Optional[Literal["perspective", "screen"]] = None,
        normals: Optional[Literal["auto", "mean", "area", "angle"]] = None,
        crease: Optional[Union[float, str]] = None,
        specular: Optional[Literal["phong", "blinn"]] = None,
        two_sided: Optional[Union[bool, str]] = None,
        cull: Optional[Literal["none", "back", "front"]] = None,
        rasterizer: Optional[Literal["tiled", "reference"]] = None,
        terms: Optional[Union[Sequence[str], str]] = None,
        threads: Optional[Union[int, str]] = None,
        file_colors: Optional[Union[bool, str]] = None,
        eye: Optional[Union[Sequence[float], str]] = None,
        target: Optional[Union[Sequence[float], str]] = None,
        up: Optional[Union[Sequence[float], str]] = None,
        fov: Optional[Union[float, str]] = None,
        near: Optional[Union[float, str]] = None,
        far: Optional[Union[float, str]] = None,
        projection: Optional[Literal["perspective", "orthographic"]] = None,
        ortho_height: Optional[Union[float, str]] = None,
        azimuth: Optional[Union[float, str]] = None,
        elevation: Optional[Union[float, str]] = None,
        distance: Optional[Union[float, str]] = None,
        zoom: Optional[Union[float, str]] = None,
        up_axis: Optional[Literal["x", "y", "z", "-x", "-y", "-z"]] = None,
        ka: Optional[Union[float, str]] = None,
        kd: Optional[Union[float, str]] = None,
        ks: Optional[Union[float, str]] = None,
        shininess: Optional[Union[float, str]] = None,
        color: Optional[Union[float, Sequence[float], str]] = None,
        specular_color: Optional[Union[float, Sequence[float], str]] = None,
        emission: Optional[Union[float, Sequence[float], str]] = None,
    ) -> None: ...
    def forget(self) -> None: ...
