# SPDX-License-Identifier: MIT
# meshdiff.Mesh: any array layout in with one copy, read-only views out, row-level errors.
import math

import numpy as np
import pytest

import meshdiff


def tetrahedron(dtype=np.float64, idtype=np.int64):
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=dtype)
    F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], dtype=idtype)
    return V, F


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
@pytest.mark.parametrize("idtype", [np.int32, np.int64, np.uint32])
@pytest.mark.parametrize("order", ["C", "F"])
def test_every_layout_gives_the_same_mesh(dtype, idtype, order):
    V, F = tetrahedron(dtype, idtype)
    m = meshdiff.Mesh(np.asarray(V, order=order), np.asarray(F, order=order))
    assert m.n_vertices == 4 and m.n_faces == 4
    np.testing.assert_array_equal(m.V, V.astype(np.float64))
    np.testing.assert_array_equal(m.F, F)
    assert m.V.dtype == np.float64 and m.V.shape == (4, 3)


def test_strided_views_lists_and_the_array_interface_are_read():
    V, F = tetrahedron()
    wide = np.zeros((4, 6))
    wide[:, ::2] = V  # every other column: strides the buffer protocol must follow
    m = meshdiff.Mesh(wide[:, ::2], F[::1])
    np.testing.assert_array_equal(m.V, V)

    class Interface:  # not an ndarray: only __array_interface__
        def __init__(self, a):
            self.__array_interface__ = a.__array_interface__
            self.keep = a

    m2 = meshdiff.Mesh(Interface(V), Interface(F))
    np.testing.assert_array_equal(m2.F, F)
    m3 = meshdiff.Mesh(V.tolist(), F.tolist())
    np.testing.assert_array_equal(m3.V, V)


def test_views_are_read_only_and_not_copies():
    m = meshdiff.Mesh(*tetrahedron())
    a, b = m.V, m.V
    assert a.__array_interface__["data"][0] == b.__array_interface__["data"][0]
    assert not a.flags.writeable and not m.F.flags.writeable
    with pytest.raises(ValueError):
        a[0, 0] = 5
    del m  # the view keeps the mesh alive
    assert a[1, 0] == 1.0


def test_the_input_is_copied_once_not_referenced():
    V, F = tetrahedron()
    m = meshdiff.Mesh(V, F)
    V[0, 0] = 42  # the mesh owns its copy
    assert m.V[0, 0] == 0
    assert not np.shares_memory(m.V, V)


@pytest.mark.parametrize("V, F, message", [
    (np.zeros((4, 2)), [[0, 1, 2]], r"V: expected shape \(n, 3\), got \(4, 2\)"),
    (np.zeros(12), [[0, 1, 2]], r"V: expected shape \(n, 3\), got \(12,\)"),
    (np.zeros((4, 3)), [[0, 1]], r"F: expected shape \(n, 3\), got \(1, 2\)"),
    (np.zeros((4, 3)), [[0, 1, 4]], r"F: row 0 uses vertex 4, but V has 4 rows"),
    (np.zeros((4, 3)), [[0, 1, 2], [0, -1, 2]], r"F: row 1 uses vertex -1"),
    (np.zeros((4, 3)), np.zeros((1, 3)), r"F: dtype float64 is not supported"),
    (np.array([["a", "b", "c"]]), [[0, 0, 0]], r"V: dtype <U1 is not supported"),
    ("abc", [[0, 1, 2]], r"V: expected shape"),
])
def test_bad_arrays_name_the_problem(V, F, message):
    with pytest.raises(meshdiff.InputError, match=message) as e:
        meshdiff.Mesh(V, F)
    assert isinstance(e.value, ValueError)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_a_row_that_is_not_finite_is_named(bad):
    V, F = tetrahedron()
    V[2, 1] = bad
    with pytest.raises(ValueError, match=r"V: row 2 is not finite"):
        meshdiff.Mesh(V, F)


def test_fields_travel_with_the_mesh_and_through_ply(tmp_path):
    V, F = tetrahedron()
    m = meshdiff.Mesh(V, F, fields={"height": V[:, 2] * 2}, face_fields={"id": np.arange(4)})
    np.testing.assert_array_equal(m.fields["height"], V[:, 2] * 2)
    np.testing.assert_array_equal(m.face_fields["id"], np.arange(4))
    with pytest.raises(ValueError, match=r"fields\['bad'\]: expected shape \(4,\)"):
        meshdiff.Mesh(V, F, fields={"bad": np.zeros(3)})
    path = tmp_path / "t.ply"
    meshdiff.save(m, path)
    back = meshdiff.load(path)
    np.testing.assert_array_equal(back.V, V)
    np.testing.assert_array_equal(back.F, F)
    np.testing.assert_array_equal(back.fields["height"], V[:, 2] * 2)


def test_save_is_atomic_and_names_the_reason(tmp_path):
    m = meshdiff.Mesh(*tetrahedron())
    with pytest.raises(meshdiff.InputError, match=r"no writer|\.xyz"):
        meshdiff.save(m, tmp_path / "t.xyz")
    assert list(tmp_path.iterdir()) == []


def test_load_errors_carry_the_file_and_line(tmp_path):
    with pytest.raises(meshdiff.InputError, match="missing.off"):
        meshdiff.load(tmp_path / "missing.off")
    bad = tmp_path / "bad.off"
    bad.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")  # truncated: a vertex and the face missing
    with pytest.raises(meshdiff.InputError, match="bad.off"):
        meshdiff.load(bad)
    with pytest.raises(meshdiff.UsageError, match="nope"):
        meshdiff.load("gen:torus", params={"gen.nope": 1})


def test_generated_shapes_match_their_analytic_area():
    m = meshdiff.load("gen:icosphere?subdivisions=5")
    s = m.summary()
    # an inscribed polyhedron: its area approaches 4 pi from below
    assert 4 * math.pi * 0.995 < s["area"] < 4 * math.pi
    assert m.bounding_box[1][0] == pytest.approx(1.0, abs=1e-12)


def test_meshio_round_trip(tmp_path):
    meshio = pytest.importorskip("meshio", reason="python3-meshio is not installed")
    V, F = tetrahedron()
    m = meshdiff.Mesh(V, F, fields={"h": V[:, 0]})
    mm = m.to_meshio()
    assert isinstance(mm, meshio.Mesh)
    back = meshdiff.Mesh.from_meshio(mm)
    np.testing.assert_array_equal(back.V, V)
    np.testing.assert_array_equal(back.F, F)
    np.testing.assert_array_equal(back.fields["h"], V[:, 0])
