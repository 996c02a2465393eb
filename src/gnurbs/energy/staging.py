"""Staged compilation of functionals: samples, integrands and their adjoint compiled apart.

XLA's compile time grows faster than linearly with the size of a program: the
value and gradient of the surface curvature variation compiled as one program
take about twice as long as its three natural pieces compiled separately. A
built-in energy is an integral ``sum_p w_p f(D_p)`` of an integrand ``f`` of
the derivatives ``D`` sampled at the quadrature nodes (Xie & Qin eq. 9-10), so
its value and gradient are computed in stages, each one jit-compiled on its
own and cached by *structure* (never by object identity):

* ``A``: the samples ``D(x)`` of the geometry ``x`` (one program per sampling:
  rule, derivative order, geometry shapes; shared by every energy using it);
* ``B``: ``sum_i c_i f_i(D)`` and its gradient with respect to ``D`` (one
  program per combination of integrands; the coefficients ``c_i`` are traced
  arguments, so changing them never recompiles);
* ``C``: the adjoint ``(dD/dx)^T dE/dD`` (one program per sampling);
* ``D``: the value and gradient of the terms that are not integrals
  (least motion, point curvature, user functions), with their parameters
  (reference geometry, targets) as traced arguments.

The result equals ``jax.value_and_grad`` of the whole functional to rounding
(the same operations, in the same order within each stage).

:func:`n_traces` counts the traces of these programs (a trace precedes every
compilation), so tests can check that an equal functional rebuilt from
scratch, or one with new coefficients, compiles nothing.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Callable, Hashable
from typing import Any, NamedTuple, TypeAlias

import jax
import jax.numpy as jnp
import numpy as np

from .compiled import Plan, PlanCall, Stage, compile_options, quiet

__all__ = ["integral", "n_traces", "compiler_options", "Integral", "Program", "program"]


class Integral(NamedTuple):
    """An integral term: ``integrand(sample(geometry))``, ``key`` naming the sampling.

    ``widen(n)``, when given, returns ``(key, sample)`` of the same sampling
    with derivatives up to order ``n`` (above the term's own ``order``); the
    integrand reads the lower orders of that data unchanged, so terms of one
    functional in the same ``family`` (same rule, different derivative
    orders) share one sampling.
    """

    key: Hashable
    sample: Callable[[Any], Any]
    integrand: Callable[[Any], Any]
    order: int = 0
    family: Hashable = None
    widen: Callable[[int], tuple[Hashable, Callable[[Any], Any]]] | None = None


class _Recorded:
    """Returned by :func:`integral` while a functional is being staged."""


RECORDED = _Recorded()

IntegralValue: TypeAlias = "jax.Array | _Recorded"
"""What :func:`integral` returns: the value, or a placeholder while a functional is staged."""
_LOCAL = threading.local()
_TRACES = [0]
_LOCK = threading.Lock()


def n_traces() -> int:
    """Number of staged programs traced so far in this process (each trace precedes a compile).

    Returns
    -------
    int
    """
    return _TRACES[0]


def _count() -> None:
    if quiet():  # a background re-optimization, not a new structure
        return
    with _LOCK:
        _TRACES[0] += 1


def compiler_options() -> dict[str, Any]:
    """XLA options of the optimized staged programs (:func:`.compiled.compile_options`).

    Stages compile at level 0 first and are re-optimized with these options
    once they are called repeatedly (:class:`.compiled.Stage`).

    Returns
    -------
    dict
        XLA option names to values (level 2).
    """
    return compile_options(2)


def integral(
    geometry: Any,
    key: Hashable,
    sample: Callable[[Any], Any],
    integrand: Callable[[Any], Any],
    *,
    order: int = 0,
    family: Hashable = None,
    widen: Callable[[int], tuple[Hashable, Callable[[Any], Any]]] | None = None,
) -> IntegralValue:
    """``integrand(sample(geometry))``, or record the term while a functional is staged.

    Parameters
    ----------
    geometry : Curve or Surface
        The geometry (concrete or traced).
    key : hashable
        Identifies ``sample`` (the same key must mean the same sampling).
    sample : callable
        ``sample(geometry)``: a pytree of arrays (derivatives and quadrature
        weights at the nodes).
    integrand : callable
        ``integrand(data)``: a scalar.
    order, family, widen
        As in :class:`Integral`.

    Returns
    -------
    jax.Array or placeholder
        The 0-d value; while a functional is staged, the placeholder ``RECORDED``.
    """
    parts = getattr(_LOCAL, "parts", None)
    if parts is not None:
        parts.append(Integral(key, sample, integrand, order, family, widen))
        return RECORDED
    return integrand(sample(geometry))


def record(fn: Callable[[Any], Any], geometry: Any) -> Integral | None:
    """The :class:`Integral` that ``fn(geometry)`` returns directly, or ``None``.

    ``fn`` is traced abstractly (``jax.eval_shape``): nothing is computed.

    Parameters
    ----------
    fn : callable
        A functional's implementation, ``fn(geometry)``.
    geometry : Curve or Surface
        A geometry of the structure to trace with.

    Returns
    -------
    Integral or None
        The one integral term ``fn`` returns, or ``None`` when its value is not a
        plain :func:`integral`.
    """
    found: list[bool] = []

    def probe(g: Any) -> Any:
        try:
            out = fn(g)
        except TypeError:  # the integral's value was used in arithmetic: not a plain integral
            out = None
        found.append(out is RECORDED)
        return jnp.zeros(())

    _LOCAL.parts = parts = []
    try:
        jax.eval_shape(probe, geometry)
    finally:
        _LOCAL.parts = None
    if found and found[0] and len(parts) == 1:
        return parts[0]
    return None


class Term(NamedTuple):
    """One term of a linear combination: ``coefficient * fn(geometry, params)``.

    ``key`` is hashable and structural: two terms with equal keys compute the
    same function of ``(geometry, params)``. ``direct=True`` says the term is
    not a plain :func:`integral` (least motion, a point's curvature, a
    penalty): it goes to the direct stage without the abstract trace that
    otherwise tells the two kinds apart (:func:`record`), so a process that
    loads its programs from the persistent store traces nothing for it.
    """

    key: Hashable
    fn: Callable[[Any, Any], Any]
    params: Any
    direct: bool = False


def _leaf_spec(geometry: Any) -> tuple[Any, tuple[Any, ...]]:
    leaves, treedef = jax.tree_util.tree_flatten(geometry)
    return treedef, tuple((np.shape(x), np.result_type(x).str) for x in leaves)


class Program:
    """Staged value (and gradient) of a linear combination of terms on one geometry structure."""

    def __init__(self, terms: tuple[Term, ...], template: Any) -> None:
        self.treedef = jax.tree_util.tree_structure(template)
        self.integrals: list[tuple[int, Integral, int]] = []  # (term, integral, sampling)
        self.direct: list[tuple[int, Term]] = []
        keys: list[Hashable] = []
        samplers: list[Callable[[Any], Any]] = []
        parts: list[tuple[int, Integral]] = []
        for i, t in enumerate(terms):
            part = None if t.direct else record(lambda g, t=t: t.fn(g, t.params), template)
            if part is None:
                self.direct.append((i, t))
            else:
                parts.append((i, part))
        for i, part in _widened(parts):
            if part.key not in keys:
                keys.append(part.key)
                samplers.append(part.sample)
            self.integrals.append((i, part, keys.index(part.key)))
        self.n_terms = len(terms)
        self._samplers = samplers

        spec = _leaf_spec(template)
        stages = [_sampling(k, s, spec) for k, s in zip(keys, samplers, strict=True)]
        skey = (tuple(t.key for t in terms), str(spec[0]))  # what the stages below compute

        def samples(leaves: Any) -> Any:
            g = jax.tree_util.tree_unflatten(self.treedef, leaves)
            return tuple(s(g) for s in samplers)

        def integrands(datas: Any, coefs: Any) -> Any:
            _count()
            total = jnp.zeros((), dtype=jnp.float64)
            for i, part, j in self.integrals:
                total = total + coefs[i] * part.integrand(datas[j])
            return total

        def direct(leaves: Any, coefs: Any, params: Any) -> Any:
            _count()
            g = jax.tree_util.tree_unflatten(self.treedef, leaves)
            total = jnp.zeros((), dtype=jnp.float64)
            for (i, t), p in zip(self.direct, params, strict=True):
                total = total + coefs[i] * jnp.asarray(t.fn(g, p), dtype=jnp.float64).reshape(())
            return total

        def whole(leaves: Any, coefs: Any, params: Any) -> Any:
            total = direct(leaves, coefs, params) if self.direct else 0.0
            if self.integrals:
                total = total + integrands(samples(leaves), coefs)
            return total

        self._stages = stages
        self._integrands = Stage(jax.value_and_grad(integrands), name="integrands", key=skey)
        self._direct = Stage(jax.value_and_grad(direct), name="direct", key=skey)
        self._value = Stage(whole, name="value", key=skey)
        # the stages of value_and_grad, in the order of their indices in the stored plan
        order = [x for st in stages for x in (st.samples, st.adjoint)]
        self._plan = Plan([*order, self._integrands, self._direct], name="vg", key=skey)

    def _params(self, terms: tuple[Term, ...]) -> tuple[Any, ...]:
        return tuple(terms[i].params for i, _ in self.direct)

    def value(self, leaves: Any, coefs: Any, terms: tuple[Term, ...], level: int = 0) -> jax.Array:
        """The value (one compiled program, no gradient; ``level``: :class:`.compiled.Stage`).

        Parameters
        ----------
        leaves : sequence of array
            The geometry's pytree leaves (control points, weights, knots).
        coefs : array_like, shape (n_terms,)
            The terms' coefficients.
        terms : tuple of Term
            The terms, whose ``params`` are passed to the direct stage.
        level : int, default 0
            XLA optimization level (0 compiles fast, 2 runs fast).

        Returns
        -------
        jax.Array, shape ()
        """
        return self._value.run(level, leaves, coefs, self._params(terms))

    def value_and_grad(
        self, leaves: Any, coefs: Any, terms: tuple[Term, ...], level: int = 0
    ) -> tuple[jax.Array, list[jax.Array]]:
        """``(value, gradient leaves)``; the gradient has the structure of ``leaves``.

        ``level`` is the XLA optimization level of the executables
        (:class:`.compiled.Stage`: 0 compiles fast, 2 runs fast).

        Parameters
        ----------
        leaves : sequence of array
            The geometry's pytree leaves.
        coefs : array_like, shape (n_terms,)
            The terms' coefficients.
        terms : tuple of Term
            The terms (their ``params``).
        level : int, default 0
            XLA optimization level.

        Returns
        -------
        value : jax.Array, shape ()
        gradient : list of jax.Array
            One array per leaf, of the leaf's shape.
        """
        params = self._params(terms)
        call = self._plan.begin(level, (leaves, coefs, params))  # the first call: loads at once
        if call is None:
            return self._value_and_grad(self._plan.stages, level, leaves, coefs, params)
        try:
            out = self._value_and_grad(call, level, leaves, coefs, params)
        except BaseException:
            call.finish(store=False)
            raise
        call.finish()
        return out

    def _value_and_grad(
        self, run: PlanCall | tuple[Stage, ...], level: int, leaves: Any, coefs: Any, params: Any
    ) -> tuple[jax.Array, list[jax.Array]]:
        """:meth:`value_and_grad` by ``run``: the plan's stages, or a call recording them."""

        def stage(i: int, *args: Any) -> Any:
            if isinstance(run, PlanCall):
                return run.run(i, level, *args)
            return run[i].run(level, *args)

        n = len(self._stages)
        value: Any = 0.0
        grads: list[Any] | None = None
        if self.integrals:
            datas = tuple(stage(2 * j, leaves) for j in range(n))
            value, cot = stage(2 * n, datas, coefs)
            for j, c in enumerate(cot):
                g = stage(2 * j + 1, leaves, c)
                grads = list(g) if grads is None else [a + b for a, b in zip(grads, g, strict=True)]
        if self.direct:
            vd, gd = stage(2 * n + 1, leaves, coefs, params)
            value = vd if not self.integrals else value + vd
            grads = list(gd) if grads is None else [a + b for a, b in zip(grads, gd, strict=True)]
        assert grads is not None
        return value, grads


def _widened(parts: list[tuple[int, Integral]]) -> list[tuple[int, Integral]]:
    """Each widenable integral sampled at the highest order its family needs."""
    top: dict[Hashable, int] = {}
    for _, p in parts:
        if p.widen is not None:
            top[p.family] = max(top.get(p.family, p.order), p.order)
    out = []
    for i, p in parts:
        if p.widen is not None and top[p.family] > p.order:
            key, sample = p.widen(top[p.family])
            p = p._replace(key=key, sample=sample)
        out.append((i, p))
    return out


class _Sampling(NamedTuple):
    samples: Stage
    adjoint: Stage


_SAMPLINGS: OrderedDict[Hashable, _Sampling] = OrderedDict()


def _sampling(key: Hashable, sample: Callable[[Any], Any], spec: Any) -> _Sampling:
    """Compiled samples and their adjoint, shared by every functional using the sampling."""
    full = (key, spec)
    with _LOCK:
        hit = _SAMPLINGS.get(full)
        if hit is not None:
            _SAMPLINGS.move_to_end(full)
            return hit
    treedef = spec[0]

    def samples(leaves: Any) -> Any:
        _count()
        return sample(jax.tree_util.tree_unflatten(treedef, leaves))

    def adjoint(leaves: Any, cot: Any) -> Any:
        _count()
        return jax.vjp(samples, leaves)[1](cot)[0]

    skey = (key, str(treedef))
    out = _Sampling(
        Stage(samples, name="samples", key=skey), Stage(adjoint, name="adjoint", key=skey)
    )
    with _LOCK:
        _SAMPLINGS[full] = out
        while len(_SAMPLINGS) > _PROGRAMS_SIZE:
            _SAMPLINGS.popitem(last=False)
    return out


_PROGRAMS: OrderedDict[Hashable, Program] = OrderedDict()
_PROGRAMS_SIZE = 64


def program(terms: tuple[Term, ...], geometry: Any) -> Program:
    """The cached :class:`Program` of ``terms`` on geometries shaped like ``geometry``.

    The cache key is the terms' structural keys and the geometry's pytree
    structure and leaf shapes: coefficients and parameters are arguments.

    Parameters
    ----------
    terms : tuple of Term
    geometry : Curve or Surface
        Its structure and leaf shapes select the program.

    Returns
    -------
    Program
        Shared by every call with the same key (64 programs kept, least recently
        used dropped).
    """
    key = (tuple(t.key for t in terms), _leaf_spec(geometry))
    with _LOCK:
        hit = _PROGRAMS.get(key)
        if hit is not None:
            _PROGRAMS.move_to_end(key)
            return hit
    prog = Program(terms, geometry)
    with _LOCK:
        _PROGRAMS[key] = prog
        while len(_PROGRAMS) > _PROGRAMS_SIZE:
            _PROGRAMS.popitem(last=False)
    return prog


def option_key(options: dict[str, Any]) -> Hashable | None:
    """A hashable, content-based key of keyword options (``None`` if one is not hashable).

    Parameters
    ----------
    options : dict
        Keyword options of a functional (rules and arrays keyed by their bytes).

    Returns
    -------
    tuple or None
        Sorted ``(name, value)`` pairs, or ``None`` when a value is not hashable.
    """
    from .quadrature import Rule

    items = []
    for k, v in sorted(options.items()):
        if isinstance(v, Rule):
            v = ("rule", v.nodes.tobytes(), v.weights.tobytes())
        elif isinstance(v, np.ndarray):
            v = ("array", v.shape, v.tobytes())
        try:
            hash(v)
        except TypeError:
            return None
        items.append((k, v))
    return tuple(items)


def rule_key(rule: Any) -> Hashable:
    """Content key of a quadrature rule.

    Parameters
    ----------
    rule : Rule

    Returns
    -------
    tuple of bytes
        The nodes' and weights' bytes.
    """
    return (rule.nodes.tobytes(), rule.weights.tobytes())
