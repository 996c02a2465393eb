"""Tessellation and mesh files: sag against the exact surface, watertightness, the torus volume.

The sag is measured independently of the mesher: 20 random barycentric points per triangle,
their distance to the torus from its implicit form ``|sqrt((rho - R)^2 + z^2) - r|``.
"""

from __future__ import annotations

import numpy as np
import pytest

import gnurbs
from gnurbs import io as gio
from gnurbs._errors import FormatError
from gnurbs.io.tessellate import Mesh, tessellate

R, r = 2.0, 0.5
SAG = 2e-3


@pytest.fixture(scope="module")
def torus_mesh():
    return tessellate(gnurbs.torus([0, 0, 0], R, r), sag=SAG, max_edge=0.3)


def torus_distance(p):
    rho = np.hypot(p[:, 0], p[:, 1])
    return np.abs(np.hypot(rho - R, p[:, 2]) - r)


def samples(m, n=20, seed=0):
    w = np.random.default_rng(seed).dirichlet([1.0, 1.0, 1.0], size=n)
    tri = m.vertices[m.triangles]  # (m, 3, 3)
    return np.einsum("kj,ijd->ikd", w, tri).reshape(-1, 3)


def test_torus_sag_edges_normals(torus_mesh):
    m = torus_mesh
    assert torus_distance(m.vertices).max() <= 1e-14  # vertices on the torus
    assert torus_distance(samples(m)).max() <= SAG
    e = m.edges()
    assert np.linalg.norm(m.vertices[e[:, 0]] - m.vertices[e[:, 1]], axis=1).max() <= 0.3
    v = m.vertices
    rho = np.hypot(v[:, 0], v[:, 1])
    centre = np.stack([R * v[:, 0] / rho, R * v[:, 1] / rho, 0 * rho], axis=1)
    exact = (v - centre) / r  # closed-form unit normal (outward)
    dots = np.einsum("ij,ij->i", m.normals, exact)
    sign = np.sign(dots[0])
    np.testing.assert_allclose(m.normals, sign * exact, rtol=0, atol=1e-12)


def test_torus_stl_is_watertight_and_its_volume_within_the_sag_bound(torus_mesh, tmp_path):
    path = gio.save(gnurbs.torus([0, 0, 0], R, r), tmp_path / "torus.stl", sag=SAG, max_edge=0.3)
    m = gio.load(path)
    assert isinstance(m, Mesh) and m.is_watertight
    assert m.n_triangles == torus_mesh.n_triangles
    exact, area = 2 * np.pi**2 * R * r**2, 4 * np.pi**2 * R * r
    vol = abs(m.volume)
    # vertices on the torus, every triangle within SAG of it: the volume differs by <= area * sag
    assert abs(vol - exact) <= area * SAG
    assert vol < exact  # inscribed (the torus is convex across its tube)


def test_sphere_and_revolved_solids_are_watertight():
    sphere = tessellate(gnurbs.sphere([1, 2, 3], 1.5), sag=1e-3)
    assert sphere.is_watertight
    v = sphere.vertices - [1, 2, 3]
    np.testing.assert_allclose(
        np.abs(np.einsum("ij,ij->i", sphere.normals, v / 1.5)), 1.0, atol=1e-12
    )
    assert abs(abs(sphere.volume) - 4 / 3 * np.pi * 1.5**3) <= 4 * np.pi * 1.5**2 * 1e-3
    profile = gnurbs.Curve(
        1, [0, 0, 0.5, 1, 1], [[0.0, 0.0, -1.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    )
    solid = tessellate(gnurbs.revolve(profile), sag=1e-3)
    assert solid.is_watertight
    # double cone of radius 1 and height 2: volume 2 pi / 3
    assert abs(abs(solid.volume) - 2 * np.pi / 3) <= 2 * np.pi * np.sqrt(2) * 1e-3


@pytest.mark.parametrize("ext", ["obj", "ply", "vtk", "vtu"])
def test_mesh_formats_keep_the_exact_normals(tmp_path, ext):
    s = gnurbs.sphere([0, 0, 0], 1.0)
    m = tessellate(s, sag=5e-3)
    back = gio.load(gio.save(m, tmp_path / f"sphere.{ext}"))
    np.testing.assert_array_equal(back.vertices, m.vertices)
    np.testing.assert_array_equal(back.triangles, m.triangles)
    np.testing.assert_array_equal(back.normals, m.normals)
    assert back.is_watertight


def test_ascii_stl(tmp_path):
    from gnurbs.io import mesh

    path = tmp_path / "t.stl"
    mesh.write([gnurbs.torus([0, 0, 0], R, r)], path, sag=1e-2, binary=False)
    assert path.read_bytes().startswith(b"solid")
    assert gio.load(path).is_watertight


def test_curves_have_no_mesh_form(tmp_path):
    with pytest.raises(FormatError, match="curve cannot be written to a mesh format"):
        gio.save(gnurbs.circle([0, 0, 0], 1.0), tmp_path / "c.stl")
    assert not (tmp_path / "c.stl").exists()
