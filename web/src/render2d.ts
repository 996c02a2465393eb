// SVG markup of the 2-D views, built as strings from the server's scene (pure: unit-tested).
import type { CurveScene, Overlays, Vec } from "./types";
import { niceStep, rulerX, toScreen, type Viewport } from "./viewport";

const f = (x: number): string => (Math.round(x * 100) / 100).toString();

export function esc(s: string): string {
  return s.replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]!);
}

export function fmt(x: number): string {
  return Number.isInteger(x) ? x.toString() : Number(x.toPrecision(4)).toString();
}

export function path(v: Viewport, pts: Vec[]): string {
  let d = "";
  for (let i = 0; i < pts.length; i++) {
    const [x, y] = toScreen(v, pts[i]);
    d += (i === 0 ? "M" : "L") + f(x) + " " + f(y);
  }
  return d;
}

/** One SVG element of a view: tag, attributes as flat [name, value, ...] pairs, text content. */
export interface El {
  t: string;
  a: string[];
  x?: string;
}

/** The markup of `els` (attribute values as given; text escaped). */
export function markup(els: El[]): string {
  let out = "";
  for (const e of els) {
    out += "<" + e.t;
    for (let i = 0; i < e.a.length; i += 2) out += ` ${e.a[i]}="${e.a[i + 1]}"`;
    out += e.x === undefined ? "/>" : `>${esc(e.x)}</${e.t}>`;
  }
  return out;
}

function polyline(out: El[], v: Viewport, pts: Vec[], cls: string, close = false): void {
  if (pts.length === 0) return;
  out.push({ t: "path", a: ["class", cls, "d", path(v, pts) + (close ? "Z" : "")] });
}

function grid(out: El[], v: Viewport): void {
  const step = niceStep(v.scale);
  const x0 = Math.floor(-v.ox / v.scale / step) * step;
  const x1 = (v.width - v.ox) / v.scale;
  const y0 = Math.floor((v.oy - v.height) / v.scale / step) * step;
  const y1 = v.oy / v.scale;
  let d = "";
  for (let x = x0; x <= x1 && d.length < 20000; x += step) {
    const sx = f(v.ox + v.scale * x);
    d += `M${sx} 0V${v.height}`;
  }
  for (let y = y0; y <= y1 && d.length < 40000; y += step) {
    const sy = f(v.oy - v.scale * y);
    d += `M0 ${sy}H${v.width}`;
  }
  const [ax, ay] = toScreen(v, [0, 0]);
  out.push({ t: "path", a: ["class", "grid", "d", d] });
  out.push({ t: "path", a: ["class", "axes", "d", `M${f(ax)} 0V${v.height}M0 ${f(ay)}H${v.width}`] });
}

function weightText(w: number[] | number[][] | null, i: number): string {
  if (w === null) return "";
  const wi = w[i];
  return Array.isArray(wi) ? `(${wi.map(fmt).join(", ")})` : fmt(wi);
}

function text(out: El[], cls: string, x: number, y: number, t: string): void {
  out.push({ t: "text", a: ["class", cls, "x", f(x), "y", f(y)], x: t });
}

function labels(out: El[], s: CurveScene, v: Viewport, mode: Overlays["labels"]): void {
  if (mode === "spans") {
    for (let j = 0; j + 1 < s.joints.u.length; j++) {
      const um = (s.joints.u[j] + s.joints.u[j + 1]) / 2;
      let k = 0;
      while (k + 1 < s.u.length && s.u[k] < um) k++;
      const [x, y] = toScreen(v, s.points[k]);
      text(out, "label span", x, y - 10, `[${fmt(s.joints.u[j])}, ${fmt(s.joints.u[j + 1])})`);
    }
    return;
  }
  s.control_points.forEach((p, i) => {
    const [x, y] = toScreen(v, p);
    let t = `P${i}`;
    if (mode === "weights") t = `w${i}=${weightText(s.weights, i) || "1"}`;
    if (mode === "blossoms") t = `P(${s.blossoms[i].map(fmt).join(",")})`;
    text(out, "label", x + 8, y - 8, t);
  });
  if (mode === "weights" && s.kind === "GNURBS") {
    // the equivalent NURBS's own weights beside its control points (orange squares)
    s.equivalent.control_points.forEach((p, i) => {
      const [x, y] = toScreen(v, p);
      text(out, "label label-eq", x + 6, y + 14, weightText(s.equivalent.weights, i));
    });
  }
}

export interface MainOptions {
  overlays: Overlays;
  selected: number | null;
  pending: Vec[]; // points clicked for a new curve, not yet sent
}

/** The inner markup of the main 2-D view (an <svg> of v.width x v.height). */
export function renderMain(s: CurveScene, v: Viewport, o: MainOptions): string {
  return markup(mainElements(s, v, o));
}

function boxes(out: El[], s: CurveScene, v: Viewport): void {
  // the bounding-box property holds span by span (a GNURBS keeps it, Fig. 1)
  for (const [cls, [lo, hi]] of [["bbox", s.bbox], ...(s.span_boxes ?? []).map((b) => ["span-box", b])] as [string, [Vec, Vec]][]) {
    const [x0, y0] = toScreen(v, lo);
    const [x1, y1] = toScreen(v, hi);
    out.push({ t: "rect", a: ["class", cls, "x", f(x0), "y", f(y1), "width", f(x1 - x0), "height", f(y0 - y1)] });
  }
}

function comb(out: El[], s: CurveScene, v: Viewport): void {
  const [lo, hi] = s.bbox;
  const diag = Math.hypot(hi[0] - lo[0], hi[1] - lo[1]) || 1;
  const kmax = Math.max(1e-12, ...s.comb.map((k) => Math.hypot(k[0], k[1])));
  const c = (0.15 * diag) / kmax;
  let d = "";
  let tip = "";
  s.points.forEach((p, j) => {
    if (j % 2) return;
    const q = [p[0] - c * s.comb[j][0], p[1] - c * s.comb[j][1]];
    const [x0, y0] = toScreen(v, p);
    const [x1, y1] = toScreen(v, q);
    d += `M${f(x0)} ${f(y0)}L${f(x1)} ${f(y1)}`;
    tip += (tip ? "L" : "M") + `${f(x1)} ${f(y1)}`;
  });
  out.push({ t: "path", a: ["class", "comb", "d", d] }, { t: "path", a: ["class", "comb-tip", "d", tip] });
}

function circle(out: El[], cls: string, x: number, y: number, r: string): void {
  out.push({ t: "circle", a: ["class", cls, "cx", f(x), "cy", f(y), "r", r] });
}

function deboor(out: El[], s: CurveScene, v: Viewport): void {
  if (!s.deboor) return;
  s.deboor.levels.forEach((lev, r) => {
    polyline(out, v, lev, `deboor level${r % 4}`);
    for (const p of lev) {
      const [x, y] = toScreen(v, p);
      circle(out, `deboor-pt level${r % 4}`, x, y, "3");
    }
  });
  const [x, y] = toScreen(v, s.deboor.point);
  circle(out, "deboor-point", x, y, "5");
}

/** The elements of the main 2-D view, in drawing order (`renderMain` is their markup; the page
 * patches the elements that changed from one scene to the next, see `patch`). */
export function mainElements(s: CurveScene, v: Viewport, o: MainOptions): El[] {
  const ov = o.overlays;
  const out: El[] = [{ t: "rect", a: ["class", "bg", "width", `${v.width}`, "height", `${v.height}`] }];
  if (ov.grid) grid(out, v);
  if (ov.bbox) boxes(out, s, v);
  if (ov.hulls) {
    if (s.hull) polyline(out, v, s.hull.map((i) => s.control_points[i]), "hull", true);
    const e = s.equivalent;
    if (e.hull) polyline(out, v, e.hull.map((i) => e.control_points[i]), "hull-eq", true);
  }
  if (ov.equivalent && s.kind === "GNURBS") {
    polyline(out, v, s.equivalent.control_points, "polygon-eq");
    for (const p of s.equivalent.control_points) {
      const [x, y] = toScreen(v, p);
      out.push({ t: "rect", a: ["class", "point-eq", "x", f(x - 3), "y", f(y - 3), "width", "6", "height", "6"] });
    }
    polyline(out, v, s.equivalent.points, "curve-eq");
  }
  if (ov.comb) comb(out, s, v);
  polyline(out, v, s.points, "curve");
  if (ov.support && o.selected !== null && o.selected < s.n_ctrl) {
    const [a, b] = s.support[o.selected];
    polyline(out, v, s.points.filter((_, j) => s.u[j] >= a && s.u[j] <= b), "support");
  }
  if (ov.joints) {
    for (const p of s.joints.points) {
      const [x, y] = toScreen(v, p);
      out.push({ t: "path", a: ["class", "joint", "d", `M${f(x)} ${f(y - 5)}l5 5l-5 5l-5 -5z`] });
    }
  }
  if (s.seam) {
    const [x, y] = toScreen(v, s.seam.point);
    out.push({ t: "path", a: ["class", "seam", "d", `M${f(x - 7)} ${f(y - 7)}l14 14m0 -14l-14 14`] });
    text(out, "seam-label", x + 9, y - 9, `seam C${s.seam.continuity}`);
  }
  if (ov.deboor) deboor(out, s, v);
  if (ov.polygon) polyline(out, v, s.control_points, "polygon");
  s.control_points.forEach((p, i) => {
    const [x, y] = toScreen(v, p);
    out.push({ t: "circle", a: ["class", i === o.selected ? "ctrl selected" : "ctrl", "data-i", `${i}`, "cx", f(x), "cy", f(y), "r", "6"] });
  });
  for (const p of o.pending) {
    const [x, y] = toScreen(v, p);
    circle(out, "pending", x, y, "5");
  }
  if (ov.labels !== "none") labels(out, s, v, ov.labels);
  return out;
}

export interface RulerGeometry {
  width: number;
  height: number;
  left: number;
  right: number;
}

/** The knot ruler: domain axis, one tick per knot (stacked by multiplicity). */
export function renderRuler(s: CurveScene, g: RulerGeometry, deboor: number | null): string {
  const [a, b] = [s.knots[0], s.knots[s.knots.length - 1]];
  const y = g.height / 2;
  const parts = [
    `<rect class="bg" width="${g.width}" height="${g.height}"/>`,
    `<path class="ruler-axis" d="M${g.left} ${y}H${g.right}"/>`,
  ];
  const seen = new Map<number, number>();
  s.knots.forEach((k, i) => {
    const m = seen.get(k) ?? 0;
    seen.set(k, m + 1);
    const x = rulerX(k, a, b, g.left, g.right);
    const interior = i >= s.degree + 1 && i <= s.knots.length - s.degree - 2;
    const cls = interior ? "knot interior" : "knot";
    parts.push(
      `<path class="${cls}" data-k="${i}" d="M${f(x)} ${f(y - 8 - 7 * m)}v14" stroke-width="${interior ? 5 : 2}"/>`,
    );
  });
  for (const [k, m] of seen) {
    const x = rulerX(k, a, b, g.left, g.right);
    const mult = m > 1 ? `×${m}` : "";
    parts.push(`<text class="knot-label" x="${f(x)}" y="${g.height - 4}">${fmt(k)}${mult}</text>`);
  }
  if (s.seam) {
    for (const u of [s.domain[0], s.domain[1]]) {
      const x = rulerX(u, a, b, g.left, g.right);
      parts.push(`<path class="seam-mark" d="M${f(x)} 2v${g.height - 14}"/>`);
    }
  }
  if (deboor !== null) {
    const x = rulerX(deboor, a, b, g.left, g.right);
    parts.push(`<path class="deboor-mark" d="M${f(x)} 2v${g.height - 14}"/>`);
  }
  return parts.join("");
}

/** Panel of the rational basis functions of each weight column (selected one highlighted). */
export function renderBasis(s: CurveScene, width: number, rowHeight: number, selected: number | null): string {
  const cols = s.basis.columns;
  const names = cols.length === 1 ? [s.kind === "B-spline" ? "N" : "R"] : ["x", "y", "z"].map((c) => `R^${c}`);
  const [a, b] = [s.basis.u[0], s.basis.u[s.basis.u.length - 1]];
  const parts: string[] = [];
  cols.forEach((col, c) => {
    const top = c * rowHeight;
    parts.push(`<rect class="bg" y="${top}" width="${width}" height="${rowHeight}"/>`);
    parts.push(`<text class="panel-title" x="4" y="${top + 12}">${esc(names[c])}</text>`);
    col.forEach((vals, i) => {
      let d = "";
      vals.forEach((val, j) => {
        const x = rulerX(s.basis.u[j], a, b, 24, width - 6);
        const y = top + rowHeight - 6 - val * (rowHeight - 20);
        d += (j === 0 ? "M" : "L") + f(x) + " " + f(y);
      });
      const cls = i === selected ? "basis selected" : "basis";
      parts.push(`<path class="${cls} b${i % 8}" data-i="${i}" d="${d}"/>`);
    });
  });
  return parts.join("");
}

/** The hodograph C'(u) (first two coordinates) with its origin. */
export function renderHodograph(s: CurveScene, v: Viewport): string {
  return markup(hodographElements(s, v));
}

/** The elements of the hodograph panel (`renderHodograph` is their markup). */
export function hodographElements(s: CurveScene, v: Viewport): El[] {
  const [ox, oy] = toScreen(v, [0, 0]);
  return [
    { t: "rect", a: ["class", "bg", "width", `${v.width}`, "height", `${v.height}`] },
    { t: "path", a: ["class", "axes", "d", `M${f(ox)} 0V${v.height}M0 ${f(oy)}H${v.width}`] },
    { t: "path", a: ["class", "hodograph", "d", path(v, s.hodograph)] },
  ];
}
