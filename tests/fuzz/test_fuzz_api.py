"""Fuzz: every public entry point with hostile arguments, one argument at a time (issue 13).

A deterministic table (no randomness): for each public function and method of
``gnurbs``, ``gnurbs.toolkit``, ``gnurbs.io``, ``gnurbs.energy``,
``gnurbs.optimize``, ``gnurbs.sculpt`` and ``gnurbs.fit`` one valid call is
given; the sweep first runs it as given (it must succeed), then replaces each
argument in turn by each value of ``HOSTILE`` (``None``, strings, complex
numbers, nested lists, wrong shapes, NaN and infinities, 0-d arrays, booleans,
huge counts, an object). Every case must return finite geometry/arrays or raise
a gnurbs error (a ``ValueError`` subclass) with a plain-number message, within
the time bound of ``fuzzlib``.
"""

from __future__ import annotations

import resource
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from fuzzlib import run_case

import gnurbs
import reference
from gnurbs import Curve, Surface, energy, fit, io, optimize, sculpt, toolkit
from gnurbs import basis as gbasis
from gnurbs import knots as gknots
from gnurbs import properties as gprops

HOSTILE: list[Any] = [
    None,
    "x",
    "0.5",
    1j,
    [[0.5]],
    [[[0.5, 0.5]]],
    [],
    float("nan"),
    float("inf"),
    -float("inf"),
    np.array(0.5),
    np.zeros((2, 2, 2)),
    True,
    -1,
    10**9,
    10**30,
    object(),
]


def _names(v: Any) -> str:
    r = repr(v)
    return r if len(r) < 40 else r[:37] + "..."


CURVE = Curve(2, [0, 0, 0, 0.5, 1, 1, 1], [[0, 0], [1, 2], [3, 1], [4, 0]], [1, 0.5, 2, 1])
GCURVE = Curve(2, [0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]], [[1, 2], [2, 1], [1, 1]])
CURVE3 = Curve(3, [0, 0, 0, 0, 1, 1, 1, 1], [[0, 0, 0], [1, 2, 0], [2, -1, 1], [3, 0, 2]])
SCALAR = Curve(2, [0, 0, 0, 1, 1, 1], [[0.0], [1.0], [0.5]])
SURF = gnurbs.sphere([0, 0, 0], 1.0)
PATCH = Surface(
    (2, 2),
    ([0, 0, 0, 1, 1, 1], [0, 0, 0, 1, 1, 1]),
    [[[i, j, 0.3 * (i - 1) * (j - 1)] for j in range(3)] for i in range(3)],
)
SSCALAR = Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), [[[0.0], [1.0]], [[1.0], [2.0]]])
PTS = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.5], [3.0, 2.0], [4.0, 1.0], [5.0, 0.0]])
GRID = np.array([[[i, j, np.sin(i + j)] for j in range(5)] for i in range(5)], dtype=float)
U = np.linspace(0.0, 1.0, 7)

Call = tuple[str, Callable[..., Any], tuple[Any, ...], dict[str, Any]]


def method(obj: Any, name: str) -> Callable[..., Any]:
    return getattr(obj, name)


def _table() -> list[Call]:  # noqa: PLR0915 (one table)
    t: list[Call] = []

    def add(label: str, fn: Callable[..., Any], *args: Any, **kwargs: Any) -> None:
        t.append((label, fn, args, kwargs))

    # constructors and shapes (gnurbs.__all__)
    add("Curve", Curve, 1, [0, 0, 1, 1], [[0.0, 0.0], [1.0, 1.0]], [1.0, 2.0])
    add("Surface", Surface, (1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), np.zeros((2, 2, 3)))
    add("multiply", gnurbs.multiply, SCALAR, SCALAR)
    add("line", gnurbs.line, [0, 0], [1, 1])
    add("polyline", gnurbs.polyline, PTS)
    add("circle", gnurbs.circle, [0, 0, 0], 1.0, [0, 0, 1], n_arcs=4)
    add("arc", gnurbs.arc, [0, 0], 1.0, 0.0, 1.0)
    add("ellipse", gnurbs.ellipse, [0, 0], 2.0, 1.0)
    add("revolve", gnurbs.revolve, gnurbs.line([1, 0, 0], [1, 0, 1]), angle=3.0)
    add("cylinder", gnurbs.cylinder, [0, 0, 0], 1.0, 2.0)
    add("sphere", gnurbs.sphere, [0, 0, 0], 1.0)
    add("torus", gnurbs.torus, [0, 0, 0], 2.0, 0.5)
    add("periodic_curve", gnurbs.periodic_curve, 2, [[1, 0], [0, 1], [-1, 0], [0, -1]])
    add(
        "periodic_surface",
        gnurbs.periodic_surface,
        (2, 1),
        np.array([[[np.cos(a), np.sin(a), z] for z in (0, 1)] for a in np.arange(5) * 1.2]),
    )
    add("make_periodic", gnurbs.make_periodic, gnurbs.circle([0, 0], 1.0), continuity=0)
    add("quarter_circle", gnurbs.quarter_circle, 2.0, degree=2, n_spans=1)
    add("lift", gnurbs.lift, SCALAR, [1.0, 2.0, 3.0])
    add("lift_surface", gnurbs.lift_surface, SSCALAR, np.ones((2, 2)))
    add("interpolate", gnurbs.interpolate, PTS, 3)
    add("approximate", gnurbs.approximate, PTS, 2, n_ctrl=4)
    add("interpolate_surface", gnurbs.interpolate_surface, GRID, (2, 2))
    add("approximate_surface", gnurbs.approximate_surface, GRID, (2, 2), n_ctrl=(4, 4))

    # Curve methods
    for name, args, kwargs in [
        ("evaluate", (U,), {}),
        ("derivatives", (U, 2), {}),
        ("insert_knot", (0.3, 1), {}),
        ("refine", ([0.2, 0.7],), {}),
        ("remove_knot", (0.5,), {"times": 1, "tol": 1e-9}),
        ("elevate_degree", (1,), {}),
        ("split", (0.4,), {}),
        ("reparameterize", ((0.0, 2.0),), {}),
        ("arc_length", (0.1, 0.9), {}),
        ("translate", ([1.0, 2.0],), {}),
        ("scale", (2.0,), {}),
        ("transform", (np.eye(2), [1.0, 0.0]), {}),
        ("allclose", (CURVE,), {"atol": 1e-9}),
        ("derivative", (1,), {}),
        ("tangent", (U,), {}),
        ("normal", (U,), {}),
        ("curvature", (U,), {}),
        ("project", (PTS,), {}),
        ("parameter_at_length", ([0.5, 1.0],), {}),
        ("bezier_extraction", (), {}),
        ("to_bezier", (), {}),
        ("add_coordinate", ([0.0, 1.0, 2.0, 3.0],), {}),
    ]:
        add(f"Curve.{name}", method(CURVE, name), *args, **kwargs)
    add("Curve.torsion", method(CURVE3, "torsion"), U)
    add("Curve.binormal", method(CURVE3, "binormal"), U)
    add("Curve(gnurbs).to_nurbs", method(GCURVE, "to_nurbs"))
    add("Curve(gnurbs).elevate_degree", method(GCURVE, "elevate_degree"), 1, multiplier=None)

    # Surface methods
    for name, args, kwargs in [
        ("evaluate", (U, U), {}),
        ("evaluate_grid", (U, U[:3]), {}),
        ("derivatives", (U, U, 1), {}),
        ("derivatives_grid", (U, U[:3], 1), {}),
        ("insert_knot", (), {"u": 0.3, "v": 0.6, "times": 1}),
        ("refine", (), {"u": [0.2], "v": [0.3, 0.6]}),
        ("remove_knot", (), {"u": 0.5, "times": 1, "tol": 1e-9}),
        ("elevate_degree", (1, 1), {}),
        ("split", (), {"u": 0.3}),
        ("isocurve", (), {"v": 0.4}),
        ("reverse", (), {"u": True}),
        ("derivative", (1, 0), {}),
        ("translate", ([1.0, 2.0, 3.0],), {}),
        ("scale", (2.0,), {}),
        ("transform", (np.eye(3), [0.0, 0.0, 1.0]), {}),
        ("normal", ([0.3], [0.4]), {}),
        ("gaussian_curvature", ([0.3], [0.4]), {}),
        ("mean_curvature", ([0.3], [0.4]), {}),
        ("principal_curvatures", ([0.3], [0.4]), {}),
        ("first_fundamental_form", ([0.3], [0.4]), {}),
        ("second_fundamental_form", ([0.3], [0.4]), {}),
        ("project", ([[0.1, 0.2, 0.1]],), {}),
        ("allclose", (PATCH,), {}),
        ("to_bezier", (), {}),
    ]:
        add(f"Surface.{name}", method(PATCH, name), *args, **kwargs)
    add("Surface(sphere).to_nurbs", method(SURF, "to_nurbs"))

    # knots, basis, properties
    k = [0, 0, 0, 0.5, 1, 1, 1]
    add("knots.validate_degree", gknots.validate_degree, 2)
    add("knots.validate_knots", gknots.validate_knots, k, 2)
    add("knots.domain", gknots.domain, k, 2)
    add("knots.multiplicity", gknots.multiplicity, k, 0.5)
    add("knots.unique_knots", gknots.unique_knots, k)
    add("knots.breakpoints", gknots.breakpoints, k, 2)
    add("knots.is_clamped", gknots.is_clamped, k, 2)
    add("knots.clamped_uniform", gknots.clamped_uniform, 5, 2)
    add("knots.clamped", gknots.clamped, [0.5], 2, (0.0, 1.0))
    add("knots.periodic_knots", gknots.periodic_knots, 5, 2)
    add("knots.is_periodic", gknots.is_periodic, gknots.periodic_knots(5, 2), 2)
    add("knots.cyclic_structure", gknots.cyclic_structure, gknots.periodic_knots(5, 2), 2)
    add("knots.periodic_window", gknots.periodic_window, [0.0, 0.5, 1.0], 2)
    add("knots.wrap_parameters", gknots.wrap_parameters, [1.5, -0.2], (0.0, 1.0))
    add("knots.uniform_parameters", gknots.uniform_parameters, 5)
    add("knots.chord_length_parameters", gknots.chord_length_parameters, PTS)
    add("knots.centripetal_parameters", gknots.centripetal_parameters, PTS)
    add("knots.averaging_knots", gknots.averaging_knots, np.linspace(0, 1, 6), 3)
    add("knots.greville", gknots.greville, k, 2)
    add("knots.reparameterize", gknots.reparameterize, k, 2, (0.0, 2.0))
    add("knots.knot_gap_floor", gknots.knot_gap_floor, k, 2, 1e-3)
    add("basis.basis_functions", gbasis.basis_functions, k, 2, U)
    add("basis.basis_derivatives", gbasis.basis_derivatives, k, 2, U, 2)
    add("basis.design_matrix", gbasis.design_matrix, k, 2, U)
    add("basis.bernstein", gbasis.bernstein, 3, U)
    add("basis.check_parameters", gbasis.check_parameters, U, (0.0, 1.0))
    add("properties.span_bounding_boxes", gprops.span_bounding_boxes, CURVE)
    add("properties.in_bounding_boxes", gprops.in_bounding_boxes, CURVE, U)
    add("properties.in_convex_hull", gprops.in_convex_hull, CURVE, U)
    add("properties.weight_support", gprops.weight_support, CURVE, 1)
    add("properties.is_nurbs_inclusion", gprops.is_nurbs_inclusion, GCURVE)
    add("properties.as_nurbs", gprops.as_nurbs, CURVE)

    # toolkit
    add("toolkit.curve_parameters", toolkit.curve_parameters, PTS, "chord")
    add("toolkit.grid_parameters", toolkit.grid_parameters, GRID, "chord")
    add("toolkit.interpolation_knots", toolkit.interpolation_knots, np.linspace(0, 1, 6), 3)
    add("toolkit.approximation_knots", toolkit.approximation_knots, np.linspace(0, 1, 9), 2, 4)
    add(
        "toolkit.periodic_knots_from_breaks",
        toolkit.periodic_knots_from_breaks,
        np.linspace(0, 1, 6),
        3,
    )
    add("toolkit.least_squares_curve", toolkit.least_squares_curve, PTS, 2, n_ctrl=4)
    add("toolkit.fit_curve", toolkit.fit_curve, PTS, 2, tolerance=0.1)
    add("toolkit.correct_parameters", toolkit.correct_parameters, CURVE, PTS[:4] / 2, U[:4])
    add("toolkit.least_squares_surface", toolkit.least_squares_surface, GRID, (2, 2), n_ctrl=(4, 4))
    add("toolkit.fit_surface", toolkit.fit_surface, GRID, (2, 2), tolerance=0.1)
    add("toolkit.project_curve", toolkit.project_curve, CURVE, PTS)
    add("toolkit.project_surface", toolkit.project_surface, PATCH, [[0.1, 0.2, 0.3]])
    # points on the curve and the patch by the naive reference: evaluating them with gnurbs here,
    # at collection, made each xdist worker compile (or wait for) the evaluation kernels
    on_curve = reference.nurbs_curve_derivatives(
        CURVE.knots, CURVE.degree, CURVE.control_points, CURVE.weights, [0.3], 0
    )[0]
    on_patch = reference.nurbs_surface_derivatives(
        PATCH.knots, PATCH.degrees, PATCH.control_points, PATCH.weights, [0.3], [0.6], 0
    )[0, 0]
    add("toolkit.invert_curve", toolkit.invert_curve, CURVE, on_curve)
    add("toolkit.invert_surface", toolkit.invert_surface, PATCH, on_patch)
    add("toolkit.derivative_curve", toolkit.derivative_curve, CURVE, 1)
    add("toolkit.derivative_surface", toolkit.derivative_surface, PATCH, 1, 0)
    add("toolkit.parameter_at_length", toolkit.parameter_at_length, CURVE, [0.5])
    add("toolkit.equally_spaced", toolkit.equally_spaced, CURVE, 5)
    add(
        "toolkit.arc_length_parameterization",
        toolkit.arc_length_parameterization,
        CURVE,
        tolerance=1e-3,
    )

    # io
    text = io.dumps(CURVE)
    add("io.dumps", io.dumps, CURVE)
    add("io.loads", io.loads, text, max_bytes=10**6, max_numbers=10**5)
    add("io.to_document", io.to_document, CURVE)
    add("io.from_document", io.from_document, io.to_document(CURVE))
    add("io.format_for", io.format_for, "a.json")

    # fit
    base = Curve(1, [0, 0, 1, 1], [[0.0], [1.0]])
    su = np.linspace(0, 1, 9)
    vals = 1.0 + su**2
    add("fit.fit_linear", fit.fit_linear, base, su, vals)
    add("fit.fit_ma", fit.fit_ma, base, su, vals)
    add("fit.fit_gr", fit.fit_gr, base, su, vals, q=1)
    add("fit.elevation_operator", fit.elevation_operator, base, 1)
    add("fit.rational_design_matrix", fit.rational_design_matrix, base, su)
    sb = Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), [[[0.0, 0], [0, 1]], [[1, 0], [1, 1]]])
    uu, vv = np.meshgrid(su, su, indexing="ij")
    add("fit.fit_surface_linear", fit.fit_surface_linear, sb, uu.ravel(), vv.ravel(), uu.ravel())
    add("fit.surface_design_matrix", fit.surface_design_matrix, sb, uu.ravel(), vv.ravel())
    height = Curve(1, [0, 0, 1, 1], [[0.0, 1.5], [1.0, 1.5]])  # base x, height 1.5
    add("fit.relative_l2_error", fit.relative_l2_error, height, lambda u: np.ones(len(u)))

    # energy (values of a functional; building only for the constraints)
    add("energy.arc_length", lambda g, **kw: energy.arc_length(g, **kw), CURVE, n_gauss=4)
    add("energy.curvature_energy", energy.curvature_energy, CURVE, n_gauss=4)
    add("energy.derivative_energy", energy.derivative_energy, CURVE, order=2, n_gauss=4)
    add("energy.area", energy.area, PATCH, n_gauss=3)
    add("energy.thin_plate_energy", energy.thin_plate_energy, PATCH, n_gauss=3)
    add("energy.gaussian_curvature", energy.gaussian_curvature, PATCH, 0.3, 0.4)
    add("energy.mean_curvature", energy.mean_curvature, PATCH, 0.3, 0.4)
    add("energy.point_constraint", energy.point_constraint, [1.0, 1.0], 0.5)
    add("energy.normal_constraint", energy.normal_constraint, [0.0, 0.0, 1.0], 0.3, 0.4)
    add("energy.area_constraint", energy.area_constraint, 1.0, n_gauss=3)
    add("energy.gauss_legendre", energy.gauss_legendre, 4)
    add("energy.graded", energy.graded, 4, 2)
    add("energy.simpson", energy.simpson, 4)
    add("energy.least_motion", energy.least_motion, CURVE)
    add("energy.Freedom", energy.Freedom, CURVE, {"control_points": True})
    add(
        "energy.measure",
        energy.measure,
        energy.arc_length,
        CURVE,
        rtol=1e-6,
        n_gauss=4,
        max_levels=3,
    )

    # optimize and sculpt (short runs)
    add(
        "optimize.minimize",
        optimize.minimize,
        energy.arc_length,
        CURVE,
        max_iterations=2,
    )
    add(
        "sculpt.move_point",
        sculpt.move_point,
        CURVE,
        0.5,
        None,
        [2.0, 1.5],
        max_iterations=2,
    )
    add("sculpt.curvature_constraint", sculpt.curvature_constraint, 0.5, 0.3, 0.4)
    return t


TABLE = _table()

# Entry points that still let a hostile argument through as a bare exception (or would
# allocate past memory): issue 13 item 7. They are not run (a huge count could exhaust the
# machine); the list may only shrink. Empty: every entry of the table is swept.
KNOWN_FAILING: dict[str, str] = {}


def _params():
    for entry in TABLE:
        label = entry[0]
        if label in KNOWN_FAILING:
            mark = pytest.mark.xfail(reason=KNOWN_FAILING[label], run=False)
            yield pytest.param(entry, id=label, marks=mark)
        else:
            yield pytest.param(entry, id=label)


def _variants(args: tuple[Any, ...], kwargs: dict[str, Any]):
    for i in range(len(args)):
        for h in HOSTILE:
            a = list(args)
            a[i] = h
            yield f"arg{i}={_names(h)}", tuple(a), kwargs
    for key in kwargs:
        for h in HOSTILE:
            yield f"{key}={_names(h)}", args, {**kwargs, key: h}


@pytest.fixture
def _memory_bound():
    """Bound the address space to 8 GiB while a sweep runs: an unchecked count fails fast."""
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    bound = 8 * 2**30
    if soft == resource.RLIM_INFINITY or soft > bound:
        resource.setrlimit(resource.RLIMIT_AS, (bound, hard))
    yield
    resource.setrlimit(resource.RLIMIT_AS, (soft, hard))


@pytest.mark.parametrize("entry", list(_params()))
def test_public_entry_point_with_hostile_arguments(entry, _memory_bound):
    label, fn, args, kwargs = entry
    run_case("api-sweep", f"{label} (valid)", lambda: fn(*args, **kwargs))
    failures = []
    for what, a, kw in _variants(args, kwargs):
        try:
            run_case("api-sweep", f"{label}({what})", lambda a=a, kw=kw: fn(*a, **kw))
        except AssertionError as exc:
            failures.append(str(exc).splitlines()[0][:300])
    assert not failures, f"{len(failures)} cases failed:\n" + "\n".join(failures)
