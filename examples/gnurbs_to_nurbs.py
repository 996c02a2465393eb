"""Fig. 4 of Taheri et al.: a quadratic 2-D GNURBS and its exact quartic NURBS.

Run: ``.venv/bin/python examples/gnurbs_to_nurbs.py``
"""

import numpy as np

import gnurbs

knots = [0, 0, 0, 0.5, 1, 1, 1]
control_points = [[0.0, 0.0], [1.0, 2.0], [2.5, -0.5], [3.0, 1.5]]
weights = np.array([[1.0, 1.0], [2.5, 1.0], [1.5, 2.5], [3.0, 2.0]])  # columns w^x, w^y

g = gnurbs.Curve(2, knots, control_points, weights)
n = g.to_nurbs()
u = np.linspace(0, 1, 1001)
print(f"GNURBS degree {g.degree} -> NURBS degree {n.degree}, {n.n_ctrl} control points")
print("quartic weights:", np.round(n.weights, 4).tolist())
err = np.abs(g.evaluate(u) - n.evaluate(u)).max()
print(f"max |GNURBS - NURBS| over 1001 parameters: {err:.2e}")
