from pathlib import Path
from typing import Any, Callable, Dict, List, Literal, Optional, Sequence, Union

import anywidget

class Widget(anywidget.AnyWidget):
    """The sculpting view as a notebook widget, its settings synced with Python."""

    preset: str
    surface: str
    state: str
    boundary: List[List[float]]
    E: Optional[float]
    nu: Optional[float]
    h: Optional[float]
    q: Optional[float]
    model: Optional[Literal["paper", "size-aware", "exact", "large"]]
    value: Dict[str, Any]
    error: str
    height: int
    webgl2: bool
    png: bytes
    def __init__(
        self,
        *,
        preset: str = "",
        surface: str = "",
        state: str = "",
        boundary: Union[Sequence[Sequence[float]], Any] = (),
        E: Optional[float] = None,
        nu: Optional[float] = None,
        h: Optional[float] = None,
        q: Optional[float] = None,
        model: Optional[Literal["paper", "size-aware", "exact", "large"]] = None,
        height: int = 400,
        webgl2: bool = False,
        **kwargs: Any,
    ) -> None: ...
    def to_png(
        self,
        path: Optional[Union[str, Path]] = None,
        callback: Optional[Callable[[bytes], Any]] = None,
    ) -> None:
        """Asks the view for a PNG snapshot; it lands in ``png``, ``path`` and ``callback``."""
        ...
