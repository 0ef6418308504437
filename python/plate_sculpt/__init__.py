"""Sculpt a surface like a thin elastic plate, from Python.

The same core as the ``plate-sculpt`` command line and the browser demo:
a closed boundary on a surface (a built-in one or your own mesh) bounds a
region that bulges or sinks like a clamped thin plate under a force, by the
paper's closed form ``w(rho) = m (rho^2 - 1)^2`` with ``m = q / (64 D)`` and
``D = E h^3 / (12 (1 - nu^2))``, or by the plate solved on the region
itself.

>>> import plate_sculpt
>>> r = plate_sculpt.deform(surface="plane", boundary=[[-2, -1.5, 0], [2, -1.5, 0], [0, 2, 0]])
>>> r.stats["m"][2]
1.70625

``deform`` mirrors ``plate-sculpt deform``: its ``stats`` are the command
line's ``--stats -`` JSON as a dict (the same keys, the same values), and a
refusal is a ``ValueError`` carrying the command line's one-line message.
The settings keyword arguments (E, nu, h, model, ...) come from the
library's settings table; ``settings()`` lists them.
"""

from __future__ import annotations

import json
import os
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from . import _native

__all__ = [
    "Deformation",
    "ExactPlate",
    "deform",
    "presets",
    "settings",
    "solve_exact",
]


class ExactPlate:
    """The exact (linear) plate's deflection on the region's own solve mesh.

    Attributes:
        vertices: (k, 3) float array, the solve mesh's vertices on the surface.
        triangles: (t, 3) int array, its triangles (indices into ``vertices``).
        w: (k,) float array, the deflection at each vertex, signed along the
            force (the stats' ``exact.max`` is its extreme).
    """

    def __init__(self, vertices: np.ndarray, triangles: np.ndarray, w: np.ndarray):
        self.vertices = vertices
        self.triangles = triangles
        self.w = w

    def __repr__(self) -> str:
        return (
            f"ExactPlate({len(self.vertices)} vertices, {len(self.triangles)} triangles, "
            f"w from {self.w.min():.6g} to {self.w.max():.6g})"
        )


class Deformation:
    """What ``deform`` gives back: the deformed mesh and its stats.

    Attributes:
        vertices: (n, 3) float array, every vertex deformed (in the mesh's
            own units, as ``--out`` writes them).
        displacement: (n, 3) float array, each vertex's displacement.
        faces: (m, 3) int array, the mesh's triangles.
        region: int array, the vertices strictly inside the region (mirror
            images too), ascending.
        stats: dict, exactly the command line's ``--stats -`` JSON.
        exact: an ``ExactPlate`` where one was asked for (``exact=True`` or
            ``solve_exact``), else None.
    """

    def __init__(self, native: Dict[str, Any]):
        self.vertices: np.ndarray = native["vertices"]
        self.displacement: np.ndarray = native["displacement"]
        self.faces: np.ndarray = native["faces"]
        self.region: np.ndarray = native["region"]
        self.stats: Dict[str, Any] = native["stats"]
        exact = native.get("exact")
        self.exact: Optional[ExactPlate] = (
            ExactPlate(exact["vertices"], exact["triangles"], exact["w"]) if exact else None
        )

    def __repr__(self) -> str:
        s = self.stats
        return (
            f"Deformation({s['surface']}, {len(self.vertices)} vertices, "
            f"{s['region_vertices']} in the region, model {s['model']}, "
            f"D {s['D']:.6g}, m {s['m']})"
        )


def _mesh_arguments(vertices: Any, faces: Any, input: Any) -> Dict[str, Any]:
    out: Dict[str, Any] = {}
    if vertices is not None:
        out["vertices"] = np.asarray(vertices, dtype=np.float64)
    if faces is not None:
        out["faces"] = np.asarray(faces, dtype=np.int64)
    if input is not None:
        out["input"] = os.fspath(input)
    return out


def deform(
    surface: Optional[str] = None,
    boundary: Any = None,
    *,
    vertices: Any = None,
    faces: Any = None,
    input: Any = None,
    preset: Optional[str] = None,
    resolution: Optional[int] = None,
    force: Any = None,
    q: Optional[float] = None,
    normal_force: Optional[float] = None,
    solve_vertices: Optional[int] = None,
    compare: bool = False,
    exact: bool = False,
    query: Any = None,
    load: Any = None,
    **settings: Any,
) -> Deformation:
    """Deform the region inside a boundary, as ``plate-sculpt deform`` does.

    Args:
        surface: a built-in surface: plane, dome, wave, sphere, torus or bust
            (default plane).
        boundary: (k, 3) array-like of points, snapped to the surface and
            closed from the last to the first (k >= 3).
        vertices: (n, 3) float array-like, a mesh of your own (with ``faces``).
        faces: (m, 3) int array-like, its triangles.
        input: a mesh file's path (OBJ, STL, PLY, GLB or .gltf) instead; everything
            is then in the file's own units.
        preset: one of the paper's figures (see ``presets()``): its surface,
            regions and parameters; E, nu, h and the force override its live
            region's.
        resolution: quads per side of a built-in surface (1 to 1024, default 128).
        force: the force per unit area as a vector (qx, qy, qz); default (0, 0, 100).
        q: the force's signed magnitude along its direction (the start's:
            +z on a new surface, the figure's for a preset).
        normal_force: a force along the surface normal at every point instead.
        solve_vertices: vertices of the exact plate's and the harmonic map's
            solve mesh on a built-in surface (default 20000).
        compare: also solve the exact plate; the stats gain ``exact``,
            ``size_aware`` and ``large`` as with ``--compare``.
        exact: also hand back the exact plate's field (``Deformation.exact``);
            implies ``compare``.
        query: (j, 3) array-like of surface points: the stats gain ``query``,
            the displacement there from the disk map itself (as ``--query``).
        load: a painted load, as ``--load`` reads it: a list of brush dabs
            ``{"at": [x, y, z], "radius": r, "amount": a}`` (or ``{"dabs":
            [...]}``), each adding ``a`` times q under the bump (1 - d²/r²)²
            round its point; the exact and large models answer it, and the
            stats' ``load`` gives its total and largest pressure.
        **settings: the settings table's ({settings_names}):

{settings_doc}

    Returns:
        A ``Deformation``: ``vertices``, ``displacement``, ``faces``,
        ``region``, ``stats`` (the command line's stats) and ``exact``.

    Raises:
        ValueError: bad input, with the command line's one-line message
            (for example ``cannot deform: ...``, ``unknown surface "teapot";
            choose one of ...``).
        TypeError: a keyword argument that is not a setting.
    """
    native = _native.deform(
        surface,
        None if boundary is None else np.asarray(boundary, dtype=np.float64),
        preset=preset,
        resolution=resolution,
        force=None if force is None else [float(c) for c in force],
        q=q,
        normal_force=normal_force,
        solve_vertices=solve_vertices,
        compare=compare,
        exact=exact,
        query=None if query is None else np.asarray(query, dtype=np.float64),
        load=None if load is None else json.dumps(load, default=_plain),
        **_mesh_arguments(vertices, faces, input),
        # A setting left at None is not given (the table's default holds).
        **{k: v for k, v in settings.items() if v is not None},
    )
    return Deformation(native)


def _plain(value: Any) -> Any:
    """numpy arrays and scalars in a load, as JSON takes them."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"load: {type(value).__name__} is not a number or a list")


def solve_exact(
    surface: Optional[str] = None, boundary: Any = None, **kwargs: Any
) -> ExactPlate:
    """The exact (linear) plate on the region: D Δ²w = q, solved on its own mesh.

    Takes ``deform``'s arguments (a surface or mesh, the boundary, E, nu, h,
    the force, the edge, ...) and gives the field the command line's
    ``--compare`` reports: an ``ExactPlate`` with ``vertices``,
    ``triangles`` and ``w``. On a disk of radius a, clamped, ``w`` at the
    centre is q a^4 / (64 D) within the discretisation's error.

    Raises:
        ValueError: as ``deform``, or where the region has no exact plate.
    """
    result = deform(surface, boundary, exact=True, **kwargs)
    if result.exact is None:
        raise ValueError("cannot solve the exact plate: the scene has no closed region")
    return result.exact


def presets() -> List[Tuple[str, str]]:
    """The paper's figures, as ``plate-sculpt presets`` lists them: (id, title) pairs."""
    return list(_native.presets())


def settings() -> List[Dict[str, Any]]:
    """The settings ``deform`` takes as keyword arguments, from the library's table.

    Each is a dict with ``name`` (the keyword, the command line's flag),
    ``label``, ``default`` (as text), ``doc``, ``kind`` (number, choice or
    choice or count), ``choices`` and, for a number, ``range`` (the
    sliders' min, max and step).
    """
    return list(_native.settings())


def _settings_doc() -> Tuple[str, str]:
    lines = []
    for s in _native.settings():
        values = f" One of {', '.join(s['choices'])}" if s["choices"] else ""
        if values:
            values += f", or a number of {s['counts']}." if "counts" in s else "."
        lines.append(f"            {s['name']}: {s['doc']}{values} Default {s['default']}.")
    return ", ".join(s["name"] for s in _native.settings()), "\n".join(lines)


# The settings' part of deform's docstring comes from the table, as the
# command line's --help does.
_names, _doc = _settings_doc()
deform.__doc__ = (deform.__doc__ or "").replace("{settings_names}", _names).replace(
    "{settings_doc}", _doc
)
del _names, _doc



def __getattr__(name: str) -> Any:
    # Why lazily (and not in __all__): anywidget is the optional `widget`
    # extra, and the rest of the package does not need it.
    if name == "Widget":
        from .widget import Widget

        return Widget
    raise AttributeError(f"module 'plate_sculpt' has no attribute {name!r}")
