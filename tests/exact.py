"""Exact rational arithmetic references (tests only): fractions.Fraction everywhere."""

from __future__ import annotations

from fractions import Fraction

__all__ = ["F", "basis", "spline", "interpolate"]

F = Fraction


def basis(knots: list[Fraction], degree: int, i: int, u: Fraction) -> Fraction:
    """B-spline basis N_{i,p}(u) by the Cox-de Boor recursion, the last span closed."""
    if degree == 0:
        if knots[i] <= u < knots[i + 1]:
            return F(1)
        last = knots[-1]
        if u == last and knots[i] < knots[i + 1] == last:
            return F(1)
        return F(0)
    out = F(0)
    if knots[i + degree] != knots[i]:
        out += (u - knots[i]) / (knots[i + degree] - knots[i]) * basis(knots, degree - 1, i, u)
    if knots[i + degree + 1] != knots[i + 1]:
        out += (
            (knots[i + degree + 1] - u)
            / (knots[i + degree + 1] - knots[i + 1])
            * basis(knots, degree - 1, i + 1, u)
        )
    return out


def spline(knots: list[Fraction], degree: int, coefs: list[Fraction], u: Fraction) -> Fraction:
    """Scalar spline value sum_i c_i N_{i,p}(u)."""
    return sum((c * basis(knots, degree, i, u) for i, c in enumerate(coefs)), F(0))


def _solve(a: list[list[Fraction]], b: list[Fraction]) -> list[Fraction]:
    n = len(b)
    m = [row[:] + [bb] for row, bb in zip(a, b, strict=True)]
    for c in range(n):
        piv = next(r for r in range(c, n) if m[r][c] != 0)
        m[c], m[piv] = m[piv], m[c]
        for r in range(n):
            if r != c and m[r][c] != 0:
                fac = m[r][c] / m[c][c]
                m[r] = [x - fac * y for x, y in zip(m[r], m[c], strict=True)]
    return [m[i][n] / m[i][i] for i in range(n)]


def interpolate(knots: list[Fraction], degree: int, func) -> list[Fraction]:
    """Exact spline coefficients of ``func`` (known to lie in the spline space) by
    collocation at the Greville abscissae (Schoenberg-Whitney holds there)."""
    n = len(knots) - degree - 1
    if degree == 0:
        pts = [(knots[i] + knots[i + 1]) / 2 for i in range(n)]
    else:
        pts = [sum(knots[i + 1 : i + degree + 1], F(0)) / degree for i in range(n)]
    a = [[basis(knots, degree, j, u) for j in range(n)] for u in pts]
    return _solve(a, [func(u) for u in pts])
