"""Shared guards of the public boundary: finite, real, bounded values and atomic writes.

One small module every layer may call (it imports only :mod:`gnurbs._errors`
and :mod:`gnurbs._config`). The limits it enforces are listed, with their
defaults and errors, in ``docs/limits.md``:

- :func:`real_array`: a float64 array from user input, refusing complex
  numbers, strings and objects (NumPy would drop an imaginary part with only a
  ``ComplexWarning``) and, by default, NaN and infinities;
- :func:`finite_scalar`, :func:`bounded_int`: one real number / one integer
  with a documented range, the message showing plain numbers (``0.5``, not
  ``np.float64(0.5)``);
- :func:`require_x64` (re-exported from :mod:`gnurbs._config`): raises
  :class:`~gnurbs.PrecisionError` in traced entry points when JAX's 64-bit
  mode was switched off;
- :func:`atomic_write`: write a file through a temporary file in the same
  directory and :func:`os.replace`, so a crash never leaves a half-written file.
"""

from __future__ import annotations

import numbers
import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ._config import PrecisionError, require_x64
from ._errors import GnurbsError, ParameterError

__all__ = [
    "plain",
    "real_array",
    "finite_scalar",
    "bounded_int",
    "require_x64",
    "PrecisionError",
    "atomic_write",
    "real_vector",
    "finite_points",
    "MAX_DERIVATIVE_ORDER",
    "MAX_GRID_POINTS",
    "MAX_ELEVATION",
    "MAX_QUADRATURE_POINTS",
    "MAX_ITERATIONS",
]

MAX_DERIVATIVE_ORDER = 64
"""Largest derivative order accepted by ``derivatives`` (orders above the degree are zero)."""

MAX_GRID_POINTS = 10**8
"""Largest number of evaluation points (or grid nodes) one call may request."""

MAX_ELEVATION = 64
"""Largest degree elevation count (``times``) of one call."""

MAX_QUADRATURE_POINTS = 64
"""Largest Gauss-Legendre order per span accepted by the energies."""

MAX_ITERATIONS = 10**7
"""Largest iteration count an optimizer option may ask for."""


def plain(x: Any) -> Any:
    """A NumPy scalar as a plain Python number (for messages: ``0.5``, not ``np.float64(0.5)``)."""
    if isinstance(x, np.generic):
        return x.item()
    return x


def _is_complex(a: Any) -> bool:
    if isinstance(a, complex | np.complexfloating):
        return True
    if isinstance(a, np.ndarray):
        return np.iscomplexobj(a)
    return False


def real_array(
    value: Any,
    name: str,
    *,
    error: type[GnurbsError] = ParameterError,
    finite: bool = True,
    ndim: int | tuple[int, ...] | None = None,
) -> NDArray[np.float64]:
    """``value`` as a float64 array, refusing complex, string, object and (by default) NaN/inf.

    Parameters
    ----------
    value : array_like
        User input.
    name : str
        Argument name used in the message.
    error : type, default ParameterError
        The :class:`~gnurbs.GnurbsError` subclass raised.
    finite : bool, default True
        Refuse NaN and infinities.
    ndim : int or tuple of int, optional
        Accepted ranks.

    Examples
    --------
    >>> real_array([1, 2.5], "u").tolist()
    [1.0, 2.5]
    >>> real_array([1j], "u")
    Traceback (most recent call last):
    ...
    gnurbs._errors.ParameterError: u must be real numbers: got a complex value
    """
    if _is_complex(value):
        raise error(f"{name} must be real numbers: got a complex value")
    try:
        raw = np.asarray(value)
    except (TypeError, ValueError) as exc:
        raise error(f"{name} must be an array of real numbers: {exc}") from None
    if raw.dtype.kind == "c":
        raise error(f"{name} must be real numbers: got a complex value")
    if raw.dtype.kind not in "biuf":
        raise error(f"{name} must be an array of real numbers: got dtype {raw.dtype}")
    a = raw.astype(np.float64, copy=False)
    if ndim is not None:
        allowed = (ndim,) if isinstance(ndim, int) else ndim
        if a.ndim not in allowed:
            raise error(
                f"{name} must have {' or '.join(map(str, allowed))} axes: got shape {a.shape}"
            )
    if finite and not np.all(np.isfinite(a)):
        flat = int(np.flatnonzero(~np.isfinite(a.reshape(-1)))[0])
        idx = tuple(int(i) for i in np.unravel_index(flat, a.shape))
        where = f"{name}[{', '.join(map(str, idx))}]" if idx else name
        raise error(f"{name} must be finite: {where}={float(a[idx])}")
    return a


def finite_scalar(
    value: Any,
    name: str,
    *,
    error: type[GnurbsError] = ParameterError,
    low: float | None = None,
    high: float | None = None,
    low_open: bool = False,
) -> float:
    """``value`` as a finite Python float, optionally in ``[low, high]`` (``(low, high]``).

    Examples
    --------
    >>> finite_scalar(0.5, "gtol", low=0.0, low_open=True)
    0.5
    >>> finite_scalar(float("nan"), "gtol")
    Traceback (most recent call last):
    ...
    gnurbs._errors.ParameterError: gtol must be a finite real number: got nan
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise error(f"{name} must be a real number: got {type(value).__name__} {value!r}")
    x = float(value)
    if not np.isfinite(x):
        raise error(f"{name} must be a finite real number: got {x}")
    if low is not None and (x < low or (low_open and x == low)):
        raise error(f"{name} must be {'>' if low_open else '>='} {low}: got {x}")
    if high is not None and x > high:
        raise error(f"{name} must be <= {high}: got {x}")
    return x


def bounded_int(
    value: Any,
    name: str,
    *,
    low: int = 0,
    high: int | None = None,
    error: type[GnurbsError] = ParameterError,
    limit_name: str | None = None,
) -> int:
    """``value`` as a Python int in ``[low, high]``; bools and floats are refused.

    ``limit_name`` names the documented limit (``docs/limits.md``) in the message.

    Examples
    --------
    >>> bounded_int(3, "times", low=1, high=64)
    3
    >>> bounded_int(10**9, "times", low=1, high=64)
    Traceback (most recent call last):
    ...
    gnurbs._errors.ParameterError: times must be <= 64: got 1000000000
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise error(f"{name} must be an integer: got {type(value).__name__} {plain(value)!r}")
    n = int(value)
    if n < low:
        raise error(f"{name} must be >= {low}: got {n}")
    if high is not None and n > high:
        why = f" ({limit_name}, docs/limits.md)" if limit_name else ""
        raise error(f"{name} must be <= {high}{why}: got {n}")
    return n


def atomic_write(path: str | os.PathLike[str], data: str | bytes) -> Path:
    """Write ``data`` to ``path`` atomically: a temporary file in the same directory, then rename.

    Text is written as UTF-8. On any failure the temporary file is removed and
    ``path`` keeps its previous content.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> atomic_write(d / "a.txt", "hello").read_text()
    'hello'
    """
    p = Path(path)
    payload = data.encode("utf-8") if isinstance(data, str) else data
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=p.parent or ".")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(payload)
            f.flush()
            os.fsync(f.fileno())
        if p.exists():
            try:
                os.chmod(tmp, p.stat().st_mode & 0o7777)
            except OSError:
                pass
        else:
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, p)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    return p


def real_vector(value: Any, name: str, dim: int, *, broadcast: bool = False) -> NDArray[np.float64]:
    """A finite real vector of length ``dim`` (a scalar too when ``broadcast``).

    Examples
    --------
    >>> real_vector([1, 2], "offset", 2).tolist()
    [1.0, 2.0]
    >>> real_vector([1, 2, 3], "offset", 2)
    Traceback (most recent call last):
    ...
    gnurbs._errors.ShapeError: offset must have shape (2,): got shape (3,)
    """
    from ._errors import ShapeError

    a = real_array(value, name)
    if broadcast and a.ndim == 0:
        return np.full(dim, float(a))
    if a.shape != (dim,):
        raise ShapeError(f"{name} must have shape ({dim},): got shape {a.shape}")
    return a


def finite_points(points: NDArray[np.float64], operation: str) -> NDArray[np.float64]:
    """``points`` read-only, or :class:`~gnurbs.ControlPointError` when an entry overflowed."""
    from ._errors import ControlPointError

    if not np.all(np.isfinite(points)):
        raise ControlPointError(
            f"{operation} overflows float64: the resulting control points are not finite"
        )
    points.setflags(write=False)
    return points
