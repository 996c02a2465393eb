"""Time per optimizer iteration: the paper's CG against L-BFGS (Xie & Qin 2001, Fig. 9 setting).

A closed bicubic torus-like surface of 6x6 patches (cyclic knots, 9x9 control
points with the wrap), all control points, weights and interior knots free,
thin-plate energy (``gnurbs.energy.thin_plate_energy``; a local Gauss-point
version if the energy package is missing). Compilation is excluded (one
warm-up run). XLA is pinned to one thread, so the figures are one core.

Run: ``.venv/bin/python benchmarks/bench_optimize.py [n_iterations]``
"""

from __future__ import annotations

import os

os.environ.setdefault(
    "XLA_FLAGS", "--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1"
)

import sys  # noqa: E402
import time  # noqa: E402

import jax.numpy as jnp  # noqa: E402
import numpy as np  # noqa: E402

import gnurbs  # noqa: E402
from gnurbs.optimize import minimize  # noqa: E402


def torus_like(
    n: int = 6, major: float = 2.0, minor: float = 0.7, noise: float = 0.0
) -> gnurbs.Surface:
    a = 2 * np.pi * np.arange(n) / n
    cu, su = np.cos(a)[:, None], np.sin(a)[:, None]
    cv, sv = np.cos(a)[None, :], np.sin(a)[None, :]
    rho = major + minor * cv
    cp = np.stack(np.broadcast_arrays(rho * cu, rho * su, minor * sv + 0 * cu), -1)
    cp = cp + noise * np.random.default_rng(0).standard_normal(cp.shape)
    return gnurbs.periodic_surface((3, 3), cp, np.ones((n, n)), periodic=(True, True))


def _local_thin_plate(surface: gnurbs.Surface) -> object:
    xg, wg = np.polynomial.legendre.leggauss(4)
    parts = []
    for d, k in enumerate(surface.knots):
        p = surface.degrees[d]
        k = jnp.asarray(k)[p : len(k) - p]
        a, b = k[:-1, None], k[1:, None]
        parts.append((((b - a) / 2 * xg + (a + b) / 2).ravel(), ((b - a) / 2 * wg).ravel()))
    (u, wu), (v, wv) = parts
    uu, vv = (x.ravel() for x in jnp.meshgrid(u, v, indexing="ij"))
    ww = jnp.outer(wu, wv).ravel()
    d = surface.derivatives(uu, vv, 2)
    e = jnp.sum(d[2, 0] ** 2, -1) + 2 * jnp.sum(d[1, 1] ** 2, -1) + jnp.sum(d[0, 2] ** 2, -1)
    return jnp.sum(ww * e)


def main(n_iterations: int = 30) -> None:
    try:
        from gnurbs.energy import thin_plate_energy as energy

        name = "gnurbs.energy.thin_plate_energy"
    except ImportError:  # pragma: no cover
        energy, name = _local_thin_plate, "local thin plate"
    s = torus_like(noise=0.05)  # perturbed distinct rows, wrapped: closed, cyclic ties on
    free = {"control_points": True, "weights": True, "knots": True}
    print(f"torus-like 6x6 bicubic patches, n_ctrl={s.n_ctrl}, energy: {name}")
    for method in ("cg", "lbfgs"):
        minimize(energy, s, free=free, method=method, max_iterations=1)  # compile
        t = time.perf_counter()
        r = minimize(energy, s, free=free, method=method, max_iterations=n_iterations)
        dt = time.perf_counter() - t
        it = max(r.n_iterations, 1)
        print(
            f"{method:6s} {r.n_iterations:4d} it  {dt / it * 1e3:8.2f} ms/it  "
            f"{r.report.n_evaluations / it:5.2f} evals/it  energy {r.report.energy_history[0]:.6g}"
            f" -> {r.energy:.6g}  ({r.report.stop_reason})"
        )


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 30)
