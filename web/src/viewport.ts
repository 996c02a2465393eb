// World <-> screen mapping of the 2-D views, grid steps, snapping and drag constraints.
// Pure functions: unit-tested with node --test (web/test/).

export interface Viewport {
  scale: number; // pixels per world unit
  ox: number; // screen x of world x = 0
  oy: number; // screen y of world y = 0 (world y points up)
  width: number;
  height: number;
}

export function fit(
  lo: number[],
  hi: number[],
  width: number,
  height: number,
  margin = 40,
): Viewport {
  const w = Math.max(hi[0] - lo[0], 1e-9);
  const h = Math.max(hi[1] - lo[1], 1e-9);
  const scale = Math.min((width - 2 * margin) / w, (height - 2 * margin) / h);
  const cx = (lo[0] + hi[0]) / 2;
  const cy = (lo[1] + hi[1]) / 2;
  return { scale, ox: width / 2 - scale * cx, oy: height / 2 + scale * cy, width, height };
}

export function toScreen(v: Viewport, p: number[]): [number, number] {
  return [v.ox + v.scale * p[0], v.oy - v.scale * p[1]];
}

export function toWorld(v: Viewport, sx: number, sy: number): [number, number] {
  return [(sx - v.ox) / v.scale, (v.oy - sy) / v.scale];
}

/** Zoom by `factor` keeping the world point under (sx, sy) fixed. */
export function zoomAt(v: Viewport, sx: number, sy: number, factor: number): Viewport {
  const scale = v.scale * factor;
  return { ...v, scale, ox: sx - (sx - v.ox) * factor, oy: sy - (sy - v.oy) * factor };
}

/** A "nice" grid step (1, 2 or 5 times a power of ten) giving about `target` pixels. */
export function niceStep(scale: number, target = 50): number {
  const raw = target / scale;
  const e = Math.pow(10, Math.floor(Math.log10(raw)));
  const m = raw / e;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * e;
}

export function snap(x: number, step: number): number {
  const s = Math.round(x / step) * step;
  return Math.abs(s) < step * 1e-9 ? 0 : Number(s.toPrecision(12));
}

export type Constraint = "free" | "x" | "y";

/** The dragged point: `start` moved to `target`, only along x or y if constrained, snapped. */
export function dragPoint(
  start: number[],
  target: number[],
  constraint: Constraint,
  step: number | null,
): number[] {
  const p = start.slice();
  if (constraint !== "y") p[0] = target[0];
  if (constraint !== "x") p[1] = target[1];
  if (step !== null) {
    if (constraint !== "y") p[0] = snap(p[0], step);
    if (constraint !== "x") p[1] = snap(p[1], step);
  }
  return p;
}

/** Bounds [lo, hi] of many 2-D point lists (first two coordinates). */
export function bounds(lists: number[][][]): [number[], number[]] {
  const lo = [Infinity, Infinity];
  const hi = [-Infinity, -Infinity];
  for (const list of lists) {
    for (const p of list) {
      for (let k = 0; k < 2; k++) {
        if (p[k] < lo[k]) lo[k] = p[k];
        if (p[k] > hi[k]) hi[k] = p[k];
      }
    }
  }
  if (!isFinite(lo[0])) return [[-1, -1], [1, 1]];
  return [lo, hi];
}

/** Knot ruler: parameter <-> pixel over [a, b] drawn between `left` and `right`. */
export function rulerX(u: number, a: number, b: number, left: number, right: number): number {
  return left + ((u - a) / (b - a || 1)) * (right - left);
}

export function rulerU(x: number, a: number, b: number, left: number, right: number): number {
  return a + ((x - left) / (right - left || 1)) * (b - a);
}

/** An interior knot dragged to `u`: kept between its neighbours (the server checks again). */
export function clampKnot(knots: number[], index: number, u: number): number {
  const lo = knots[index - 1];
  const hi = knots[index + 1];
  return Math.min(hi, Math.max(lo, u));
}

/** Indices of the draggable interior knots of a vector of degree p. */
export function interiorKnots(knots: number[], degree: number): number[] {
  const out: number[] = [];
  for (let i = degree + 1; i <= knots.length - degree - 2; i++) out.push(i);
  return out;
}

/** Parse a typed list of numbers ("0, 0, 0.5 1"): null when a token is not a number. */
export function parseNumbers(text: string): number[] | null {
  const parts = text.split(/[\s,;]+/).filter((s) => s.length > 0);
  const out = parts.map(Number);
  return out.every((x) => Number.isFinite(x)) ? out : null;
}
