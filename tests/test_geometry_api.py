"""One shape for Curve and Surface (issue 15 points 2-3); surface limits (issue 13 items 6-7).

Every number is a closed form: a bilinear patch ``S(u, v) = (u, v, u v)`` and a line.
"""

import numpy as np
import pytest

import gnurbs
from gnurbs import Curve, ParameterError, ShapeError, Surface
from gnurbs.core.geometry import Geometry

PATCH = Surface(
    (1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]
)
LINE = Curve(1, [0, 0, 1, 1], [[0.0, 0.0], [2.0, 4.0]])
PARABOLA = Curve(2, [0, 0, 0, 1, 1, 1], [[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])


def exact(u, v):
    u, v = np.broadcast_arrays(np.asarray(u, float), np.asarray(v, float))
    return np.stack([u, v, u * v], axis=-1)


def test_one_base_class_holds_the_shared_properties():
    assert isinstance(LINE, Geometry) and isinstance(PATCH, Geometry)
    assert (LINE.kind, PATCH.kind) == ("B-spline", "B-spline")
    assert gnurbs.circle([0, 0], 1.0).kind == "NURBS"
    g = Curve(1, [0, 0, 1, 1], [[0, 0], [1, 1]], [[1, 1], [2, 1]])
    assert (g.kind, g.is_gnurbs, g.n_weight_columns) == ("GNURBS", True, 2)
    moved = PATCH.translate([1, 2, 3])
    assert isinstance(moved, Surface)
    np.testing.assert_allclose(moved.evaluate(0.25, 0.5), exact(0.25, 0.5) + [1, 2, 3], atol=1e-15)
    assert PATCH.allclose(PATCH.insert_knot(u=0.5).remove_knot(u=0.5, tol=1e-12))
    assert not PATCH.allclose(moved) and not PATCH.allclose(LINE)
    assert repr(PATCH).startswith("Surface(B-spline, degrees=(1, 1)")
    with pytest.raises(AttributeError, match="Surface is immutable"):
        PATCH.degrees = (2, 2)


def test_scalar_parameters_give_one_point_on_both():
    assert LINE.evaluate(0.25).shape == (2,)
    np.testing.assert_allclose(LINE.evaluate(0.25), [0.5, 1.0], atol=1e-15)
    p = PATCH.evaluate(0.25, 0.5)
    assert p.shape == (3,)
    np.testing.assert_allclose(p, [0.25, 0.5, 0.125], atol=1e-15)
    assert PATCH.evaluate([0.25], [0.5]).shape == (1, 3)
    d = PATCH.derivatives(0.25, 0.5, 1)
    assert d.shape == (2, 2, 3)
    np.testing.assert_allclose(d[1, 0], [1, 0, 0.5], atol=1e-15)  # S_u = (1, 0, v)
    np.testing.assert_allclose(d[0, 1], [0, 1, 0.25], atol=1e-15)  # S_v = (0, 1, u)
    n = PATCH.normal(0.25, 0.5)
    np.testing.assert_allclose(n, np.array([-0.5, -0.25, 1]) / np.sqrt(1.3125), atol=1e-15)
    u = np.array([0.0, 0.3, 1.0])  # a scalar pairs with every entry of an array
    np.testing.assert_allclose(PATCH.evaluate(u, 0.5), exact(u, 0.5), atol=1e-15)


@pytest.mark.parametrize("method", ["evaluate", "normal", "gaussian_curvature"])
def test_ragged_paired_parameters_name_both(method):
    with pytest.raises(ShapeError, match=r"len\(u\)=3 and len\(v\)=2"):
        getattr(PATCH, method)([0.1, 0.2, 0.3], [0.1, 0.2])
    with pytest.raises(ShapeError, match="u and v must be scalars or 1-D"):
        PATCH.evaluate([[0.1]], [0.1])


def test_surface_counts_and_grids_are_bounded_before_allocation():
    huge = np.broadcast_to(0.5, (10**8 + 1,))  # no memory: the check must come first
    with pytest.raises(ParameterError, match=r"times_u must be <= 64 \(MAX_ELEVATION"):
        PATCH.elevate_degree(10**6)
    with pytest.raises(ParameterError, match=r"times_v must be <= 64 \(MAX_ELEVATION"):
        PATCH.elevate_degree(0, 65)
    with pytest.raises(ParameterError, match="times must be <= 2"):
        PATCH.insert_knot(v=0.5, times=10**9)
    with pytest.raises(ParameterError, match="v: 100000001 knots exceed MAX_GRID_POINTS"):
        PATCH.refine(v=huge)
    with pytest.raises(ParameterError, match="10001 x 10000 = 100010000 nodes exceeds"):
        PATCH.evaluate_grid(np.broadcast_to(0.5, (10001,)), np.broadcast_to(0.5, (10000,)))


def test_surface_parameters_are_named():
    with pytest.raises(ParameterError, match=r"^v must lie in the domain \[0.0, 1.0\]: got v=2.0$"):
        PATCH.insert_knot(v=2.0)
    with pytest.raises(ParameterError, match="^v must be a real number"):
        PATCH.insert_knot(v="0.5")
    with pytest.raises(ParameterError, match=r"^v must lie strictly inside the domain"):
        PATCH.split(v=1.0)
    with pytest.raises(ParameterError, match="^u must be real numbers"):
        PATCH.split(1j)
    with pytest.raises(ParameterError, match="exactly one of u= or v="):
        PATCH.split(0.5, 0.5)


def test_remove_knot_returns_geometry_and_the_count_on_request():
    c = PARABOLA.insert_knot(0.5)
    assert isinstance(c.remove_knot(0.5), Curve)
    back, n = c.remove_knot(0.5, return_count=True)
    assert n == 1 and back.allclose(PARABOLA, atol=1e-14)
    kept, n = PARABOLA.insert_knot(0.5).translate([0, 0]).remove_knot(0.5, 2, return_count=True)
    assert n == 1  # the second copy was never there
    s = PATCH.elevate_degree(1, 1).insert_knot(u=0.5)
    assert isinstance(s.remove_knot(u=0.5), Surface)
    assert s.remove_knot(u=0.5, return_count=True)[1] == 1


def test_split_has_one_convention():
    a = PATCH.split(0.25)
    b = PATCH.split(u=0.25)
    assert len(a) == 2 and all(x.allclose(y, atol=0) for x, y in zip(a, b, strict=True))
    np.testing.assert_allclose(a[0].evaluate(0.25, 0.5), exact(0.25, 0.5), atol=1e-15)
    left, right = LINE.split(0.25)
    assert (left.domain, right.domain) == ((0.0, 0.25), (0.25, 1.0))
    low, high = PATCH.split(v=[0.5])  # an array of one parameter: two pieces
    assert (low.domain[1], high.domain[1]) == ((0.0, 0.5), (0.5, 1.0))


def test_elevate_degree_counts_have_count_names():
    e = PATCH.elevate_degree(1, 2)
    assert e.degrees == (2, 3)
    assert PATCH.elevate_degree(times_u=1, times_v=2).allclose(e, atol=0)
    u = np.array([0.1, 0.7])
    np.testing.assert_allclose(e.evaluate(u, u), exact(u, u), atol=1e-15)
    with pytest.warns(DeprecationWarning, match="is deprecated"):
        old = PATCH.elevate_degree(u=1, v=2)
    assert old.allclose(e, atol=0)
    with pytest.raises(ParameterError, match="pass times_u= only"):
        PATCH.elevate_degree(1, u=1)
    with pytest.warns(DeprecationWarning, match="is deprecated"):
        d_old = PATCH.derivative(v=1, u=0)
    d = PATCH.derivative(0, 1)  # S_v = (0, 1, u)
    assert d_old.allclose(d, atol=0)
    np.testing.assert_allclose(d.evaluate(0.25, 0.5), [0, 1, 0.25], atol=1e-15)
