"""Equality constraints ``c(geometry) = 0`` by an augmented Lagrangian (Xie & Qin 2001, Sec. 3.4).

A constraint is any callable ``c(geometry) -> residual`` (a JAX array of any
shape, flattened), for example :func:`gnurbs.energy.point_constraint` (a
point at a parameter equals a target), ``normal_constraint``,
``area_constraint``, or a user function (a curvature value). The outer loop
(Nocedal & Wright, Numerical Optimization, Alg. 17.4, simplified) minimizes

    L_A(x) = E(x) + lam . c(x) + (mu / 2) |c(x)|^2

with the inner method, updates ``lam <- lam + mu c(x)`` and multiplies ``mu``
by 10 when the violation did not fall by a factor 4 (up to ``1e8`` times the
initial penalty: beyond that the inner problem is too ill-conditioned for a
first-order method to make progress), until ``|c|_inf <= ctol``.

An augmented Lagrangian reaches small violations only slowly. Once the
violation is below ``1e-4`` (and at the end), :func:`project` finishes the
job exactly: Gauss-Newton steps to the nearest point of ``c(x) = 0``,
``dx = -J^T (J J^T)^+ c`` with ``J = dc/dx`` over the free variables (exact,
by JAX), each accepted only if it keeps the hard constraints (weights above
the floor, knot gaps) and lowers the violation. The minimum-norm step moves
the geometry by ``O(|c|)``, so the energy changes only to that order.
"""

from __future__ import annotations

import functools
from collections import OrderedDict
from collections.abc import Callable, Sequence
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from numpy.typing import NDArray

from ..energy.compiled import Stage

__all__ = [
    "residuals",
    "n_residuals",
    "compiled_objective",
    "compiled_jacobian",
    "project",
    "violation",
]


def residuals(
    constraints: Sequence[Callable[[Any], Any]], geometry: Any, params: Any = None
) -> jax.Array:
    """All residuals stacked, shape ``(m,)`` (``jax.numpy``).

    ``params`` (one entry per constraint) replaces the parameters of keyed
    constraints (:class:`gnurbs.energy.Constraint` with a ``key``).

    Parameters
    ----------
    constraints : sequence of callable
    geometry : Curve or Surface
    params : tuple, optional

    Returns
    -------
    jax.Array, shape (m,)
    """
    if not constraints:
        return jnp.zeros(0)
    if params is None:
        params = _params(constraints)
    out = []
    for c, p in zip(constraints, params, strict=True):
        r = c.evaluate(geometry, p) if _keyed(c) else c(geometry)
        out.append(jnp.ravel(jnp.asarray(r)))
    return jnp.concatenate(out)


def _keyed(c: Any) -> bool:
    return getattr(c, "key", None) is not None and hasattr(c, "evaluate")


def _params(constraints: Sequence[Any]) -> tuple[Any, ...]:
    return tuple(c.params if _keyed(c) else None for c in constraints)


def _constraint_key(constraints: Sequence[Any]) -> tuple[Any, ...]:
    # structural for keyed constraints (their parameters are arguments), identity otherwise
    return tuple(("key", c.key) if _keyed(c) else ("id", id(c)) for c in constraints)


def n_residuals(constraints: Sequence[Callable[[Any], Any]], geometry: Any) -> int:
    """Number of scalar residuals (by shape evaluation, no computation).

    Parameters
    ----------
    constraints : sequence of callable
    geometry : Curve or Surface

    Returns
    -------
    int
    """
    if not constraints:
        return 0
    return int(jax.eval_shape(lambda g: residuals(constraints, g), geometry).shape[0])


def _leaves(geometry: Any) -> tuple[Any, ...]:
    knots = geometry.knots if isinstance(geometry.knots, tuple) else (geometry.knots,)
    return (geometry.control_points, geometry.weights, *knots)


def _rebuild(template: Any, leaves: tuple[Any, ...]) -> Any:
    from ..core.curve import Curve
    from ..core.surface import Surface

    cp, w, *knots = leaves
    seams = getattr(template, "_seam", None)  # the template's known periodicity, if any
    if isinstance(template, Curve):
        return Curve._make(template.degree, knots[0], cp, w, seams=seams)
    return Surface._make(template.degrees, tuple(knots), cp, w, seams=seams)


_CACHE: OrderedDict[tuple[Any, ...], tuple[Any, ...]] = OrderedDict()
_CACHE_SIZE = 32


def compiled_objective(
    energy: Callable[[Any], Any],
    constraints: Sequence[Callable[[Any], Any]],
    geometry: Any,
) -> tuple[Callable[..., Any], Callable[..., Any]]:
    """Compiled ``(value_and_grad, residuals)`` of the augmented Lagrangian.

    ``value_and_grad(leaves, lam, mu, level=0)`` (``level``: the XLA
    optimization level, :class:`gnurbs.energy.compiled.Stage`) returns ``L_A`` and its gradient with
    respect to every leaf ``(control_points, weights, knots...)`` of a geometry
    shaped like ``geometry``; ``residuals(leaves)`` the stacked ``c``. The
    compiled functions depend only on the structure of ``energy``,
    ``constraints`` and the geometry (degrees and shapes), not on which entries
    are free, so repeated optimizations reuse them. A
    :class:`gnurbs.energy.Functional` is compiled in stages and cached by its
    structure (:mod:`gnurbs.energy.staging`); keyed constraints (point, normal,
    area) by their keys, with their targets as arguments; other energies and
    constraints by identity (a small LRU cache of 32 entries keeps them alive).

    Parameters
    ----------
    energy : callable
    constraints : sequence of callable
    geometry : Curve or Surface
        The structure (degrees, shapes) the compiled functions serve.

    Returns
    -------
    value_and_grad, residuals : callable
    """
    from ..energy.compose import Functional

    params = _params(constraints)
    cons_fns = _constraint_fns(constraints, geometry)
    res = functools.partial(_call_residuals, cons_fns[1], params)
    if isinstance(energy, Functional):
        return _fused(energy, constraints, params, geometry), res
    key = (id(energy), _constraint_key(constraints), _structure(geometry))
    hit = _CACHE.get(key)
    if hit is None:

        def objective(leaves: tuple[Any, ...], params: Any, lam: Any, mu: Any) -> Any:
            g = _rebuild(geometry, leaves)
            e = jnp.asarray(energy(g), dtype=jnp.float64).reshape(())
            if not constraints:
                return e
            c = residuals(constraints, g, params)
            return e + jnp.dot(lam, c) + 0.5 * mu * jnp.dot(c, c)

        hit = (Stage(jax.value_and_grad(objective), name="objective"), energy, tuple(constraints))
        _CACHE[key] = hit
        while len(_CACHE) > _CACHE_SIZE:
            _CACHE.popitem(last=False)
    _CACHE.move_to_end(key)
    full = hit[0]

    def vg_opaque(leaves: tuple[Any, ...], lam: Any, mu: Any, level: int = 0) -> Any:
        return full.run(level, leaves, params, lam, _scalar(mu))

    return vg_opaque, res


def _scalar(x: Any) -> Any:
    return np.asarray(x, dtype=np.float64)


def _fused(
    energy: Any, constraints: Sequence[Callable[[Any], Any]], params: Any, geometry: Any
) -> Callable[..., Any]:
    """``value_and_grad(leaves, lam, mu)`` of a Functional plus the penalty, one staged program.

    The penalty ``lam . c + (mu / 2) |c|^2`` is one more term of the
    functional (keyed by the constraints' keys, with ``(params, lam, mu)`` as
    its parameters), so least motion, the constraints and every non-integral
    energy term compile into a single program (:mod:`gnurbs.energy.staging`).
    """
    from ..energy.staging import Term, program

    cons = tuple(constraints)

    def penalty(g: Any, p: Any) -> Any:
        prm, lam, mu = p
        c = residuals(cons, g, prm)
        return jnp.dot(lam, c) + 0.5 * mu * jnp.dot(c, c)

    base = tuple(t for _, t in energy._terms)
    pkey = ("penalty", _constraint_key(cons))
    terms = base + ((Term(pkey, penalty, None, direct=True),) if cons else ())
    coefs = np.asarray([c for c, _ in energy._terms] + ([1.0] if cons else []), dtype=np.float64)
    prog = program(terms, geometry)

    def vg(leaves: tuple[Any, ...], lam: Any, mu: Any, level: int = 0) -> tuple[Any, Any]:
        g = _rebuild(geometry, leaves)
        now = base + (
            (Term(pkey, penalty, (params, lam, _scalar(mu)), direct=True),) if cons else ()
        )
        value, grads = prog.value_and_grad(jax.tree_util.tree_leaves(g), coefs, now, level)
        return value, _leaves(jax.tree_util.tree_unflatten(prog.treedef, grads))

    return vg


def _structure(geometry: Any) -> tuple[Any, ...]:
    from ..core.curve import Curve

    shapes = tuple(None if a is None else np.shape(a) for a in _leaves(geometry))
    degrees = (geometry.degree,) if isinstance(geometry, Curve) else tuple(geometry.degrees)
    return (type(geometry).__name__, degrees, shapes, jax.tree_util.tree_structure(geometry))


def _stage_key(constraints: Sequence[Any], geometry: Any) -> Any:
    # persistent only when every constraint is keyed (structural), never by identity
    if not all(_keyed(c) for c in constraints):
        return None
    return (_constraint_key(constraints), str(jax.tree_util.tree_structure(geometry)))


def _call_residuals(fn: Callable[..., Any], params: Any, leaves: Any) -> Any:
    return fn(leaves, params)


_CONS_CACHE: OrderedDict[tuple[Any, ...], tuple[Any, ...]] = OrderedDict()


def _constraint_fns(
    constraints: Sequence[Callable[[Any], Any]], geometry: Any
) -> tuple[Callable[..., Any], Callable[..., Any]]:
    """Compiled ``(penalty value_and_grad(leaves, params, lam, mu), residuals(leaves, params))``."""
    key = (_constraint_key(constraints), _structure(geometry))
    hit = _CONS_CACHE.get(key)
    if hit is None:

        def penalty(leaves: tuple[Any, ...], params: Any, lam: Any, mu: Any) -> Any:
            c = residuals(constraints, _rebuild(geometry, leaves), params)
            return jnp.dot(lam, c) + 0.5 * mu * jnp.dot(c, c)

        def res(leaves: tuple[Any, ...], params: Any) -> Any:
            return residuals(constraints, _rebuild(geometry, leaves), params)

        hit = (
            Stage(jax.value_and_grad(penalty), name="penalty"),
            Stage(res, name="residuals", key=_stage_key(constraints, geometry)),
            tuple(constraints),
        )
        _CONS_CACHE[key] = hit
        while len(_CONS_CACHE) > _CACHE_SIZE:
            _CONS_CACHE.popitem(last=False)
    _CONS_CACHE.move_to_end(key)
    return hit[0], hit[1]


_JAC_CACHE: OrderedDict[tuple[Any, ...], tuple[Any, ...]] = OrderedDict()


def compiled_jacobian(
    constraints: Sequence[Callable[[Any], Any]], geometry: Any
) -> Callable[..., Any]:
    """Compiled ``jacobian(leaves) -> tuple of d c / d leaf`` (reverse mode), cached.

    Each entry has shape ``(m, *leaf.shape)`` (``None`` for absent weights).
    Keyed constraints share it across parameters (targets are arguments).

    Parameters
    ----------
    constraints : sequence of callable
    geometry : Curve or Surface
        The structure (degrees, shapes) the compiled function serves.

    Returns
    -------
    callable
    """
    params = _params(constraints)
    key = (_constraint_key(constraints), _structure(geometry))
    hit = _JAC_CACHE.get(key)
    if hit is None:

        def jac(leaves: tuple[Any, ...], params: Any) -> Any:
            return jax.jacrev(lambda lv: residuals(constraints, _rebuild(geometry, lv), params))(
                leaves
            )

        hit = (
            Stage(jac, name="jacobian", key=_stage_key(constraints, geometry)),
            tuple(constraints),
        )
        _JAC_CACHE[key] = hit
        while len(_JAC_CACHE) > _CACHE_SIZE:
            _JAC_CACHE.popitem(last=False)
    _JAC_CACHE.move_to_end(key)
    fn = hit[0]
    return lambda leaves: fn(leaves, params)


def project(
    x: NDArray[np.float64],
    *,
    residual: Callable[[NDArray[np.float64]], NDArray[np.float64]],
    jacobian: Callable[[NDArray[np.float64]], NDArray[np.float64]],
    feasible: Callable[[NDArray[np.float64]], bool],
    ctol: float,
    max_steps: int = 8,
) -> tuple[NDArray[np.float64], float, int]:
    """Gauss-Newton projection onto ``c(x) = 0`` that keeps the hard constraints.

    Parameters
    ----------
    x : ndarray, shape (n_free,)
    residual : callable
        ``residual(x) -> c``, shape ``(m,)``.
    jacobian : callable
        ``jacobian(x) -> J``, shape ``(m, n_free)``.
    feasible : callable
        ``feasible(x) -> bool``: hard constraints hold.
    ctol : float
        Stop when ``|c|_inf <= ctol``.
    max_steps : int

    Returns
    -------
    x : ndarray
        The last accepted point.
    violation : float
        ``|c(x)|_inf`` there.
    n_steps : int
        Accepted steps.
    """
    c = np.asarray(residual(x), dtype=np.float64)
    viol = float(np.max(np.abs(c))) if c.size else 0.0
    n = 0
    for _ in range(max_steps):
        if viol <= ctol:
            break
        jm = np.asarray(jacobian(x), dtype=np.float64)
        y, *_ = np.linalg.lstsq(jm @ jm.T, c, rcond=1e-14)
        dx = -(jm.T @ y)
        accepted = False
        for t in (1.0, 0.5, 0.25, 0.125):
            xt = x + t * dx
            if not feasible(xt):
                continue
            ct = np.asarray(residual(xt), dtype=np.float64)
            vt = float(np.max(np.abs(ct)))
            if vt < viol:
                x, c, viol, accepted = xt, ct, vt, True
                break
        if not accepted:
            break
        n += 1
    return x, viol, n


def violation(constraints: Sequence[Callable[[Any], Any]], geometry: Any) -> float:
    """``|c(geometry)|_inf`` (0 without constraints).

    Parameters
    ----------
    constraints : sequence of callable
    geometry : Curve or Surface

    Returns
    -------
    float
    """
    if not constraints:
        return 0.0
    return float(np.max(np.abs(np.asarray(residuals(constraints, geometry)))))
