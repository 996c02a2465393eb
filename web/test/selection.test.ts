import { test } from "node:test";
import assert from "node:assert/strict";
import { boundary, inBox, indices, key, lines } from "../src/selection";
import { logRange, renderPlot } from "../src/plot";

test("rows and columns of a selection cover the whole line", () => {
  const sel = new Set([key(1, 2)]);
  assert.deepEqual(indices(lines(sel, 4, 5, 0)), [[1, 0], [1, 1], [1, 2], [1, 3], [1, 4]]);
  assert.deepEqual(indices(lines(sel, 4, 5, 1)), [[0, 2], [1, 2], [2, 2], [3, 2]]);
});

test("the boundary of a 4 x 5 net has 2*4 + 2*5 - 4 points; a periodic u has none there", () => {
  assert.equal(boundary(4, 5).size, 14);
  const b = boundary(4, 5, [true, false]);
  assert.equal(b.size, 8); // only the columns j = 0 and j = 4
  for (const k of b) assert.ok(k.endsWith(",0") || k.endsWith(",4"));
});

test("a box selects the points whose screen position lies inside it", () => {
  const screen = [{ x: 0, y: 0 }, { x: 10, y: 0 }, { x: 0, y: 10 }, { x: 10, y: 10 }]; // 2 x 2
  assert.deepEqual(indices(inBox(screen, 2, [5, -1, 11, 11])), [[0, 1], [1, 1]]);
});

test("the plot's log range spans the positive values and at least a decade", () => {
  const rows = [
    { iteration: 0, energy: 100, gradient_norm: 1e-3, violation: 0 },
    { iteration: 1, energy: 10, gradient_norm: null, violation: null },
  ];
  assert.deepEqual(logRange(rows), [-3, 2]);
  assert.deepEqual(logRange([{ iteration: 0, energy: 5, gradient_norm: null, violation: null }]), [
    Math.log10(5) - 0.5, Math.log10(5) + 0.5,
  ]);
  const svg = renderPlot(rows, 300, 120);
  assert.match(svg, /data-series="energy"/);
  assert.doesNotMatch(svg, /data-series="violation"/); // 0 and null are not drawn on a log axis
});

import { parseSamples } from "../src/samples";

test("samples: CSV with a header, comments, commas or blanks; errors name the line", () => {
  assert.deepEqual(parseSamples("x,y\n0, 1\n# note\n2 3\n4;5\n"), [[0, 1], [2, 3], [4, 5]]);
  assert.match(parseSamples("0,1\n2,oops\n") as string, /line 2/);
  assert.match(parseSamples("0,1,2\n3,4\n") as string, /same 2 or 3/);
  assert.match(parseSamples("1,2\n") as string, /at least 2/);
});
