import os
from typing import Any, Literal, Sequence, Union

import numpy as np
import numpy.typing as npt

from . import fresnel as fresnel

__version__: str

# A path as open() takes it; one with a NUL raises ValueError.
_Path = Union[str, bytes, os.PathLike[str], os.PathLike[bytes]]

class Environment:
    @staticmethod
    def load(path: _Path, range: Literal["hdr", "ldr"] = "hdr", rotate: float = 0.0) -> Environment: ...
    @property
    def light(self) -> dict[str, Any]: ...
    @property
    def sh(self) -> npt.NDArray[np.float32]: ...
    @property
    def image(self) -> npt.NDArray[np.float32]: ...
    def lookup(self, directions: npt.ArrayLike) -> npt.NDArray[np.float32]: ...
    def info(self) -> dict[str, Any]: ...

class Scene:
    @staticmethod
    def load(path: _Path) -> Scene: ...
    @property
    def triangles(self) -> int: ...
    @property
    def spheres(self) -> int: ...
    @property
    def materials(self) -> list[dict[str, Any]]: ...
    @property
    def textures(self) -> list[dict[str, Any]]: ...
    @property
    def cameras(self) -> list[dict[str, Any]]: ...

def render(
    scene: Scene,
    env: Environment,
    *,
    size: Sequence[int] = ...,
    spp: int = ...,
    fov: float = ...,
    camera_pos: Sequence[float] = ...,
    look_at: Sequence[float] = ...,
    up: Sequence[float] = ...,
    camera: str | int = ...,
    blend: str = ...,
    ior: float = ...,
    f0: float = ...,
    material: str = ...,
    diffuse: Sequence[float] = ...,
    specular: Sequence[float] = ...,
    shininess: float = ...,
    shadows: bool = ...,
    polarizer: float = ...,
    background: str = ...,
    threads: int = ...,
    backend: Literal["cpu", "gl"] = ...,
    max_side: int = ...,
    max_pixels: int = ...,
) -> npt.NDArray[np.float32]: ...
def render_layers(
    scene: Scene,
    env: Environment,
    layers: str | Sequence[str],
    **options: Any,
) -> dict[str, npt.NDArray[np.float32]]: ...
def write_image(
    path: _Path,
    image: npt.ArrayLike,
    exposure: float = 0.0,
    tonemap: Literal["aces", "reinhard", "none"] = "aces",
    comment: str = "",
) -> None: ...
