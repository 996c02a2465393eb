"""float64 policy of the traced entry points: energies, constraints, optimize, sculpt (issue 13).

With JAX's 64-bit mode switched off after ``import gnurbs``, every traced
entry point raises :class:`gnurbs.PrecisionError` instead of running in
float32 (on main before this change energies, their gradients and
``optimize`` ran in float32 with only JAX warnings). A fresh process is
used: the setting is process-wide.
"""

from __future__ import annotations

import subprocess
import sys
import textwrap

import gnurbs

_SCRIPT = textwrap.dedent(
    """
    import jax, jax.numpy as jnp, numpy as np, warnings
    warnings.simplefilter("ignore")  # JAX's own float32 warnings are not what is tested
    import gnurbs
    from gnurbs import energy as E, sculpt
    jax.config.update("jax_enable_x64", False)
    c = gnurbs.Curve(3, [0, 0, 0, 0, 0.5, 1, 1, 1, 1], [[0, 0], [1, 2], [2, -1], [3, 1], [4, 0]])
    s = gnurbs.Surface((2, 2), ([0, 0, 0, 1, 1, 1], [0, 0, 0, 1, 1, 1]),
                       np.random.default_rng(0).standard_normal((3, 3, 3)))
    cases = {
        "energy value": lambda: E.curvature_energy(c),
        "energy grad": lambda: jax.grad(E.arc_length)(c),
        "value_and_grad": lambda: E.curvature_variation.value_and_grad(c),
        "combination": lambda: (1.0 * E.arc_length + 0.5 * E.curvature_energy)(c),
        "surface energy": lambda: E.area(s),
        "constraint": lambda: E.point_constraint([1.0, 1.0], 0.5)(c),
        "optimize": lambda: gnurbs.minimize(E.curvature_energy, c),
        "sculpt": lambda: sculpt.minimize_curvature_variation(s),
    }
    for name, fn in cases.items():
        try:
            out = fn()
            print(name.replace(" ", "_"), "no-error", getattr(out, "dtype", type(out).__name__))
        except gnurbs.PrecisionError as exc:
            ok = "jax_enable_x64" in str(exc)
            print(name.replace(" ", "_"), "PrecisionError" if ok else "bad-message")
        except Exception as exc:
            print(name.replace(" ", "_"), type(exc).__name__)
    """
)


def test_every_traced_entry_point_raises_precision_error_without_x64():
    res = subprocess.run(
        [sys.executable, "-c", _SCRIPT], capture_output=True, text=True, timeout=300
    )
    assert res.returncode == 0, res.stderr[-3000:]
    got = dict(line.split(" ", 1) for line in res.stdout.strip().splitlines())
    expected = {
        k: "PrecisionError"
        for k in [
            "energy_value",
            "energy_grad",
            "value_and_grad",
            "combination",
            "surface_energy",
            "constraint",
            "optimize",
            "sculpt",
        ]
    }
    assert got == expected


def test_precision_error_is_exported_and_a_gnurbs_error():
    assert issubclass(gnurbs.PrecisionError, gnurbs.GnurbsError)
    assert issubclass(gnurbs.PrecisionError, ValueError)
    assert "PrecisionError" in gnurbs.__all__
