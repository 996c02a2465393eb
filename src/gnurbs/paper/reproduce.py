"""``gnurbs reproduce``: the experiments of Taheri et al. Section 4 (Tables 1-2, Figs 4, 9-14).

Setup as the paper states it: the exact quadratic rational quarter circle of
eq. 35 (:func:`gnurbs.domains.quarter_circle`), 100 samples uniform in the
parameter (``linspace(0, 1, 100)``), end control values interpolating the
height, the relative L2 error of eq. 52 over arc length (denominator
``int z dGamma`` as printed; the ``sqrt(int z^2)`` variant is reported as
``*_root``).

The height's argument. Eq. 53-54 write ``phi = (pi/2) xi``, but the exact
rational arc is not parameterized by angle. Two readings are computed:

* ``phi="angle"``: the true polar angle ``atan2(y, x)`` of ``C(xi)``;
* ``phi="parameter"``: ``phi = (pi/2) xi``.

Only the polar angle reproduces Table 1 (with ``phi = (pi/2) xi`` the helix
height is linear in ``xi`` and every fit of degree >= 3 is exact) and Fig.
11. Table 2's NURBS column is reproduced (to 0.1 %) only with a much larger
``alpha`` than the ``alpha = 20`` of Fig. 12, e.g. ``--alpha 400``; the
default runs both ``alpha = 20`` (stated) and ``alpha = 400`` (the value found
to reproduce it; see the project note).

Keys of ``--json`` (all errors are eq. 52 unless ``*_root``)::

    table1: [{degree, n_ctrl, n_weights, r_bezier, gr_bezier, error_ratio,
              paper_r_bezier, paper_gr_bezier, ratio_r_bezier, ratio_gr_bezier,
              r_bezier_root, gr_bezier_root, gr_weights, gr_iterations,
              gr_converged}]
    table2: [{degree, n_ctrl, alpha, nurbs, gnurbs, gnurbs_ma, ma_strategy,
              selected, remark, paper_nurbs, paper_gnurbs, ratio_nurbs,
              ratio_gnurbs, nurbs_root, gnurbs_root, min_weight, iterations,
              converged}]
    fig11: {levels: [{spans, n_ctrl, nurbs, gnurbs, gnurbs_ma, selected,
            remark}], rate_nurbs,
            rate_gnurbs, rate_{nurbs,gnurbs}_n_ctrl, rate_{nurbs,gnurbs}_h,
            rate_{nurbs,gnurbs}_h_finest, paper_rate_nurbs, paper_rate_gnurbs,
            ratio_rate_nurbs, ratio_rate_gnurbs}
    fig4: {weights, exact, paper, ratio}
    setup: {...}; variants: {"<experiment>[<setting>]": same structure}

``gnurbs`` is the eq. 52 error of the 1st-GNURBS fit selected by the fitting
objective a user has, the sum of squared residuals over the samples (eq. 36),
between Ma's method followed by the nonlinear polish and Ma's method alone;
``selected`` names it, ``remark`` (``None`` when they agree) says when the eq.
52 error against the exact height would have chosen the other one; the
selection never looks at that error. ``gnurbs_ma`` is Ma's linear method alone.

Rates. The paper does not say how its Fig. 11 rates are measured.
``rate_nurbs`` / ``rate_gnurbs`` are the slopes of ``log error`` against
``log n_ctrl`` between the two finest levels (with levels 1..32 spans this
gives 3.27 / 4.25, the paper's 3.3 / 4.3); ``*_n_ctrl`` is the least-squares
slope over all levels, ``*_h`` the slope against ``log spans`` (``h = 1 /
spans``; asymptotically ``p + 1 = 3`` for NURBS and ``p + 2 = 4`` for GNURBS),
``*_h_finest`` the latter between the two finest levels.
"""

from __future__ import annotations

import argparse
import json
import math
from collections.abc import Callable
from fractions import Fraction
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .._guards import MAX_ELEVATION, atomic_write, bounded_int
from ..domains import quarter_circle

__all__ = [
    "add_parser",
    "run",
    "table1",
    "table2",
    "fig11",
    "fig4",
    "polar_angle",
    "parameter_angle",
    "helix",
    "rapid",
    "PAPER",
]

PAPER: dict[str, Any] = {
    "table1": {
        2: (2.41e-2, 2.41e-2),
        3: (1.50e-4, 1.50e-4),
        4: (1.50e-4, 1.23e-6),
        5: (2.30e-6, 1.10e-8),
    },
    "table2": {
        2: (6.86e-2, 7.43e-3),
        3: (5.35e-2, 5.46e-3),
        4: (6.27e-2, 4.38e-3),
        5: (5.48e-2, 1.35e-3),
    },
    "fig11": (3.3, 4.3),
    "fig4": (1.00, 1.75, 2.30, 3.19, 3.81, 4.04, 5.25, 6.00),
}

EXPERIMENTS = ("table1", "table2", "fig11", "fig4")

Height = Callable[[NDArray[np.float64]], NDArray[np.float64]]


def polar_angle(radius: float = 1.0) -> Height:
    """``phi(xi) = atan2(y, x)`` of the exact arc ``C(xi)`` (reading ``"angle"``).

    Parameters
    ----------
    radius : float
        Radius of the quarter circle.

    Returns
    -------
    callable
        ``phi(xi)``.
    """
    arc = quarter_circle(radius)

    def phi(t: NDArray[np.float64]) -> NDArray[np.float64]:
        pts = np.asarray(arc.evaluate(np.atleast_1d(np.asarray(t, dtype=np.float64))))
        return np.arctan2(pts[:, 1], pts[:, 0]).reshape(np.shape(t))

    return phi


def parameter_angle(radius: float = 1.0) -> Height:
    """``phi(xi) = (pi / 2) xi`` (reading ``"parameter"``).

    Parameters
    ----------
    radius : float
        Unused (the same signature as :func:`polar_angle`).

    Returns
    -------
    callable
        ``phi(xi)``.
    """
    del radius
    return lambda t: 0.5 * np.pi * np.asarray(t, dtype=np.float64)


def _phi(name: str, radius: float) -> Height:
    return polar_angle(radius) if name == "angle" else parameter_angle(radius)


def helix(phi: Height, b: float = 1.0) -> Height:
    """Eq. 53: ``z = b phi``.

    Parameters
    ----------
    phi : callable
        The angle ``phi(xi)``.
    b : float
        Pitch.

    Returns
    -------
    callable
        ``z(xi)``.
    """
    return lambda t: b * phi(t)


def rapid(phi: Height, alpha: float) -> Height:
    """Eq. 54: ``z = phi (1 + exp(-alpha (phi - 0.5)^2) + exp(-alpha (phi - 0.8)^2))``.

    Parameters
    ----------
    phi : callable
        The angle ``phi(xi)``.
    alpha : float
        Sharpness of the two bumps.

    Returns
    -------
    callable
        ``z(xi)``.
    """

    def z(t: NDArray[np.float64]) -> NDArray[np.float64]:
        f = phi(t)
        return f * (1.0 + np.exp(-alpha * (f - 0.5) ** 2) + np.exp(-alpha * (f - 0.8) ** 2))

    return z


def _by_objective(fits: dict[str, Any]) -> tuple[str, Any, str | None]:
    """The fit a user would keep: the least sum of squared residuals over the samples.

    Selection uses only what a user has, the samples (the objective of eq. 36),
    never the eq. 52 error against the exact height, which is the number
    reported. Ties keep the first of ``fits``. Returns ``(name, fit, remark)``;
    ``remark`` says when the eq. 52 error would have chosen another fit
    (``None`` otherwise).
    """
    names = list(fits)
    sq = {n: float(np.sum(np.square(fits[n].residual))) for n in names}
    chosen = min(names, key=lambda n: sq[n])
    by_error = min(names, key=lambda n: fits[n].error)
    remark = None
    if fits[by_error].error < fits[chosen].error:
        remark = (
            f"selected {chosen} by the residual over the samples ({sq[chosen]:.3e} < "
            f"{sq[by_error]:.3e}); {by_error} has the lower eq. 52 error "
            f"({fits[by_error].error:.3e} < {fits[chosen].error:.3e}), which needs the exact "
            "height and is not used to choose"
        )
    return chosen, fits[chosen], remark


def _ratio(ours: float, paper: float | None) -> float | None:
    return None if paper is None or paper == 0 else float(ours / paper)


def _sampled(z: Height, samples: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The paper's samples: ``samples`` parameters uniform in ``[0, 1]`` and the height there."""
    u = np.linspace(0.0, 1.0, samples)
    return u, z(u)


def _beside_paper(
    first: tuple[str, Any], second: tuple[str, Any], paper: tuple[float | None, float | None]
) -> dict[str, Any]:
    """A table row's columns for two fits ``(key, fit)`` beside the paper's two values.

    ``paper_<key>``, ``ratio_<key>`` (ours / paper) and ``<key>_root`` (the
    ``sqrt(int z^2)`` variant of the error), in the order of ``--json``'s rows.
    """
    (a, fit_a), (b, fit_b) = first, second
    return {
        f"paper_{a}": paper[0],
        f"paper_{b}": paper[1],
        f"ratio_{a}": _ratio(fit_a.error, paper[0]),
        f"ratio_{b}": _ratio(fit_b.error, paper[1]),
        f"{a}_root": fit_a.error_root,
        f"{b}_root": fit_b.error_root,
    }


def table1(
    *,
    radius: float = 1.0,
    samples: int = 100,
    degrees: tuple[int, ...] = (2, 3, 4, 5),
    phi: str = "angle",
    keep: bool = False,
) -> list[dict[str, Any]]:
    """Table 1: helix height, R-Bezier (linear) vs 2nd GR-Bezier (``q = degree - 2``).

    Parameters
    ----------
    radius : float
        Radius of the quarter circle.
    samples : int
        Number of samples of the height.
    degrees : tuple of int
        The degrees of the table's rows.
    phi : {"angle", "parameter"}
        Reading of the angle (:func:`polar_angle`, :func:`parameter_angle`).
    keep : bool
        Keep the fitted geometry in the rows.

    Returns
    -------
    list of dict
        One row per degree.
    """
    from ..fit import fit_gr, fit_linear

    z = helix(_phi(phi, radius))
    u, zs = _sampled(z, samples)
    rows = []
    for n in degrees:
        lin = fit_linear(quarter_circle(radius, degree=n), u, zs, exact=z)
        gr = fit_gr(quarter_circle(radius), u, zs, q=n - 2, exact=z)
        pr, pg = PAPER["table1"].get(n, (None, None))
        row: dict[str, Any] = {
            "degree": n,
            "n_ctrl": n + 1,
            "n_weights": 0 if n == 2 else n - 1,
            "r_bezier": lin.error,
            "gr_bezier": gr.error,
            "error_ratio": lin.error / gr.error if gr.error > 0 else None,
            **_beside_paper(("r_bezier", lin), ("gr_bezier", gr), (pr, pg)),
            "gr_weights": gr.height_weights.tolist(),
            "gr_iterations": gr.report.n_iterations,
            "gr_converged": gr.report.converged,
        }
        if keep:
            row["_fits"] = (lin, gr)
        rows.append(row)
    return rows


def table2(
    *,
    radius: float = 1.0,
    samples: int = 100,
    degrees: tuple[int, ...] = (2, 3, 4, 5),
    spans: int = 16,
    alpha: float = 20.0,
    phi: str = "angle",
    starts: int = 0,
    max_nfev: int = 1000,
    min_weight: float = 1e-6,
    keep: bool = False,
) -> list[dict[str, Any]]:
    """Table 2: rapidly varying height, NURBS vs 1st GNURBS on ``spans`` uniform spans.

    ``min_weight`` bounds the GNURBS weights (:func:`gnurbs.fit.fit_ma`: Ma's
    QP keeps ``w >= min_weight`` at mean weight 1, the polish
    ``min w / max w >= min_weight``).

    Parameters
    ----------
    radius, samples, degrees, phi, keep
        As in :func:`table1`.
    spans : int
        Uniform spans of the base.
    alpha : float
        Sharpness of the height (:func:`rapid`).
    starts : int
        Extra random starts of the weight fit.
    max_nfev, min_weight
        Options of :func:`gnurbs.fit.fit_ma`.

    Returns
    -------
    list of dict
        One row per degree.
    """
    from ..fit import fit_linear, fit_ma

    z = rapid(_phi(phi, radius), alpha)
    u, zs = _sampled(z, samples)
    rows = []
    for p in degrees:
        base = quarter_circle(radius, degree=p, n_spans=spans)
        lin = fit_linear(base, u, zs, exact=z)
        ma = fit_ma(base, u, zs, exact=z, min_weight=min_weight)
        best = fit_ma(
            base,
            u,
            zs,
            exact=z,
            polish=True,
            n_random_starts=starts,
            max_nfev=max_nfev,
            min_weight=min_weight,
        )
        selected, best, remark = _by_objective({"Ma + polish": best, "Ma": ma})
        pn, pg = PAPER["table2"].get(p, (None, None)) if spans == 16 else (None, None)
        row: dict[str, Any] = {
            "degree": p,
            "n_ctrl": base.n_ctrl,
            "alpha": alpha,
            "nurbs": lin.error,
            "gnurbs": best.error,
            "gnurbs_ma": ma.error,
            "selected": selected,
            "remark": remark,
            "ma_strategy": ma.extra["ma_strategy"],
            **_beside_paper(("nurbs", lin), ("gnurbs", best), (pn, pg)),
            "min_weight": float(best.height_weights.min()),
            "iterations": best.report.n_iterations,
            "converged": best.report.converged,
        }
        if keep:
            row["_fits"] = (lin, best)
        rows.append(row)
    return rows


def _slope(x: list[float], y: list[float]) -> float:
    return float(-np.polyfit(np.log(x), np.log(y), 1)[0])


def fig11(
    *,
    radius: float = 1.0,
    samples: int = 100,
    levels: tuple[int, ...] = (1, 2, 4, 8, 16, 32),
    degree: int = 2,
    phi: str = "angle",
) -> dict[str, Any]:
    """Fig. 11: helix, NURBS vs 1st GNURBS under uniform refinement, convergence rates.

    Parameters
    ----------
    radius, samples, phi
        As in :func:`table1`.
    levels : tuple of int
        Span counts of the refinement study.
    degree : int

    Returns
    -------
    dict
        The figure's series.
    """
    from ..fit import fit_linear, fit_ma

    z = helix(_phi(phi, radius))
    u, zs = _sampled(z, samples)
    out = []
    for s in levels:
        base = quarter_circle(radius, degree=degree, n_spans=s)
        lin = fit_linear(base, u, zs, exact=z)
        ma = fit_ma(base, u, zs, exact=z)
        pol = fit_ma(base, u, zs, exact=z, polish=True)
        selected, best, remark = _by_objective({"Ma + polish": pol, "Ma": ma})
        out.append(
            {
                "spans": s,
                "n_ctrl": base.n_ctrl,
                "nurbs": lin.error,
                "gnurbs": best.error,
                "gnurbs_ma": ma.error,
                "selected": selected,
                "remark": remark,
            }
        )
    res: dict[str, Any] = {"levels": out, "degree": degree}
    sp = [float(r["spans"]) for r in out]
    nc = [float(r["n_ctrl"]) for r in out]
    for key in ("nurbs", "gnurbs"):
        e = [max(float(r[key]), 1e-300) for r in out]
        ok = len(e) >= 2 and min(e) > 1e-14
        res[f"rate_{key}"] = _slope(nc[-2:], e[-2:]) if ok else None
        res[f"rate_{key}_h"] = _slope(sp, e) if ok else None
        res[f"rate_{key}_n_ctrl"] = _slope(nc, e) if ok else None
        res[f"rate_{key}_h_finest"] = _slope(sp[-2:], e[-2:]) if ok else None
    res["paper_rate_nurbs"], res["paper_rate_gnurbs"] = PAPER["fig11"]
    for key, paper in (("nurbs", PAPER["fig11"][0]), ("gnurbs", PAPER["fig11"][1])):
        r = res[f"rate_{key}"]
        res[f"ratio_rate_{key}"] = None if r is None else r / paper
    return res


def fig4() -> dict[str, Any]:
    """Fig. 4: weights of the quartic NURBS equal to a quadratic 2-D GNURBS (Theorem, eq. 15).

    Returns
    -------
    dict
        The figure's numbers.
    """
    from ..algorithms.convert import gnurbs_to_nurbs

    knots = np.array([0, 0, 0, 0.5, 1, 1, 1], dtype=np.float64)
    wx, wy = [1, 2.5, 1.5, 3], [1, 1, 2.5, 2]
    cp = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])  # not given; irrelevant
    _, _, _, w = gnurbs_to_nurbs((2,), (knots,), cp, np.stack([wx, wy], axis=1).astype(float))
    exact = [
        Fraction(1),
        Fraction(7, 4),
        Fraction(55, 24),
        Fraction(51, 16),
        Fraction(61, 16),
        Fraction(97, 24),
        Fraction(21, 4),
        Fraction(6),
    ]
    paper = list(PAPER["fig4"])
    weights = np.asarray(w, dtype=np.float64).tolist()
    return {
        "weights": weights,
        "exact": [str(f) for f in exact],
        "paper": paper,
        "ratio": [a / b for a, b in zip(weights, paper, strict=True)],
        "note": "the caption prints 2.30 for 55/24 = 2.2917 (rounding misprint)",
    }


# ----------------------------------------------------------------------------- output


def _fmt(x: Any) -> str:
    if x is None:
        return "-"
    if isinstance(x, float):
        return f"{x:.3e}"
    return str(x)


def _rt(x: Any) -> str:
    return "-" if x is None else f"{x:.3f}"


def _print_table1(rows: list[dict[str, Any]], title: str) -> None:
    print(title)
    print("  deg  R-Bezier   paper      ratio  | GR-Bezier  paper      ratio  | R/GR")
    for r in rows:
        print(
            f"  {r['degree']:>3}  {_fmt(r['r_bezier'])}  {_fmt(r['paper_r_bezier'])}  "
            f"{_rt(r['ratio_r_bezier'])}  | {_fmt(r['gr_bezier'])}  "
            f"{_fmt(r['paper_gr_bezier'])}  {_rt(r['ratio_gr_bezier'])}  | "
            f"{_rt(r['error_ratio'])}"
        )


def _print_table2(rows: list[dict[str, Any]], title: str) -> None:
    print(title)
    print("  deg  NURBS      paper      ratio  | GNURBS     paper      ratio  | Ma alone")
    for r in rows:
        print(
            f"  {r['degree']:>3}  {_fmt(r['nurbs'])}  {_fmt(r['paper_nurbs'])}  "
            f"{_rt(r['ratio_nurbs'])}  | {_fmt(r['gnurbs'])}  {_fmt(r['paper_gnurbs'])}  "
            f"{_rt(r['ratio_gnurbs'])}  | {_fmt(r['gnurbs_ma'])} ({r['ma_strategy']})"
        )
    _print_remarks([(f"degree {r['degree']}", r["remark"]) for r in rows])


def _print_fig11(res: dict[str, Any], title: str) -> None:
    print(title)
    print("  spans n_ctrl  NURBS      GNURBS     (Ma alone)")
    for r in res["levels"]:
        print(
            f"  {r['spans']:>5} {r['n_ctrl']:>6}  {_fmt(r['nurbs'])}  {_fmt(r['gnurbs'])}  "
            f"{_fmt(r['gnurbs_ma'])}"
        )
    _print_remarks([(f"{r['spans']} spans", r["remark"]) for r in res["levels"]])
    for key, name in (("nurbs", "NURBS"), ("gnurbs", "GNURBS")):
        print(
            f"  rate {name:<6}: {_rt(res[f'rate_{key}'])} in n_ctrl, finest two levels (paper "
            f"{res[f'paper_rate_{key}']}, ratio {_rt(res[f'ratio_rate_{key}'])}); fitted over "
            f"all levels: {_rt(res[f'rate_{key}_n_ctrl'])} in n_ctrl, "
            f"{_rt(res[f'rate_{key}_h'])} in h = 1/spans; "
            f"{_rt(res[f'rate_{key}_h_finest'])} in h, finest two levels"
        )


def _print_remarks(remarks: list[tuple[str, str | None]]) -> None:
    for where, text in remarks:
        if text:
            print(f"  remark ({where}): {text}")


def _print_fig4(res: dict[str, Any]) -> None:
    print("Fig. 4: weights of the equivalent quartic NURBS")
    print("  ours     exact   paper  ratio")
    for w, e, p, r in zip(res["weights"], res["exact"], res["paper"], res["ratio"], strict=True):
        print(f"  {w:.4f}  {e:>6}  {p:.2f}   {r:.4f}")
    print(f"  ({res['note']})")


# ----------------------------------------------------------------------------- figures


def _figures(out: Path, args: argparse.Namespace, results: dict[str, Any]) -> list[Path]:
    """Write the PNG figures of the experiments in ``results`` to ``out``; the paths written."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    out.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []

    def save(fig: Any, name: str) -> None:
        FigureCanvasAgg(fig)
        path = out / name
        atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=120, format="png"))
        written.append(path)

    if "_table1" in results:
        _table1_figures(results["_table1"], args, save)
    if "fig11" in results:
        _fig11_figure(results["fig11"], save)
    if "_table2" in results:
        _table2_figures(results["_table2"], args, save)
    return written


_T = np.linspace(0.0, 1.0, 400)  # the parameters every figure samples


def _rational_basis(curve: Any, w: Any = None) -> NDArray[np.float64]:
    """The rational basis functions of ``curve`` (last weight column of a GNURBS) at ``_T``."""
    from ..core.basis import design_matrix

    n = design_matrix(np.asarray(curve.knots), curve.degree, _T).toarray()
    if w is None:
        w = np.ones(curve.n_ctrl) if curve.weights is None else np.asarray(curve.weights)
        w = w if w.ndim == 1 else w[:, -1]
    nw = n * np.asarray(w)
    return nw / nw.sum(axis=1, keepdims=True)


def _table1_figures(rows: list[Any], args: argparse.Namespace, save: Any) -> None:
    """Figs. 9 and 10 and the helix height errors of Table 1."""
    from matplotlib.figure import Figure

    t = _T
    fig = Figure(figsize=(10, 4))
    for k, row in enumerate([r for r in rows if r["degree"] in (4, 5)][:2]):
        ax = fig.add_subplot(1, 2, k + 1)
        lin, gr = row["_fits"]
        ax.plot(t, _rational_basis(lin.curve), "k--", lw=0.8)
        ax.plot(t, _rational_basis(gr.curve), lw=1.2)
        ax.set_title(f"Fig. 9: basis, degree {row['degree']} (dashed: initial)")
        ax.set_xlabel("xi")
    save(fig, "fig9_basis_gr_bezier.png")
    fig = Figure(figsize=(12, 3.4))
    for k, row in enumerate(rows[:4]):
        ax = fig.add_subplot(1, len(rows[:4]), k + 1)
        lin, gr = row["_fits"]
        arc = np.asarray(gr.curve.evaluate(t))
        ax.plot(arc[:, 0], arc[:, 1], "k-", lw=0.8)
        for c, style in ((lin.curve, "o--"), (gr.curve, "s-")):
            cp = np.asarray(c.control_points)
            ax.plot(cp[:, 0], cp[:, 1], style, ms=4, lw=0.8)
        ax.set_aspect("equal")
        ax.set_title(f"Fig. 10: degree {row['degree']}")
    save(fig, "fig10_control_nets.png")
    fig = Figure(figsize=(6, 4))
    ax = fig.add_subplot(1, 1, 1)
    radius = float(args.radius)
    for row in rows:
        lin, gr = row["_fits"]
        z = helix(polar_angle(radius))(t) if args.phi != "parameter" else 0.5 * np.pi * t
        ax.semilogy(
            t,
            np.abs(np.asarray(gr.curve.evaluate(t))[:, 2] - z) + 1e-18,
            label=f"GR-Bezier n={row['degree']}",
        )
    ax.set_xlabel("xi")
    ax.set_ylabel("|z_hat - z|")
    ax.legend()
    ax.set_title("Helix height errors (Table 1)")
    save(fig, "table1_errors.png")


def _fig11_figure(res: dict[str, Any], save: Any) -> None:
    """Fig. 11: the convergence of NURBS and 1st GNURBS fits."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(5, 4))
    ax = fig.add_subplot(1, 1, 1)
    nc = [r["n_ctrl"] for r in res["levels"]]
    ax.loglog(nc, [r["nurbs"] for r in res["levels"]], "o-", label="NURBS")
    ax.loglog(nc, [r["gnurbs"] for r in res["levels"]], "s-", label="1st GNURBS")
    ax.set_xticks(nc, [str(n) for n in nc])
    ax.minorticks_off()
    ax.set_xlabel("control points")
    ax.set_ylabel("relative L2 error (eq. 52)")
    ax.legend()
    ax.set_title("Fig. 11: convergence, p = 2")
    save(fig, "fig11_convergence.png")


def _table2_figures(rows: list[Any], args: argparse.Namespace, save: Any) -> None:
    """Figs. 13 and 14: the rapid fits of the highest degree of Table 2 and their bases."""
    from matplotlib.figure import Figure

    t = _T
    row = max(rows, key=lambda r: r["degree"])
    lin, best = row["_fits"]
    z = rapid(_phi(args.phi if args.phi != "both" else "angle", float(args.radius)), row["alpha"])
    fig = Figure(figsize=(11, 4))
    for k, (fit, name) in enumerate(((lin, "NURBS"), (best, "1st GNURBS"))):
        ax = fig.add_subplot(1, 2, k + 1)
        ax.plot(t, z(t), "k-", lw=1.0, label="exact")
        ax.plot(t, np.asarray(fit.curve.evaluate(t))[:, -1], "r--", lw=1.0, label=name)
        ax.set_title(f"Fig. 13: degree {row['degree']}, {name}, alpha={row['alpha']:g}")
        ax.legend()
    save(fig, "fig13_rapid_fits.png")
    fig = Figure(figsize=(11, 4))
    for k, (fit, name) in enumerate(((lin, "initial"), (best, "optimal"))):
        ax = fig.add_subplot(1, 2, k + 1)
        ax.plot(t, _rational_basis(fit.curve, fit.height_weights), lw=0.9)
        ax.set_title(f"Fig. 14: {name} height basis, degree {row['degree']}")
    save(fig, "fig14_basis_gnurbs.png")


# ----------------------------------------------------------------------------- CLI


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``reproduce`` on an argparse subparsers object; sets ``run``.

    Parameters
    ----------
    subparsers : argparse subparsers action

    Returns
    -------
    argparse.ArgumentParser
    """
    p = subparsers.add_parser(
        "reproduce",
        help="recompute the experiments of Taheri et al. Sec. 4 beside the paper's values",
        description=__doc__.split("\n\n")[0] if __doc__ else None,
    )
    p.add_argument(
        "experiments",
        nargs="*",
        choices=[*EXPERIMENTS, []],  # [] lets an empty list pass argparse's choice check
        metavar="EXPERIMENT",
        help="table1 table2 fig11 fig4 (all when none is named)",
    )
    p.add_argument("--json", action="store_true", help="print machine-readable JSON")
    p.add_argument("--figures", type=Path, metavar="DIR", help="write PNG figures to DIR")
    p.add_argument(
        "--alpha",
        type=float,
        nargs="+",
        default=[20.0, 400.0],
        help="alpha of eq. 54 for Table 2; the first is the main one (default 20 400)",
    )
    p.add_argument("--spans", type=int, default=16, help="uniform spans of Table 2 (16)")
    p.add_argument(
        "--levels", type=int, nargs="+", default=[1, 2, 4, 8, 16, 32], help="span counts of Fig. 11"
    )
    p.add_argument("--samples", type=int, default=100, help="uniform samples (100)")
    p.add_argument("--degrees", type=int, nargs="+", default=[2, 3, 4, 5])
    p.add_argument("--radius", type=float, default=1.0, help="arc radius r of eq. 35 (1)")
    p.add_argument(
        "--phi",
        choices=["angle", "parameter", "both"],
        default="both",
        help="the height's argument: polar angle, (pi/2) xi, or both (default)",
    )
    p.add_argument(
        "--starts", type=int, default=0, help="extra random starts of the GNURBS polish (0)"
    )
    p.add_argument(
        "--min-weight",
        type=float,
        default=1e-6,
        help="lower bound of the Table 2 GNURBS weights: Ma's QP keeps w >= MIN at mean weight 1, "
        "the polish min w / max w >= MIN (1e-6)",
    )
    p.set_defaults(run=run)
    return p


def run(args: argparse.Namespace) -> int:
    """Run the experiments named in ``args``; print text or JSON; return 0.

    Parameters
    ----------
    args : argparse.Namespace

    Returns
    -------
    int
        The exit status.
    """
    names = list(args.experiments) or list(EXPERIMENTS)
    _check_options(args)
    phis = ["angle", "parameter"] if args.phi == "both" else [args.phi]
    main_phi = phis[0]
    kw = {"radius": float(args.radius), "samples": int(args.samples)}
    degrees = tuple(int(d) for d in args.degrees)
    keep = args.figures is not None
    results: dict[str, Any] = {
        "setup": {
            "radius": args.radius,
            "samples": args.samples,
            "phi": main_phi,
            "alpha": args.alpha[0],
            "spans": args.spans,
            "levels": args.levels,
            "error": "eq. 52, Gauss-Legendre 20 points per knot span",
        },
        "variants": {},
    }
    text: list[tuple[str, Any, str]] = []
    for name in names:
        for ph in phis:
            if name == "table1":
                rows = table1(**kw, degrees=degrees, phi=ph, keep=keep and ph == main_phi)
                key = "table1" if ph == main_phi else f"table1[phi={ph}]"
                text.append(("t1", rows, f"Table 1 (helix, phi={ph})"))
                if keep and ph == main_phi:
                    results["_table1"] = rows
                _store(results, key, rows)
            elif name == "table2":
                for k, a in enumerate(args.alpha):
                    main = ph == main_phi and k == 0
                    rows = table2(
                        **kw,
                        degrees=degrees,
                        spans=args.spans,
                        alpha=a,
                        phi=ph,
                        starts=args.starts,
                        min_weight=args.min_weight,
                        keep=keep and main,
                    )
                    key = "table2" if main else f"table2[alpha={a:g},phi={ph}]"
                    text.append(
                        ("t2", rows, f"Table 2 (alpha={a:g}, {args.spans} spans, phi={ph})")
                    )
                    if keep and main:
                        results["_table2"] = rows
                    _store(results, key, rows)
            elif name == "fig11":
                res = fig11(**kw, levels=tuple(args.levels), phi=ph)
                key = "fig11" if ph == main_phi else f"fig11[phi={ph}]"
                text.append(("f11", res, f"Fig. 11 (helix, p = 2, phi={ph})"))
                _store(results, key, res)
        if name == "fig4":
            res4 = fig4()
            results["fig4"] = res4
            text.append(("f4", res4, ""))
    figures = _figures(args.figures, args, results) if keep else []
    results.pop("_table1", None)
    results.pop("_table2", None)
    if args.json:
        print(json.dumps(_clean(results), indent=1))
        return 0
    printers: dict[str, Callable[[Any, str], None]] = {
        "t1": _print_table1,
        "t2": _print_table2,
        "f11": _print_fig11,
        "f4": lambda obj, title: _print_fig4(obj),
    }
    for kind, obj, title in text:
        printers[kind](obj, title)
        print()
    for f in figures:
        print(f"wrote {f}")
    return 0


MAX_SAMPLES = 10**5
"""Largest ``--samples`` of ``gnurbs reproduce`` (docs/limits.md)."""

MAX_SPANS = 1024
"""Largest ``--spans`` and ``--levels`` entry of ``gnurbs reproduce`` (docs/limits.md)."""

MAX_STARTS = 100
"""Largest ``--starts`` of ``gnurbs reproduce`` (docs/limits.md)."""


def _check_options(args: argparse.Namespace) -> None:
    """Every work-setting option of ``reproduce`` in its documented range (``ParameterError``)."""
    from .._errors import ParameterError

    bounded_int(args.samples, "--samples", low=3, high=MAX_SAMPLES, limit_name="MAX_SAMPLES")
    bounded_int(args.spans, "--spans", low=1, high=MAX_SPANS, limit_name="MAX_SPANS")
    bounded_int(args.starts, "--starts", low=0, high=MAX_STARTS, limit_name="MAX_STARTS")
    for n in args.levels:
        bounded_int(n, "--levels", low=1, high=MAX_SPANS, limit_name="MAX_SPANS")
    if not args.degrees:
        raise ParameterError("--degrees needs at least one degree")
    for d in args.degrees:
        bounded_int(d, "--degrees", low=2, high=MAX_ELEVATION + 2, limit_name="MAX_ELEVATION + 2")
    for a in args.alpha:
        if not (math.isfinite(a) and 0 <= a <= 1e6):
            raise ParameterError(f"--alpha must be in [0, 1e6] (eq. 54): got {a}")
    if not 0 < args.min_weight < 1:
        raise ParameterError(f"--min-weight must be in (0, 1): got {args.min_weight}")
    if not (math.isfinite(args.radius) and args.radius > 0):
        raise ParameterError(f"--radius must be positive: got {args.radius}")


def _store(results: dict[str, Any], key: str, value: Any) -> None:
    if "[" in key:
        results["variants"][key] = value
    else:
        results[key] = value


def _clean(obj: Any) -> Any:
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items() if not str(k).startswith("_")}
    if isinstance(obj, list | tuple):
        return [_clean(v) for v in obj]
    if isinstance(obj, np.generic):
        return obj.item()
    return obj
