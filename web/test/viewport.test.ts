import { test } from "node:test";
import assert from "node:assert/strict";
import {
  bounds, clampKnot, dragPoint, fit, interiorKnots, niceStep, parseNumbers, rulerU, rulerX, snap,
  toScreen, toWorld, zoomAt,
} from "../src/viewport";

test("fit maps the box into the view with the margin and y up", () => {
  const v = fit([0, 0], [4, 2], 440, 240, 20);
  assert.equal(v.scale, 100); // min((440-40)/4, (240-40)/2)
  assert.deepEqual(toScreen(v, [0, 0]), [20, 220]);
  assert.deepEqual(toScreen(v, [4, 2]), [420, 20]);
});

test("toWorld inverts toScreen", () => {
  const v = fit([-1.5, 3], [2.25, 7], 613, 401);
  for (const p of [[0, 0], [-1.5, 3], [1.1, 6.9]]) {
    const [sx, sy] = toScreen(v, p);
    const w = toWorld(v, sx, sy);
    assert.ok(Math.abs(w[0] - p[0]) < 1e-12 && Math.abs(w[1] - p[1]) < 1e-12);
  }
});

test("zoomAt keeps the point under the cursor", () => {
  const v = fit([0, 0], [1, 1], 300, 300);
  const before = toWorld(v, 120, 80);
  const z = zoomAt(v, 120, 80, 1.7);
  const after = toWorld(z, 120, 80);
  assert.ok(Math.abs(before[0] - after[0]) < 1e-12 && Math.abs(before[1] - after[1]) < 1e-12);
  assert.equal(z.scale, v.scale * 1.7);
});

test("niceStep gives 1, 2 or 5 times a power of ten", () => {
  assert.equal(niceStep(100, 50), 0.5);
  assert.equal(niceStep(10, 50), 5);
  assert.equal(niceStep(1000, 50), 0.05);
  assert.equal(niceStep(37, 50), 1);
});

test("snap rounds to the grid without -0 or float noise", () => {
  assert.equal(snap(0.26, 0.1), 0.3);
  assert.equal(snap(-0.04, 0.1), 0);
  assert.ok(Object.is(snap(-0.04, 0.1), 0));
  assert.equal(snap(1.23456, 0.05), 1.25);
});

test("dragPoint: free, along x, along y, snapped", () => {
  assert.deepEqual(dragPoint([1, 2], [3.3, 4.4], "free", null), [3.3, 4.4]);
  assert.deepEqual(dragPoint([1, 2], [3.3, 4.4], "x", null), [3.3, 2]);
  assert.deepEqual(dragPoint([1, 2], [3.3, 4.4], "y", null), [1, 4.4]);
  assert.deepEqual(dragPoint([1, 2], [3.33, 4.41], "free", 0.5), [3.5, 4.5]);
  assert.deepEqual(dragPoint([1, 2, 7], [3.3, 4.4], "x", 1), [3, 2, 7]);
});

test("bounds of point lists, and a default for none", () => {
  assert.deepEqual(bounds([[[0, 1], [2, -1]], [[5, 0.5]]]), [[0, -1], [5, 1]]);
  assert.deepEqual(bounds([]), [[-1, -1], [1, 1]]);
});

test("ruler mapping round-trips and clampKnot keeps the order", () => {
  assert.equal(rulerX(0.5, 0, 1, 20, 220), 120);
  assert.equal(rulerU(120, 0, 1, 20, 220), 0.5);
  const k = [0, 0, 0, 0.3, 0.6, 1, 1, 1];
  assert.equal(clampKnot(k, 3, 0.7), 0.6);
  assert.equal(clampKnot(k, 3, -1), 0);
  assert.equal(clampKnot(k, 4, 0.45), 0.45);
  assert.deepEqual(interiorKnots(k, 2), [3, 4]);
});

test("parseNumbers accepts commas and spaces, rejects words", () => {
  assert.deepEqual(parseNumbers("0, 0 0.5;1"), [0, 0, 0.5, 1]);
  assert.equal(parseNumbers("0, a, 1"), null);
  assert.deepEqual(parseNumbers("  "), []);
});
