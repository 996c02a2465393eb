"""A height over the exact quarter circle (Taheri et al. Sec. 2.2 and 3, Figs 5-6).

Partial decoupling (1st GNURBS) and generalized order elevation (2nd GNURBS)
change the height's rational basis without moving the in-plane circle.

Run: ``.venv/bin/python examples/height_over_arc.py``
"""

import numpy as np

import gnurbs

arc = gnurbs.quarter_circle(1.0, degree=3, n_spans=2)
u = np.linspace(0, 1, 201)

# 1st GNURBS: own out-of-plane weights w^z
z = np.linspace(0.0, 1.0, arc.n_ctrl)
g1 = gnurbs.lift(arc, z, height_weights=[1, 2, 0.5, 3, 1])
drift = np.abs(g1.evaluate(u)[:, :2] - arc.evaluate(u)).max()
print(f"1st GNURBS: in-plane drift {drift:.1e}; equivalent NURBS degree {g1.to_nurbs().degree}")

# 2nd GNURBS: generalized order elevation with f = B_0 + 2.5 B_1 + B_2, then a height
f = gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[1.0], [2.5], [1.0]])
e = gnurbs.quarter_circle(1.0).elevate_degree(2, multiplier=f)
g2 = e.add_coordinate([0.0, 0.2, 0.5, 0.8, 1.0])
radius_error = np.abs(np.linalg.norm(g2.evaluate(u)[:, :2], axis=1) - 1).max()
print(f"2nd GNURBS: degree {g2.degree}, weights {np.round(e.weights, 4).tolist()}")
print(f"            in-plane radius error {radius_error:.1e}")
