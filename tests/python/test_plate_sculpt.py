"""The Python package against the plate's numbers and the command line.

Run by `cargo xtask test` (its stage installs the wheel, numpy and pytest
into a virtual environment); PLATE_SCULPT_CLI, when set, names the command
line's binary, whose `--stats -` JSON the package's stats must equal.
"""

import ast
import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

import plate_sculpt

TRIANGLE = [[-2, -1.5, 0], [2, -1.5, 0], [0, 2, 0]]
# The paper's base case: E 10000, nu 0.3, h 0.1, q 100.
D = 10000 * 0.1**3 / (12 * (1 - 0.3**2))
M = 100 / (64 * D)


def test_the_base_case_numbers():
    assert D == pytest.approx(0.915751, abs=5e-7)
    assert M == pytest.approx(1.70625, abs=5e-6)
    r = plate_sculpt.deform(surface="plane", boundary=TRIANGLE)
    assert r.stats["D"] == pytest.approx(D, rel=1e-12)
    assert r.stats["m"][2] == pytest.approx(1.70625, rel=1e-12)
    assert r.stats["m"][:2] == [0.0, 0.0]
    assert (r.stats["E"], r.stats["nu"], r.stats["h"]) == (10000.0, 0.3, 0.1)
    assert r.stats["model"] == "paper"


def test_the_centre_moves_by_m_and_the_rest_by_less():
    r = plate_sculpt.deform(surface="plane", boundary=TRIANGLE)
    centre = r.stats["centre"]
    assert r.stats["region_vertices"] > 100
    # The displacement at O itself, from the disk map (--query).
    at = plate_sculpt.deform(surface="plane", boundary=TRIANGLE, query=[centre])
    (answer,) = at.stats["query"]
    assert answer["rho"] == pytest.approx(0.0, abs=1e-6)
    assert answer["displacement"] == pytest.approx([0.0, 0.0, M], rel=1e-9)
    # Every vertex moves along z by m (rho^2 - 1)^2 <= m, inside the region only.
    dz = r.displacement[:, 2]
    assert dz.max() <= M * (1 + 1e-6)
    assert dz.max() == pytest.approx(r.stats["max_displacement"], rel=1e-6)
    assert dz.max() > 0.9 * M
    outside = np.setdiff1d(np.arange(len(dz)), r.region)
    assert np.all(dz[outside] == 0.0)
    assert len(r.region) == r.stats["region_vertices"]
    # Undeformed, the plane z = 0.
    np.testing.assert_allclose((r.vertices - r.displacement)[:, 2], 0.0, atol=1e-12)
    np.testing.assert_allclose(r.displacement[:, :2], 0.0, atol=1e-12)


def test_the_settings_keywords_act():
    r = plate_sculpt.deform(surface="plane", boundary=TRIANGLE, E=20000, q=50)
    assert r.stats["D"] == pytest.approx(2 * D, rel=1e-12)
    assert r.stats["m"][2] == pytest.approx(50 / (64 * 2 * D), rel=1e-12)
    r = plate_sculpt.deform(surface="plane", boundary=TRIANGLE, nu=0.6, h=0.15, model="size-aware")
    assert r.stats["model"] == "size-aware"
    assert r.stats["D"] == pytest.approx(10000 * 0.15**3 / (12 * (1 - 0.36)), rel=1e-12)
    r = plate_sculpt.deform(surface="plane", boundary=TRIANGLE, force=[0, 0, -50])
    assert r.stats["force"] == [0.0, 0.0, -50.0]
    assert r.stats["m"][2] == pytest.approx(-M / 2, rel=1e-12)


def test_the_keywords_are_the_tables():
    names = [s["name"] for s in plate_sculpt.settings()]
    assert names[:3] == ["E", "nu", "h"]
    assert {"model", "map", "mirror", "refine", "edge", "inplane"} <= set(names)
    for s in plate_sculpt.settings():
        assert s["name"] in plate_sculpt.deform.__doc__
    # The type hints list the same keywords.
    stub = pathlib.Path(plate_sculpt.__file__).with_name("__init__.pyi").read_text()
    tree = ast.parse(stub)
    (deform,) = [n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == "deform"]
    hinted = [a.arg for a in deform.args.kwonlyargs]
    assert hinted[-len(names):] == names
    with pytest.raises(TypeError, match="unexpected keyword argument 'colour'"):
        plate_sculpt.deform(surface="plane", boundary=TRIANGLE, colour="red")


def test_the_exact_plate_on_a_disk():
    a = 2.0
    disk = [[a * math.cos(t), a * math.sin(t), 0.0] for t in np.linspace(0, 2 * math.pi, 96, endpoint=False)]
    plate = plate_sculpt.solve_exact(surface="plane", boundary=disk, solve_vertices=8000)
    expected = 100 * a**4 / (64 * D)  # 27.3
    assert expected == pytest.approx(27.3, rel=1e-9)
    centre = np.argmin(np.linalg.norm(plate.vertices[:, :2], axis=1))
    assert plate.w[centre] == pytest.approx(expected, rel=0.01)
    assert plate.w.max() == pytest.approx(expected, rel=0.01)
    assert plate.w.min() >= -1e-9
    assert plate.triangles.shape[1] == 3 and plate.triangles.max() < len(plate.vertices)
    assert len(plate.vertices) == pytest.approx(8000, rel=0.25)
    np.testing.assert_allclose(plate.vertices[:, 2], 0.0, atol=1e-12)
    r = plate_sculpt.deform(surface="plane", boundary=disk, compare=True, solve_vertices=8000)
    assert r.stats["exact"]["max"] == pytest.approx(plate.w.max(), rel=1e-3)
    # The paper's formula ignores the size: sixteen times too small here.
    assert r.stats["exact"]["ratio"] == pytest.approx(1 / 16, rel=0.02)


def test_a_painted_load_is_the_command_lines():
    # One dab of radius 1 and amount 1 at the centre of the clamped unit
    # disk: w(0) = m (1 + 23/36) (docs/method.md, "The painted load").
    disk = [[math.cos(t), math.sin(t), 0.0] for t in np.linspace(0, 2 * math.pi, 128, endpoint=False)]
    dab = {"at": np.zeros(3), "radius": 1.0, "amount": 1.0}
    kwargs = dict(surface="plane", boundary=disk, model="exact", solve_vertices=8000)
    uniform = plate_sculpt.deform(**kwargs)
    painted = plate_sculpt.deform(load=[dab], **kwargs)
    rise = painted.stats["max_displacement"] / uniform.stats["max_displacement"]
    assert rise == pytest.approx(1 + 23 / 36, rel=2e-3)
    assert painted.stats["load"]["total"] == pytest.approx(100 * (math.pi + math.pi / 3), rel=3e-3)
    assert painted.stats["load"]["dabs"] == 1
    assert uniform.stats["load"]["dabs"] == 0
    with pytest.raises(ValueError, match="load: load dab 0 has a radius of zero or less"):
        plate_sculpt.deform(load={"dabs": [dict(dab, radius=0.0)]}, **kwargs)
    with pytest.raises(ValueError, match="take a uniform load"):
        plate_sculpt.deform(load=[dab], surface="plane", boundary=disk)


def grid(n=24, size=4.0):
    xs = np.linspace(-size / 2, size / 2, n + 1)
    vertices = np.array([[x, y, 0.0] for y in xs for x in xs])
    faces = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            faces += [[a, a + 1, a + n + 2], [a, a + n + 2, a + n + 1]]
    return vertices, np.array(faces)


def test_a_mesh_round_trip(tmp_path):
    vertices, faces = grid()
    r = plate_sculpt.deform(vertices=vertices, faces=faces, boundary=[[-1, -1, 0], [1, -1, 0], [0, 1, 0]])
    # Refined first (a small region on a coarse mesh): the mesh's own vertices keep their indices.
    assert len(r.vertices) >= len(vertices)
    np.testing.assert_allclose(r.vertices[: len(vertices)] - r.displacement[: len(vertices)], vertices, atol=1e-6)
    assert r.stats["surface"] == "imported"
    assert r.stats["vertices"] == len(r.vertices)
    assert r.stats["region_vertices"] == len(r.region) > 0
    same = plate_sculpt.deform(vertices=vertices, faces=faces, refine="off", boundary=[[-1, -1, 0], [1, -1, 0], [0, 1, 0]])
    assert same.vertices.shape == vertices.shape and same.faces.shape == faces.shape
    np.testing.assert_array_equal(same.faces, faces)
    # The same mesh as a file.
    path = tmp_path / "grid.obj"
    path.write_text(
        "".join(f"v {x} {y} {z}\n" for x, y, z in vertices)
        + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in faces)
    )
    from_file = plate_sculpt.deform(input=path, refine="off", boundary=[[-1, -1, 0], [1, -1, 0], [0, 1, 0]])
    assert from_file.stats["input"] == str(path)
    assert from_file.vertices.shape == vertices.shape
    assert from_file.stats["m"] == pytest.approx(same.stats["m"], rel=1e-9)
    assert from_file.stats["region_vertices"] == same.stats["region_vertices"]


def test_presets_are_the_figures():
    ids = [i for i, _ in plate_sculpt.presets()]
    assert ids[0] == "fig3" and "fig5c" in ids and "fig6f" in ids
    r = plate_sculpt.deform(preset="fig5c")
    assert r.stats["preset"] == "fig5c"
    assert r.stats["D"] == pytest.approx(2.747253, abs=5e-7)
    assert r.stats["m"][2] == pytest.approx(1.1375, rel=1e-9)
    assert plate_sculpt.deform(preset="fig5c", q=-120).stats["m"][2] == pytest.approx(-0.6825, rel=1e-9)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(surface="plane", boundary=TRIANGLE[:2]), "at least 3 distinct points"),
        (dict(surface="plane", boundary=TRIANGLE, nu=1.0), "Poisson's ratio μ = 1"),
        (dict(surface="plane", boundary=TRIANGLE, nu=1.5), "Poisson's ratio μ = 1.5"),
        (dict(surface="plane", boundary=TRIANGLE, nu=float("nan")), "not a finite number"),
        (dict(surface="plane", boundary=[[0, float("nan"), 0]] + TRIANGLE[1:]), '--boundary: point 1: "NaN" is not a finite number'),
        (dict(surface="teapot", boundary=TRIANGLE), 'unknown surface "teapot"; choose one of plane, dome, wave, sphere, torus, bust'),
        (dict(preset="fig99"), "unknown"),
        (dict(surface="plane", boundary=TRIANGLE, model="real"), "--model: unknown model"),
        (dict(surface="plane", boundary=[[0, 0], [1, 1]]), "boundary: needs k×3 numbers"),
    ],
)
def test_bad_input_is_a_value_error_with_the_clis_message(kwargs, message):
    with pytest.raises(ValueError) as refused:
        plate_sculpt.deform(**kwargs)
    text = str(refused.value)
    assert message in text
    assert "\n" not in text
    cli = os.environ.get("PLATE_SCULPT_CLI")
    if cli and "boundary" in kwargs and len(kwargs["boundary"][0]) == 3 and "NaN" not in message:
        args = [cli, "deform", "--stats", "-"]
        for key, value in kwargs.items():
            if key == "boundary":
                value = ";".join(",".join(str(c) for c in p) for p in value)
            args.append(f"--{key}={value}")
        run = subprocess.run(args, capture_output=True, text=True)
        assert run.returncode != 0
        assert run.stderr.strip() == f"plate-sculpt: {text}"


def test_the_stats_are_the_command_lines():
    cli = os.environ.get("PLATE_SCULPT_CLI")
    if not cli:
        pytest.skip("PLATE_SCULPT_CLI names no command line binary")
    cases = [
        (dict(surface="plane", boundary=TRIANGLE), []),
        (dict(preset="fig5c", q=-120), ["--preset", "fig5c", "--force=0,0,-120"]),
        (dict(surface="dome", boundary=[[-1, -1, 0], [1, -1, 0], [0, 1, 0]], model="exact", nu=0.25),
         ["--surface", "dome", "--boundary=-1,-1,0;1,-1,0;0,1,0", "--model", "exact", "--nu", "0.25"]),
    ]
    for kwargs, args in cases:
        if not args:
            args = ["--surface", "plane", "--boundary=" + ";".join(",".join(str(c) for c in p) for p in TRIANGLE)]
        python = plate_sculpt.deform(**kwargs).stats
        run = subprocess.run([cli, "deform", *args, "--stats", "-"], capture_output=True, text=True, check=True)
        expected = json.loads(run.stdout)
        for timing in ("exact", "large"):
            for stats in (python, expected):
                if stats.get(timing):
                    stats[timing].pop("seconds")
        assert python == expected


def test_the_example_notebook_runs():
    # docs/examples/plate.ipynb's cells, in order, without matplotlib's window;
    # the widget's cells (tagged "widget") run in tests/widget, where
    # anywidget and the wheel's web/ are.
    notebook = pathlib.Path(__file__).parents[2] / "docs/examples/plate.ipynb"
    cells = json.loads(notebook.read_text())["cells"]
    scope = {}
    os.environ.setdefault("MPLBACKEND", "Agg")
    for cell in cells:
        if cell["cell_type"] == "code" and "widget" not in cell["metadata"].get("tags", []):
            exec(compile("".join(cell["source"]), str(notebook), "exec"), scope)
    assert scope["s"]["m"][2] == pytest.approx(1.1375, rel=1e-9)
    assert 0 < scope["s"]["exact"]["ratio"]
    assert len(scope["plate"].w) == scope["s"]["exact"]["vertices"]


def test_the_solve_releases_the_gil():
    import threading
    import time

    a = 2.0
    disk = [[a * math.cos(t), a * math.sin(t), 0.0] for t in np.linspace(0, 2 * math.pi, 64, endpoint=False)]
    done = threading.Event()

    def solve():
        plate_sculpt.solve_exact(surface="plane", boundary=disk, solve_vertices=5000)
        done.set()

    started = time.perf_counter()
    worker = threading.Thread(target=solve)
    worker.start()
    # This thread runs on while the other solves: with the GIL held it
    # would stand still for the whole solve.
    ticks, last, longest = 0, time.perf_counter(), 0.0
    while not done.is_set():
        now = time.perf_counter()
        longest = max(longest, now - last)
        last = now
        ticks += 1
        time.sleep(0.001)
    worker.join()
    took = time.perf_counter() - started
    assert took > 0.2, f"the solve took {took:.3f} s: too short to tell"
    assert longest < 0.5 * took, f"this thread stood still {longest:.3f} s of {took:.3f} s"
