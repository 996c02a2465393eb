"""Stress test: 216 random optimizations, hard-constraint invariants at every accepted step.

Random starts (control points, weights, interior knots) on a few fixed
structures so the compiled energies are reused, random free sets (control
points, weights, knots, masks), random floors, both methods, random energies
(derivative norms, a least-squares misfit, terms that push weights to their
floor and knots into each other). The checks are written here from the
definitions: non-decreasing knots, fixed entries (end knots included)
unchanged, weights at or above the floor, energy never increasing.
"""

from __future__ import annotations

import time

import jax.numpy as jnp
import numpy as np

import gnurbs
from gnurbs.optimize import minimize

_U = jnp.linspace(0.0, 1.0, 23)
_TARGET2 = np.c_[np.linspace(0, 3, 23), np.sin(np.linspace(0, 3, 23))]
_TARGET3 = np.c_[_TARGET2, np.cos(np.linspace(0, 2, 23))]


def _curve_deriv(c):
    d = c.derivatives(_U, 2)
    return jnp.sum(d[1] ** 2) + 0.1 * jnp.sum(d[2] ** 2) + jnp.sum((c.knots - 0.5) ** 2)


def _curve_misfit(c):
    target = _TARGET2 if c.control_points.shape[1] == 2 else _TARGET3
    w = jnp.sum(c.weights) if c.weights is not None else 0.0
    return jnp.sum((c.evaluate(_U) - target) ** 2) + 0.5 * w


_SU, _SV = (a.ravel() for a in np.meshgrid(np.linspace(0, 1, 7), np.linspace(0, 1, 6)))


def _surface_energy(s):
    d = s.derivatives(jnp.asarray(_SU), jnp.asarray(_SV), 1)
    knots = jnp.sum((s.knots[0] - 0.5) ** 2) + jnp.sum((s.knots[1] - 0.5) ** 2)
    return jnp.sum(d[1, 0] ** 2 + d[0, 1] ** 2) + knots + 0.3 * jnp.sum(s.weights)


def _random_knots(rng, degree, n_ctrl):
    inner = np.sort(rng.uniform(0.05, 0.95, n_ctrl - degree - 1))
    if rng.random() < 0.3 and len(inner) > 1:
        inner[1] = inner[0]  # a double knot
    return np.r_[np.zeros(degree + 1), inner, np.ones(degree + 1)]


def _random_geometry(rng, kind):
    if kind == 0:
        cp = np.c_[np.linspace(0, 3, 6), rng.normal(size=6)]
        return gnurbs.Curve(2, _random_knots(rng, 2, 6), cp, rng.uniform(0.5, 1.5, 6))
    if kind == 1:
        cp = np.c_[np.linspace(0, 3, 7), rng.normal(size=(7, 2))]
        return gnurbs.Curve(3, _random_knots(rng, 3, 7), cp, rng.uniform(0.5, 1.5, (7, 3)))
    i, j = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
    cp = np.stack([i, j, rng.normal(size=(4, 4))], -1)
    knots = (_random_knots(rng, 2, 4), _random_knots(rng, 2, 4))
    return gnurbs.Surface((2, 2), knots, cp, rng.uniform(0.5, 1.5, (4, 4)))


def _random_spec(rng, shape):
    r = rng.random()
    if r < 0.3:
        return True
    return rng.random(shape) < 0.5


def _random_free(rng, g):
    free = {}
    grid = g.control_points.shape[:-1]
    for key in ("control_points", "weights"):
        if rng.random() < 0.7:
            free[key] = _random_spec(rng, grid)
    if rng.random() < 0.7:
        if isinstance(g, gnurbs.Curve):
            free["knots"] = _random_spec(rng, g.knots.shape)
        else:
            free["knots"] = (rng.random(len(g.knots[0])) < 0.7, rng.random(len(g.knots[1])) < 0.7)
    return free


def _expanded(spec, shape):
    if spec is None or spec is False:
        return np.zeros(shape, dtype=bool)
    if spec is True:
        return np.ones(shape, dtype=bool)
    m = np.asarray(spec)
    return np.broadcast_to(m.reshape(m.shape + (1,) * (len(shape) - m.ndim)), shape)


def _knot_list(g):
    return (
        [np.asarray(g.knots)] if isinstance(g, gnurbs.Curve) else [np.asarray(k) for k in g.knots]
    )


def _degrees(g):
    return [g.degree] if isinstance(g, gnurbs.Curve) else list(g.degrees)


def _check(start, g, free, floor):
    cp0, cp = np.asarray(start.control_points), np.asarray(g.control_points)
    fixed_cp = ~_expanded(free.get("control_points"), cp0.shape)
    assert np.array_equal(cp[fixed_cp], cp0[fixed_cp])
    w0, w = np.asarray(start.weights), np.asarray(g.weights)
    fixed_w = ~_expanded(free.get("weights"), w0.shape)
    assert np.array_equal(w[fixed_w], w0[fixed_w])
    assert np.all(w >= floor)
    kspec = free.get("knots")
    for d, (k0, k, p) in enumerate(zip(_knot_list(start), _knot_list(g), _degrees(g), strict=True)):
        assert np.all(np.diff(k) >= 0), k
        spec = kspec if isinstance(g, gnurbs.Curve) or kspec in (None, True) else kspec[d]
        fixed = ~_expanded(spec, k0.shape)
        fixed[: p + 1] = True
        fixed[len(k0) - p - 1 :] = True
        assert np.array_equal(k[fixed], k0[fixed])


def test_random_optimizations_keep_invariants():
    rng = np.random.default_rng(2026)
    # one energy per structure (each pair compiles once; compilation dominates the time)
    energies = {0: (_curve_deriv, _curve_misfit), 1: (_curve_misfit,), 2: (_surface_energy,)}
    n_runs = n_steps = 0
    t0 = time.perf_counter()
    for run in range(216):
        kind = run % 3
        start = _random_geometry(rng, kind)
        free = _random_free(rng, start)
        energy = energies[kind][(run // 3) % len(energies[kind])]
        floor = float(rng.choice([1e-4, 0.45]))
        gap = float(rng.choice([1e-12, 1e-3]))
        method = "cg" if rng.random() < 0.5 else "lbfgs"
        steps = []

        def cb(g, start=start, free=free, floor=floor, steps=steps):
            _check(start, g, free, floor)
            steps.append(1)

        res = minimize(
            energy,
            start,
            free=free,
            method=method,
            max_iterations=6,
            weight_floor=floor,
            knot_gap=gap,
            callback=cb,
        )
        _check(start, res.geometry, free, floor)
        hist = np.asarray(res.report.energy_history)
        assert np.all(np.diff(hist) <= 1e-12 * np.maximum(1.0, np.abs(hist[:-1])))
        assert len(steps) == res.n_iterations
        n_runs += 1
        n_steps += len(steps)
    assert n_runs == 216
    print(f"{n_runs} runs, {n_steps} steps, {time.perf_counter() - t0:.1f} s")
    assert n_steps > 500
