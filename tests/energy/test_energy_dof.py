"""Degrees of freedom, reduction, cyclic knots, constraints, least motion, composition."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from energy_helpers import random_curve, random_surface, sphere

import gnurbs
from compile_options import quick_jit
from gnurbs import energy
from gnurbs.energy import Dof, Freedom, Reduction


def test_pack_unpack_round_trip_and_masks():
    s = random_surface(1, degrees=(2, 2), n_ctrl=(4, 5), kind="nurbs")
    dof = Freedom(s, {"control_points": [[1, 2], [2, 2]], "knots": ("interior", None)})
    # 2 points x 3 coordinates + interior u knots (n_u - p - 1 = 1)
    assert dof.n_free == 2 * 3 + 1
    x = dof.pack(s)
    np.testing.assert_allclose(x[:3], s.control_points[1, 2])
    s2 = dof.unpack(x + 0.1)
    moved = np.asarray(s2.control_points) - s.control_points
    assert np.count_nonzero(moved) == 6
    np.testing.assert_allclose(np.asarray(s2.knots[0])[3], s.knots[0][3] + 0.1)
    np.testing.assert_allclose(np.asarray(s2.knots[1]), s.knots[1])
    # end knots are kept by default
    c = random_curve(2, degree=3, n_ctrl=7, dim=2)
    d = Freedom(c, {"control_points": True, "weights": True, "knots": True})
    assert d.n_free == 7 * 2 + 7 + 3


def test_gradient_over_free_vector_matches_geometry_gradient():
    c = random_curve(3, degree=3, n_ctrl=6, dim=3, kind="gnurbs")
    dof = Freedom(
        c, {"control_points": True, "weights": np.array([1, 0, 1, 0, 1, 0], bool), "knots": True}
    )
    f = energy.curvature_variation.using(n_gauss=4)
    gx = quick_jit(jax.grad(dof.objective(f._fn)))(dof.pack(c))
    gg = quick_jit(jax.grad(f._fn))(c)
    np.testing.assert_allclose(gx, dof.pack(gg), rtol=1e-13, atol=1e-13)


def test_cyclic_reduction_keeps_periodicity():
    """A periodic cubic (wrapped control points, cyclic knots) stays periodic after any z."""
    p, n_distinct = 3, 6
    ang = np.linspace(0, 2 * np.pi, n_distinct, endpoint=False)
    base = np.stack([np.cos(ang), np.sin(ang)], 1)
    cp = np.concatenate([base, base[:p]])
    n_ctrl = n_distinct + p
    knots = np.arange(n_ctrl + p + 1, dtype=float) - p
    c = gnurbs.Curve(p, knots, cp)
    dof = Freedom(c, {"control_points": True, "knots": "all"}, cyclic=False)
    a, b = energy.cyclic_constraints(dof)
    red = Reduction(dof, a, b)
    z = red.pack(c) + 0.05 * np.random.default_rng(0).normal(size=red.n_reduced)
    c2 = red.unpack(z)
    k2 = np.asarray(c2.knots)
    period = k2[n_ctrl] - k2[p]
    np.testing.assert_allclose(k2[n_distinct:] - k2[:-n_distinct], period, atol=1e-12)
    np.testing.assert_allclose(
        np.asarray(c2.control_points)[-p:], np.asarray(c2.control_points)[:p]
    )
    # closed and C2 at the seam: compare ends by an independent host evaluation
    c2h = gnurbs.Curve(p, k2, np.asarray(c2.control_points))
    d0 = c2h.derivatives(np.array([k2[p], k2[n_ctrl]]), 2)
    np.testing.assert_allclose(d0[:, 0], d0[:, 1], atol=1e-10)


def test_linear_constraint_by_reduction():
    c = random_curve(4, degree=2, n_ctrl=5, dim=2, kind="bspline")
    dof = Freedom(c, {"control_points": True})
    # keep the first control point's x equal to the last one's y
    a = np.zeros((1, dof.n_full))
    a[0, dof.position("control_points", (0, 0))] = 1
    a[0, dof.position("control_points", (4, 1))] = -1
    red = Reduction(dof, a, [0.0])
    assert red.n_reduced == dof.n_free - 1
    g = red.unpack(jnp.ones(red.n_reduced))
    assert float(g.control_points[0, 0]) == pytest.approx(float(g.control_points[4, 1]), abs=1e-14)


def test_constraint_jacobians_against_finite_differences():
    s = random_surface(5, degrees=(2, 2), n_ctrl=(3, 4), kind="nurbs")
    dof = Freedom(s, {"control_points": True, "weights": True, "knots": True})
    x = np.asarray(dof.pack(s))
    for con in (
        energy.point_constraint([0.1, 0.2, 0.3], 0.3, 0.6),
        energy.normal_constraint([0, 0, 1], 0.4, 0.5),
        energy.area_constraint(1.0, n_gauss=3),
    ):
        r, jac = con.jacobian(s, dof)
        f = quick_jit(lambda xx, con=con: con(dof.unpack(xx)))
        h = 1e-6
        rng = np.random.default_rng(0)
        for _ in range(2):
            d = rng.normal(size=x.size)
            fd = (np.asarray(f(x + h * d)) - np.asarray(f(x - h * d))) / (2 * h)
            np.testing.assert_allclose(np.asarray(jac) @ d, fd, rtol=1e-6, atol=1e-7)
    # residual values, checked independently
    r = energy.point_constraint([0.1, 0.2, 0.3], 0.3, 0.6)(s)
    np.testing.assert_allclose(r, s.evaluate([0.3], [0.6])[0] - [0.1, 0.2, 0.3], atol=1e-14)
    sph = sphere(1.0)
    assert float(energy.area_constraint(4 * np.pi, n_gauss=12)(sph)[0]) == pytest.approx(
        0, abs=1e-10
    )


def test_least_motion_by_hand():
    c0 = random_curve(6, degree=2, n_ctrl=4, dim=2, kind="nurbs")
    cp = np.asarray(c0.control_points) + np.array([[0, 0], [0.1, 0], [0, -0.2], [0, 0]])
    w = np.asarray(c0.weights) + np.array([0, 0, 0.3, 0])
    k = np.asarray(c0.knots).copy()
    k[3] += 0.05
    c = gnurbs.Curve(2, k, cp, w)
    sigma = np.array([[1.0], [2.0], [3.0], [4.0]])  # per point
    f = energy.least_motion(c0, control_points=sigma, weights=5.0, knots=7.0)
    expected = 2.0 * 0.01 + 3.0 * 0.04 + 5.0 * 0.09 + 7.0 * 0.0025
    assert f(c) == pytest.approx(expected, rel=1e-13)
    dof = Freedom(c0, {"control_points": [1]})
    assert energy.least_motion(c0, dof=dof)(c) == pytest.approx(0.01, rel=1e-13)


def test_hold_functionals_vanish_at_reference_and_detect_motion():
    s0 = random_surface(7, degrees=(2, 2), n_ctrl=(3, 3))
    cp = np.asarray(s0.control_points).copy()
    cp[1, 1, 2] += 0.2
    s1 = gnurbs.Surface(s0.degrees, s0.knots, cp, s0.weights)
    u, v = [0.5], [0.5]
    for make in (energy.hold_position, energy.hold_normal, energy.hold_curvature):
        assert make(s0, u, v)(s0) == pytest.approx(0.0, abs=1e-24)
        assert make(s0, u, v)(s1) > 1e-6
    # position at (u, v): an independent value from host evaluation
    d = s1.evaluate(u, v) - s0.evaluate(u, v)
    assert energy.hold_position(s0, u, v, stiffness=3.0)(s1) == pytest.approx(3 * np.sum(d**2))
    c0 = random_curve(8, degree=3, n_ctrl=5, dim=2)
    c1 = gnurbs.Curve(3, c0.knots, np.asarray(c0.control_points) * 1.1, c0.weights)
    x = np.linspace(0.1, 0.9, 3)
    kap0, kap1 = c0.curvature(x), c1.curvature(x)  # host, independent of the energy module
    got = energy.hold_curvature(c0, x)(c1)
    assert got == pytest.approx(np.sum((kap1 - kap0) ** 2), rel=1e-10)
    assert energy.hold_position(c0, n_gauss=4)(c0) == pytest.approx(0.0, abs=1e-24)


def test_functional_algebra():
    c = random_curve(9, degree=3, n_ctrl=5, dim=2)
    a = energy.curvature_variation(c)
    b = energy.arc_length(c)
    f = 1.0 * energy.curvature_variation + 0.1 * energy.least_motion(c) - 2 * energy.arc_length
    assert f(c) == pytest.approx(a - 2 * b, rel=1e-13)
    g = sum([energy.arc_length, energy.arc_length / 2])
    assert g(c) == pytest.approx(1.5 * b, rel=1e-13)
    assert isinstance(energy.curvature_variation(c), float)
    val, grad = f.value_and_grad(c)
    assert float(val) == pytest.approx(a - 2 * b, rel=1e-13)
    assert grad.knots.shape == c.knots.shape


def test_dof_is_a_deprecated_keyword_form_of_freedom():
    c = random_curve(10, degree=3, n_ctrl=6, dim=2, kind="nurbs")
    with pytest.warns(DeprecationWarning, match="Dof is deprecated"):
        dof = Dof(c, control_points=[1, 2], knots="interior")
    fr = Freedom(c, {"control_points": [1, 2], "weights": True, "knots": True}, cyclic=False)
    assert isinstance(dof, Freedom) and dof.reference is c
    np.testing.assert_array_equal(dof.pack(c), fr.pack(c))
    # 2 points x 2 coordinates, 6 weights, 2 interior knots
    assert dof.n_free == fr.n_free == 4 + 6 + 2
    b = random_curve(11, degree=2, n_ctrl=4, dim=2, kind="bspline")
    with pytest.warns(DeprecationWarning):
        assert Dof(b).unpack(Dof(b).pack(b)).weights is None  # a B-spline's weights are ignored
    from gnurbs.optimize import freedom

    assert freedom.Freedom is Freedom is gnurbs.optimize.Freedom


def test_periodic_knots_stay_periodic_when_free_and_traced():
    """Issue 16: the tied knots follow the free ones; traced geometry evaluates modulo T."""
    rng = np.random.default_rng(12)
    c = gnurbs.periodic_curve(3, rng.normal(size=(7, 2)), rng.uniform(0.5, 2, 7))
    fr = Freedom(c, {"control_points": True, "weights": True, "knots": True})
    u = jnp.linspace(0.0, 1.0, 33)
    target = jnp.stack([jnp.cos(2 * jnp.pi * u), jnp.sin(2 * jnp.pi * u)], -1)

    def misfit(x):
        return jnp.sum((fr.unpack(x).evaluate(u) - target) ** 2)

    # gradient descent on the free vector (knots included), independent of gnurbs.optimize:
    # a step is halved until the knots stay increasing and the misfit falls
    step = quick_jit(jax.value_and_grad(misfit))
    x = np.asarray(fr.pack(c))
    f0, g = step(x)
    f = f0
    for _ in range(15):
        t = 1e-2
        while t > 1e-12:
            trial = x - t * np.asarray(g)
            ft, gt = step(trial)
            if np.all(np.diff(fr.unpack_np(trial).knots) > 0) and ft < f:
                x, f, g = trial, ft, gt
                break
            t /= 2
    assert float(f) < 0.9 * float(f0)
    end = fr.unpack_np(x)
    k = np.asarray(end.knots)
    L = 7
    assert not np.allclose(k, c.knots)  # the knots moved
    np.testing.assert_allclose(k[L:] - k[:-L], 1.0, rtol=0, atol=1e-14)
    assert end.is_periodic
    # traced, with free knots: u + 2T and u - T give the points at u (host evaluation)
    got = quick_jit(lambda xx: fr.unpack(xx).evaluate(jnp.array([2.3, -0.6])))(x)
    np.testing.assert_allclose(got, end.evaluate([0.3, 0.4]), rtol=0, atol=1e-13)


_COMPILES: list[float] = []
_COUNTING = [False]


def _count_compile(event: str, seconds: float, **_: object) -> None:
    if _COUNTING[0] and event == "/jax/core/compile/backend_compile_duration":
        _COMPILES.append(seconds)


jax.monitoring.register_event_duration_secs_listener(_count_compile)


def test_keyed_constraint_on_a_concrete_geometry_is_one_compiled_program():
    """On a concrete geometry a keyed constraint runs one program per structure, not op by op.

    The first call compiles at most one program (op by op the area quadrature compiled
    99); a constraint of the same key with another target compiles nothing. The values
    agree with the staged ``energy.area`` functional (another code path) to rounding.
    """
    s = random_surface(8, degrees=(2, 3), n_ctrl=(4, 5), kind="gnurbs")
    first, second = energy.area_constraint(1.0, n_gauss=5), energy.area_constraint(2.5, n_gauss=5)
    _COMPILES.clear()
    _COUNTING[0] = True
    try:
        r1 = np.asarray(first(s))
        n_first = len(_COMPILES)
        r2 = np.asarray(second(s))
    finally:
        _COUNTING[0] = False
    assert n_first <= 1 and len(_COMPILES) == n_first, _COMPILES
    area = float(energy.area(s, n_gauss=5))
    assert r1.shape == r2.shape == (1,)
    assert abs(r1[0] - (area - 1.0)) <= 1e-13 * area
    assert abs(r2[0] - (area - 2.5)) <= 1e-13 * area
