# SPDX-License-Identifier: MIT
# meshdiff.compare: the numbers of `meshdiff compare`, bit for bit, on the shared meshes.
import csv
import json
import math
import subprocess

import numpy as np
import pytest

import meshdiff


def cli_compare(cli, tmp_path, base, other, *args):
    report, table = tmp_path / "r.json", tmp_path / "r.csv"
    subprocess.run([cli, "compare", str(base), str(other), "--report", str(report), "--csv",
                    str(table), "--quiet", *args], check=True,
                   env={"MESHDIFF_PLUGIN_PATH": "", "MESHDIFF_USER_PLUGIN_DIR": "",
                        "PATH": "/usr/bin:/bin"})
    with open(table, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    columns = {name: np.array([float(r[i]) for r in body]) for i, name in enumerate(header)}
    return json.loads(report.read_text()), columns


def without_timings(report):
    report = dict(report)
    report.pop("timings_s")
    return report


def assert_fields_equal(r, columns):
    assert set(r.fields) == set(columns) - {"vertex", "x", "y", "z"}
    for name, values in r.fields.items():
        # the CSV has 17 significant digits: float() gives back the very double
        np.testing.assert_array_equal(values, columns[name], err_msg=name, strict=True)


def test_paths_give_the_cli_numbers_bit_for_bit(cli, data, tmp_path):
    base, other = data / "bun_zipper.ply", data / "bun_zipper_res3.ply"
    report, columns = cli_compare(cli, tmp_path, base, other, "--seed", "3")
    r = meshdiff.compare(str(base), str(other), seed=3)
    assert_fields_equal(r, columns)
    assert without_timings(r.to_dict()) == without_timings(report)
    assert without_timings(json.loads(r.to_json())) == without_timings(report)
    assert r.stats["distance"]["max"] == np.max(r.fields["distance"])
    assert r.stats["distance"] == report["metrics"]["distance"]["field"]


def test_meshes_from_numpy_give_the_cli_numbers(cli, data, tmp_path):
    base, other = data / "bun_zipper_res2.ply", data / "bun_zipper_res4.ply"
    params = {"distance.mode": "montecarlo", "distance.samples": 5000}
    report, columns = cli_compare(cli, tmp_path, base, other, "--seed", "7",
                                  "--set", "distance.mode=montecarlo",
                                  "--set", "distance.samples=5000",
                                  "--metrics", "distance,hausdorff,mean_curvature")
    b, o = meshdiff.load(base), meshdiff.load(other)
    # rebuilt from plain arrays in other layouts: float32 would change the numbers, so the
    # positions stay float64 but in Fortran order, the indices int32
    b2 = meshdiff.Mesh(np.asfortranarray(np.array(b.V)), np.array(b.F, dtype=np.int32))
    o2 = meshdiff.Mesh(np.array(o.V), np.array(o.F, dtype=np.int64))
    r = meshdiff.compare(b2, o2, metrics=["distance", "hausdorff", "mean_curvature"],
                         params=params, seed=7)
    assert_fields_equal(r, columns)
    assert r.metrics == report["metrics"]
    assert r.settings == report["settings"]
    # loaded Meshes keep their paths: the whole report but its timings is the CLI's
    r2 = meshdiff.compare(b, o, metrics="distance,hausdorff,mean_curvature", params=params,
                          seed=7)
    assert without_timings(r2.to_dict()) == without_timings(report)


def test_both_directions_and_the_hausdorff_intervals(cli, data, tmp_path):
    base, other = data / "bun_zipper_res2.ply", data / "bun_zipper_res3.ply"
    report, _ = cli_compare(cli, tmp_path, base, other, "--both-directions", "--metrics",
                            "distance,hausdorff")
    r = meshdiff.compare(base, other, metrics=["distance", "hausdorff"], both_directions=True)
    assert r.reverse == report["metrics"]["reverse"]
    assert "reverse" not in r.metrics
    h = r.hausdorff
    for key in ("base_to_other", "other_to_base", "symmetric"):
        lo, hi = h[key]
        assert lo <= hi
        assert (lo, hi) == (report["metrics"]["hausdorff"][key]["lower"],
                            report["metrics"]["hausdorff"][key]["upper"])
    # the one-sided maximum of the exact distance over BASE's vertices is a lower bound
    assert r.stats["distance"]["max"] <= h["base_to_other"][1]
    assert h["symmetric"][0] == max(h["base_to_other"][0], h["other_to_base"][0])


def test_a_mesh_against_itself_is_zero(sphere):
    r = meshdiff.compare(sphere, sphere, metrics=["distance", "hausdorff"])
    assert np.all(r.fields["distance"] == 0)
    assert r.stats["distance"]["max"] == 0
    lo, hi = r.hausdorff["symmetric"]
    assert lo == 0 and hi <= 1e-4 * math.sqrt(12) + 1e-12  # tolerance x diagonal


def test_distance_to_a_sphere_is_analytic(sphere):
    # BASE: a sphere of radius 1.1 scaled from the icosphere; OTHER the unit icosphere. Every
    # BASE vertex lies at 1.1 from the centre, the OTHER surface within the chord error of 1.
    V = np.array(sphere.V) * 1.1
    big = meshdiff.Mesh(V, sphere.F)
    r = meshdiff.compare(big, sphere, metrics=["distance"])
    d = r.fields["distance"]
    assert np.all(d >= 0.1 - 1e-12)
    assert np.all(d <= 0.1 + 0.02)  # the icosphere at subdivision 4 lies within 0.02 of r=1


def test_report_fields_are_views_of_the_report(sphere, coarse_sphere):
    r = meshdiff.compare(sphere, coarse_sphere, metrics=["distance"])
    a, b = r.fields["distance"], r.fields["distance"]
    assert a.__array_interface__["data"][0] == b.__array_interface__["data"][0]
    assert not a.flags.writeable
    assert a.shape == (sphere.n_vertices,)
    assert r.base.n_vertices == sphere.n_vertices
    np.testing.assert_array_equal(r.base.V, sphere.V)
    hist = r.stats["distance"]["histogram"]
    assert sum(hist["counts"]) == sphere.n_vertices


def test_bad_calls_raise_usage_errors(sphere):
    with pytest.raises(meshdiff.UsageError, match="no metric 'nope'"):
        meshdiff.compare(sphere, sphere, metrics=["nope"])
    with pytest.raises(meshdiff.UsageError, match="distance.nope"):
        meshdiff.compare(sphere, sphere, params={"distance.nope": 1})
    with pytest.raises(meshdiff.UsageError, match="threads"):
        meshdiff.compare(sphere, sphere, threads=-1)
    with pytest.raises(meshdiff.InputError, match="expected a meshdiff.Mesh or a path"):
        meshdiff.compare(sphere, 3)
    empty = meshdiff.Mesh(np.zeros((3, 3)), np.zeros((0, 3), dtype=np.int64))
    with pytest.raises(meshdiff.InputError, match="empty|no faces|triangles"):
        meshdiff.compare(empty, sphere)


def test_the_same_numbers_at_any_thread_count(sphere, coarse_sphere):
    one = meshdiff.compare(sphere, coarse_sphere, threads=1, seed=5)
    two = meshdiff.compare(sphere, coarse_sphere, threads=2, seed=5)
    for name in one.fields:
        np.testing.assert_array_equal(one.fields[name], two.fields[name], err_msg=name)
    assert one.metrics == two.metrics


def test_keep_fields_false_keeps_the_statistics_only(sphere, coarse_sphere):
    kept = meshdiff.compare(sphere, coarse_sphere, metrics=["distance"], seed=2)
    freed = meshdiff.compare(sphere, coarse_sphere, metrics=["distance"], seed=2,
                             keep_fields=False)
    assert freed.fields == {} and freed.stats == {}
    assert freed.metrics == kept.metrics
