import { test } from "node:test";
import assert from "node:assert/strict";
import { esc, fmt, path, renderBasis, renderMain, renderRuler } from "../src/render2d";
import { defaultOverlays, type CurveScene } from "../src/types";
import { fit } from "../src/viewport";

// a hand-written scene: a degree-1 B-spline with three points (what the server would send)
const part = {
  kind: "GNURBS" as const,
  degree: 1,
  knots: [0, 0, 0.5, 1, 1],
  control_points: [[0, 0], [1, 1], [2, 0]],
  weights: [[1, 1], [2, 1], [1, 1]],
  points: [[0, 0], [1, 1], [2, 0]],
  hull: [0, 2, 1],
  bbox: [[0, 0], [2, 1]] as [number[], number[]],
};
const scene: CurveScene = {
  ...part,
  type: "curve",
  dim: 2,
  n_ctrl: 3,
  domain: [0, 1],
  u: [0, 0.5, 1],
  equivalent: { ...part, kind: "NURBS", weights: [1, 2, 1] },
  joints: { u: [0, 0.5, 1], points: [[0, 0], [1, 1], [2, 0]] },
  comb: [[0, 0], [0, 0], [0, 0]],
  hodograph: [[2, 2], [2, -2], [2, -2]],
  basis: { u: [0, 0.5, 1], columns: [[[1, 0, 0], [0, 1, 0], [0, 0, 1]], [[1, 0, 0], [0, 1, 0], [0, 0, 1]]] },
  support: [[0, 0.5], [0, 1], [0.5, 1]],
  span_boxes: [[[0, 0], [1, 1]], [[1, 0], [2, 1]]],
  blossoms: [[0], [0.5], [1]],
  deboor: null,
  seam: null,
};

test("path maps world points to screen commands", () => {
  const v = fit([0, 0], [2, 1], 240, 140, 20);
  assert.equal(path(v, [[0, 0], [2, 1]]), "M20 120L220 20");
});

test("the main view draws the curve, one circle per control point, the selection", () => {
  const v = fit([0, 0], [2, 1], 240, 140, 20);
  const svg = renderMain(scene, v, { overlays: defaultOverlays, selected: 1, pending: [] });
  assert.equal((svg.match(/class="ctrl[^"]*" data-i=/g) ?? []).length, 3);
  assert.equal((svg.match(/class="ctrl selected" data-i="1"/g) ?? []).length, 1);
  assert.ok(svg.includes('class="curve" d="M20 120L120 20L220 120"'));
  assert.ok(svg.includes('class="polygon-eq"'));
  assert.ok(svg.includes(">P2<"));
  const noEq = renderMain(scene, v, {
    overlays: { ...defaultOverlays, equivalent: false, labels: "weights", hulls: true },
    selected: null,
    pending: [],
  });
  assert.ok(!noEq.includes("polygon-eq"));
  assert.ok(noEq.includes("w1=(2, 1)"));
  assert.equal((noEq.match(/class="label label-eq"/g) ?? []).length, 3); // the equivalent's weights
  assert.ok(noEq.includes('class="label label-eq" x="126" y="34">2<'));
  assert.ok(noEq.includes('class="hull"') && noEq.includes('class="hull-eq"'));
  const boxes = renderMain(scene, v, { overlays: { ...defaultOverlays, bbox: true }, selected: null, pending: [] });
  assert.equal((boxes.match(/class="span-box"/g) ?? []).length, 2);
  assert.ok(boxes.includes('class="bbox" x="20" y="20" width="200" height="100"'));
});

test("the ruler draws every knot, interior ones draggable, multiplicities labelled", () => {
  const svg = renderRuler(scene, { width: 240, height: 60, left: 20, right: 220 }, 0.25);
  assert.equal((svg.match(/class="knot( interior)?" /g) ?? []).length, 5);
  assert.equal((svg.match(/class="knot interior" data-k="2"/g) ?? []).length, 1);
  assert.ok(svg.includes(">0×2<") && svg.includes(">1×2<"));
  assert.ok(svg.includes("deboor-mark"));
});

test("a periodic curve's seam is marked in the view and on the ruler", () => {
  const v = fit([0, 0], [2, 1], 240, 140, 20);
  const open = renderMain(scene, v, { overlays: defaultOverlays, selected: null, pending: [] });
  assert.ok(!open.includes('class="seam"'));
  const closed = { ...scene, seam: { u: 0, point: [0, 0], continuity: 1 } };
  const svg = renderMain(closed, v, { overlays: defaultOverlays, selected: null, pending: [] });
  assert.ok(svg.includes('class="seam" d="M13 113l14 14m0 -14l-14 14"'));
  assert.ok(svg.includes(">seam C1<"));
  const ruler = renderRuler(closed, { width: 240, height: 60, left: 20, right: 220 }, null);
  assert.equal((ruler.match(/class="seam-mark"/g) ?? []).length, 2);
});

test("the basis panel has one row per weight column and highlights the selection", () => {
  const svg = renderBasis(scene, 200, 100, 0);
  assert.ok(svg.includes(">R^x<") && svg.includes(">R^y<"));
  assert.equal((svg.match(/class="basis selected/g) ?? []).length, 2);
});

test("text helpers", () => {
  assert.equal(esc('<a&"'), "&lt;a&amp;&quot;");
  assert.equal(fmt(0.123456), "0.1235");
  assert.equal(fmt(3), "3");
});
