"""Compiled stages: both optimization levels agree, the persistent store skips tracing, the
fused move-point objective, and results that never depend on what ran before."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import gnurbs
from gnurbs import energy
from gnurbs.energy import compiled, staging
from gnurbs.optimize import constraints as oc
from gnurbs.optimize import minimize


def _surface(seed: int = 5) -> gnurbs.Surface:
    rng = np.random.default_rng(seed)
    gu, gv = np.meshgrid(np.linspace(0, 1, 5), np.linspace(0, 1, 5), indexing="ij")
    cp = np.stack([gu, gv, 0.3 * np.sin(2 * gu) * gv + 0.02 * rng.normal(size=gu.shape)], -1)
    k = [0, 0, 0, 0, 0.4, 1, 1, 1, 1]
    return gnurbs.Surface((3, 3), (k, k), cp, rng.uniform(0.8, 1.2, gu.shape))


def _flat(tree):
    return np.concatenate([np.ravel(np.asarray(x)) for x in jax.tree_util.tree_leaves(tree)])


@pytest.fixture(scope="module")
def cv_both():
    s = _surface()
    f = energy.curvature_variation
    return s, f.value_and_grad(s), f.value_and_grad(s, optimized=True)


def test_levels_agree_to_rounding_and_with_central_differences(cv_both):
    s, (v0, g0), (v2, g2) = cv_both
    assert abs(float(v0) - float(v2)) <= 1e-12 * abs(float(v2))
    a, b = _flat(g0), _flat(g2)
    assert np.max(np.abs(a - b)) <= 1e-10 * np.max(np.abs(b))
    # the level-0 gradient against central differences in one control point's z
    cp = np.asarray(s.control_points)
    h = 1e-5
    vals = []
    for sign in (1, -1):
        c = cp.copy()
        c[2, 2, 2] += sign * h
        vals.append(energy.curvature_variation(gnurbs.Surface(s.degrees, s.knots, c, s.weights)))
    fd = (vals[0] - vals[1]) / (2 * h)
    assert abs(fd - float(np.asarray(g0.control_points)[2, 2, 2])) <= 1e-6 * max(1.0, abs(fd))


def test_stable_keys_refuse_identity_keyed_parts():
    from gnurbs.energy import surfaces

    assert "surfaces:area_impl" in compiled.stable_key(("p", surfaces.area_impl, (("a", 1),)))
    with pytest.raises(compiled.Unstable):
        compiled.stable_key(("fn", lambda g: g))
    with pytest.raises(compiled.Unstable):
        compiled.stable_key(("obj", object()))


def test_store_loads_without_tracing_and_gives_the_same_bits(tmp_path):
    traced = []

    def fn(x, y):
        traced.append(1)
        return jnp.sin(x) @ y + jnp.sum(jnp.exp(-x))

    args = (jnp.arange(6.0).reshape(2, 3) / 7, jnp.linspace(0.0, 1.0, 3))
    old = getattr(jax.config, "jax_compilation_cache_dir", None)
    jax.config.update("jax_compilation_cache_dir", str(tmp_path))
    try:
        key = ("test-store", str(tmp_path))
        first = compiled.Stage(fn, name="store_test", key=key)(*args)
        assert len(traced) == 1 and list((tmp_path / "gnurbs-stages").glob("*.bin"))
        again = compiled.Stage(fn, name="store_test", key=key)(*args)  # as in a new process
        assert len(traced) == 1  # loaded: nothing traced
        np.testing.assert_array_equal(np.asarray(first), np.asarray(again))
        unkeyed = compiled.Stage(fn, name="store_test")  # no structural key: never stored
        np.testing.assert_array_equal(np.asarray(unkeyed(*args)), np.asarray(first))
        assert len(traced) == 2
    finally:
        jax.config.update("jax_compilation_cache_dir", old)


def test_a_preloaded_executable_is_run_once_on_zeros_unless_a_caller_waits(tmp_path, monkeypatch):
    traced, warmed = [], []

    def fn(x, y):
        traced.append(1)
        return jnp.sum(jnp.sqrt(x) * y)  # sqrt(0) * 0: zeros are a valid warm-up input

    args = (jnp.linspace(1.0, 2.0, 7), jnp.arange(7.0))
    zeros = compiled._zeros
    monkeypatch.setattr(compiled, "_zeros", lambda a: warmed.append(a) or zeros(a))
    old = getattr(jax.config, "jax_compilation_cache_dir", None)
    jax.config.update("jax_compilation_cache_dir", str(tmp_path))
    try:
        key = ("test-warm", str(tmp_path))
        first = compiled.Stage(fn, name="warm_test", key=key)(*args)
        assert warmed == []  # compiled by the call: nothing to warm
        stage = compiled.Stage(fn, name="warm_test", key=key)  # as in a new process
        stage.preload(compiled.spec_of(*args), 0).join()
        (abstract,) = warmed  # loaded, then run once on zeros of the arguments' shapes
        assert [a.shape for a in abstract] == [(7,), (7,)]
        assert float(stage(*args)) == float(first) and len(traced) == 1
        stage = compiled.Stage(fn, name="warm_test", key=key)
        job = stage._claim(compiled.spec_of(*args), 0)
        job.entry.waiting = True  # a caller waits for it: it runs the program itself
        ((thread, loaded),) = compiled._start_loads([[job]], "gnurbs-load")
        thread.join()
        assert loaded.is_set() and len(warmed) == 1
        assert float(stage(*args)) == float(first) and len(traced) == 1
    finally:
        jax.config.update("jax_compilation_cache_dir", old)


def test_stage_programs_carry_no_source_locations():
    # dropped before compiling (a fifth of a stored executable); the values are unchanged
    def fn(x):
        return jnp.sum(jnp.sin(x) * jnp.exp(x))

    x = jnp.linspace(0.0, 1.0, 5)
    stage = compiled.Stage(fn, name="locations_test")
    assert float(stage(x)) == float(jax.jit(fn, compiler_options=compiled.compile_options(0))(x))
    (entry,) = stage._entries.values()
    text = entry.exes[0].as_text()
    assert "ENTRY" in text and "metadata=" not in text
    assert "op_name" in jax.jit(fn).lower(x).compile().as_text()  # what is dropped


def test_move_point_objective_is_one_program_and_exact():
    s = _surface()
    lm = energy.least_motion(s)
    con = energy.point_constraint([0.5, 0.5, 0.3], 0.45, 0.55)
    vg, _ = oc.compiled_objective(lm, [con], s)
    prog = staging.program(
        tuple(t for _, t in lm._terms)
        + (staging.Term(("penalty", (("key", con.key),)), lambda g, p: 0.0, None),),
        s,
    )
    assert not prog.integrals and len(prog.direct) == 2  # least motion + penalty: one stage
    moved = gnurbs.Surface(s.degrees, s.knots, np.asarray(s.control_points) + 0.01, s.weights)
    leaves = oc._leaves(moved)
    lam, mu = np.array([0.3, -0.2, 0.1]), 7.0
    f, grads = vg(leaves, lam, mu)

    def reference(x):  # the augmented Lagrangian written out, one traced program
        c = oc.residuals([con], x)
        return lm(x) + jnp.dot(lam, c) + 0.5 * mu * jnp.dot(c, c)

    f_ref, g_ref = jax.value_and_grad(reference)(moved)
    assert abs(float(f) - float(f_ref)) <= 1e-13 * abs(float(f_ref))
    np.testing.assert_allclose(
        np.asarray(grads[0]), np.asarray(g_ref.control_points), rtol=0, atol=1e-12
    )
    np.testing.assert_allclose(np.asarray(grads[1]), np.asarray(g_ref.weights), rtol=0, atol=1e-12)


def test_optimization_runs_at_one_level_and_do_not_depend_on_history():
    # every evaluation of a run uses the optimized executables (RUN_LEVEL), the first one
    # included; level-0 evaluations in between (which compile the fast executables and reach
    # the background upgrade's count) leave a second identical run bit for bit the same
    from gnurbs.optimize import RUN_LEVEL

    s = _surface(7)
    f = energy.thin_plate_energy
    free = {"control_points": True, "weights": True}
    a = minimize(f, s, free=free, max_iterations=60)
    prog = staging.program(tuple(t for _, t in f._terms), s)
    leaves = jax.tree_util.tree_leaves(s)
    (sampling,) = prog._stages
    assert RUN_LEVEL == 2 and a.report.n_evaluations > 1
    assert sampling.samples.levels(leaves) == (2,)  # the run compiled nothing at level 0
    for _ in range(compiled.UPGRADE_AFTER + 1):
        f.value_and_grad(s)
    assert sampling.samples.levels(leaves) == (0, 2)
    compiled.wait_upgrades()
    b = minimize(f, s, free=free, max_iterations=60)
    np.testing.assert_array_equal(
        np.asarray(a.geometry.control_points), np.asarray(b.geometry.control_points)
    )
    assert a.energy == b.energy


def test_a_sum_on_one_rule_samples_once_at_the_highest_order(cv_both):
    s, (v_cv, g_cv), _ = cv_both
    f = 1.0 * energy.curvature_variation + 0.1 * energy.thin_plate_energy
    prog = staging.program(tuple(t for _, t in f._terms), s)
    assert len(prog._stages) == 1  # third-order samples serve the thin plate too
    v, g = f.value_and_grad(s)
    v_tp, g_tp = energy.thin_plate_energy.value_and_grad(s)  # its own second-order sampling
    assert abs(float(v) - (float(v_cv) + 0.1 * float(v_tp))) <= 1e-12 * abs(float(v))
    ref = _flat(g_cv) + 0.1 * _flat(g_tp)
    assert np.max(np.abs(_flat(g) - ref)) <= 1e-10 * np.max(np.abs(ref))


def test_point_curvature_energy_is_structural_in_the_point():
    from gnurbs.sculpt import operations

    s = _surface()
    f1 = operations.point_curvature_energy(0.3, 0.4, kind="both")
    v1, g1 = f1.value_and_grad(s)
    n = staging.n_traces()
    f2 = operations.point_curvature_energy(0.6, 0.2, kind="both")  # another point: no trace
    v2, g2 = f2.value_and_grad(s)
    assert staging.n_traces() == n
    for (u, v), val, grad in (((0.3, 0.4), v1, g1), ((0.6, 0.2), v2, g2)):
        k = float(energy.gaussian_curvature(s, np.array([u]), np.array([v]))[0])
        h = float(energy.mean_curvature(s, np.array([u]), np.array([v]))[0])
        assert abs(float(val) - (k * k + h * h)) <= 1e-12 * (k * k + h * h)
        ref = jax.grad(
            lambda x, u=u, v=v: (
                energy.gaussian_curvature(x, jnp.array([u]), jnp.array([v]))[0] ** 2
                + energy.mean_curvature(x, jnp.array([u]), jnp.array([v]))[0] ** 2
            )
        )(s)
        np.testing.assert_allclose(
            _flat(grad), _flat(ref), rtol=0, atol=1e-10 * np.abs(_flat(ref)).max()
        )


def test_direct_terms_are_not_traced_to_classify_them():
    # a term marked direct goes to the direct stage unprobed: its function is traced once, to
    # compile (nothing when loaded from the store); an unmarked one is probed first
    calls = []

    def fn(g, p):
        calls.append(1)
        return p * jnp.sum(jnp.asarray(g.control_points) ** 2)

    s = _surface()
    leaves = jax.tree_util.tree_leaves(s)
    direct = staging.Term(("test-direct", id(fn)), fn, np.float64(2.0), direct=True)
    prog = staging.Program((direct,), s)
    assert not calls and len(prog.direct) == 1 and not prog.integrals
    v, _ = prog.value_and_grad(leaves, np.ones(1), (direct,))
    assert len(calls) == 1
    assert float(v) == pytest.approx(2.0 * np.sum(np.asarray(s.control_points) ** 2), rel=1e-14)
    probed = staging.Term(("test-probed", id(fn)), fn, np.float64(2.0))
    prog = staging.Program((probed,), s)
    assert len(calls) == 2 and len(prog.direct) == 1  # the abstract probe
