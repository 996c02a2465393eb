"""Host-side accurate values: ``energy.quadrature.adaptive`` vs ``scipy.integrate.quad`` and
``energy.measure`` (issue 15 point 6: both were minutes of the test suite).

Each case runs in this process once, first call included (``energy.measure`` compiles one
program per level); times are process CPU seconds. Run:
``.venv/bin/python benchmarks/bench_measure.py``.
"""

from __future__ import annotations

import time

import numpy as np
from scipy import integrate

import gnurbs
from gnurbs import energy
from gnurbs.energy import quadrature


def _cpu(fn):
    t = time.process_time()
    out = fn()
    return out, time.process_time() - t


def main() -> None:
    def fig3(x):
        return x**-0.5 + (1 - x) ** -0.5  # Xie & Qin Fig. 3: singular at both ends, integral 4

    calls = [0]

    def counted(x):
        calls[0] += 1
        return fig3(x)

    ours, t_ours = _cpu(lambda: quadrature.adaptive(counted, 0.0, 1.0, tol=1e-10))
    peer, t_peer = _cpu(lambda: integrate.quad(fig3, 0.0, 1.0, epsabs=1e-10, limit=500)[0])
    print("adaptive, Fig. 3 integrand, tol 1e-10")
    print(f"  gnurbs: error {ours - 4:.2e}, {calls[0]} calls, {t_ours:.4f} s CPU")
    print(f"  scipy.integrate.quad: error {peer - 4:.2e}, {t_peer:.4f} s CPU")
    print(f"  ratio gnurbs / scipy: {t_ours / max(t_peer, 1e-9):.1f}")
    rng = np.random.default_rng(0)
    knots = [0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1]
    curve = gnurbs.Curve(3, knots, rng.normal(size=(6, 3)), rng.uniform(0.5, 2, (6, 3)))
    cases = [
        ("arc_length, cubic 3-D GNURBS", energy.arc_length, curve),
        ("area, exact sphere", energy.area, gnurbs.sphere([0, 0, 0], 1.0)),
        ("curvature_energy, cubic 3-D GNURBS", energy.curvature_energy, curve),
    ]
    print("energy.measure (rtol 1e-12), first call in this process")
    for name, functional, geometry in cases:
        m, t = _cpu(lambda f=functional, g=geometry: energy.measure(f, g))
        print(f"  {name}: {m.value!r}, converged {m.converged}, {m.n_levels} levels, {t:.2f} s CPU")


if __name__ == "__main__":
    main()
