"""The notebook widget: the ``<plate-sculpt>`` view in Jupyter, marimo or any
front end that runs anywidget.

>>> from plate_sculpt import Widget          # doctest: +SKIP
>>> w = Widget(preset="fig5c"); w           # doctest: +SKIP
>>> w.q = -120                              # doctest: +SKIP

The wasm modules and the scripts ship inside the wheel (``web/``) and reach
the browser with the model, so the widget needs no network and no server.
"""

from __future__ import annotations

import itertools
from importlib import resources
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Union

import anywidget
import numpy as np
import traitlets

# The three modules and Draco's decoder (draco.js's, for a Draco-compressed
# glTF file), sent as bytes; every other file of web/ (the dist/ builds of
# the element's scripts and style, minified, as `cargo xtask dist` put them
# there) is sent as text.
_MODULES = {
    "_webgpu": "pkg/plate_sculpt_bg.wasm",
    "_webgl2": "pkg/plate_sculpt_webgl2_bg.wasm",
    "_solver": "pkg/plate_sculpt_solver_bg.wasm",
    "_draco": "draco-decoder.wasm",
}

_cache: Dict[str, Any] = {}


def _web() -> Path:
    web = Path(str(resources.files("plate_sculpt"))) / "web"
    if not (web / "plate-sculpt.js").is_file():
        raise RuntimeError(
            "this plate_sculpt has no web/ folder (the widget's scripts and wasm): "
            "it was built without dist/; build the wheel with `cargo xtask dist`"
        )
    return web


def _files() -> Dict[str, str]:
    if "files" not in _cache:
        web = _web()
        _cache["files"] = {
            path.relative_to(web).as_posix(): path.read_text("utf-8")
            for path in sorted(web.rglob("*"))
            if path.is_file() and path.suffix != ".wasm"
        }
    return _cache["files"]


def _module(trait: str) -> bytes:
    if trait not in _cache:
        _cache[trait] = (_web() / _MODULES[trait]).read_bytes()
    return _cache[trait]


class _Points(traitlets.List):
    """A boundary: (k, 3) points as lists, from a numpy array or nested
    sequences. A bad shape is a ``ValueError`` in the cell that sets it,
    rather than a refusal in the view."""

    def validate(self, obj: Any, value: Any) -> Any:
        if len(value) == 0:
            return super().validate(obj, [])
        array = np.asarray(value, dtype=float)
        if array.ndim != 2 or array.shape[1] != 3:
            raise ValueError(f"boundary: expected (k, 3) points, got shape {array.shape}")
        if len(array) < 3:
            raise ValueError(f"boundary: a boundary needs at least 3 points, not {len(array)}")
        if not np.isfinite(array).all():
            raise ValueError("boundary: the points must be finite numbers")
        return super().validate(obj, array.tolist())


class Widget(anywidget.AnyWidget):
    """The sculpting view as a notebook widget, its settings synced with Python.

    Args:
        preset: one of the paper's figures (``presets()``), e.g. ``"fig5c"``.
        surface: a built-in surface (``"plane"``, ``"bunny"``, ...) where no
            preset is given.
        state: a link's state (the page's ``#...`` without ``#``) to open.
        boundary: the region's boundary, a (k, 3) array of points (the
            surface's units, each snapped to it), as ``deform`` takes it.
        E, nu, h: the material (Young's modulus, Poisson's ratio, thickness);
            None keeps the preset's.
        q: the force; None keeps the preset's.
        model: ``"paper"``, ``"size-aware"``, ``"exact"`` or ``"large"``.
        height: the view's height in CSS pixels.
        webgl2: draw with WebGL2 even where the browser has WebGPU.

    Every setting is a synced trait: setting ``w.q`` moves the view, moving
    the view's force slider changes ``w.q``; ``w.observe(f, "q")`` sees
    both. ``w.value`` holds the readouts (the element's ``value``:
    ``m``, ``D``, ``amplitude``, ``plate``, ...), ``w.boundary`` the
    boundary's points, ``w.state`` the scene as a link's state and
    ``w.error`` the last refusal. ``to_png`` asks the view for a
    snapshot.
    """

    _esm = Path(__file__).with_name("widget.js")

    preset = traitlets.Unicode("", help="The paper's figure shown ('' for none).").tag(sync=True)
    surface = traitlets.Unicode("", help="The built-in surface ('' for the preset's).").tag(sync=True)
    state = traitlets.Unicode("", help="The scene as a link's state.").tag(sync=True)
    boundary = _Points(
        help="The boundary's points, [x, y, z] each in the surface's (or mesh's) units; "
        "setting it closes that region ([] keeps the preset's)."
    ).tag(sync=True)
    E = traitlets.Float(None, allow_none=True, help="Young's modulus.").tag(sync=True)
    nu = traitlets.Float(None, allow_none=True, help="Poisson's ratio.").tag(sync=True)
    h = traitlets.Float(None, allow_none=True, help="The plate's thickness.").tag(sync=True)
    q = traitlets.Float(None, allow_none=True, help="The force.").tag(sync=True)
    model = traitlets.Unicode(None, allow_none=True, help="The plate model.").tag(sync=True)
    value = traitlets.Dict(help="The view's readouts (read only).").tag(sync=True)
    error = traitlets.Unicode("", help="The view's last refusal, or ''.").tag(sync=True)
    height = traitlets.Int(400, help="The view's height in CSS pixels.").tag(sync=True)
    webgl2 = traitlets.Bool(False, help="Draw with WebGL2 even where the browser has WebGPU.").tag(sync=True)
    png = traitlets.Bytes(b"", help="The last snapshot's PNG bytes (to_png).")

    _files = traitlets.Dict().tag(sync=True)
    # The modules as bytes (a DataView in the browser): no fetch at run time.
    _webgpu = traitlets.Bytes().tag(sync=True)
    _webgl2 = traitlets.Bytes().tag(sync=True)
    _solver = traitlets.Bytes().tag(sync=True)
    _draco = traitlets.Bytes().tag(sync=True)

    def __init__(self, **kwargs: Any) -> None:
        files = {"_files": _files(), **{t: _module(t) for t in _MODULES}}
        super().__init__(**files, **kwargs)
        self._snapshots: Dict[int, Optional[Union[str, Path]]] = {}
        self._ids = itertools.count(1)
        self._png_callbacks: Dict[int, Callable[[bytes], Any]] = {}
        self.on_msg(self._on_message)

    def to_png(
        self,
        path: Optional[Union[str, Path]] = None,
        callback: Optional[Callable[[bytes], Any]] = None,
    ) -> None:
        """Asks the view for a PNG snapshot (the element's ``toBlob()``).

        The answer comes back as a message once the kernel is idle, so it is
        not returned: it lands in ``w.png`` (observe it, or read it in a later
        cell), in ``path`` if given and through ``callback(png_bytes)``.
        """
        id = next(self._ids)
        self._snapshots[id] = path
        if callback is not None:
            self._png_callbacks[id] = callback
        self.send({"type": "png", "id": id})

    def _on_message(self, _widget: Any, content: Dict[str, Any], buffers: List[Any]) -> None:
        if content.get("type") != "png":
            return
        id = content.get("id")
        path = self._snapshots.pop(id, None)
        callback = self._png_callbacks.pop(id, None)
        if content.get("error") or not buffers:
            self.error = f"snapshot: {content.get('error', 'no image')}"
            return
        png = bytes(buffers[0])
        if path is not None:
            Path(path).write_bytes(png)
        self.png = png
        if callback is not None:
            callback(png)
