"""The Gauss-Newton constraint projection of the augmented Lagrangian's finish.

Independent checks: the nearest point of a circle and of a plane (closed forms).
"""

from __future__ import annotations

import numpy as np

from gnurbs.optimize.constraints import project


def test_projection_onto_a_circle_and_a_plane_is_the_nearest_point():
    def residual(x):
        return np.array([x @ x - 1.0])

    def jacobian(x):
        return 2.0 * x[None, :]

    x0 = np.array([1.5, 2.0, 0.0])
    x, viol, n = project(
        x0, residual=residual, jacobian=jacobian, feasible=lambda x: True, ctol=1e-15
    )
    assert viol <= 1e-15 and n >= 1
    np.testing.assert_allclose(x, x0 / np.linalg.norm(x0), rtol=0, atol=1e-15)

    a, b = np.array([1.0, -2.0, 2.0]), 3.0  # plane a.x = b: one linear step, exact
    x, viol, n = project(
        x0,
        residual=lambda x: np.array([a @ x - b]),
        jacobian=lambda x: a[None, :],
        feasible=lambda x: True,
        ctol=1e-14,
    )
    assert n == 1 and viol <= 1e-14
    np.testing.assert_allclose(x, x0 - (a @ x0 - b) / (a @ a) * a, rtol=0, atol=1e-15)


def test_projection_never_leaves_the_feasible_set():
    # the circle lies in the infeasible region x[1] < 2: steps are shortened to stay feasible,
    # so the violation falls but cannot reach zero
    x0 = np.array([0.0, 3.0])
    x, viol, n = project(
        x0,
        residual=lambda x: np.array([x @ x - 1.0]),
        jacobian=lambda x: 2.0 * x[None, :],
        feasible=lambda x: bool(x[1] >= 2.0),
        ctol=1e-12,
    )
    assert x[1] >= 2.0 and viol == float(x @ x - 1.0)
    assert n >= 1 and 3.0 <= viol < 8.0  # 3 = 2^2 - 1 is the best a feasible point can do
