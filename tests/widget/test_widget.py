"""plate_sculpt.Widget on the kernel's side (the view's side is
tests/browser/jupyter.mjs, in JupyterLab): the wheel ships the modules and
scripts, the traits are synced and take Python's values, a snapshot's
answer lands where to_png says."""

import json
import os
import pathlib

import plate_sculpt
import pytest
from plate_sculpt import Widget

WASM_MAGIC = b"\0asm"


def test_the_wheel_ships_the_three_modules_and_the_scripts():
    w = Widget(preset="fig5c")
    for trait in ("_webgpu", "_webgl2", "_solver"):
        module = getattr(w, trait)
        assert module[:4] == WASM_MAGIC, trait
        assert len(module) > 100_000, trait
    files = w._files
    assert "customElements.define" in files["plate-sculpt.js"]
    # The meshopt decoder the view imports for a compressed glTF file.
    assert "meshopt.js" in files and "meshopt-decoder.js" in files
    for glue in ("pkg/plate_sculpt.js", "pkg/plate_sculpt_webgl2.js", "pkg/plate_sculpt_solver.js"):
        # The reference widget.js rewrites to a Blob URL.
        assert glue.split("/")[1].replace(".js", "_bg.wasm") in files[glue], glue


def test_the_settings_are_synced_traits_and_none_keeps_the_presets():
    w = Widget(preset="fig5c", q=-120)
    synced = set(w.keys)
    for name in ("preset", "surface", "state", "E", "nu", "h", "q", "model", "value", "error"):
        assert name in synced, name
    assert w.q == -120
    assert w.E is None and w.model is None
    seen = []
    w.observe(lambda change: seen.append(change["new"]), "q")
    w.q = 37
    assert seen == [37]


def test_the_widget_is_plate_sculpts_and_its_esm_the_view():
    assert plate_sculpt.Widget is Widget
    esm = str(Widget._esm)
    assert "export default" in esm and "render" in esm


def test_a_snapshots_answer_lands_in_png_the_path_and_the_callback(tmp_path):
    w = Widget(preset="fig3")
    sent = []
    w.send = lambda content, buffers=None: sent.append(content)
    got = []
    target = tmp_path / "shot.png"
    w.to_png(target, callback=got.append)
    assert sent == [{"type": "png", "id": 1}]
    png = b"\x89PNG\r\n\x1a\n" + b"x" * 20
    w._on_message(w, {"type": "png", "id": 1}, [memoryview(png)])
    assert w.png == png and target.read_bytes() == png and got == [png]


def test_a_failed_snapshot_says_why():
    w = Widget(preset="fig3")
    w.send = lambda content, buffers=None: None
    w.to_png()
    w._on_message(w, {"type": "png", "id": 1, "error": "no GPU"}, [])
    assert "no GPU" in w.error and w.png == b""


def test_the_boundary_takes_an_array_and_refuses_a_bad_one_with_its_reason():
    import numpy as np

    triangle = np.array([[-2.0, -1.5, 0.0], [2.0, -1.5, 0.0], [0.0, 2.0, 0.0]])
    w = Widget(surface="plane", boundary=triangle)
    assert w.boundary == triangle.tolist()
    assert "boundary" in w.keys
    for bad, says in (
        (triangle[:2], "at least 3 points"),
        (triangle[:, :2], r"\(k, 3\) points"),
        ([[0, 0, float("nan")]] * 3, "finite"),
    ):
        with pytest.raises(ValueError, match=says):
            w.boundary = bad
        assert w.boundary == triangle.tolist()
    w.boundary = []
    assert w.boundary == []


def test_an_unknown_trait_value_is_refused_in_python():
    with pytest.raises(Exception):
        Widget(q="a lot")


def test_the_example_notebook_runs_with_its_widget_cells(tmp_path, monkeypatch):
    # All of docs/examples/plate.ipynb, its widget cells too (no front end:
    # the snapshot's request goes nowhere, so no file is written).
    notebook = pathlib.Path(__file__).parents[2] / "docs/examples/plate.ipynb"
    cells = json.loads(notebook.read_text())["cells"]
    assert any("widget" in c["metadata"].get("tags", []) for c in cells)
    monkeypatch.chdir(tmp_path)
    os.environ.setdefault("MPLBACKEND", "Agg")
    scope = {}
    for cell in cells:
        if cell["cell_type"] == "code":
            exec(compile("".join(cell["source"]), str(notebook), "exec"), scope)
    w = scope["w"]
    assert isinstance(w, Widget) and w.preset == "fig5c" and w.q == -120
