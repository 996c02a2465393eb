"""Public operations between geometries: products of B-spline functions (Lemma 2)."""

from __future__ import annotations

import numpy as np

from ._errors import OperationError
from .core.curve import Curve
from .core.homogeneous import to_homogeneous
from .core.surface import Surface

__all__ = ["multiply"]


def multiply(f: Curve | Surface, g: Curve | Surface) -> Curve | Surface:
    """Product ``h = f * g`` of two scalar splines, exactly (Taheri et al. Lemma 1-2).

    The three-step algorithm: Bezier extraction of both factors on the union of
    their breakpoints, Bezier products by eq. 10-11, recomposition into
    B-spline form by knot removal. The product has degree ``p + q`` (per
    direction for surfaces) and the knot vector that the factors' continuities
    allow (:func:`gnurbs.algorithms.product.product_knots`). Rational factors
    multiply numerators and denominators.

    Parameters
    ----------
    f, g : Curve or Surface
        Scalar (``dim == 1``) curves on the same domain, or scalar tensor-product
        surfaces on the same domain.

    Returns
    -------
    Curve or Surface
        Of degree ``f.degree + g.degree`` (``degrees`` added per direction).

    Examples
    --------
    >>> import numpy as np
    >>> from gnurbs import Curve
    >>> f = Curve(1, [0, 0, 1, 1], [[1.0], [2.0]])
    >>> h = multiply(f, f)
    >>> h.degree, h.control_points.ravel().tolist()
    (2, [1.0, 2.0, 4.0])
    """
    from .algorithms.product import multiply_tensor

    if isinstance(f, Curve) and isinstance(g, Curve):
        degs_f, degs_g = (f.degree,), (g.degree,)
        kf, kg = (np.asarray(f.knots),), (np.asarray(g.knots),)
    elif isinstance(f, Surface) and isinstance(g, Surface):
        degs_f, degs_g = f.degrees, g.degrees
        kf = tuple(np.asarray(k) for k in f.knots)
        kg = tuple(np.asarray(k) for k in g.knots)
    else:
        raise OperationError(
            f"multiply needs two Curves or two Surfaces: got {type(f).__name__} and "
            f"{type(g).__name__}"
        )
    if f.dim != 1 or g.dim != 1:
        raise OperationError(
            f"multiply needs scalar factors (dim 1): got f.dim={f.dim}, g.dim={g.dim}"
        )
    rational = f.is_rational or g.is_rational
    hf = np.asarray(to_homogeneous(np.asarray(f.control_points), _w(f)))
    hg = np.asarray(to_homogeneous(np.asarray(g.control_points), _w(g)))
    if rational:
        hf, hg = _with_weight(hf, f), _with_weight(hg, g)
    knots, h = multiply_tensor(degs_f, kf, hf, degs_g, kg, hg)
    degs = tuple(a + b for a, b in zip(degs_f, degs_g, strict=True))
    k = 1 if rational else 0
    if isinstance(f, Curve):
        return Curve._from_homogeneous(degs[0], knots[0], h, 1, k)
    return Surface._from_homogeneous((degs[0], degs[1]), knots, h, 1, k)


def _w(c: Curve | Surface):
    return None if c.weights is None else np.asarray(c.weights)


def _with_weight(h: np.ndarray, c: Curve | Surface) -> np.ndarray:
    if c.is_rational:
        return h
    return np.concatenate([h, np.ones(h.shape[:-1] + (1,))], axis=-1)
