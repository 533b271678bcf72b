# SPDX-License-Identifier: MIT
# Calling conventions: the GIL is released, Ctrl-C cancels, progress reaches a callable,
# simplify/render/study/plugins work as documented, help() lists every parameter.
import ast
import inspect
import os
import pathlib
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import meshdiff


@pytest.fixture(scope="module")
def fine():
    return meshdiff.load("gen:icosphere?subdivisions=7")  # 327,680 faces


def test_a_second_thread_runs_while_a_compare_runs(fine, sphere):
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=tick)
    t.start()
    time.sleep(0.01)
    start = time.perf_counter()
    meshdiff.compare(fine, sphere, metrics=["msdm2"])  # about a second of pure C++
    end = time.perf_counter()
    stop.set()
    t.join()
    during = [x for x in ticks if start < x < end]
    # with the GIL held the thread could not tick at all inside the call
    assert (end - start) > 0.05
    assert len(during) >= 10, f"{len(during)} ticks in {end - start:.2f} s"


def test_keyboard_interrupt_cancels_a_long_compare(fine, sphere):
    timer = threading.Timer(0.2, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        meshdiff.compare(fine, sphere, metrics=["msdm2"])  # about a second uninterrupted
    timer.join()
    assert time.perf_counter() - start > 0.2
    # the engine is usable again afterwards
    r = meshdiff.compare(sphere, sphere, metrics=["distance"])
    assert r.stats["distance"]["max"] == 0


def test_an_interrupted_study_leaves_no_results(tmp_path):
    spec = {"name": "interrupted", "datasets": [{"name": "s", "mesh": "gen:icosphere?subdivisions=7"}],
            "methods": [{"id": "quadric"}], "levels": [{"ratio": 0.5}],
            "metrics": ["msdm2"], "images": {"enabled": False}}
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        meshdiff.study(spec, tmp_path / "out")  # a simplification and msdm2: seconds
    timer.join()
    out = tmp_path / "out"
    assert not (out / "results.csv").exists() and not (out / "tables.md").exists()
    leftovers = [p for p in out.rglob("*") if p.is_file() and ".tmp" in p.name]
    assert leftovers == []


def test_progress_reaches_the_callable_and_false_cancels(fine, sphere):
    seen = []

    def progress(fraction, message):
        seen.append((fraction, message))

    meshdiff.compare(fine, sphere, metrics=["msdm2"], progress=progress)
    assert seen and all(0 <= f <= 1 and isinstance(m, str) for f, m in seen)
    with pytest.raises(meshdiff.Cancelled):
        meshdiff.compare(fine, sphere, metrics=["msdm2"], progress=lambda f, m: False)

    def boom(f, m):
        raise ZeroDivisionError("from the callable")

    with pytest.raises(ZeroDivisionError):
        meshdiff.compare(fine, sphere, metrics=["msdm2"], progress=boom)


def test_simplify_meets_its_target_and_reports(sphere):
    out, info = meshdiff.simplify(sphere, "quadric", faces=1000)
    assert abs(out.n_faces - 1000) <= 50
    assert info["reported_error"] >= 0 and info["time_s"] >= 0
    assert info["input"]["faces"] == sphere.n_faces
    assert info["output"]["faces"] == out.n_faces
    assert isinstance(info["warnings"], list)
    assert len(info["vertex_origin"]) in (0, out.n_vertices)
    half, _ = meshdiff.simplify(sphere, "quadric", ratio=0.5)
    assert abs(half.n_faces - sphere.n_faces // 2) <= 0.05 * sphere.n_faces
    bounded, info = meshdiff.simplify(sphere, "envelope", max_error="1%diag")
    r = meshdiff.compare(sphere, bounded, metrics=["hausdorff"])
    diag = np.linalg.norm(np.ptp(np.array(sphere.V), axis=0))
    assert r.hausdorff["base_to_other"][0] <= 0.01 * diag * (1 + 1e-9)
    with pytest.raises(meshdiff.UsageError, match="exactly one"):
        meshdiff.simplify(sphere, "quadric", faces=10, ratio=0.5)
    with pytest.raises(meshdiff.UsageError, match="no simplifier 'nope'"):
        meshdiff.simplify(sphere, "nope", ratio=0.5)


def test_render_gives_an_rgba_picture(tmp_path, sphere, coarse_sphere):
    try:
        img = meshdiff.render(sphere, size=(64, 48))
    except meshdiff.ComputationError as e:
        pytest.skip(f"no headless OpenGL here: {e}")
    assert img.shape == (48, 64, 4) and img.dtype == np.uint8
    assert (img[..., :3] < 250).any()  # the sphere is drawn over the white background
    r = meshdiff.compare(sphere, coarse_sphere, metrics=["distance"])
    coloured = meshdiff.render(r, field="distance", size=(160, 120), view=(10, 10))
    assert coloured.shape == (120, 160, 4)
    # a rainbow map puts saturated colours where grey shading had none
    sat = coloured[..., :3].max(axis=2).astype(int) - coloured[..., :3].min(axis=2)
    assert sat.max() > 100
    png = tmp_path / "d.png"
    meshdiff.write_png(png, coloured)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(meshdiff.InputError, match="no vertex field 'nope'"):
        meshdiff.render(sphere, field="nope")
    with pytest.raises(meshdiff.InputError, match=r"field: expected shape \(162,\)"):
        meshdiff.render(coarse_sphere, field=np.zeros(3))


def test_study_returns_the_results_table(tmp_path):
    spec = {"name": "small", "seed": 2,
            "datasets": [{"name": "sphere", "mesh": "gen:icosphere?subdivisions=3"}],
            "methods": [{"id": "quadric"}, {"id": "meshoptimizer"}],
            "levels": [{"faces": 320}], "metrics": ["distance", "hausdorff"],
            "images": {"enabled": False}}
    rows = meshdiff.study(spec, tmp_path / "out")
    assert [r["method"] for r in rows] == ["quadric", "meshoptimizer"]
    text = (tmp_path / "out" / "results.csv").read_text().splitlines()
    assert len(text) == 1 + len(rows)
    for row in rows:
        assert isinstance(row["faces"], int) and abs(row["faces"] - 320) <= 16
        lo, hi = row["hausdorff.base_to_other.lower"], row["hausdorff.base_to_other.upper"]
        assert 0 < lo <= hi
    again = meshdiff.study(spec, tmp_path / "out")  # from the cache: the same numbers
    for a, b in zip(rows, again):
        assert a["distance.field.max"] == b["distance.field.max"]
    with pytest.raises(meshdiff.InputError, match=r"<dict>: \$.methods\[0\]"):
        meshdiff.study({**spec, "methods": [{"id": "nope"}]}, tmp_path / "bad")


def test_plugins_list_every_component_with_its_params():
    plugins = meshdiff.plugins()
    ids = {p["id"] for p in plugins}
    assert {"metric.distance", "metric.hausdorff", "simplifier.quadric", "reader.ply"} <= ids
    distance = next(p for p in plugins if p["id"] == "metric.distance")
    mode = next(s for s in distance["params"] if s["key"] == "mode")
    assert mode["default"] == "exact" and "montecarlo" in mode["choices"]
    assert all(pathlib.Path(p["file"]).is_file() for p in plugins)


def test_load_plugins_names_a_broken_library(tmp_path):
    (tmp_path / "metric.broken.so").write_bytes(b"not an ELF file")
    with pytest.raises(meshdiff.PluginLoadError, match="metric.broken.so"):
        meshdiff.load_plugins(tmp_path)
    with pytest.raises(meshdiff.InputError, match="no such folder"):
        meshdiff.load_plugins(tmp_path / "missing")


def test_help_lists_every_metric_parameter():
    doc = meshdiff.compare.__doc__
    for p in meshdiff.plugins("metric"):
        for s in p["params"]:
            assert f"{p['name']}.{s['key']} = " in doc
    assert "quadric." in meshdiff.simplify.__doc__
    assert "gen.radius = " in meshdiff.load.__doc__


def test_the_stub_file_declares_the_public_api():
    stub = pathlib.Path(meshdiff.__file__).with_suffix(".pyi")
    tree = ast.parse(stub.read_text())
    names = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    assert set(meshdiff.__all__) <= names
    for name in ("compare", "simplify", "render", "study", "load"):
        real = set(inspect.signature(getattr(meshdiff, name)).parameters)
        fn = next(n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == name)
        declared = {a.arg for a in fn.args.args + fn.args.kwonlyargs}
        assert real == declared, name


def test_debians_python_imports_it_without_pythonpath():
    # scripts/setup points /usr/bin/python3 at this build (a .pth file in its site folder)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    out = subprocess.run(["/usr/bin/python3", "-c",
                          "import meshdiff; print(meshdiff.__file__); "
                          "print(len(meshdiff.plugins()))"],
                         env=env, capture_output=True, text=True, cwd="/")
    assert out.returncode == 0, out.stderr
    # this very build, not another install
    assert out.stdout.split()[0] == meshdiff.__file__
    assert int(out.stdout.split()[1]) == len(meshdiff.plugins())


def test_the_example_script_runs_on_the_built_in_data(tmp_path):
    script = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python" / \
        "compare_series.py"
    out = subprocess.run([sys.executable, str(script), "gen:torus", "--methods",
                          "quadric,meshoptimizer", "--out", str(tmp_path)],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "quadric" in out.stdout and "meshoptimizer" in out.stdout
    lines = (tmp_path / "series.csv").read_text().splitlines()
    assert len(lines) == 1 + 2 * 3


def test_the_readme_example_runs(data, tmp_path, monkeypatch):
    readme = (pathlib.Path(__file__).resolve().parents[2] / "README.md").read_text()
    section = readme[readme.index("## Python: `import meshdiff`"):]
    code = section[section.index("```python\n") + 10:section.index("```\n", 10)]
    monkeypatch.chdir(tmp_path)
    exec(compile(code.replace("../shared/data", str(data)), "README.md", "exec"), {})
    assert (tmp_path / "r.json").stat().st_size > 0
    assert (tmp_path / "distance.png").read_bytes()[:4] == b"\x89PNG"
