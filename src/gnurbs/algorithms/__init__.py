"""Exact algorithms on homogeneous coefficients, one 1-D operator along an axis.

Modules: :mod:`~gnurbs.algorithms.insertion` (knot insertion and refinement),
:mod:`~gnurbs.algorithms.bezier` (Bezier decomposition and extraction
operators), :mod:`~gnurbs.algorithms.split` (splitting and reversal), and the
knot removal and degree elevation modules. Each kernel takes ``(degree,
knots, h, ..., axis=...)`` where ``h`` holds coefficients (``[w * P, w]`` for
rational geometry) with the control-point index along ``axis``.
"""
