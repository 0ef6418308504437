"""Type hints of plate_sculpt (the settings keywords: tests/python checks them against settings())."""

import os
from typing import Any, Dict, List, Literal, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from .widget import Widget as Widget

_Points = Union[npt.ArrayLike, Sequence[Sequence[float]]]
_Path = Union[str, "os.PathLike[str]"]

class ExactPlate:
    """The exact (linear) plate's deflection on the region's own solve mesh."""

    vertices: npt.NDArray[np.float64]
    triangles: npt.NDArray[np.uint32]
    w: npt.NDArray[np.float64]
    def __init__(
        self,
        vertices: npt.NDArray[np.float64],
        triangles: npt.NDArray[np.uint32],
        w: npt.NDArray[np.float64],
    ) -> None: ...

class Deformation:
    """What deform gives back: the deformed mesh and its stats."""

    vertices: npt.NDArray[np.float64]
    displacement: npt.NDArray[np.float64]
    faces: npt.NDArray[np.uint32]
    region: npt.NDArray[np.uint32]
    stats: Dict[str, Any]
    exact: Optional[ExactPlate]
    def __init__(self, native: Dict[str, Any]) -> None: ...

def deform(
    surface: Optional[Literal["plane", "dome", "wave", "sphere", "torus", "bust"]] = None,
    boundary: Optional[_Points] = None,
    *,
    vertices: Optional[_Points] = None,
    faces: Optional[npt.ArrayLike] = None,
    input: Optional[_Path] = None,
    preset: Optional[str] = None,
    resolution: Optional[int] = None,
    force: Optional[Sequence[float]] = None,
    q: Optional[float] = None,
    normal_force: Optional[float] = None,
    solve_vertices: Optional[int] = None,
    compare: bool = False,
    exact: bool = False,
    query: Optional[_Points] = None,
    load: Optional[Union[Sequence[Mapping[str, Any]], Mapping[str, Any]]] = None,
    E: Optional[float] = None,
    nu: Optional[float] = None,
    h: Optional[float] = None,
    model: Optional[Literal["paper", "size-aware", "exact", "large"]] = None,
    edge: Optional[Literal["clamped", "simply-supported"]] = None,
    inplane: Optional[Literal["held", "sliding"]] = None,
    map: Optional[Literal["auto", "radial", "harmonic"]] = None,
    mirror: Optional[Literal["off", "x", "y", "z"]] = None,
    refine: Optional[Union[Literal["auto", "off"], int]] = None,
) -> Deformation:
    """Deform the region inside a boundary, as plate-sculpt deform does."""
    ...

def solve_exact(
    surface: Optional[str] = None, boundary: Optional[_Points] = None, **kwargs: Any
) -> ExactPlate:
    """The exact (linear) plate on the region, solved on its own mesh."""
    ...

def presets() -> List[Tuple[str, str]]:
    """The paper's figures: (id, title) pairs."""
    ...

def settings() -> List[Dict[str, Any]]:
    """The settings deform takes as keyword arguments, from the library's table."""
    ...
