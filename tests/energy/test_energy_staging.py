"""Staged compilation of functionals: same numbers as one program, compiled once per structure."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import gnurbs
from compile_options import quick_jit
from gnurbs import energy
from gnurbs.energy import compiled, elements, quadrature, staging
from gnurbs.optimize import constraints as oc


def _surface(seed: int = 3) -> gnurbs.Surface:
    rng = np.random.default_rng(seed)
    gu, gv = np.meshgrid(np.linspace(0, 1, 5), np.linspace(0, 1.2, 6), indexing="ij")
    cp = np.stack(
        [gu, gv, 0.3 * np.sin(2 * gu) * np.cos(gv) + 0.02 * rng.normal(size=gu.shape)], -1
    )
    ku = [0, 0, 0, 0, 0.45, 1, 1, 1, 1]
    kv = [0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1]
    return gnurbs.Surface((3, 3), (ku, kv), cp, rng.uniform(0.8, 1.2, gu.shape))


def _flat(tree):
    return np.concatenate([np.ravel(np.asarray(x)) for x in jax.tree_util.tree_leaves(tree)])


@pytest.mark.parametrize(
    "name", ["curvature_variation", "thin_plate_energy", "area", "principal_curvature_energy"]
)
def test_staged_value_and_gradient_equal_one_program(name):
    s = _surface()
    f = getattr(energy, name)
    v, g = f.value_and_grad(s)
    # traced: one program (XLA level 0: the same float64 operations, compiled faster)
    v_ref, g_ref = quick_jit(jax.value_and_grad(lambda x: f(x)))(s)
    assert abs(float(v) - float(v_ref)) <= 1e-12 * abs(float(v_ref))
    a, b = _flat(g), _flat(g_ref)
    assert np.max(np.abs(a - b)) <= 1e-10 * np.max(np.abs(b))


def test_staged_gradient_matches_central_differences():
    s = _surface()
    f = 1.0 * energy.curvature_variation + 0.1 * energy.thin_plate_energy
    _, g = f.value_and_grad(s)
    cp = np.asarray(s.control_points)
    h = 1e-6
    for idx in [(1, 2, 2), (3, 4, 0), (2, 1, 1)]:
        e = np.zeros_like(cp)
        e[idx] = h
        plus = gnurbs.Surface(s.degrees, s.knots, cp + e, s.weights)
        minus = gnurbs.Surface(s.degrees, s.knots, cp - e, s.weights)
        fd = (f(plus) - f(minus)) / (2 * h)
        assert abs(fd - float(np.asarray(g.control_points)[idx])) <= 1e-5 * max(1.0, abs(fd))
    ku = np.array(s.knots[0], dtype=float)
    e = np.zeros_like(ku)
    e[4] = h
    plus = gnurbs.Surface(s.degrees, (ku + e, s.knots[1]), cp, s.weights)
    minus = gnurbs.Surface(s.degrees, (ku - e, s.knots[1]), cp, s.weights)
    fd = (f(plus) - f(minus)) / (2 * h)
    assert abs(fd - float(np.asarray(g.knots[0])[4])) <= 1e-5 * max(1.0, abs(fd))


def test_equal_functional_and_new_coefficients_do_not_recompile(monkeypatch):
    # the persistent store of an earlier run would load a new structure without tracing it
    monkeypatch.setattr(compiled, "_store_dir", lambda: None)
    s = _surface()
    a, b = energy.curvature_variation, energy.thin_plate_energy
    v1, g1 = (1.0 * a + 0.1 * b).value_and_grad(s)
    n = staging.n_traces()
    v2, g2 = (1.0 * a + 0.1 * b).value_and_grad(s)  # rebuilt from scratch
    v3, _ = (2.0 * a + 0.5 * b).value_and_grad(s)  # other coefficients
    assert staging.n_traces() == n
    assert float(v2) == float(v1)
    np.testing.assert_array_equal(_flat(g2), _flat(g1))
    va, vb = a(s), b(s)  # the coefficients are used: linear in them
    assert abs(float(v3) - (2.0 * va + 0.5 * vb)) <= 1e-12 * abs(float(v3))
    n = staging.n_traces()
    energy.surface_curvature_variation.using(n_gauss=5, umbilic_tol=2e-8).value_and_grad(s)
    assert staging.n_traces() > n  # new options: a new structure
    n = staging.n_traces()
    energy.surface_curvature_variation.using(n_gauss=5, umbilic_tol=2e-8).value_and_grad(s)
    assert staging.n_traces() == n


def test_least_motion_reference_is_an_argument():
    s = _surface()
    moved = gnurbs.Surface(s.degrees, s.knots, np.asarray(s.control_points) + 0.1, s.weights)
    energy.least_motion(s).value_and_grad(moved)
    n = staging.n_traces()
    v, g = energy.least_motion(moved).value_and_grad(s)  # other reference: same structure
    assert staging.n_traces() == n
    n_cp = np.asarray(s.control_points).size
    assert abs(float(v) - 0.01 * n_cp) <= 1e-12
    np.testing.assert_allclose(np.asarray(g.control_points), -0.2, rtol=0, atol=1e-14)


def test_point_constraints_share_compiled_code():
    s = _surface()
    c1 = energy.point_constraint([0.5, 0.6, 0.1], 0.3, 0.4)
    c2 = energy.point_constraint([0.4, 0.2, 0.0], 0.7, 0.2)
    _, res1 = oc.compiled_objective(energy.least_motion(s), [c1], s)
    leaves = oc._leaves(s)
    r1 = np.asarray(res1(leaves))
    size = len(oc._CONS_CACHE)
    _, res2 = oc.compiled_objective(energy.least_motion(s), [c2], s)
    r2 = np.asarray(res2(leaves))
    assert len(oc._CONS_CACHE) == size
    for r, (t, u, v) in ((r1, c1.params), (r2, c2.params)):
        np.testing.assert_allclose(r, np.asarray(s.evaluate([u], [v]))[0] - t, atol=1e-14)


def test_surface_samples_per_coordinate_layout_matches_public_layout():
    s = _surface()
    r = quadrature.gauss_legendre(3)
    d = elements.surface_data(s, r, r, 2)
    pub = elements.surface_samples(s, r, r, 2)
    back = elements.stack_partials(d.ders, d.shape)
    np.testing.assert_array_equal(np.asarray(back), np.asarray(pub.ders))
    u = np.broadcast_to(np.asarray(pub.u), pub.weights.shape).reshape(-1)
    v = np.broadcast_to(np.asarray(pub.v), pub.weights.shape).reshape(-1)
    host = s.derivatives(u, v, 2)  # numba kernels (P&T A3.6, A4.4): an independent path
    for a in range(3):
        for b in range(3 - a):
            got = np.stack([np.asarray(x) for x in d.ders[a][b]], -1)
            np.testing.assert_allclose(got, host[a, b], rtol=1e-11, atol=1e-11)


def test_traced_use_inside_jax_still_works():
    s = _surface()
    f = 1.0 * energy.curvature_variation + 0.1 * energy.least_motion(s)
    g = quick_jit(jax.grad(lambda x: f(x)))(s)  # a user's jit (at XLA level 0: faster)
    _, g2 = f.value_and_grad(s)
    np.testing.assert_allclose(
        _flat(g), _flat(g2), rtol=1e-10, atol=1e-10 * np.abs(_flat(g2)).max()
    )
    assert float(jnp.asarray(f(s))) == pytest.approx(energy.curvature_variation(s), rel=1e-12)


@pytest.fixture()
def fresh_store(tmp_path, monkeypatch):
    """A persistent store in ``tmp_path``; ``new()`` forgets every program, as a new process."""
    old = getattr(jax.config, "jax_compilation_cache_dir", None)
    jax.config.update("jax_compilation_cache_dir", str(tmp_path))

    def new() -> None:
        monkeypatch.setattr(staging, "_PROGRAMS", type(staging._PROGRAMS)())
        monkeypatch.setattr(staging, "_SAMPLINGS", type(staging._SAMPLINGS)())

    try:
        yield tmp_path / "gnurbs-stages", new
    finally:
        jax.config.update("jax_compilation_cache_dir", old)


def _logged_loads(monkeypatch):
    """Wrap the store's loader: the list of (thread name, thread, loaded) of each load."""
    import threading

    log = []
    load = compiled._load

    def logged(path):
        exe = load(path)
        thread = threading.current_thread()
        log.append((thread.name, thread, exe is not None))  # held: ids stay distinct
        return exe

    monkeypatch.setattr(compiled, "_load", logged)
    return log


def test_stored_plan_loads_every_stage_at_once_with_the_same_bits(fresh_store, monkeypatch):
    # area (samples, integrands, adjoint) + least motion (the direct stage): four executables
    store, new = fresh_store
    s = _surface()
    moved = gnurbs.Surface(s.degrees, s.knots, np.asarray(s.control_points) + 0.01, s.weights)
    f = energy.area + 0.5 * energy.least_motion(moved)
    new()
    v1, g1 = f.value_and_grad(s)  # compiled, stored, and the plan written
    assert len(list(store.glob("*.bin"))) == 4 and len(list(store.glob("*.plan"))) == 1
    log = _logged_loads(monkeypatch)
    new()
    n = staging.n_traces()
    v2, g2 = f.value_and_grad(s)
    assert staging.n_traces() == n  # nothing traced: all four loaded
    # each once, in the loading threads (started before the first stage ran): one per core
    assert [ok for _, _, ok in log] == [True] * 4 and {name for name, _, _ in log} == {
        "gnurbs-load"
    }
    assert len({id(t) for _, t, _ in log}) == min(4, compiled._cores())
    assert float(v2) == float(v1)
    np.testing.assert_array_equal(_flat(g2), _flat(g1))
    v_ref, g_ref = quick_jit(jax.value_and_grad(lambda x: f(x)))(s)  # one program
    assert abs(float(v1) - float(v_ref)) <= 1e-13 * abs(float(v_ref))
    assert np.max(np.abs(_flat(g1) - _flat(g_ref))) <= 1e-12 * np.max(np.abs(_flat(g_ref)))


def test_plan_loads_are_spread_longest_first_and_kept_in_call_order():
    def job(size):
        return compiled._Load(None, None, 0, size)

    jobs = [(i, job(n)) for i, n in enumerate([100, 30, 50, 20])]
    sizes = [[j.size for j in b] for b in compiled._schedule(jobs, 2)]
    assert sizes == [[100], [30, 50, 20]]  # 100 alone; 50, 30, 20 to the lighter, in call order
    assert [[j.size for j in b] for b in compiled._schedule(jobs, 1)] == [[100, 30, 50, 20]]
    assert sorted(len(b) for b in compiled._schedule(jobs, 8)) == [1, 1, 1, 1]
    assert compiled._schedule([], 4) == []


def test_a_damaged_or_foreign_plan_costs_time_never_a_wrong_result(fresh_store, monkeypatch):
    store, new = fresh_store
    s = _surface()
    other = gnurbs.Surface((2, 2), ([0, 0, 0, 1, 1, 1],) * 2, np.asarray(s.control_points)[:3, :3])
    f = energy.area
    new()
    v1, g1 = f.value_and_grad(s)
    (plan,) = store.glob("*.plan")
    f.value_and_grad(other)  # another structure: its own stages and plan
    (foreign,) = set(store.glob("*.plan")) - {plan}
    log = _logged_loads(monkeypatch)
    for content in (b"GNURBSP1 not json", foreign.read_bytes()):
        plan.write_bytes(content)  # damaged; then valid but naming the other shapes
        log.clear()
        new()
        v2, g2 = f.value_and_grad(s)
        assert float(v2) == float(v1)
        np.testing.assert_array_equal(_flat(g2), _flat(g1))
        ours = [name for name, _, ok in log if name == "MainThread"]
        assert len(ours) == 3  # s's three executables loaded by the call itself, as without a plan
        assert plan.read_bytes() != content  # and the right plan stored again
    (stage,) = [
        p
        for p in store.glob("*.bin")
        if p.stat().st_size == max(q.stat().st_size for q in store.glob("*.bin"))
    ]
    stage.write_bytes(b"damaged")  # a planned executable that does not load: compiled
    new()
    n = staging.n_traces()
    v3, g3 = f.value_and_grad(s)
    assert staging.n_traces() > n  # traced again (the adjoint's trace counts its samples too)
    assert float(v3) == float(v1)
    np.testing.assert_array_equal(_flat(g3), _flat(g1))
