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
- :func:`atomic_write`: the one file writer of gnurbs (JSON, CAD, meshes,
  figures, reports): a temporary file in the same directory, fsync and
  :func:`os.replace`, so a crash never leaves a half-written file.
"""

from __future__ import annotations

import numbers
import os
import secrets
import types
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ._config import PrecisionError, require_x64
from ._errors import ArgumentTypeError, GnurbsError, ParameterError

__all__ = [
    "plain",
    "real_array",
    "finite_scalar",
    "bounded_int",
    "nonnegative_int",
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
    "MAX_RESULT_DEGREE",
    "MAX_GRADED_LEVELS",
    "MAX_SIMPSON_INTERVALS",
    "MAX_SUBDIVISIONS",
    "as_path",
    "expect_type",
    "int_pair",
]

MAX_DERIVATIVE_ORDER = 64
"""Largest derivative order accepted by ``derivatives`` (orders above the degree are zero)."""

MAX_GRID_POINTS = 10**8
"""Largest number of evaluation points (or grid nodes) one call may request."""

MAX_ELEVATION = 64
"""Largest degree elevation count (``times``) of one call."""

MAX_QUADRATURE_POINTS = 64
"""Largest Gauss-Legendre order per span accepted by the energies."""

MAX_GRADED_LEVELS = 64
"""Largest ``n_levels`` of the graded quadrature rule (``energy.graded``): ``2 n_levels + 2``
pieces per span; at the default ratio 0.2 level 64 is a piece of width ~1e-45."""

MAX_SIMPSON_INTERVALS = 4096
"""Largest ``n_intervals`` of the composite Simpson rule (``energy.simpson``) per span."""

MAX_ITERATIONS = 10**7
"""Largest iteration count an optimizer option may ask for."""

MAX_SUBDIVISIONS = 1024
"""Largest number of pieces per knot span of an arc-length table (``n_sub``)."""

MAX_RESULT_DEGREE = 256
"""Largest degree of a curve (product of the two degrees of a surface) that an exact
construction may build: an exact rational derivative doubles the degree per order."""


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
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
        value = value.item()  # a 0-d array is a number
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


def nonnegative_int(value: Any, name: str, error: type[GnurbsError]) -> int:
    """``value`` as a Python int ``>= 0``; NumPy integers accepted, bools and floats refused.

    The rule of degrees (:func:`gnurbs.knots.validate_degree`) and of
    multiplicity counts, with their messages (``repr`` of the value).

    Parameters
    ----------
    value : object
        A count or a degree: an int or a NumPy integer.
    name : str
        The argument, as the message names it.
    error : type
        The :class:`~gnurbs.GnurbsError` subclass to raise.

    Returns
    -------
    int

    Examples
    --------
    >>> nonnegative_int(np.int64(2), "degree", ParameterError)
    2
    >>> nonnegative_int(-1, "times", ParameterError)
    Traceback (most recent call last):
    ...
    gnurbs._errors.ParameterError: times must be non-negative: times=-1 < 0
    """
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise error(f"{name} must be an integer: got {value!r}")
    if value < 0:
        raise error(f"{name} must be non-negative: {name}={int(value)} < 0")
    return int(value)


def int_pair(
    value: Any,
    name: str,
    *,
    low: int = 0,
    high: int | None = None,
    error: type[GnurbsError] = ParameterError,
    limit_name: str | None = None,
) -> tuple[int, int]:
    """``value`` as a pair of Python ints, each in ``[low, high]`` (degrees, net sizes).

    A tuple, list or 1-d array of two integers; anything else (a scalar, a
    string, a nested list, floats, bools) raises ``error`` naming the argument,
    the value and the rule, before any allocation.

    Parameters
    ----------
    value : object
        User input.
    name : str
        Argument name used in the message (entries are ``name[0]``, ``name[1]``).
    low, high : int
        Bounds of each entry (``high`` optional).
    error : type, default ParameterError
        The :class:`~gnurbs.GnurbsError` subclass raised.
    limit_name : str, optional
        The documented limit of ``high`` (``docs/limits.md``), named in the message.

    Returns
    -------
    (int, int)

    Examples
    --------
    >>> int_pair((2, 3), "degrees")
    (2, 3)
    >>> int_pair(3, "degrees")
    Traceback (most recent call last):
    ...
    gnurbs._errors.ParameterError: degrees must be a pair of integers: got int 3
    """
    ok = isinstance(value, tuple | list) or (isinstance(value, np.ndarray) and value.ndim == 1)
    if not ok or len(value) != 2:
        raise error(f"{name} must be a pair of integers: got {type(value).__name__} {value!r:.60}")
    a, b = (
        bounded_int(
            plain(v), f"{name}[{i}]", low=low, high=high, error=error, limit_name=limit_name
        )
        for i, v in enumerate(value)
    )
    return a, b


def expect_type(
    value: Any, name: str, kinds: type | types.UnionType | tuple[type, ...], what: str
) -> Any:
    """``value`` when it is an instance of ``kinds``, else :class:`~gnurbs.ArgumentTypeError`.

    Parameters
    ----------
    value : object
        User input.
    name : str
        Argument name used in the message.
    kinds : type, union of types or tuple of type
        Accepted classes.
    what : str
        What the argument takes, in words (``"a gnurbs.Curve"``).

    Returns
    -------
    object
        ``value``, unchanged.

    Examples
    --------
    >>> expect_type(None, "curve", int, "an int")
    Traceback (most recent call last):
    ...
    gnurbs._errors.ArgumentTypeError: curve must be an int: got NoneType None
    """
    if not isinstance(value, kinds):
        raise ArgumentTypeError(f"{name} must be {what}: got {type(value).__name__} {value!r:.60}")
    return value


def atomic_write(
    path: str | os.PathLike[str],
    data: str | bytes | Callable[[Path], object],
    *,
    fsync: bool = True,
) -> Path:
    """Write a file atomically: a temporary file beside ``path``, fsync, then :func:`os.replace`.

    The one writer every gnurbs file output goes through (JSON, CAD and mesh
    files, PNG figures, reports). On any failure (an exception in the writer, a
    full disk, an interrupt) the temporary file is removed and ``path`` keeps its
    previous content.

    Parameters
    ----------
    path : str or os.PathLike
        The target. A symbolic link is followed: its target file is replaced and
        the link kept.
    data : str, bytes or callable
        Text (written as UTF-8), bytes, or ``write(tmp)``, a function that writes
        the file at the temporary path ``tmp`` itself (a library writer). ``tmp``
        keeps ``path``'s extension, since libraries choose formats by it.
    fsync : bool
        Flush the new file to the disk before the rename (default). ``False``
        suits a frequent autosave: still atomic, not durable across a power cut.

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    GnurbsError
        When ``write(tmp)`` left no file or an empty one (the target is kept).
    OSError
        From the file system (the target is kept).

    Notes
    -----
    The new file has the mode of the file it replaces, or for a new file
    ``0o666`` less the process umask, as :func:`open` would give it (the
    temporary file is created by :func:`os.open` with mode ``0o666``, so the
    kernel applies the umask; ``mkstemp``'s ``0o600`` is never used).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> atomic_write(d / "a.txt", "hello").read_text()
    'hello'
    >>> atomic_write(d / "b.bin", lambda tmp: tmp.write_bytes(b"ab")).read_bytes()
    b'ab'
    """
    p = as_path(path)
    target = Path(os.path.realpath(p)) if p.is_symlink() else p
    tmp, fd = _temporary_beside(target)
    try:
        if callable(data):
            os.close(fd)
            fd = -1
            data(tmp)
            if not tmp.exists() or tmp.stat().st_size == 0:
                raise GnurbsError(f"{p}: the writer produced no data")
            fd = os.open(tmp, os.O_RDONLY) if fsync else -1
        else:
            payload = data.encode("utf-8") if isinstance(data, str) else bytes(data)
            view = memoryview(payload)
            while view:
                view = view[os.write(fd, view) :]
        if fd >= 0:
            if fsync:
                os.fsync(fd)
            os.close(fd)
            fd = -1
        if target.exists():
            os.chmod(tmp, target.stat().st_mode & 0o7777)
        os.replace(tmp, target)
    except BaseException:
        if fd >= 0:
            os.close(fd)
        tmp.unlink(missing_ok=True)
        raise
    return p


def _temporary_beside(target: Path) -> tuple[Path, int]:
    """A new file ``.STEM.RANDOM.SUFFIX`` beside ``target``, open to write, mode 0o666 & ~umask."""
    folder = target.parent if str(target.parent) else Path(".")
    for _ in range(100):
        tmp = folder / f".{target.stem}.{secrets.token_hex(4)}{target.suffix}"
        try:
            return tmp, os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
        except FileExistsError:
            continue
    raise FileExistsError(f"{target}: no free temporary name beside it")


def as_path(path: Any, error: type[GnurbsError] = ParameterError) -> Path:
    """``path`` (a ``str`` or :class:`os.PathLike`) as a :class:`~pathlib.Path`, else ``error``.

    Examples
    --------
    >>> as_path("a.json").suffix
    '.json'
    """
    if isinstance(path, bool) or not isinstance(path, str | os.PathLike):
        raise error(f"path must be a str or os.PathLike: got {type(path).__name__} {path!r:.60}")
    return Path(path)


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
