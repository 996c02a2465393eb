"""The data model and its kernels: the bottom layer of gnurbs.

- :mod:`.knots`, :mod:`.basis`: knot vectors and B-spline basis functions
  (public as :mod:`gnurbs.knots` and :mod:`gnurbs.basis`);
- :mod:`.homogeneous`: homogeneous coordinates ``[W * P, W]`` of NURBS and
  GNURBS control points and the rational derivative formulas;
- :mod:`.validation`: the array checks at the public boundary;
- :mod:`.kernels`: the compiled (numba) host evaluation kernels;
- :mod:`.geometry`: what :class:`~gnurbs.Curve` and :class:`~gnurbs.Surface`
  share; :mod:`.curve`, :mod:`.surface`: the two classes.

Imports point down only: the array modules import nothing of gnurbs but
``gnurbs._errors`` and ``gnurbs._config``; the classes import them and the
array operators of :mod:`gnurbs.algorithms` (see ``docs/architecture.md``).
"""
