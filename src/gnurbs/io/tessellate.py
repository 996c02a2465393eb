"""Triangle meshes of surfaces to a chord-height (sag) tolerance and a maximum edge length.

The mesh is a tensor grid of parameters, refined where needed: it starts at
the distinct knots with ``degree + 1`` pieces per span (``max(p, 1) + 1``),
then every cell whose two triangles deviate from the exact surface by more
than ``sag`` at 13 test parameters (corners' midpoints, quarter points and
centre), or whose edges are longer than ``max_edge``, has its ``u`` and/or
``v`` interval halved, until none does. Halving whole grid lines keeps the
mesh conforming (no T-junctions). The deviation measured is
``|S(u, v) - L(u, v)|``, ``L`` the triangle's linear interpolation, an upper
bound of the distance from the mesh point ``L(u, v)`` to the surface.

Vertices that coincide (seams of closed surfaces, collapsed rows at poles)
are welded and the triangles that degenerate are dropped, so the mesh of a
closed surface (torus, sphere, revolved solid) is watertight. Vertex normals
come from the exact surface, ``S_u x S_v / |S_u x S_v|``, and at a pole (a
collapsed row, ``S_u = 0`` or ``S_v = 0``) from its limit ``S_uv x S_v`` or
``S_u x S_uv`` (signed by the side of the domain).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .._errors import OperationError, ParameterError
from ..core import knots as _knots
from ..core.surface import Surface

__all__ = ["Mesh", "tessellate"]

# Test points inside a cell (s, t in [0, 1]^2), away from the corners (exact there).
_S, _T = np.meshgrid([0.25, 0.5, 0.75], [0.25, 0.5, 0.75], indexing="ij")
_TEST = np.concatenate(
    [np.stack([_S.ravel(), _T.ravel()], 1), [[0.5, 0.0], [0.0, 0.5], [1.0, 0.5], [0.5, 1.0]]]
)


@dataclass(frozen=True, eq=False)
class Mesh:
    """A triangle mesh: ``vertices (n, 3)``, ``triangles (m, 3)`` (int), ``normals (n, 3)`` or None.

    Triangles are counter-clockwise seen from the side the normals point to.
    """

    vertices: NDArray[np.float64]
    triangles: NDArray[np.int64]
    normals: NDArray[np.float64] | None = None

    def __post_init__(self) -> None:
        v = np.array(self.vertices, dtype=np.float64)
        t = np.array(self.triangles, dtype=np.int64).reshape(-1, 3)
        if v.ndim != 2 or v.shape[1] != 3:
            raise ParameterError(f"vertices: must have shape (n, 3): got {v.shape}")
        if t.size and (t.min() < 0 or t.max() >= v.shape[0]):
            raise ParameterError(f"triangles: indices must lie in [0, {v.shape[0]})")
        for a in (v, t):
            a.setflags(write=False)
        object.__setattr__(self, "vertices", v)
        object.__setattr__(self, "triangles", t)
        if self.normals is not None:
            n = np.array(self.normals, dtype=np.float64)
            n.setflags(write=False)
            object.__setattr__(self, "normals", n)

    @property
    def n_vertices(self) -> int:
        """Number of vertices."""
        return int(self.vertices.shape[0])

    @property
    def n_triangles(self) -> int:
        """Number of triangles."""
        return int(self.triangles.shape[0])

    def edges(self) -> NDArray[np.int64]:
        """Directed edges ``(3 m, 2)`` of the triangles, in triangle order.

        Returns
        -------
        ndarray of int64, shape (3 m, 2)
        """
        t = self.triangles
        return np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])

    @property
    def is_watertight(self) -> bool:
        """Every edge is shared by exactly two triangles, traversed in opposite directions."""
        e = self.edges()
        if e.size == 0:
            return False
        key = np.sort(e, axis=1)
        _, counts = np.unique(key, axis=0, return_counts=True)
        _, directed = np.unique(e, axis=0, return_counts=True)
        return bool(np.all(counts == 2) and np.all(directed == 1))

    @property
    def area(self) -> float:
        """Total triangle area."""
        a, b, c = (self.vertices[self.triangles[:, i]] for i in range(3))
        return float(0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum())

    @property
    def volume(self) -> float:
        """Signed enclosed volume (divergence theorem; meaningful when watertight)."""
        a, b, c = (self.vertices[self.triangles[:, i]] for i in range(3))
        return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def _initial(knots: NDArray[np.float64], degree: int) -> NDArray[np.float64]:
    bp = _knots.breakpoints(knots, degree)
    pieces = max(degree, 1) + 1
    steps = np.linspace(0.0, 1.0, pieces + 1)[:-1]
    inner = (bp[:-1, None] + np.diff(bp)[:, None] * steps[None, :]).ravel()
    return np.append(inner, bp[-1])


def _cell_errors(
    s: Surface, u: NDArray[np.float64], v: NDArray[np.float64], grid: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Per cell: max deviation on the u-edge midpoints, the v-edge midpoints, and overall."""
    du, dv = np.diff(u), np.diff(v)
    su, tv = _TEST[:, 0], _TEST[:, 1]
    uu = u[:-1, None, None] + du[:, None, None] * su[None, None, :]
    vv = v[None, :-1, None] + dv[None, :, None] * tv[None, None, :]
    uu, vv = np.broadcast_arrays(uu, vv)
    exact = np.asarray(s.evaluate(uu.ravel(), vv.ravel())).reshape(*uu.shape, 3)
    p00, p10 = grid[:-1, :-1, None], grid[1:, :-1, None]
    p01, p11 = grid[:-1, 1:, None], grid[1:, 1:, None]
    lower = (su >= tv)[None, None, :, None]  # triangle (00, 10, 11) below the diagonal s = t
    a, b = su[None, None, :, None], tv[None, None, :, None]
    lin_lo = p00 + a * (p10 - p00) + b * (p11 - p10)
    lin_hi = p00 + b * (p01 - p00) + a * (p11 - p01)
    dev = np.linalg.norm(exact - np.where(lower, lin_lo, lin_hi), axis=-1)
    # Test points 9 and 12 lie on the cell's u-edges, 10 and 11 on its v-edges.
    on_u = np.maximum(dev[..., 9], dev[..., 12])
    on_v = np.maximum(dev[..., 10], dev[..., 11])
    return on_u, on_v, dev.max(-1)


def _refine_grid(
    s: Surface, sag: float, max_edge: float, max_vertices: int
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    u = _initial(np.asarray(s.knots[0]), s.degrees[0])
    v = _initial(np.asarray(s.knots[1]), s.degrees[1])
    for _ in range(60):
        grid = np.asarray(s.evaluate_grid(u, v))
        err_u, err_v, err = _cell_errors(s, u, v, grid)
        len_u = np.linalg.norm(np.diff(grid, axis=0), axis=-1)  # (nu-1, nv)
        len_v = np.linalg.norm(np.diff(grid, axis=1), axis=-1)  # (nu, nv-1)
        diag = np.linalg.norm(grid[1:, 1:] - grid[:-1, :-1], axis=-1)
        bad = (err > sag) | (diag > max_edge)
        big_u, big_v = err_u >= 0.5 * err, err_v >= 0.5 * err
        both = ~big_u & ~big_v  # the error is inside the cell: halve it both ways
        long_u = (len_u[:, 1:] > max_edge) | (len_u[:, :-1] > max_edge)
        long_v = (len_v[1:, :] > max_edge) | (len_v[:-1, :] > max_edge)
        split_u = (bad & (big_u | both)) | long_u
        split_v = (bad & (big_v | both)) | long_v
        iu, iv = np.flatnonzero(split_u.any(axis=1)), np.flatnonzero(split_v.any(axis=0))
        if iu.size == 0 and iv.size == 0:
            return u, v, grid
        u = np.sort(np.concatenate([u, 0.5 * (u[iu] + u[iu + 1])]))
        v = np.sort(np.concatenate([v, 0.5 * (v[iv] + v[iv + 1])]))
        if u.size * v.size > max_vertices:
            break
    raise OperationError(
        f"tessellate: sag={sag!r}, max_edge={max_edge!r} need more than max_vertices="
        f"{max_vertices} vertices"
    )


def _normals(s: Surface, u: NDArray[np.float64], v: NDArray[np.float64]) -> NDArray[np.float64]:
    d = np.asarray(s.derivatives_grid(u, v, 2))
    su, sv, suv = d[1, 0], d[0, 1], d[1, 1]
    n = np.cross(su, sv)
    lu, lv = np.linalg.norm(su, axis=-1), np.linalg.norm(sv, axis=-1)
    su_zero, sv_zero = lu <= 1e-9 * lv, lv <= 1e-9 * lu
    if (su_zero | sv_zero).any():  # pole: the limit of S_u x S_v along the collapsed row
        vmid, umid = 0.5 * (v[0] + v[-1]), 0.5 * (u[0] + u[-1])
        sign_v = np.where(v[None, :] <= vmid, 1.0, -1.0)[..., None]
        sign_u = np.where(u[:, None] <= umid, 1.0, -1.0)[..., None]
        n = np.where(su_zero[..., None], sign_v * np.cross(suv, sv), n)
        n = np.where(sv_zero[..., None], sign_u * np.cross(su, suv), n)
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def _weld(points: NDArray[np.float64], tol: float) -> NDArray[np.int64]:
    """Index of the representative of each point (points within ``tol`` merged)."""
    from scipy.spatial import KDTree

    parent = np.arange(points.shape[0])
    pairs = KDTree(points).query_pairs(tol, output_type="ndarray")
    for a, b in pairs[np.argsort(pairs[:, 0], kind="stable")].tolist():
        ra, rb = a, b
        while parent[ra] != ra:
            ra = parent[ra]
        while parent[rb] != rb:
            rb = parent[rb]
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)
    while True:
        nxt = parent[parent]
        if np.array_equal(nxt, parent):
            return parent
        parent = nxt


def tessellate(
    surface: Surface, *, sag: float, max_edge: float | None = None, max_vertices: int = 2_000_000
) -> Mesh:
    """A triangle mesh within ``sag`` of the surface with edges at most ``max_edge`` long.

    Parameters
    ----------
    surface : Surface
        A 3-D surface (B-spline, NURBS or GNURBS).
    sag : float, keyword-only
        Chord-height tolerance: the largest deviation of a triangle from the
        surface at the test parameters (see the module docstring).
    max_edge : float, keyword-only, optional
        Longest allowed triangle edge (default: no limit).
    max_vertices : int, keyword-only
        Refinement stops with :class:`OperationError` beyond this many grid vertices.

    Returns
    -------
    Mesh
        Welded (watertight for closed surfaces), with exact unit vertex normals.

    Examples
    --------
    >>> import gnurbs
    >>> m = tessellate(gnurbs.sphere([0, 0, 0], 1.0), sag=1e-3)
    >>> m.is_watertight, abs(m.volume - 4 / 3 * np.pi) < 4 * np.pi * 1e-3
    (True, True)
    """
    if not isinstance(surface, Surface) or surface.dim != 3:
        raise OperationError("surface: tessellate needs a 3-D gnurbs Surface")
    if not (np.isfinite(sag) and sag > 0):
        raise ParameterError(f"sag={float(sag)!r}: must be a positive finite number")
    limit = np.inf if max_edge is None else float(max_edge)
    if not limit > 0:
        raise ParameterError(f"max_edge={float(limit)!r}: must be positive")
    u, v, grid = _refine_grid(surface, float(sag), limit, int(max_vertices))
    normals = _normals(surface, u, v).reshape(-1, 3)
    points = grid.reshape(-1, 3)
    nv = v.size
    i, j = np.meshgrid(np.arange(u.size - 1), np.arange(nv - 1), indexing="ij")
    a, b = (i * nv + j).ravel(), ((i + 1) * nv + j).ravel()
    c, d = ((i + 1) * nv + j + 1).ravel(), (i * nv + j + 1).ravel()
    tris = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    scale = float(np.ptp(points, axis=0).max()) or 1.0
    rep = _weld(points, 1e-10 * scale)
    tris = rep[tris]
    keep = (tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 0] != tris[:, 2])
    used, inverse = np.unique(tris[keep], return_inverse=True)
    return Mesh(points[used], inverse.reshape(-1, 3), normals[used])
