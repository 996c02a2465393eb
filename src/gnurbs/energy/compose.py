"""Composable functionals: sums and scalar multiples (user integrands: :mod:`.custom`).

A :class:`Functional` maps a geometry (a :class:`~gnurbs.Curve` or
:class:`~gnurbs.Surface`) to a scalar and is differentiable with JAX. The
built-in energies of :mod:`gnurbs.energy` are :class:`Primitive` functionals:
calling one with a geometry returns its value (a float on the host, a traced
scalar inside ``jax.grad``/``jit``), keyword options included
(``curvature_energy(c, measure="arc_length")``), and ``.using(...)`` fixes
options to give a functional for composition. Sums and scalar multiples of
functionals are functionals (Xie & Qin, Sec. 3: energies as weighted
combinations of primitives).

Examples
--------
>>> import numpy as np
>>> import gnurbs
>>> from gnurbs import energy
>>> c = gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]])
>>> f = 1.0 * energy.derivative_energy.using(order=2) + 0.5 * energy.arc_length.using(n_gauss=30)
>>> exact = 16.0 + 0.5 * (np.sqrt(2) + np.arcsinh(1))  # int |c''|^2 = 16; arc length
>>> bool(abs(f(c) - exact) < 1e-12)
True

A user-defined functional from its integrand (here ``int |c'|^4 du``), given the
derivatives evaluated at the quadrature nodes:

>>> import jax.numpy as jnp
>>> quartic = energy.register(lambda s: jnp.sum(s.ders[1] ** 2, -1) ** 2, n_derivs=1,
...                           name="speed4")
>>> bool(abs(quartic(c) - 448 / 15) < 1e-12)  # int_0^1 (4 + (2 - 4u)^2)^2 du
True
>>> g = quartic + 2.0 * energy.arc_length.using(n_gauss=30)  # registered functionals compose too
>>> bool(abs(g(c) - 448 / 15 - 2 * (np.sqrt(2) + np.arcsinh(1))) < 1e-12)
True
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any

import jax
import numpy as np

from .._config import require_x64
from .._errors import ParameterError
from .._guards import MAX_DERIVATIVE_ORDER, MAX_QUADRATURE_POINTS, bounded_int
from ..core.curve import Curve
from ..core.surface import Surface
from ..core.validation import is_traced
from .staging import Term, option_key, program

__all__ = ["Functional", "Primitive"]


def _to_float(x: Any) -> Any:
    if is_traced(x):
        return x
    return float(np.asarray(x))


def _opaque(fn: Callable[[Any], Any]) -> Term:
    # a user function: only the same object is known to compute the same thing
    return Term(("fn", id(fn), fn), lambda g, _p, fn=fn: fn(g), ())


class Functional:
    """A scalar, differentiable functional of a geometry.

    Parameters
    ----------
    fn : callable
        ``fn(geometry) -> scalar``, written with ``jax.numpy``.
    name : str
        Used in ``repr``.
    requires : tuple of (str, str)
        ``(kind, term name)`` pairs, ``kind`` ``"curve"``, ``"surface"`` or ``"any"``: the
        geometry every call is checked against (a surface energy applied to a
        curve raises :class:`~gnurbs.ParameterError` naming ``geometry``).

    Notes
    -----
    A functional is a linear combination ``sum_i c_i T_i`` of terms. Host calls
    (:meth:`__call__` and :meth:`value_and_grad` on concrete geometries) are
    compiled in stages (:mod:`gnurbs.energy.staging`) and cached by the terms'
    structure and the geometry's shapes, with the coefficients as arguments: a
    functional rebuilt from the same built-ins and options, or with other
    coefficients, reuses the compiled code. Terms made from an arbitrary
    ``fn`` are identified by the function object.
    """

    def __init__(
        self,
        fn: Callable[[Any], Any],
        *,
        name: str = "functional",
        terms: tuple[tuple[float, Term], ...] | None = None,
        requires: tuple[tuple[str, str], ...] = (),
    ) -> None:
        self._fn = fn
        self.name = name
        self._requires = requires
        self._terms: tuple[tuple[float, Term], ...] = (
            ((1.0, _opaque(fn)),) if terms is None else terms
        )

    @classmethod
    def _from_terms(
        cls,
        terms: tuple[tuple[float, Term], ...],
        name: str,
        requires: tuple[tuple[str, str], ...] = (),
    ) -> Functional:
        def fn(geometry: Any) -> Any:
            total: Any = 0.0
            for c, t in terms:
                total = total + c * t.fn(geometry, t.params)
            return total

        return cls(fn, name=name, terms=terms, requires=requires)

    def _check(self, geometry: Any) -> None:
        """A :class:`~gnurbs.ParameterError` unless ``geometry`` is a geometry this applies to."""
        if not self._requires:
            return  # a user's function: any pytree it accepts
        if not isinstance(geometry, Curve | Surface):
            raise ParameterError(
                f"geometry of {self.name} must be a gnurbs Curve or Surface: got "
                f"{type(geometry).__name__}"
            )
        got = "curve" if isinstance(geometry, Curve) else "surface"
        for kind, term in self._requires:
            if kind not in (got, "any"):
                raise ParameterError(
                    f"geometry: {term} is a {kind} energy, it does not apply to a {got} "
                    f"({type(geometry).__name__} of dimension {geometry.dim})"
                )

    def _program(self, geometry: Any) -> tuple[Any, Any, tuple[Term, ...], Any]:
        terms = tuple(t for _, t in self._terms)
        coefs = np.asarray([c for c, _ in self._terms], dtype=np.float64)
        leaves = jax.tree_util.tree_leaves(geometry)
        return program(terms, geometry), leaves, terms, coefs

    def __call__(self, geometry: Any) -> float | jax.Array:
        """Value at ``geometry`` (a float on the host, traced inside JAX transformations)."""
        require_x64()  # every energy traces: never silently float32
        self._check(geometry)
        if _traced_geometry(geometry):
            return self._fn(geometry)
        prog, leaves, terms, coefs = self._program(geometry)
        return _to_float(prog.value(leaves, coefs, terms))

    def value_and_grad(self, geometry: Any, *, optimized: bool = False) -> tuple[jax.Array, Any]:
        """``(value, gradient)``; the gradient is geometry-shaped (knots included).

        Compiled on first use for each structure of functional and geometry
        (staged, cached by structure: see the class notes), at XLA's fast-compile
        level; ``optimized=True`` uses the optimized executables (slower to
        compile, about 3x faster to run: for loops of many evaluations; the two
        agree to rounding, see :class:`gnurbs.energy.compiled.Stage`).

        Parameters
        ----------
        geometry : Curve or Surface
            Concrete or traced, of a kind this functional applies to.
        optimized : bool, default False
            Use the optimized executables.

        Returns
        -------
        value : jax.Array, shape ()
        gradient : Curve or Surface
            The derivative of ``value`` with respect to each leaf (control points,
            weights, knots), in a geometry of ``geometry``'s structure.
        """
        require_x64()
        self._check(geometry)
        if _traced_geometry(geometry):
            return jax.value_and_grad(self._fn)(geometry)
        prog, leaves, terms, coefs = self._program(geometry)
        value, grads = prog.value_and_grad(leaves, coefs, terms, 2 if optimized else 0)
        return value, jax.tree_util.tree_unflatten(prog.treedef, grads)

    def __repr__(self) -> str:
        return f"Functional({self.name})"

    # -- algebra --
    def __add__(self, other: Any) -> Functional:
        if isinstance(other, int | float) and other == 0:
            return self  # sum() starts from 0
        if not isinstance(other, Functional):
            return NotImplemented
        return Functional._from_terms(
            self._terms + other._terms,
            f"{self.name} + {other.name}",
            self._requires + other._requires,
        )

    __radd__ = __add__

    def __mul__(self, scale: Any) -> Functional:
        if isinstance(scale, Functional) or not np.ndim(scale) == 0:
            return NotImplemented
        if is_traced(scale):
            f = self._fn
            return Functional(
                lambda x: scale * f(x), name=f"scaled ({self.name})", requires=self._requires
            )
        c = float(scale)
        terms = tuple((c * a, t) for a, t in self._terms)
        return Functional._from_terms(terms, f"{scale!r} * ({self.name})", self._requires)

    __rmul__ = __mul__

    def __truediv__(self, scale: Any) -> Functional:
        return self * (1.0 / scale)

    def __neg__(self) -> Functional:
        return self * -1.0

    def __sub__(self, other: Any) -> Functional:
        if not isinstance(other, Functional):
            return NotImplemented
        return self + (-other)


def _traced_geometry(geometry: Any) -> bool:
    return is_traced(*jax.tree_util.tree_leaves(geometry))


def _check_options(options: dict[str, Any]) -> None:
    """The documented limits of ``n_gauss`` (``MAX_QUADRATURE_POINTS``) and ``order``
    (``MAX_DERIVATIVE_ORDER``), before any tracing."""
    if "order" in options:
        bounded_int(
            options["order"],
            "order",
            low=0,
            high=MAX_DERIVATIVE_ORDER,
            limit_name="MAX_DERIVATIVE_ORDER",
        )
    if options.get("n_gauss") is not None:
        bounded_int(
            options["n_gauss"],
            "n_gauss",
            low=1,
            high=MAX_QUADRATURE_POINTS,
            limit_name="MAX_QUADRATURE_POINTS",
        )


def _primitive_term(impl: Callable[..., Any], name: str, options: dict[str, Any]) -> Term:
    okey = option_key(options)
    fn = functools.partial(impl, **options)
    if okey is None:
        return _opaque(fn)
    key = ("primitive", impl, okey)  # impl: a module-level function (or a registered one)
    return Term(key, lambda g, _p, fn=fn: fn(g), ())


class Primitive(Functional):
    """A built-in functional with keyword options.

    ``primitive(geometry, **options)`` evaluates ``impl(geometry, **options)``;
    options are the keyword-only parameters of ``impl`` (its signature is
    shown by ``help``). ``primitive.using(**options)`` returns the functional
    with those options fixed. Host calls are compiled and cached by the
    options' values (not by object identity). ``kind`` (``"curve"``,
    ``"surface"`` or None for both) is checked on every call, and ``n_gauss``
    against ``MAX_QUADRATURE_POINTS`` (docs/limits.md) when it is given.
    """

    def __init__(self, impl: Callable[..., Any], *, name: str, kind: str | None = None) -> None:
        requires = (("any" if kind is None else kind, name),)
        super().__init__(
            impl, name=name, terms=((1.0, _primitive_term(impl, name, {})),), requires=requires
        )
        self._impl = impl
        functools.update_wrapper(self, impl)

    def __call__(self, geometry: Any, /, **options: Any) -> float | jax.Array:
        require_x64()
        self._check(geometry)
        if _traced_geometry(geometry):
            _check_options(options)
            return self._impl(geometry, **options)
        if not options:
            return super().__call__(geometry)
        return self.using(**options)(geometry)

    def using(self, **options: Any) -> Functional:
        """The functional with ``options`` fixed (checked now against the signature).

        Parameters
        ----------
        **options
            Keyword options of the implementation (``n_gauss``, ``measure``,
            ``rule``, ...); ``n_gauss`` and ``order`` are checked against their
            limits now (docs/limits.md).

        Returns
        -------
        Functional
            The same functional with the options bound.

        Raises
        ------
        ParameterError
            For an unknown option or a value past its limit.
        """
        import inspect

        params = inspect.signature(self._impl).parameters
        for k in options:
            if k not in params or params[k].kind is not inspect.Parameter.KEYWORD_ONLY:
                raise ParameterError(
                    f"{self.name} has no option {k!r}: options are "
                    f"{[p for p in params if params[p].kind.name == 'KEYWORD_ONLY']}"
                )
        _check_options(options)
        opts = ", ".join(f"{k}={v!r}" for k, v in options.items())
        term = _primitive_term(self._impl, self.name, options)
        return Functional(
            functools.partial(self._impl, **options),
            name=f"{self.name}({opts})",
            terms=((1.0, term),),
            requires=self._requires,
        )

    def __repr__(self) -> str:
        return f"Primitive({self.name})"
