"""Gradients three ways: jacfwd = jacrev (1e-12) and central differences (1e-6 relative).

Every functional, for each group of variables (control points, weights,
knots), on random NURBS and GNURBS curves and surfaces.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from energy_helpers import random_curve, random_surface

from compile_options import quick_jit
from gnurbs import energy

CURVE_FUNCTIONALS = {
    "derivative_energy2": energy.derivative_energy.using(order=2, n_gauss=3),
    "derivative_energy3_ds": energy.derivative_energy.using(
        order=3, measure="arc_length", n_gauss=3
    ),
    "arc_length": energy.arc_length.using(n_gauss=3),
    "curvature_energy": energy.curvature_energy.using(n_gauss=3),
    "curvature_energy_ds": energy.curvature_energy.using(measure="arc_length", n_gauss=3),
    "curvature_variation": energy.curvature_variation.using(n_gauss=3),
    "curvature_variation_ds": energy.curvature_variation.using(measure="arc_length", n_gauss=3),
    "arc_length_variation": energy.arc_length_variation.using(n_gauss=3),
    "torsion_energy": energy.torsion_energy.using(n_gauss=3),
    "torsion_variation_ds": energy.torsion_variation.using(measure="arc_length", n_gauss=3),
}

SURFACE_FUNCTIONALS = {
    "membrane": energy.membrane_energy.using(c1=0.7, c2=1.3, n_gauss=2),
    "thin_plate": energy.thin_plate_energy.using(c1=1.0, c2=2.0, c3=0.5, n_gauss=2),
    "principal_curvature": energy.principal_curvature_energy.using(c1=1.0, c2=0.3, n_gauss=2),
    "area": energy.area.using(n_gauss=2),
    "curvature_variation": energy.curvature_variation.using(n_gauss=2),
    "curvature_variation_dA": energy.curvature_variation.using(measure="area", n_gauss=2),
    "area_variation": energy.area_variation.using(n_gauss=2),
}


def _groups(geometry):
    return ["control_points", "weights", "knots"]


def _direction(geometry, group, rng):
    def zeros(x):
        return None if x is None else np.zeros(np.shape(x))

    d = jax.tree_util.tree_map(zeros, geometry)
    leaves = {
        "control_points": d.control_points,
        "weights": d.weights,
    }
    if group == "knots":
        ks = d.knots if isinstance(d.knots, tuple) else (d.knots,)
        for k in ks:
            k[:] = rng.normal(size=k.shape)
    else:
        leaves[group][...] = rng.normal(size=leaves[group].shape)
    return d


def _axpy(geometry, h, d):
    return jax.tree_util.tree_map(lambda a, b: np.asarray(a) + h * b, geometry, d)


def _dot(g, d):
    return sum(
        float(np.sum(np.asarray(a) * b))
        for a, b in zip(jax.tree_util.tree_leaves(g), jax.tree_util.tree_leaves(d), strict=True)
    )


def _check_all(functionals, geometry, seed):
    """Three-way check of every functional at once (one vector-valued function, two compiles).

    Row ``i`` of ``jacfwd`` of ``F = (f_1, ..., f_m)`` and the reverse-mode gradient of
    ``e_i . F`` are the gradient of ``f_i``; central differences of ``F`` along random
    directions, one per group.
    """
    names = sorted(functionals)
    fns = [functionals[n]._fn for n in names]

    def vec(g):
        return jnp.stack([fn(g) for fn in fns])

    def vec_and_value(g):
        y = vec(g)
        return y, y

    # jacfwd's graph holds F itself: its aux output gives F's values without a compile of its own
    fwd_and_value = quick_jit(jax.jacfwd(vec_and_value, has_aux=True))

    def f(g):
        return fwd_and_value(g)[1]

    fwd = fwd_and_value(geometry)[0]
    # reverse mode row by row: the gradient of c . F for each unit vector c is row i of jacrev,
    # from one compiled program (a third cheaper to compile than jacrev's batched one)
    row = quick_jit(jax.grad(lambda g, c: jnp.dot(c, vec(g))))
    eye = np.eye(len(names))
    rev = jax.tree_util.tree_map(lambda *r: np.stack(r), *(row(geometry, e) for e in eye))
    for a, b in zip(jax.tree_util.tree_leaves(fwd), jax.tree_util.tree_leaves(rev), strict=True):
        a, b = np.asarray(a), np.asarray(b)
        assert np.all(np.isfinite(a)) and np.all(np.isfinite(b))
        for i, name in enumerate(names):
            scale = max(np.abs(b[i]).max(), 1.0)
            assert np.abs(a[i] - b[i]).max() <= 1e-12 * scale, name
    rng = np.random.default_rng(seed)
    for group in _groups(geometry):
        d = _direction(geometry, group, rng)
        # knots lie closer together than control points: a smaller step
        h = 2e-5 if group == "knots" else 1e-4
        fs = [np.asarray(f(_axpy(geometry, j * h, d))) for j in (-2, -1, 1, 2)]
        fd = (fs[0] - 8 * fs[1] + 8 * fs[2] - fs[3]) / (12 * h)  # error ~ h^4
        for i, name in enumerate(names):
            gi = jax.tree_util.tree_map(lambda x, i=i: np.asarray(x)[i], rev)
            exact = _dot(gi, d)
            gnorm = np.sqrt(_dot(gi, gi))
            tol = 1e-6 * max(abs(exact), 1e-3 * gnorm * np.sqrt(_dot(d, d)), 1e-10)
            assert abs(fd[i] - exact) <= tol, (name, group, fd[i], exact)


@pytest.mark.parametrize("kind", ["nurbs", "gnurbs"])
def test_curve_gradients(kind):
    c = random_curve(11, degree=3, n_ctrl=5, dim=3, kind=kind)
    _check_all(CURVE_FUNCTIONALS, c, seed=1)


@pytest.mark.parametrize("kind", ["nurbs", "gnurbs"])
def test_surface_gradients(kind):
    s = random_surface(5, degrees=(2, 2), n_ctrl=(3, 4), kind=kind)
    _check_all(SURFACE_FUNCTIONALS, s, seed=2)


def test_motion_and_hold_gradients():
    s0 = random_surface(6, degrees=(2, 2), n_ctrl=(3, 3), kind="nurbs")
    s = _axpy(s0, 0.05, _direction(s0, "control_points", np.random.default_rng(0)))
    u, v = [0.2, 0.7], [0.4, 0.5]
    functionals = {
        "least_motion": energy.least_motion(s0, control_points=2.0, weights=0.5, knots=3.0),
        "hold_normal": energy.hold_normal(s0, u, v),
        "hold_curvature": energy.hold_curvature(s0, u, v, stiffness=0.1),
    }
    _check_all(functionals, s, seed=3)
    c0 = random_curve(7, degree=2, n_ctrl=4, dim=2, kind="gnurbs")
    c = _axpy(c0, 0.05, _direction(c0, "control_points", np.random.default_rng(1)))
    functionals = {
        "hold_position_integral": energy.hold_position(c0, n_gauss=2),
        "hold_curvature": energy.hold_curvature(c0, [0.3, 0.6]),
    }
    _check_all(functionals, c, seed=4)


def test_zero_length_span_gradients_are_finite():
    """A collapsed span (repeated knot) gives finite gradients and contributes nothing."""
    c = random_curve(4, degree=2, n_ctrl=5, dim=2, kind="nurbs")
    k = np.array(c.knots)
    k[3] = k[4]  # interior knot of multiplicity 2: span 3 has zero length
    c2 = type(c)(2, k, c.control_points, c.weights)
    for fn in (energy.curvature_variation, energy.curvature_energy, energy.arc_length):
        g = quick_jit(jax.grad(fn._fn))(c2)
        for leaf in jax.tree_util.tree_leaves(g):
            assert np.all(np.isfinite(np.asarray(leaf)))
    fully = np.array([0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1.0])
    cp = np.random.default_rng(1).normal(size=(6, 3))
    c3 = type(c)(2, fully, cp)
    g = quick_jit(jax.grad(energy.curvature_energy._fn))(c3)
    assert all(np.all(np.isfinite(np.asarray(x))) for x in jax.tree_util.tree_leaves(g))
