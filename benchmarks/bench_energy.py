"""Value-and-gradient of surface energies: JAX autodiff vs central finite differences.

A bicubic NURBS surface of 10 x 13 patches (13 x 16 control points) with all
control points, weights and knots free (Xie & Qin eq. 4: 624 coordinates,
208 weights, 37 knots). The paper computes knot derivatives by finite
differences (Sec. 5.1, 6.2); here both sides use the same jit-compiled energy:
``jax.value_and_grad`` against ``2 n`` central-difference evaluations.

Run: ``python benchmarks/bench_energy.py [--repeat N]``
"""

from __future__ import annotations

import argparse
import time

import jax
import numpy as np

import gnurbs
from gnurbs import energy


def make_surface(seed: int = 0) -> gnurbs.Surface:
    rng = np.random.default_rng(seed)
    p = q = 3
    n_u, n_v = 10 + p, 13 + q
    ku = np.concatenate([[0.0] * 4, np.sort(rng.uniform(0.05, 0.95, n_u - 4)), [1.0] * 4])
    kv = np.concatenate([[0.0] * 4, np.sort(rng.uniform(0.05, 0.95, n_v - 4)), [1.0] * 4])
    gu, gv = np.meshgrid(np.linspace(0, 1, n_u), np.linspace(0, 1.3, n_v), indexing="ij")
    z = 0.2 * np.sin(3 * gu) * np.cos(2 * gv) + 0.02 * rng.normal(size=gu.shape)
    cp = np.stack([gu, gv, z], -1)
    w = rng.uniform(0.8, 1.25, (n_u, n_v))
    return gnurbs.Surface((p, q), (ku, kv), cp, w)


def timeit(fn, repeat: int) -> float:
    fn()  # compile / warm up
    best = np.inf
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


def run(repeat: int) -> list[tuple[str, int, float, float, float, float]]:
    s = make_surface()
    free = {"control_points": True, "weights": s.weights is not None, "knots": "all"}
    dof = energy.Freedom(s, free, cyclic=False)
    x0 = dof.pack(s)
    rows = []
    for name, functional in [
        ("curvature_variation", energy.curvature_variation.using(n_gauss=4)),
        ("thin_plate_energy", energy.thin_plate_energy.using(n_gauss=4)),
    ]:
        f = jax.jit(dof.objective(functional._fn))
        vg = jax.jit(jax.value_and_grad(dof.objective(functional._fn)))
        n = dof.n_free
        eye = np.eye(n)
        h = 1e-6

        def fd(f=f, n=n, eye=eye, h=h):
            g = np.empty(n)
            for i in range(n):
                g[i] = (float(f(x0 + h * eye[i])) - float(f(x0 - h * eye[i]))) / (2 * h)
            return g

        def ad(vg=vg):
            v, g = vg(x0)
            return np.asarray(g)

        t_ad = timeit(ad, repeat)
        t_fd = timeit(fd, 1)
        g_ad, g_fd = ad(), fd()
        err = float(np.abs(g_ad - g_fd).max() / np.abs(g_ad).max())
        rows.append((name, n, t_ad, t_fd, t_fd / t_ad, err))
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    rows = run(args.repeat)
    print(f"device: {jax.devices()[0].platform}; bicubic NURBS, 10 x 13 patches, n_gauss = 4")
    print(
        f"{'functional':<22}{'n_free':>8}{'AD value+grad':>16}{'central FD':>14}"
        f"{'speed-up':>10}{'max rel diff':>14}"
    )
    for name, n, t_ad, t_fd, ratio, err in rows:
        print(
            f"{name:<22}{n:>8}{t_ad * 1e3:>13.2f} ms{t_fd * 1e3:>11.0f} ms{ratio:>9.0f}x"
            f"{err:>14.1e}"
        )


if __name__ == "__main__":
    main()
