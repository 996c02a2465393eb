"""Format dispatch, the documented errors (unknown extension, 0-byte, truncated and malformed
files, unrepresentable entities, missing optional libraries), atomic writes, and hypothesis
round trips of random NURBS and GNURBS curves and surfaces through STEP and 3dm."""

from __future__ import annotations

import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import gnurbs
from exchange_common import curve_params, random_curve, random_surface, scale, surface_params
from gnurbs import FormatError, MissingDependencyError
from gnurbs import io as gio

CAD = ["step", "igs", "3dm"]
ALL = [*CAD, "stl", "obj", "ply", "vtk", "vtu"]


@pytest.fixture(scope="module")
def good_files(tmp_path_factory):
    d = tmp_path_factory.mktemp("good")
    rng = np.random.default_rng(0)
    items = [random_curve(rng, "nurbs"), random_surface(rng, "nurbs")]
    out = {ext: gio.save(items, d / f"parts.{ext}") for ext in CAD}
    s = gnurbs.sphere([0, 0, 0], 1.0)
    out.update({ext: gio.save(s, d / f"sphere.{ext}", sag=0.05) for ext in ALL[3:]})
    return out


def test_format_by_extension():
    assert [gio.format_for(f"a.{e}").name for e in ["STEP", "stp", "IGS", "iges", "3dm"]] == [
        "step",
        "step",
        "iges",
        "iges",
        "3dm",
    ]
    with pytest.raises(FormatError, match=r"unknown file extension '\.dxf'.*\.step"):
        gio.format_for("part.dxf")


def test_unknown_extension_on_save_and_load(tmp_path):
    c = gnurbs.circle([0, 0, 0], 1.0)
    with pytest.raises(FormatError, match="unknown file extension"):
        gio.save(c, tmp_path / "c.xyz")
    (tmp_path / "c.xyz").write_text("hello")
    with pytest.raises(FormatError, match="unknown file extension"):
        gio.load(tmp_path / "c.xyz")
    assert [p.name for p in tmp_path.iterdir()] == ["c.xyz"]


@pytest.mark.parametrize("ext", ALL)
def test_zero_byte_files(tmp_path, ext):
    path = tmp_path / f"empty.{ext}"
    path.write_bytes(b"")
    with pytest.raises(FormatError, match="empty file"):
        gio.load(path)


@pytest.mark.parametrize("ext", ALL)
def test_truncated_files(tmp_path, good_files, ext):
    data = good_files[ext].read_bytes()
    path = tmp_path / f"cut.{ext}"
    path.write_bytes(data[: len(data) // 3])
    with pytest.raises(FormatError, match=str(path)):
        gio.load(path)


@pytest.mark.parametrize("ext", ALL)
def test_wrong_content_for_the_extension(tmp_path, ext):
    path = tmp_path / f"wrong.{ext}"
    path.write_text('{"format": "gnurbs", "schema_version": 1, "type": "collection"}\n' * 40)
    with pytest.raises(FormatError, match=str(path)):
        gio.load(path)


@pytest.mark.parametrize("ext", ["step", "igs"])
def test_malformed_data(tmp_path, good_files, ext):
    text = good_files[ext].read_text(encoding="latin-1")
    if ext == "step":
        bad = text.replace("B_SPLINE_CURVE_WITH_KNOTS(", "B_SPLINE_CURVE_WITH_KNOTS((((", 1)
    else:  # an entity 126 whose parameter data says it has 1,000 control points
        bad = text.replace("126,", "126,999,", 1)
    path = tmp_path / f"bad.{ext}"
    path.write_text(bad, encoding="latin-1")
    with pytest.raises(FormatError, match=f"bad.{ext}"):
        gio.load(path)


@pytest.mark.parametrize("ext", CAD)
def test_unrepresentable_entities(tmp_path, ext):
    rng = np.random.default_rng(1)
    target = tmp_path / f"x.{ext}"
    with pytest.raises(FormatError, match="dim=4"):
        gio.save(random_curve(rng, "nurbs", dim=4), target)
    mesh = gnurbs.io.load(gio.save(gnurbs.sphere([0, 0, 0], 1.0), tmp_path / "m.stl", sag=0.1))
    with pytest.raises(FormatError, match="Mesh"):
        gio.save(mesh, target)
    assert not target.exists()


def test_degree_beyond_opencascade(tmp_path):
    c = random_curve(np.random.default_rng(2), "bspline", degree=26, n_ctrl=27)
    with pytest.raises(FormatError, match="maximum B-spline degree 25"):
        gio.save(c, tmp_path / "c.step")


@pytest.mark.parametrize(
    ("ext", "module", "hint"),
    [("step", "OCP", "cadquery-ocp"), ("3dm", "rhino3dm", "rhino3dm"), ("stl", "meshio", "meshio")],
)
def test_missing_optional_dependency(tmp_path, monkeypatch, ext, module, hint):
    monkeypatch.setitem(sys.modules, module, None)  # "import module" now raises ImportError
    with pytest.raises(MissingDependencyError, match=f"pip install .*{hint}") as info:
        gio.save(gnurbs.sphere([0, 0, 0], 1.0), tmp_path / f"s.{ext}")
    assert isinstance(info.value, ImportError) and isinstance(info.value, ValueError)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("ext", ["json", *CAD, "stl"])
def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path, ext):
    target = tmp_path / f"part.{ext}"
    good = gnurbs.sphere([0, 0, 0], 1.0)
    gio.save(good, target, **({"sag": 0.1} if ext == "stl" else {}))
    before = target.read_bytes()
    bad = random_curve(np.random.default_rng(3), "nurbs", dim=4) if ext != "json" else object()
    with pytest.raises((FormatError, TypeError)):
        gio.save(bad, target)
    assert target.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == [target.name]


def test_a_missing_folder_leaves_nothing(tmp_path):
    with pytest.raises(FileNotFoundError):
        gio.save(gnurbs.circle([0, 0, 0], 1.0), tmp_path / "no" / "c.step")
    assert list(tmp_path.iterdir()) == []


# --------------------------------------------------------------------------- hypothesis


@st.composite
def geometry(draw):
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    kind = draw(st.sampled_from(["nurbs", "gnurbs"]))
    if draw(st.booleans()):
        p = draw(st.integers(1, 3))
        return random_curve(rng, kind, degree=p, n_ctrl=draw(st.integers(p + 1, p + 5)))
    p, q = draw(st.integers(1, 3)), draw(st.integers(1, 2))
    n = (draw(st.integers(p + 1, p + 3)), draw(st.integers(q + 1, q + 2)))
    return random_surface(rng, kind, degrees=(p, q), n_ctrl=n)


@settings(max_examples=25, deadline=None)
@given(obj=geometry(), ext=st.sampled_from(["step", "3dm"]))
def test_round_trip_property(tmp_path_factory, obj, ext):
    path = gio.save(obj, tmp_path_factory.mktemp("rt") / f"g.{ext}")
    back = gio.load(path)
    exact = obj.to_nurbs()
    assert type(back) is type(obj) and not back.is_gnurbs
    if isinstance(obj, gnurbs.Curve):
        assert back.degree == exact.degree
        u = curve_params(obj, 200)
        a, b = back.evaluate(u), obj.evaluate(u)
    else:
        assert back.degrees == exact.degrees
        u, v = surface_params(obj, 200)
        a, b = back.evaluate(u, v), obj.evaluate(u, v)
    np.testing.assert_allclose(a, b, rtol=0, atol=1e-12 * scale(obj.control_points))
    for x, y in zip(
        [back.knots] if isinstance(back, gnurbs.Curve) else back.knots,
        [exact.knots] if isinstance(exact, gnurbs.Curve) else exact.knots,
        strict=True,
    ):
        np.testing.assert_array_equal(x, y)
    np.testing.assert_array_equal(back.weights, exact.weights)


def test_written_files_get_the_usual_permissions(tmp_path):
    import os

    umask = os.umask(0o022)
    try:
        path = gio.save(gnurbs.circle([0, 0, 0], 1.0), tmp_path / "c.step")
    finally:
        os.umask(umask)
    assert path.stat().st_mode & 0o777 == 0o644
