"""gnurbs.sculpt.live: streamed jobs equal the direct calls; restart, pause, stop."""

from __future__ import annotations

import time

import numpy as np

import gnurbs
from gnurbs import energy, sculpt
from gnurbs.energy import staging
from gnurbs.optimize import minimize
from gnurbs.sculpt.live import Session


def _patch() -> gnurbs.Surface:
    gu, gv = np.meshgrid(np.linspace(0, 1, 5), np.linspace(0, 1, 5), indexing="ij")
    cp = np.stack([gu, gv, 0.2 * np.sin(3 * gu) * gv], -1)
    k = [0, 0, 0, 0, 0.5, 1, 1, 1, 1]
    return gnurbs.Surface((3, 3), (k, k), cp, np.ones((5, 5)))


def _fixed() -> np.ndarray:
    fx = np.zeros((5, 5), dtype=bool)
    fx[0] = fx[-1] = True
    return fx


def test_drag_streams_and_equals_direct_move_point():
    s0 = _patch()
    sess = Session(s0, fixed=_fixed(), weights=True)
    p = np.asarray(s0.evaluate([0.4], [0.6]))[0] + [0.0, 0.0, 0.15]
    sess.move_point(0.4, 0.6, p, max_iterations=300)
    first = sess.next_iterate(timeout=300)
    assert first is not None and first.job == 1 and first.iteration == 1
    its = [first]
    while (it := sess.next_iterate(timeout=300)) is not None:
        its.append(it)
    res = sess.wait(timeout=300)
    direct = sculpt.move_point(s0, 0.4, 0.6, p, fixed=_fixed(), weights=True, max_iterations=300)
    for a, b in (
        (res.geometry.control_points, direct.geometry.control_points),
        (res.geometry.weights, direct.geometry.weights),
    ):
        np.testing.assert_allclose(np.asarray(a), np.asarray(b), rtol=0, atol=1e-10)
    landed = np.asarray(sess.geometry.evaluate([0.4], [0.6]))[0]
    assert np.max(np.abs(landed - p)) <= 1e-9
    fixed_before = np.asarray(s0.control_points)[_fixed()]
    assert np.array_equal(np.asarray(sess.geometry.control_points)[_fixed()], fixed_before)
    assert [i.iteration for i in its] == list(range(1, len(its) + 1))
    assert its[0].violation > its[-1].violation  # the point moves to its target
    sess.close()


def test_new_target_restarts_from_current_iterate_without_compiling():
    s0 = _patch()
    sess = Session(s0, fixed=_fixed(), weights=False)
    p = np.asarray(s0.evaluate([0.5], [0.5]))[0]
    sess.move_point(0.5, 0.5, p + [0.0, 0.0, 0.1], max_iterations=300)
    sess.wait(timeout=300)
    mid = sess.geometry
    n = staging.n_traces()
    target = p + [0.02, -0.01, 0.12]
    sess.move_point(0.5, 0.5, target, max_iterations=300)
    res = sess.wait(timeout=300)
    assert staging.n_traces() == n
    direct = sculpt.move_point(
        mid, 0.5, 0.5, target, fixed=_fixed(), weights=False, max_iterations=300
    )
    np.testing.assert_allclose(
        np.asarray(res.geometry.control_points),
        np.asarray(direct.geometry.control_points),
        rtol=0,
        atol=1e-10,
    )
    sess.close()


def test_minimize_pause_resume_stop_leaves_a_valid_geometry():
    s0 = _patch()
    sess = Session(s0, fixed=_fixed(), weights=True, knots=True)
    f = 1.0 * energy.thin_plate_energy + 0.1 * energy.least_motion(s0)
    sess.warmup(energy=f, wait=True)
    assert sess.state == "idle"
    sess.minimize(f, max_iterations=100000)
    assert sess.next_iterate(timeout=300) is not None
    sess.pause()
    time.sleep(0.1)
    while sess.next_iterate(timeout=0.05) is not None:  # drain what was under way
        pass
    assert sess.state == "paused" and sess.next_iterate(timeout=0.3) is None
    sess.resume()
    assert sess.next_iterate(timeout=300) is not None
    t = time.perf_counter()
    sess.stop()
    assert time.perf_counter() - t < 1.0  # one evaluation; 100 ms on the benchmark's surfaces
    res = sess.result
    assert res.report.stop_reason == "stopped"
    g = sess.geometry
    for k in g.knots:
        assert np.all(np.diff(np.asarray(k)) >= 0)
    assert np.all(np.asarray(g.weights) >= 1e-4)
    assert np.array_equal(
        np.asarray(g.control_points)[_fixed()], np.asarray(s0.control_points)[_fixed()]
    )
    sess.close()


def test_minimize_to_the_end_equals_optimize():
    s0 = _patch()
    sess = Session(s0, fixed=_fixed(), weights=False)
    f = energy.membrane_energy
    sess.minimize(f, max_iterations=40)
    res = sess.wait(timeout=300)
    direct = minimize(f, s0, free=sess.free(s0), max_iterations=40)
    np.testing.assert_allclose(
        np.asarray(res.geometry.control_points),
        np.asarray(direct.geometry.control_points),
        rtol=0,
        atol=1e-10,
    )
    assert abs(res.energy - direct.energy) <= 1e-10 * max(1.0, abs(direct.energy))
    sess.close()


def test_hold_keeps_the_worker_at_its_next_evaluation_and_stop_still_acts():
    from gnurbs.sculpt.live import HOLD_S

    s0 = _patch()
    f = 1.0 * energy.thin_plate_energy + 0.1 * energy.least_motion(s0)
    stamps: list[float] = []
    sess = Session(s0, fixed=_fixed(), weights=True, callback=lambda it: stamps.append(it.time))
    sess.warmup(energy=f, wait=True)
    sess.minimize(f, max_iterations=100000)
    assert sess.next_iterate(timeout=300) is not None
    held = []
    for _ in range(5):
        with sess.hold():
            n0 = len(stamps)
            time.sleep(0.6 * HOLD_S)
            held.append(len(stamps) - n0)  # at most the step under way when the hold began
        time.sleep(0.6 * HOLD_S)
    assert max(held) <= 1
    free_run = len(stamps)
    time.sleep(0.3)
    assert len(stamps) > free_run + 1  # released: it goes on
    with sess.hold():
        t = time.perf_counter()
        sess.stop()  # a held job stops all the same (the hold waits at most HOLD_S)
        assert time.perf_counter() - t < 1.0
    assert sess.result.report.stop_reason == "stopped"
    sess.close()
