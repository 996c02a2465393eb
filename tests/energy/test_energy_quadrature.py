"""Quadrature rules, the end-singular case of Xie & Qin Fig. 3, zero-length spans."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import pytest

import gnurbs
from gnurbs import ParameterError, energy
from gnurbs.energy import quadrature as q


@pytest.mark.parametrize("n", [1, 2, 5, 9])
def test_gauss_exact_for_degree_2n_minus_1(n):
    r = q.gauss_legendre(n)
    for k in range(2 * n):
        assert np.sum(r.weights * r.nodes**k) == pytest.approx(1 / (k + 1), rel=1e-14)


def test_simpson_exact_for_cubics_and_samples_ends():
    r = q.simpson(4)
    assert r.nodes[0] == 0.0 and r.nodes[-1] == 1.0
    for k in range(4):
        assert np.sum(r.weights * r.nodes**k) == pytest.approx(1 / (k + 1), rel=1e-14)


def test_fig3_singular_at_span_ends():
    """Integrand singular at both ends of the span: Gauss converges slowly, the fallbacks do not.

    ``int_0^1 x^-1/2 + (1 - x)^-1/2 dx = 4`` and ``int_0^1 (x (1 - x))^-1/2 dx = pi``.
    """
    f = lambda x: x**-0.5 + (1 - x) ** -0.5  # noqa: E731
    g = q.gauss_legendre(8)
    assert abs(np.sum(g.weights * f(g.nodes)) - 4) > 1e-2
    r = q.graded(8, 16)
    assert abs(np.sum(r.weights * f(r.nodes)) - 4) < 1e-6
    assert abs(q.adaptive(f, 0.0, 1.0, tol=1e-10) - 4) < 1e-10
    h = lambda x: (x * (1 - x)) ** -0.5  # noqa: E731
    assert abs(q.adaptive(h, 0.0, 1.0, tol=1e-10) - np.pi) < 1e-10


def test_adaptive_meets_tol_at_the_singularities():
    """Global error control with extrapolation (QUADPACK's QAGS strategy): the result is within
    ``tol`` of scipy.integrate.quad (QUADPACK's own QAGS) on singular, peaked and oscillating
    integrands, with the number of calls bounded (the earlier local rule made 661,035 calls for
    ``x^-1/2 + (1-x)^-1/2``; global bisection without extrapolation 351 calls, 4e-8 off)."""
    from scipy import integrate

    cases = [
        lambda x: x**-0.5 + (1 - x) ** -0.5,  # both ends singular (Fig. 3): 4
        lambda x: np.log(x) ** 2,  # log singular at 0: 2
        lambda x: np.log(x) / np.sqrt(x),  # -4
        lambda x: x**-0.9,  # 10: a strong singularity, slowly convergent without extrapolation
        lambda x: 1.0 / (1e-4 + (x - 0.3) ** 2),  # a sharp peak inside the interval
        lambda x: np.cos(40 * x) * np.exp(x),  # smooth, oscillating
        lambda x: np.abs(x - 1 / 3),  # a kink
    ]
    for f in cases:
        calls = [0]

        def counted(x, f=f, calls=calls):
            calls[0] += 1
            return f(x)

        want = integrate.quad(f, 0.0, 1.0, epsabs=1e-13, epsrel=1e-13, limit=500, points=[0.3])[0]
        assert abs(q.adaptive(counted, 0.0, 1.0, tol=1e-10) - want) < 1e-10
        assert calls[0] < 500, calls[0]
    # closed form: int_0^1 x^-0.99 dx = 100 (scipy's quad reports roundoff trouble here)
    assert abs(q.adaptive(lambda x: x**-0.99, 0.0, 1.0, tol=1e-8) - 100.0) < 1e-8
    with pytest.raises(ParameterError, match=r"max_intervals=10 intervals"):
        q.adaptive(lambda x: np.sign(np.sin(1e4 * x)), 0.0, 1.0, max_intervals=10)
    with pytest.raises(ParameterError, match="max_intervals"):
        q.adaptive(np.sin, 0.0, 1.0, max_intervals=0)
    with pytest.raises(ParameterError, match="tol"):
        q.adaptive(np.sin, 0.0, 1.0, tol=float("nan"))


def test_adaptive_refuses_a_divergent_integral():
    """int_0^1 dx / x diverges: each level of bisection adds about log 2. The earlier code
    accepted the intervals max_depth deep and returned about 44 log 2 = 30.5 silently."""
    with pytest.raises(ParameterError, match=r"max_depth=44 bisections deep"):
        q.adaptive(lambda x: 1.0 / x, 0.0, 1.0)
    with pytest.raises(ParameterError, match=r"max_depth=10 bisections deep"):
        q.adaptive(lambda x: 1.0 / x, 0.0, 1.0, max_depth=10)
    for bad in (-1, 1075, 2.5, True):
        with pytest.raises(ParameterError, match="max_depth"):
            q.adaptive(np.sin, 0.0, 1.0, max_depth=bad)


def test_wynn_epsilon_sums_a_series_to_its_limit():
    """The epsilon algorithm on partial sums of sum (-1)^k / (k + 1) (limit log 2, error of
    the partial sums ~1/n) and of a geometric-like sequence (limit known): Wynn 1956."""
    partial = np.cumsum([(-1) ** k / (k + 1) for k in range(12)]).tolist()
    value, err = q._wynn_epsilon(partial)
    assert abs(partial[-1] - np.log(2)) > 1e-2
    assert abs(value - np.log(2)) < 1e-8 and err < 1e-6  # six orders better than the last sum
    seq = [2.0 - 0.7**n + 0.1 * 0.3**n for n in range(10)]
    assert abs(q._wynn_epsilon(seq)[0] - 2.0) < 1e-12


def test_fig3_case_through_a_registered_functional():
    """A user integrand singular at the span ends of a line, integrated with a graded rule."""
    line = gnurbs.Curve(1, [0, 0, 1, 1], [[0.0, 0.0], [1.0, 0.0]])
    f = energy.register(
        lambda s: (s.ders[0][..., 0] * (1 - s.ders[0][..., 0])) ** -0.5, n_derivs=0, name="fig3"
    )
    assert abs(f(line, n_gauss=8) - np.pi) > 1e-2  # plain Gauss is poor
    assert f(line, rule=q.graded(8, 18)) == pytest.approx(np.pi, abs=1e-6)


def test_integrate_traced_breaks_and_zero_pieces():
    import jax

    breaks = jnp.array([0.0, 0.3, 0.3, 1.0])  # a zero-length piece
    val = q.integrate(lambda t: t**3, breaks, q.gauss_legendre(2), jnp)
    assert float(val) == pytest.approx(0.25, rel=1e-14)
    g = jax.grad(lambda b: q.integrate(lambda t: t**3, b, q.gauss_legendre(2), jnp))(breaks)
    np.testing.assert_allclose(g, [0.0, 0.0, 0.0, 1.0], atol=1e-14)  # d/db int_0^b t^3 = b^3


def test_zero_length_spans_contribute_nothing():
    # the same cubic with and without a doubled, then tripled, interior knot
    c = gnurbs.Curve(3, [0, 0, 0, 0, 1, 1, 1, 1], [[0, 0], [1, 1], [2, 1.5], [3, 1]])
    from energy_helpers import insert_knot

    c2 = insert_knot(insert_knot(c, 0.4), 0.4)
    ref = energy.curvature_energy(c, n_gauss=16)
    assert energy.curvature_energy(c2, n_gauss=16) == pytest.approx(ref, rel=1e-12)
    c3 = insert_knot(c2, 0.4)  # multiplicity 3 = degree: two zero-length spans
    assert energy.curvature_energy(c3, n_gauss=16) == pytest.approx(ref, rel=1e-12)


def test_bad_options():
    from gnurbs import ParameterError

    with pytest.raises(ParameterError, match="n_gauss"):
        q.gauss_legendre(0)
    with pytest.raises(ParameterError, match="even"):
        q.simpson(3)
    c = gnurbs.Curve(1, [0, 0, 1, 1], [[0.0, 0.0], [1.0, 0.0]])
    with pytest.raises(ParameterError, match="measure"):
        energy.arc_length(c, measure="area")
    with pytest.raises(ParameterError, match="option"):
        energy.arc_length.using(bogus=1)


def test_rule_sizes_are_bounded_before_allocation():
    """Issue 13 item 6: each count has its documented limit (docs/limits.md), plain numbers."""
    from gnurbs import ArgumentTypeError, ParameterError
    from gnurbs._guards import MAX_GRADED_LEVELS, MAX_QUADRATURE_POINTS, MAX_SIMPSON_INTERVALS

    assert q.gauss_legendre(MAX_QUADRATURE_POINTS).n_points == 64
    with pytest.raises(ParameterError, match=r"n_gauss must be <= 64 .*: got 65"):
        q.gauss_legendre(65)
    assert q.graded(2, MAX_GRADED_LEVELS).n_points == 2 * (2 * 64 + 2)
    with pytest.raises(ParameterError, match=r"n_levels must be <= 64 .*: got 1000000000"):
        q.graded(4, 10**9)
    with pytest.raises(ParameterError, match=r"ratio must lie in \(0, 1\): got 1.5"):
        q.graded(4, 2, ratio=1.5)
    with pytest.raises(ParameterError, match="ratio must be a real number"):
        q.graded(4, 2, ratio="x")  # type: ignore[arg-type]
    assert q.simpson(MAX_SIMPSON_INTERVALS).n_points == 4097
    with pytest.raises(ParameterError, match=r"n_intervals must be <= 4096 .*: got 4098"):
        q.simpson(4098)
    c = gnurbs.Curve(1, [0, 0, 1, 1], [[0.0, 0.0], [1.0, 0.0]])
    with pytest.raises(ParameterError, match=r"order must be <= 64 .*: got 1000000000"):
        energy.derivative_energy(c, order=10**9)
    with pytest.raises(ParameterError, match=r"order must be <= 64"):
        energy.derivative_energy.using(order=65)
    with pytest.raises(ArgumentTypeError, match="surface must be a gnurbs.Surface: got Curve"):
        energy.gaussian_curvature(c, 0.5, 0.5)  # type: ignore[arg-type]
    with pytest.raises(ArgumentTypeError, match="reference must be a gnurbs.Curve or"):
        energy.least_motion(None)
    with pytest.raises(ArgumentTypeError, match="geometry must be a gnurbs.Curve or"):
        energy.measure(energy.arc_length, "x")
    with pytest.raises(ParameterError, match="arc_length is a curve energy"):
        energy.measure(energy.arc_length, gnurbs.sphere([0, 0, 0], 1.0))
