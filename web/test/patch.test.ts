import { test } from "node:test";
import assert from "node:assert/strict";
import { patch, SVG_NS } from "../src/patch";
import { mainElements, renderMain, type El } from "../src/render2d";
import { defaultOverlays, type CurveScene, type Overlays } from "../src/types";
import { fit } from "../src/viewport";

// A minimal DOM of its own (elements with ordered attributes, children and text) and its own
// serializer: the patched tree is compared with the full markup renderMain gives.
class FakeEl {
  attrs: [string, string][] = [];
  kids: FakeEl[] = [];
  text: string | null = null;
  writes = 0;
  constructor(readonly tag: string, readonly ns: string, readonly ownerDocument: FakeDoc | null) {}
  get children(): FakeEl[] { return this.kids; }
  get childElementCount(): number { return this.kids.length; }
  setAttribute(k: string, v: string): void {
    this.writes++;
    const a = this.attrs.find((x) => x[0] === k);
    if (a) a[1] = v;
    else this.attrs.push([k, v]);
  }
  get textContent(): string | null { return this.text; }
  set textContent(t: string | null) { this.writes++; this.text = t; }
  replaceChildren(...nodes: FakeEl[]): void { this.kids = nodes; }
  replaceChild(node: FakeEl, child: FakeEl): void { this.kids[this.kids.indexOf(child)] = node; }
}
class FakeDoc {
  created = 0;
  createElementNS(ns: string, tag: string): FakeEl { this.created++; return new FakeEl(tag, ns, this); }
}

const escape = (s: string): string => s.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");
function serialize(root: FakeEl): string {
  return root.kids
    .map((k) => {
      assert.equal(k.ns, "http://www.w3.org/2000/svg");
      const a = k.attrs.map(([n, v]) => ` ${n}="${v}"`).join("");
      return k.text === null ? `<${k.tag}${a}/>` : `<${k.tag}${a}>${escape(k.text)}</${k.tag}>`;
    })
    .join("");
}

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
const sceneA: CurveScene = {
  ...part, type: "curve", dim: 2, n_ctrl: 3, domain: [0, 1], u: [0, 0.5, 1],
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
// control point 1 dragged to (1.25, 0.75): what the server sends after a move_point
const moved = [[0, 0], [1.25, 0.75], [2, 0]];
const sceneB: CurveScene = {
  ...sceneA, control_points: moved, points: moved,
  equivalent: { ...sceneA.equivalent, control_points: moved, points: moved },
  joints: { u: [0, 0.5, 1], points: moved },
};
const v = fit([0, 0], [2, 1], 240, 140, 20);

function opts(overlays: Overlays, selected: number | null) {
  return { overlays, selected, pending: [] };
}

test("patching scene A's view into scene B gives B's full markup, writing only what moved", () => {
  const doc = new FakeDoc();
  const root = new FakeEl("svg", SVG_NS, doc);
  const ov = { ...defaultOverlays, comb: true, bbox: true, hulls: true };
  let shown: El[] = patch(root, undefined, mainElements(sceneA, v, opts(ov, 1)));
  assert.equal(serialize(root), renderMain(sceneA, v, opts(ov, 1)));
  const built = doc.created;
  const grid = root.kids[1];
  for (const k of root.kids) k.writes = 0;
  shown = patch(root, shown, mainElements(sceneB, v, opts(ov, 1)));
  assert.equal(serialize(root), renderMain(sceneB, v, opts(ov, 1)));
  assert.equal(doc.created, built); // same elements, attributes moved
  assert.equal(root.kids[1], grid);
  assert.equal(grid.writes, 0); // the grid did not change
  const p0 = root.kids.find((k) => k.attrs.some(([n, x]) => n === "data-i" && x === "0"))!;
  assert.equal(p0.writes, 0); // control point 0 did not move
  const p1 = root.kids.find((k) => k.attrs.some(([n, x]) => n === "data-i" && x === "1"))!;
  assert.equal(p1.writes, 2); // cx and cy of the dragged point
  const written = root.kids.filter((k) => k.writes > 0).length;
  assert.ok(written < root.kids.length / 2, `${written} of ${root.kids.length} elements written`);
});

test("a new selection, other labels or another element count still give the full markup", () => {
  const doc = new FakeDoc();
  const root = new FakeEl("svg", SVG_NS, doc);
  const cases: [CurveScene, Overlays, number | null][] = [
    [sceneA, defaultOverlays, null],
    [sceneB, defaultOverlays, 2], // the support path appears: one element more (rebuilt)
    [sceneB, { ...defaultOverlays, labels: "weights" }, 2], // texts change, label-eq appear
    [sceneA, { ...defaultOverlays, labels: "weights" }, 0],
    [sceneA, { ...defaultOverlays, labels: "spans", grid: false }, 0],
    [sceneB, { ...defaultOverlays, labels: "blossoms", grid: false }, 0],
  ];
  let shown: El[] | undefined;
  for (const [s, ov, sel] of cases) {
    shown = patch(root, shown, mainElements(s, v, opts(ov, sel)));
    assert.equal(serialize(root), renderMain(s, v, opts(ov, sel)));
  }
});

test("a DOM changed behind patch's back (other children) is rebuilt", () => {
  const doc = new FakeDoc();
  const root = new FakeEl("svg", SVG_NS, doc);
  const shown = patch(root, undefined, mainElements(sceneA, v, opts(defaultOverlays, null)));
  root.kids.pop();
  patch(root, shown, mainElements(sceneB, v, opts(defaultOverlays, null)));
  assert.equal(serialize(root), renderMain(sceneB, v, opts(defaultOverlays, null)));
});
