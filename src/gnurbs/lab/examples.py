"""Built-in examples of the lab (curve mode).

Each is built with gnurbs's public constructors from the papers' data:

* ``fig1_arch``: the cubic arch of Taheri et al. Fig. 1(b), weights
  ``w^x = {1, 5, 1, 1, 1, 1}``, ``w^y = 1`` (a GNURBS that leaves the convex hull of
  its control polygon but not its bounding box);
* ``fig4_gnurbs``: the quadratic 2-D GNURBS of Fig. 4 (``w^x = {1, 2.5, 1.5, 3}``,
  ``w^y = {1, 1, 2.5, 2}``), whose equivalent quartic NURBS has the weights of the
  caption;
* ``quarter_circle``: the exact rational quarter circle of eq. 35;
* ``fig5_lift``: a 3-D GNURBS over the exact cubic quarter arc (eq. 20-21, Fig. 5):
  the in-plane weights are the arc's, the height has its own weights.

Surfaces (surface mode, issue 11):

* ``fig8_patch``: Xie & Qin's Fig. 8 bicubic bump (:func:`gnurbs.paper.examples.bump_surface`);
* ``weighted_surface``: the weighted dome of the area examples, Fig. 11
  (:func:`gnurbs.paper.examples.weighted_surface`);
* ``torus`` and ``sphere``: the exact rational torus (radii 2 and 0.7) and unit sphere of
  :mod:`gnurbs.shapes`;
* ``fig9_torus``: the periodic bicubic 6 x 6 torus fit of Xie & Qin Fig. 9
  (:func:`gnurbs.paper.torus.torus_surface`);
* ``fig10_bottle``: the 10 x 13 bottle of Fig. 10 (:func:`gnurbs.paper.bottle.bottle_surface`);
* ``gnurbs_patch``: a GNURBS surface (Taheri et al.: a weight per control point *and*
  coordinate) on the Fig. 8 net: ``w^z = 2.5`` on the four middle points, ``w^x = 0.5`` on
  one point, 1 elsewhere.

The ``gnurbs sculpt`` examples (:mod:`gnurbs.paper.catalog`) run from the page as sculpting
jobs (``POST /api/sculpt {"op": "example", "name": ...}``); :func:`sculpt_examples` lists them.

>>> sorted(EXAMPLES)
['fig10_bottle', 'fig1_arch', 'fig4_gnurbs', 'fig5_lift', 'fig8_patch', 'fig9_torus', \
'gnurbs_patch', 'quarter_circle', 'sphere', 'torus', 'weighted_surface']
>>> example("fig4_gnurbs").to_nurbs().degree
4
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .._errors import ParameterError
from ..core.curve import Curve
from ..core.surface import Surface
from ..domains import lift, quarter_circle

__all__ = ["EXAMPLES", "example", "DEFAULT_EXAMPLE", "sculpt_examples"]


def _fig1_arch() -> Curve:
    w = np.ones((6, 2))
    w[1, 0] = 5.0
    cp = [[0, 0], [1, 3], [3, 4], [5, 3], [6, 0], [7, -1.0]]
    return Curve(3, [0, 0, 0, 0, 1 / 3, 2 / 3, 1, 1, 1, 1], cp, w)


def _fig4_gnurbs() -> Curve:
    w = np.array([[1, 1], [2.5, 1], [1.5, 2.5], [3, 2]], dtype=np.float64)
    cp = [[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]]
    return Curve(2, [0, 0, 0, 0.5, 1, 1, 1], cp, w)


def _quarter_circle() -> Curve:
    return quarter_circle(1.0)


def _fig5_lift() -> Curve:
    return lift(quarter_circle(1.0, degree=3), [0.0, 0.4, 0.8, 1.0], height_weights=[1, 2, 0.5, 1])


def _fig8_patch() -> Surface:
    from ..paper.examples import bump_surface

    return bump_surface()


def _weighted_surface() -> Surface:
    from ..paper.examples import weighted_surface

    return weighted_surface()


def _torus() -> Surface:
    from ..shapes import torus

    return torus((0.0, 0.0, 0.0), 2.0, 0.7)


def _sphere() -> Surface:
    from ..shapes import sphere

    return sphere((0.0, 0.0, 0.0), 1.0)


def _fig9_torus() -> Surface:
    from ..paper.torus import torus_surface

    return torus_surface()


def _fig10_bottle() -> Surface:
    from ..paper.bottle import bottle_surface

    return bottle_surface()


def _gnurbs_patch() -> Surface:
    from ..paper.examples import bump_surface

    s = bump_surface()
    w = np.ones((*s.n_ctrl, 3))
    w[2:4, 2:4, 2] = 2.5
    w[1, 4, 0] = 0.5
    return Surface(s.degrees, s.knots, s.control_points, w)


EXAMPLES: dict[str, tuple[str, Callable[[], Curve | Surface]]] = {
    "fig1_arch": ("Fig. 1(b) arch: GNURBS leaving its hull", _fig1_arch),
    "fig4_gnurbs": ("Fig. 4 quadratic 2-D GNURBS", _fig4_gnurbs),
    "quarter_circle": ("eq. 35 exact quarter circle (NURBS)", _quarter_circle),
    "fig5_lift": ("Fig. 5 lifted arc: 3-D GNURBS over a circle", _fig5_lift),
    "fig8_patch": ("Xie-Qin Fig. 8 bicubic bump patch (surface)", _fig8_patch),
    "weighted_surface": ("Xie-Qin Fig. 11 weighted dome (surface)", _weighted_surface),
    "torus": ("exact rational torus (surface)", _torus),
    "sphere": ("exact rational sphere (surface)", _sphere),
    "fig9_torus": ("Xie-Qin Fig. 9 periodic torus fit, 6 x 6 (surface)", _fig9_torus),
    "fig10_bottle": ("Xie-Qin Fig. 10 bottle, 10 x 13 (surface)", _fig10_bottle),
    "gnurbs_patch": ("GNURBS surface: per-coordinate weights (surface)", _gnurbs_patch),
}
DEFAULT_EXAMPLE = "fig4_gnurbs"


def example(name: str) -> Curve | Surface:
    """The built-in example ``name`` (one of :data:`EXAMPLES`).

    Parameters
    ----------
    name : str
        A key of :data:`EXAMPLES`.

    Returns
    -------
    gnurbs.Curve or gnurbs.Surface
        A new geometry, built at each call.

    Raises
    ------
    ParameterError
        When ``name`` is not a key of :data:`EXAMPLES`.
    """
    if name not in EXAMPLES:
        raise ParameterError(f"example must be one of {sorted(EXAMPLES)}: got {name!r}")
    return EXAMPLES[name][1]()


def sculpt_examples() -> dict[str, str]:
    """``{name: the first line of its docstring}`` of every ``gnurbs sculpt`` example
    (:func:`gnurbs.paper.catalog.examples`), in the catalog's order.

    Returns
    -------
    dict of str to str
        Example name to the first line of its run function's docstring (the name itself
        when the function has none).
    """
    from ..paper.catalog import examples

    return {n: (f.__doc__ or n).strip().splitlines()[0] for n, f in examples().items()}
