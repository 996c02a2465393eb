"""JAX behaviour: Curve and Surface as pytrees, gradients, jit, vmap, float64.

Gradients are checked three ways (style guide habit 9): ``jax.grad``,
``jax.jacfwd`` and ``jax.jacrev`` agree to 1e-12, and all agree with
fourth-order central finite differences of the *host* (NumPy/numba)
evaluation to 1e-6 relative, group by group (control points, weights,
knots). The curve value is a smooth (rational) function of every knot as long
as the parameters stay inside their spans, repeated knots included, so finite
differences in the knots are meaningful.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from compile_options import quick_jit
from gnurbs import Curve, Surface
from reference import fd_gradient

# interior parameters away from the knots below (spans fixed under perturbation)
U = np.array([0.05, 0.21, 0.33, 0.48, 0.66, 0.9, 0.97])
V = np.array([0.12, 0.3, 0.52, 0.61, 0.85, 0.4, 0.74])


def make_curve(kind, seed=0, *, degree=2, dim=3):
    rng = np.random.default_rng(seed)
    inner = [0.25, 0.25, 0.56, 0.8]  # a repeated interior knot
    kv = np.concatenate([[0.0] * (degree + 1), inner, [1.0] * (degree + 1)])
    n_ctrl = kv.size - degree - 1
    pts = rng.normal(size=(n_ctrl, dim))
    w = {
        "bspline": None,
        "nurbs": rng.uniform(0.2, 5, n_ctrl),
        "gnurbs": rng.uniform(0.2, 5, (n_ctrl, dim)),
    }[kind]
    return Curve(degree, kv, pts, w)


def make_surface(kind, seed=0):
    rng = np.random.default_rng(seed)
    ku = np.array([0, 0, 0.4, 0.4, 0.7, 1, 1.0])
    kv = np.array([0, 0, 0, 0.5, 1, 1, 1.0])
    n_u, n_v = ku.size - 2, kv.size - 3
    pts = rng.normal(size=(n_u, n_v, 3))
    w = {
        "bspline": None,
        "nurbs": rng.uniform(0.2, 5, (n_u, n_v)),
        "gnurbs": rng.uniform(0.2, 5, (n_u, n_v, 3)),
    }[kind]
    return Surface((1, 2), (ku, kv), pts, w)


def curve_objective(c, xp=jnp):
    return xp.sum(c.evaluate(U) ** 2)


def surface_objective(s, xp=jnp):
    return xp.sum(s.evaluate(U, V) ** 2)


def _three_ways(f):
    """grad, jacfwd and jacrev of ``f`` in one compiled function (one compilation)."""
    return quick_jit(lambda x: (jax.grad(f)(x), jax.jacfwd(f)(x), jax.jacrev(f)(x)))


def _close(a, b, tol):
    a, b = np.asarray(a), np.asarray(b)
    scale = max(1.0, float(np.abs(b).max()))
    np.testing.assert_allclose(a, b, rtol=0, atol=tol * scale)


def _leaves(tree):
    return jax.tree_util.tree_leaves(tree)


def _check_groups(groups):
    for name, (ad, fd) in groups.items():
        scale = float(np.abs(fd).max())
        assert scale > 0, name
        np.testing.assert_allclose(np.asarray(ad), fd, rtol=0, atol=1e-6 * scale, err_msg=name)


# ---------------------------------------------------------------------------
# gradients, three ways
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("kind", ["bspline", "nurbs", "gnurbs"])
def test_curve_gradient_three_ways(kind):
    c = make_curve(kind)
    g, jf, jr = _three_ways(curve_objective)(c)
    assert isinstance(g, Curve) and g.degree == c.degree
    assert g.knots.shape == c.knots.shape and g.control_points.shape == c.control_points.shape
    assert (g.weights is None) == (c.weights is None)
    if c.weights is not None:
        assert g.weights.shape == c.weights.shape
    for leaf in _leaves(g):
        assert leaf.dtype == jnp.float64 and bool(jnp.all(jnp.isfinite(leaf)))
    for a, b, r in zip(_leaves(jf), _leaves(jr), _leaves(g), strict=True):
        _close(a, b, 1e-12)
        _close(r, b, 1e-12)

    def host(knots, cp, w):
        return float(curve_objective(Curve._make(c.degree, knots, cp, w), np))

    kn, cp, w = np.asarray(c.knots), np.asarray(c.control_points), c.weights
    groups = {
        "control_points": (g.control_points, fd_gradient(lambda x: host(kn, x, w), cp)),
        "knots": (g.knots, fd_gradient(lambda x: host(x, cp, w), kn)),
    }
    if w is not None:
        groups["weights"] = (g.weights, fd_gradient(lambda x: host(kn, cp, x), np.asarray(w)))
    _check_groups(groups)


def test_curve_gradient_through_derivatives():
    # the derivative kernel (A2.3) and the quotient rule (A4.2) on a cubic GNURBS
    c = make_curve("gnurbs", degree=3)

    def f(c, xp=jnp):
        d = c.derivatives(U, 2)
        return xp.sum(d[1] ** 2) + 0.01 * xp.sum(d[2] * d[0])

    g = quick_jit(jax.grad(f))(c)

    def host(knots, cp, w):
        return float(f(Curve._make(c.degree, knots, cp, w), np))

    kn, cp, w = np.asarray(c.knots), np.asarray(c.control_points), np.asarray(c.weights)
    _check_groups(
        {
            "control_points": (g.control_points, fd_gradient(lambda x: host(kn, x, w), cp)),
            "weights": (g.weights, fd_gradient(lambda x: host(kn, cp, x), w)),
            "knots": (g.knots, fd_gradient(lambda x: host(x, cp, w), kn)),
        }
    )


@pytest.mark.parametrize("kind", ["nurbs", "gnurbs"])  # B-spline: the k = 0 path of curves
def test_surface_gradient_three_ways(kind):
    s = make_surface(kind)
    g, jf, jr = _three_ways(surface_objective)(s)
    assert isinstance(g, Surface) and g.degrees == s.degrees
    assert len(g.knots) == 2 and g.knots[1].shape == s.knots[1].shape
    for leaf in _leaves(g):
        assert leaf.dtype == jnp.float64 and bool(jnp.all(jnp.isfinite(leaf)))
    for a, b, r in zip(_leaves(jf), _leaves(jr), _leaves(g), strict=True):
        _close(a, b, 1e-12)
        _close(r, b, 1e-12)

    def host(ku, kv, cp, w):
        return float(surface_objective(Surface._make(s.degrees, (ku, kv), cp, w), np))

    ku, kv = (np.asarray(k) for k in s.knots)
    cp, w = np.asarray(s.control_points), s.weights
    groups = {
        "control_points": (
            g.control_points,
            fd_gradient(lambda x: host(ku, kv, x, w), cp, 1e-6, order=2),
        ),
        "knots[0]": (g.knots[0], fd_gradient(lambda x: host(x, kv, cp, w), ku, 1e-6, order=2)),
        "knots[1]": (g.knots[1], fd_gradient(lambda x: host(ku, x, cp, w), kv, 1e-6, order=2)),
    }
    if w is not None:
        groups["weights"] = (
            g.weights,
            fd_gradient(lambda x: host(ku, kv, cp, x), np.asarray(w), 1e-6, order=2),
        )
    _check_groups(groups)


def test_gradient_finite_at_repeated_knots_and_ends():
    # parameters exactly at the repeated knot and the clamped ends, derivatives
    # above the degree: 0/0 terms of A2.3 must not leak NaN into gradients
    c = make_curve("gnurbs", degree=2)
    u = np.array([0.0, 0.25, 0.56, 1.0])
    g = quick_jit(jax.grad(lambda c: jnp.sum(c.derivatives(u, 3) ** 2)))(c)
    for leaf in _leaves(g):
        assert bool(jnp.all(jnp.isfinite(leaf)))
    # an interior knot of multiplicity degree + 1 (a discontinuous curve)
    c2 = Curve(1, [0, 0, 0.5, 0.5, 1, 1], np.arange(8.0).reshape(4, 2))
    g2 = quick_jit(jax.grad(lambda c: jnp.sum(c.derivatives(np.array([0.0, 0.5, 1.0]), 2) ** 2)))(
        c2
    )
    for leaf in _leaves(g2):
        assert bool(jnp.all(jnp.isfinite(leaf)))


def test_gradient_wrt_parameter_is_the_derivative():
    c = make_curve("nurbs")
    d = c.derivatives(U, 2)

    def point(t):
        return c.evaluate(t[None])[0]

    jac, hess = quick_jit(jax.vmap(lambda t: (jax.jacfwd(point)(t), jax.hessian(point)(t))))(
        jnp.asarray(U)
    )
    _close(jac, d[1], 1e-12)
    _close(hess, d[2], 1e-11)


# ---------------------------------------------------------------------------
# traced path == host path, jit, vmap, dtype
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("kind", ["bspline", "nurbs", "gnurbs"])
def test_traced_and_host_paths_agree_curve(kind):
    u = np.concatenate([U, [0.0, 0.25, 1.0]])
    traced_fn = quick_jit(lambda c: c.derivatives(u, 3))  # same shapes: compiled once
    for seed in range(3):
        c = make_curve(kind, seed, degree=3)
        host = c.derivatives(u, 3)
        traced = traced_fn(c)
        assert traced.dtype == jnp.float64
        for k in range(4):
            _close(traced[k], host[k], 1e-13)


@pytest.mark.parametrize("kind", ["bspline", "nurbs", "gnurbs"])
def test_traced_and_host_paths_agree_surface(kind):
    s = make_surface(kind)
    u = np.concatenate([U, [0.0, 1.0]])
    v = np.concatenate([V, [1.0, 0.0]])
    host = s.derivatives(u, v, 2)
    grid_h = s.derivatives_grid(u, v[:4], 1)
    traced, grid_t = quick_jit(lambda s: (s.derivatives(u, v, 2), s.derivatives_grid(u, v[:4], 1)))(
        s
    )
    assert traced.dtype == jnp.float64 and grid_t.dtype == jnp.float64
    for a in range(3):
        for b in range(3):
            _close(traced[a, b], host[a, b], 1e-13)
            if a < 2 and b < 2:
                _close(grid_t[a, b], grid_h[a, b], 1e-13)


@pytest.mark.parametrize("kind", ["bspline", "nurbs", "gnurbs"])
def test_vmap_over_a_batch_of_curves(kind):
    curves = [make_curve(kind, seed) for seed in range(4)]
    batch = jax.tree.map(lambda *x: jnp.stack(x), *curves)
    assert isinstance(batch, Curve) and batch.control_points.shape[0] == 4
    out = quick_jit(jax.vmap(lambda c: c.evaluate(U)))(batch)
    assert out.shape == (4, U.size, 3) and out.dtype == jnp.float64
    for i, c in enumerate(curves):
        _close(out[i], c.evaluate(U), 1e-13)


def test_vmap_of_grad_and_jit_of_grad():
    curves = [make_curve("gnurbs", seed) for seed in range(3)]
    batch = jax.tree.map(lambda *x: jnp.stack(x), *curves)
    grads = quick_jit(jax.vmap(jax.grad(curve_objective)))(batch)
    single = quick_jit(jax.grad(curve_objective))
    for i, c in enumerate(curves):
        gi = single(c)
        for a, b in zip(
            _leaves(jax.tree.map(lambda x, i=i: x[i], grads)), _leaves(gi), strict=True
        ):
            _close(a, b, 1e-12)


def test_vmap_over_a_batch_of_surfaces():
    surfaces = [make_surface("nurbs", seed) for seed in range(3)]
    batch = jax.tree.map(lambda *x: jnp.stack(x), *surfaces)
    out = quick_jit(jax.vmap(lambda s: s.evaluate(U, V)))(batch)
    for i, s in enumerate(surfaces):
        _close(out[i], s.evaluate(U, V), 1e-13)


def test_pytree_structure():
    c = make_curve("nurbs")
    leaves, treedef = jax.tree_util.tree_flatten(c)
    assert len(leaves) == 3
    c2 = jax.tree_util.tree_unflatten(treedef, leaves)
    assert isinstance(c2, Curve) and c2.allclose(c, atol=0)
    paths = [jax.tree_util.keystr(p) for p, _ in jax.tree_util.tree_flatten_with_path(c)[0]]
    assert paths == [".knots", ".control_points", ".weights"]
    b = make_curve("bspline")
    assert len(jax.tree_util.tree_leaves(b)) == 2  # weights None is an empty subtree
    s = make_surface("gnurbs")
    assert len(jax.tree_util.tree_leaves(s)) == 4


# ---------------------------------------------------------------------------
# float64 policy
# ---------------------------------------------------------------------------
_X64_SCRIPT = textwrap.dedent(
    """
    import jax
    jax.config.update("jax_enable_x64", False)
    import numpy as np
    import gnurbs
    c = gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]], [1, 2, 1])
    out = jax.jit(lambda c: c.evaluate(np.array([1 / 3])))(c)
    g = jax.grad(lambda c: (c.evaluate(np.array([0.3])) ** 2).sum())(c)
    err = float(np.abs(np.asarray(out) - c.evaluate(np.array([1 / 3]))).max())
    print(out.dtype, g.control_points.dtype, jax.config.read("jax_enable_x64"), err)
    """
)


def test_x64_enabled_on_import_in_a_fresh_process():
    """Importing gnurbs enables JAX's 64-bit mode, even if it was switched off before.

    Policy (``gnurbs._config``): gnurbs computes in float64; ``import gnurbs``
    calls ``jax.config.update("jax_enable_x64", True)``, and the JAX entry
    points (traced ``Curve``/``Surface`` evaluation) check it with
    ``require_x64()``. A fresh process is used: the setting is process-wide.
    """
    res = subprocess.run(
        [sys.executable, "-c", _X64_SCRIPT], capture_output=True, text=True, timeout=120, check=True
    )
    out_dtype, grad_dtype, flag, err = res.stdout.split()
    assert (out_dtype, grad_dtype, flag) == ("float64", "float64", "True")
    assert float(err) < 1e-15


def test_x64_disabled_after_import_raises_instead_of_float32():
    """Switching x64 off after ``import gnurbs`` makes traced evaluation raise
    ``PrecisionError`` (never silent float32); host evaluation stays float64."""
    script = textwrap.dedent(
        """
        import jax, numpy as np
        import gnurbs
        from gnurbs._config import PrecisionError
        jax.config.update("jax_enable_x64", False)
        c = gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]], [1, 2, 1])
        host = c.evaluate(np.array([1 / 3]))
        try:
            jax.grad(lambda c: (c.evaluate(np.array([0.3])) ** 2).sum())(c)
            print(host.dtype, "no-error")
        except PrecisionError as exc:
            print(host.dtype, "PrecisionError" if "jax_enable_x64" in str(exc) else "bad-message")
        """
    )
    res = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=120
    )
    assert res.returncode == 0, res.stderr[-2000:]
    assert res.stdout.split() == ["float64", "PrecisionError"]


def test_compilation_cache_is_opt_in_and_respects_a_configured_directory(tmp_path):
    from gnurbs._config import enable_compilation_cache

    # tests/conftest.py configured one: it is kept
    current = jax.config.jax_compilation_cache_dir
    assert enable_compilation_cache(tmp_path / "other") == Path(current)
    # a fresh process: importing gnurbs leaves the cache off; enabling uses GNURBS_CACHE_DIR
    code = (
        "import jax, gnurbs\n"
        "assert not jax.config.jax_compilation_cache_dir\n"
        "from gnurbs._config import enable_compilation_cache\n"
        "print(enable_compilation_cache(), jax.config.jax_compilation_cache_dir)\n"
    )
    env = {**os.environ, "GNURBS_CACHE_DIR": str(tmp_path / "cache")}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == [str(tmp_path / "cache")] * 2
    assert (tmp_path / "cache").is_dir()
