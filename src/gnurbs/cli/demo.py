"""``gnurbs demo``: build an exact torus, save it as JSON and render its Gaussian curvature."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

import numpy as np

from .._errors import ParameterError
from .common import kind, num

if TYPE_CHECKING:
    from ..core.surface import Surface

__all__ = ["add_parser", "run"]


def add_parser(sub: Any) -> None:
    """Declare ``gnurbs demo`` on the subparsers ``sub``.

    Parameters
    ----------
    sub : argparse subparsers action
    """
    p = sub.add_parser(
        "demo",
        help="build an exact torus, save it as JSON and render it coloured by Gaussian curvature",
        description="Build the exact NURBS torus of gnurbs.shapes, write DIR/torus.json and "
        "DIR/torus.png (shaded, Gaussian curvature as colour map) and print a short report: "
        "control net size, the torus' implicit-equation error on a grid, curvature range.",
    )
    p.add_argument("--out", type=Path, required=True, metavar="DIR", help="output directory")
    p.add_argument("--major-radius", type=float, default=2.0, metavar="R")
    p.add_argument("--minor-radius", type=float, default=0.5, metavar="r")
    p.add_argument(
        "--resolution", type=int, default=101, metavar="N", help="grid samples per direction"
    )
    p.add_argument("--no-png", action="store_true", help="skip the picture (no matplotlib needed)")
    p.set_defaults(run=run)


MAX_RESOLUTION = 4096
"""Largest ``--resolution`` of ``gnurbs demo`` (a grid of ``N x N`` points)."""


def run(args: argparse.Namespace) -> int:
    """Run ``gnurbs demo``; returns the exit status.

    Parameters
    ----------
    args : argparse.Namespace

    Returns
    -------
    int
    """
    from .. import io, shapes

    big, small, n = float(args.major_radius), float(args.minor_radius), int(args.resolution)
    if not 0.0 < small < big:
        raise ParameterError(f"need 0 < minor radius < major radius: got r={small!r}, R={big!r}")
    if not 2 <= n <= MAX_RESOLUTION:
        raise ParameterError(
            f"--resolution must be in [2, {MAX_RESOLUTION}] (MAX_RESOLUTION, docs/limits.md): "
            f"got {n}"
        )
    center = np.zeros(3)
    torus = shapes.torus(center, big, small)
    circle = shapes.circle(center, small)

    (u0, u1), (v0, v1) = torus.domain
    u, v = np.linspace(u0, u1, n), np.linspace(v0, v1, n)
    pts = np.asarray(torus.evaluate_grid(u, v)) - center
    rho = np.hypot(pts[..., 0], pts[..., 1])
    implicit = np.abs((rho - big) ** 2 + pts[..., 2] ** 2 - small**2)
    uu, vv = (a.reshape(-1) for a in np.meshgrid(u, v, indexing="ij"))
    gauss = np.asarray(torus.gaussian_curvature(uu, vv))
    k_lo, k_hi = -1.0 / (small * (big - small)), 1.0 / (small * (big + small))

    c0, c1 = circle.domain
    cpts = np.asarray(circle.evaluate(np.linspace(c0, c1, 4 * n))) - center[: circle.dim]
    circle_err = np.abs(np.linalg.norm(cpts, axis=-1) - small).max()

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    json_path = io.save(torus, out / "torus.json")
    back = cast("Surface", io.load(json_path))  # the torus saved just above
    exact = all(
        np.asarray(a).tobytes() == np.asarray(b).tobytes()
        for a, b in zip(
            (*torus.knots, torus.control_points, torus.weights),
            (*back.knots, back.control_points, back.weights),
            strict=True,
        )
    )
    n_u, n_v = torus.n_ctrl
    print(f"torus: center (0, 0, 0), major radius R={num(big)}, minor radius r={num(small)}")
    print(
        f"  {kind(torus)} surface, degrees {torus.degrees}, control net {n_u} x {n_v} "
        f"({n_u * n_v} points)"
    )
    print(
        f"  implicit equation |(sqrt(x^2+y^2) - R)^2 + z^2 - r^2| on a {n} x {n} grid: "
        f"max {implicit.max():.3g}"
    )
    print(
        f"  Gaussian curvature on the grid: [{num(gauss.min())}, {num(gauss.max())}] "
        f"(exact [-1/(r(R-r)), 1/(r(R+r))] = [{num(k_lo)}, {num(k_hi)}])"
    )
    print(
        f"circle: radius r={num(small)}, {kind(circle)} degree {circle.degree}, "
        f"{circle.n_ctrl} control points, max radius error {circle_err:.3g}"
    )
    print(f"wrote {json_path} (reads back {'bit for bit' if exact else 'NOT exactly'})")
    if not args.no_png:
        from ..plotting import save_surface_png

        png = save_surface_png(
            torus,
            out / "torus.png",
            resolution=min(n, 120),
            title=f"NURBS torus R={num(big)}, r={num(small)}: Gaussian curvature",
        )
        print(f"wrote {png}")
    return 0 if exact else 1
