// GNURBS Lab page: wires the DOM to the server. Every number drawn comes from the server's scene.
import { Client } from "./client";
import { Coalescer } from "./coalesce";
import { canvasToPng, download, svgDocument, svgToPng } from "./export";
import { esc, fmt, hodographElements, mainElements, markup, renderBasis, renderRuler, type El } from "./render2d";
import { patch } from "./patch";
import { followPointer } from "./pointer";
import { defaultOverlays, type CurveScene, type Overlays, type Reply, type Scene, type Vec } from "./types";
import {
  bounds, clampKnot, dragPoint, fit, niceStep, parseNumbers, rulerU, toScreen, toWorld, zoomAt,
  type Constraint, type Viewport,
} from "./viewport";
import { View3D } from "./view3d";
import { SculptTools, type FrameRecord } from "./surface";
import { parseSamples, renderSamples } from "./samples";

const $ = <T extends HTMLElement = HTMLElement>(id: string): T => document.getElementById(id) as T;
const token = (document.querySelector('meta[name="gnurbs-token"]') as HTMLMetaElement | null)?.content
  || new URLSearchParams(location.search).get("token") || "";
const client = new Client(token);

const state = {
  scene: null as Scene | null,
  version: -1,
  selected: null as number | null,
  overlays: { ...defaultOverlays } as Overlays,
  constraint: "free" as Constraint,
  snap: false,
  viewport: null as Viewport | null,
  hodo: null as Viewport | null,
  newMode: false,
  pending: [] as Vec[],
  deboorT: 0.5,
  view3d: null as View3D | null,
  tableKey: "",
  netKey: "",
};

const main = $("main-view") as unknown as SVGSVGElement;
const ruler = $("ruler") as unknown as SVGSVGElement;
const basis = $("basis") as unknown as SVGSVGElement;
const hodograph = $("hodograph") as unknown as SVGSVGElement;

function status(text: string, error = false): void {
  const el = $("status");
  setText(el, text);
  if (el.className !== (error ? "error" : "")) el.className = error ? "error" : "";
}

// the writes of every drag step go through these: writing a value the DOM already has still
// invalidates style (and, for text, the layout of its box)
function setText(el: HTMLElement, text: string): void {
  if (el.textContent !== text) el.textContent = text;
}

function setHidden(id: string, hidden: boolean): void {
  const el = $(id);
  if (el.hidden !== hidden) el.hidden = hidden;
}

function view(): object {
  return { ...(state.overlays.deboor ? { deboor: state.deboorT } : {}), colour: tools.colour };
}

function curve(): CurveScene | null {
  return state.scene && state.scene.type === "curve" ? state.scene : null;
}

function handle(reply: Reply, refit: boolean): Reply {
  if (!reply.ok) {
    status(reply.error ?? "error", true);
    return reply;
  }
  if (reply.note) status(reply.note);
  else status("");
  if (reply.scene) {
    const t0 = performance.now();
    setScene(reply.scene, reply.version ?? state.version, refit, reply);
    renderTimes.push(performance.now() - t0);
    if (renderTimes.length > 1000) renderTimes.shift();
  }
  return reply;
}

const renderTimes: number[] = []; // ms spent drawing each received scene (benchmarks read them)
let inFlight = 0;
let idleWaiters: (() => void)[] = [];

async function request(op: string, args: object = {}, refit = false): Promise<Reply> {
  inFlight++;
  try {
    return handle(await client.send(op, args, view()), refit);
  } finally {
    if (--inFlight === 0) {
      const w = idleWaiters;
      idleWaiters = [];
      for (const f of w) f();
    }
  }
}

/** Resolves when no request (drag or button) is waiting for its reply. */
async function idle(): Promise<void> {
  await drags.idle();
  if (inFlight > 0) await new Promise<void>((r) => idleWaiters.push(r));
  await drags.idle();
}

const drags = new Coalescer<{ op: string; args: object }>(async (m) => {
  handle(await client.send(m.op, m.args, view()), false);
});

// --------------------------------------------------------------------------- drawing

// element sizes, read together (one layout) and cached: reading them between DOM writes would
// force a synchronous layout per panel on every drag step
const sizes = new Map<Element, [number, number]>();

function measure(): void {
  for (const el of [main, ruler, basis, hodograph]) sizes.set(el, measured(el));
}

function size(el: Element): [number, number] {
  const known = sizes.get(el);
  if (known && known[0] > 50) return known;
  const m = measured(el);
  sizes.set(el, m);
  return m;
}

function measured(el: Element): [number, number] {
  const r = el.getBoundingClientRect();
  return [Math.max(50, Math.round(r.width)), Math.max(50, Math.round(r.height))];
}

function refitViews(s: CurveScene): void {
  const [w, h] = size(main);
  const [lo, hi] = bounds([s.control_points, s.points, s.equivalent.control_points]);
  state.viewport = fit(lo, hi, w, h);
}

let mainShown: El[] | undefined; // the main view's elements as drawn (patch compares with them)

function mainMarkup(s: CurveScene, v: Viewport): [El[], string] {
  const els = mainElements(s, v, { overlays: state.overlays, selected: state.selected, pending: state.pending });
  return [els, renderSamples(s, v)];
}

function drawCurve(s: CurveScene): void {
  const v = state.viewport!;
  setAttr(main, "viewBox", `0 0 ${v.width} ${v.height}`);
  const [els, samples] = mainMarkup(s, v);
  if (samples) {
    mainShown = undefined; // samples: markup of their own, drawn in full
    setHTML(main, markup(els) + samples);
  } else {
    shown.delete(main);
    mainShown = patch<Element>(main, mainShown, els); // only what changed since the last scene
  }
  drawPanels(s);
}

let hodoShown: El[] | undefined; // the hodograph's elements as drawn

let basisShown: { basis: CurveScene["basis"]; key: unknown[] } | null = null;

function sameNumbers(a: unknown, b: unknown): boolean {
  if (a === b) return true;
  if (!Array.isArray(a) || !Array.isArray(b) || a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (!sameNumbers(a[i], b[i])) return false;
  return true;
}

function sameBasis(shown: typeof basisShown, b: CurveScene["basis"], key: unknown[]): boolean {
  return shown !== null && sameNumbers(shown.key, key) && sameNumbers(shown.basis.u, b.u) && sameNumbers(shown.basis.columns, b.columns);
}

function drawPanels(s: CurveScene): void {
  const [rw, rh] = size(ruler);
  setAttr(ruler, "viewBox", `0 0 ${rw} ${rh}`);
  setHTML(ruler, renderRuler(s, { width: rw, height: rh, left: 20, right: rw - 20 }, state.overlays.deboor ? state.deboorT : null));
  const [bw] = size(basis);
  const rowH = 110;
  const bh = rowH * s.basis.columns.length;
  setAttr(basis, "viewBox", `0 0 ${bw} ${bh}`);
  if (basis.style.height !== `${bh}px`) basis.style.height = `${bh}px`;
  // a control-point drag leaves the basis functions as they were: compare the numbers (cheap)
  // before formatting ~60 KB of path data again
  const key = [bw, rowH, state.selected, s.kind];
  if (!sameBasis(basisShown, s.basis, key)) {
    basisShown = { basis: s.basis, key };
    setHTML(basis, renderBasis(s, bw, rowH, state.selected));
  }
  const [hw, hh] = size(hodograph);
  const [lo, hi] = bounds([s.hodograph, [[0, 0]]]);
  state.hodo = fit(lo, hi, hw, hh, 12);
  setAttr(hodograph, "viewBox", `0 0 ${hw} ${hh}`);
  hodoShown = patch<Element>(hodograph, hodoShown, hodographElements(s, state.hodo));
}

// A panel's markup is rebuilt from every scene, but handed to the DOM only when it changed: while
// a control point is dragged the basis functions and the knot ruler stay the same, and re-parsing
// their ~60 KB of SVG (and laying it out again) was most of the page's time per drag step.
const shown = new WeakMap<Element, string>();

function setHTML(el: Element, html: string): void {
  if (shown.get(el) === html) return;
  shown.set(el, html);
  el.innerHTML = html;
}

function setAttr(el: Element, name: string, value: string): void {
  if (el.getAttribute(name) !== value) el.setAttribute(name, value);
}

async function ensure3d(): Promise<View3D> {
  if (!state.view3d) {
    state.view3d = new View3D($("view3d"));
    state.view3d.onSelect = (i) => { state.selected = i; };
    state.view3d.onDrag = (i, p, drag) => drags.push({ op: "move_point", args: { index: i, point: p, drag } });
    state.view3d.onSurfacePick = (u, v) => void tools.pick(u, v);
    state.view3d.onSurfaceDrag = (u, v, target, drag) => tools.drag(u, v, target, drag);
    state.view3d.onSurfaceCtrl = (flat, add) => tools.ctrlClicked(flat, add);
    state.view3d.onBox = (x0, y0, x1, y1, add) => tools.box(x0, y0, x1, y1, add);
    state.view3d.selectMode = ($("select-mode") as HTMLInputElement).checked;
  }
  return state.view3d;
}

function setScene(s: Scene, version: number, refit: boolean, reply?: Reply): void {
  const first = state.scene === null;
  state.scene = s;
  state.version = version;
  if (reply && reply.undo !== undefined) {
    for (const [id, off] of [["undo", reply.undo === 0], ["redo", reply.redo === 0]] as [string, boolean][]) {
      const b = $(id) as HTMLButtonElement;
      if (b.disabled !== off) b.disabled = off;
    }
  }
  const three = s.type === "surface" || s.dim === 3;
  const wasHidden = $("view2d-wrap").hidden;
  setHidden("view2d-wrap", three);
  setHidden("view3d", !three);
  setHidden("surface-tools", s.type !== "surface");
  setHidden("curve-sculpt-tools", s.type !== "curve");
  setHidden("tools", s.type !== "curve");
  const netKey = s.type === "surface" ? `${s.control_points.length}x${s.control_points[0].length}` : `${s.n_ctrl}`;
  if (netKey !== state.netKey) {
    state.netKey = netKey;
    tools.resetSelection();
  }
  if (s.type === "surface") {
    void ensure3d().then((v) => { v.resize(); tools.show(s, refit || first); });
    $("info").textContent = `${s.kind} surface, degrees ${s.degrees.join(" x ")}, ` +
      `${s.control_points.length} x ${s.control_points[0].length} control points`;
    return;
  }
  drawSampleInfo(s);
  if (state.selected !== null && state.selected >= s.n_ctrl) state.selected = null;
  if (first || $("view2d-wrap").hidden !== wasHidden) measure();
  if (three) void ensure3d().then((v) => { v.resize(); v.showCurve(s, state.overlays, state.selected, refit || first); });
  else {
    if (refit || first || !state.viewport) refitViews(s);
    drawCurve(s);
  }
  if (three) drawPanels(s);
  updateInfo(s);
  updateTable(s);
}

function list(xs: number[]): string {
  return xs.map(fmt).join(", ");
}

let lastInfo = "";

function updateInfo(s: CurveScene): void {
  const e = s.equivalent;
  const w = e.weights === null ? "none" : (e.weights as number[]).map(fmt).join(", ");
  const html =
    `<b>${s.kind}</b>, ${s.dim}-D, degree ${s.degree}, ${s.n_ctrl} control points<br>` +
    `knots: [${esc(list(s.knots))}]<br>` +
    `<b>equivalent NURBS</b>: degree ${e.degree}, ${e.control_points.length} control points<br>` +
    `knots: [${esc(list(e.knots))}]<br>weights: [${esc(w)}]`;
  if (html !== lastInfo) $("info").innerHTML = lastInfo = html;
  const knotsInput = $("knots-input") as HTMLInputElement;
  const knotsText = s.knots.map(String).join(", ");
  if (document.activeElement !== knotsInput && knotsInput.value !== knotsText) knotsInput.value = knotsText;
  const degreeInput = $("degree-input") as HTMLInputElement;
  if (document.activeElement !== degreeInput && degreeInput.value !== String(s.degree)) degreeInput.value = String(s.degree);
  const mode = $("weight-mode") as HTMLSelectElement;
  const kind = s.kind === "B-spline" ? "bspline" : s.kind === "NURBS" ? "nurbs" : "gnurbs";
  if (mode.value !== kind) mode.value = kind;
}

function weightCols(s: CurveScene): string[] {
  if (s.weights === null) return [];
  return Array.isArray(s.weights[0]) ? ["wx", "wy", "wz"].slice(0, s.dim) : ["w"];
}

function updateTable(s: CurveScene): void {
  const coords = ["x", "y", "z"].slice(0, s.dim);
  const wc = weightCols(s);
  const key = `${s.n_ctrl}:${s.dim}:${wc.length}`;
  const table = $("table") as HTMLTableElement;
  if (key !== state.tableKey) {
    state.tableKey = key;
    const head = ["i", ...coords, ...wc].map((c) => `<th>${c}</th>`).join("");
    let rows = "";
    for (let i = 0; i < s.n_ctrl; i++) {
      const cells = [...coords, ...wc]
        .map((c) => `<td><input data-i="${i}" data-c="${c}" type="text" inputmode="decimal"></td>`)
        .join("");
      rows += `<tr data-i="${i}"><td class="idx">${i}</td>${cells}</tr>`;
    }
    table.innerHTML = `<thead><tr>${head}</tr></thead><tbody>${rows}</tbody>`;
  }
  for (const input of table.querySelectorAll("input")) {
    if (input === document.activeElement) continue;
    const i = Number(input.dataset.i);
    const c = input.dataset.c!;
    const k = coords.indexOf(c);
    let val: number;
    if (k >= 0) val = s.control_points[i][k];
    else if (c === "w") val = (s.weights as number[])[i];
    else val = (s.weights as number[][])[i][["wx", "wy", "wz"].indexOf(c)];
    const text = String(val);
    if (input.value !== text) input.value = text; // untouched inputs keep their style and layout
  }
  for (const tr of table.querySelectorAll("tbody tr")) {
    tr.classList.toggle("selected", Number((tr as HTMLElement).dataset.i) === state.selected);
  }
}

function redraw(): void {
  const s = curve();
  if (!s) return;
  if (s.dim === 3) {
    state.view3d?.showCurve(s, state.overlays, state.selected, false);
    drawPanels(s);
  } else drawCurve(s);
  updateTable(s);
}

function select(i: number | null): void {
  state.selected = i;
  redraw();
}

// --------------------------------------------------------------------------- main view events

let dragSeq = 0;

function local(ev: MouseEvent | PointerEvent, el: Element | DOMRect): [number, number] {
  const r = el instanceof Element ? el.getBoundingClientRect() : el;
  return [ev.clientX - r.left, ev.clientY - r.top];
}

main.addEventListener("pointerdown", (ev) => {
  const s = curve();
  const v = state.viewport;
  if (!s || !v) return;
  const target = ev.target as Element;
  // the view's rectangle, read once per drag: reading it on each move, right after the last
  // reply's DOM writes, forced a synchronous style and layout per drag step
  const rect = main.getBoundingClientRect();
  const [sx, sy] = local(ev, rect);
  if (state.newMode) {
    const p = toWorld(v, sx, sy);
    const snapped = state.snap ? dragPoint([0, 0], p, "free", niceStep(v.scale)) : p;
    state.pending.push(snapped);
    const degree = Number(($("new-degree") as HTMLInputElement).value) || 2;
    if (state.pending.length >= 2) void request("new_curve", { points: state.pending, degree });
    else drawCurve(s);
    return;
  }
  if (($("curve-sculpt") as HTMLInputElement).checked && !target.classList.contains("ctrl")) {
    const k = nearestSample(s, v, sx, sy);
    if (k !== null) {
      const u = s.u[k];
      const drag = `c${++dragSeq}`;
      void tools.pick(u, null);
      followPointer(window, (e) => {
        const [mx, my] = local(e, rect);
        tools.drag(u, null, toWorld(v, mx, my), drag);
      });
      return;
    }
  }
  if (target.classList.contains("ctrl")) {
    const i = Number((target as SVGElement).dataset.i);
    state.selected = i;
    const start = s.control_points[i].slice();
    const drag = `d${++dragSeq}`;
    const move = (e: PointerEvent): void => {
      const [mx, my] = local(e, rect);
      const w = toWorld(v, mx, my);
      const step = state.snap ? niceStep(v.scale) : null;
      const p = dragPoint(start, w, state.constraint, step);
      drags.push({ op: "move_point", args: { index: i, point: p, drag } });
    };
    followPointer(window, move, undefined, { cancel: true });
    redraw();
    return;
  }
  // background: pan
  const v0 = { ...v };
  followPointer(window, (e) => {
    const [mx, my] = local(e, rect);
    state.viewport = { ...v0, ox: v0.ox + mx - sx, oy: v0.oy + my - sy };
    drawCurve(s);
  });
});

let wheelSession = 0;
let wheelLast = 0;
main.addEventListener(
  "wheel",
  (ev) => {
    const s = curve();
    if (!s || !state.viewport) return;
    ev.preventDefault();
    if (state.selected !== null && !ev.shiftKey && s.weights !== null) {
      const now = performance.now();
      if (now - wheelLast > 600) wheelSession++;
      wheelLast = now;
      const coordSel = ($("wheel-coord") as HTMLSelectElement).value;
      const gn = Array.isArray(s.weights[0]);
      const coord = gn ? Number(coordSel) : null;
      const factor = Math.exp(-ev.deltaY * 0.001);
      drags.push({ op: "scale_weight", args: { index: state.selected, coord, factor, drag: `w${wheelSession}` } });
      return;
    }
    const [sx, sy] = local(ev, main);
    state.viewport = zoomAt(state.viewport, sx, sy, Math.exp(-ev.deltaY * 0.0015));
    drawCurve(s);
  },
  { passive: false },
);

// --------------------------------------------------------------------------- knot ruler

ruler.addEventListener("pointerdown", (ev) => {
  const s = curve();
  const t = ev.target as SVGElement;
  if (!s || !t.classList.contains("interior")) return;
  const k = Number(t.dataset.k);
  const [rw] = size(ruler);
  const a = s.knots[0];
  const b = s.knots[s.knots.length - 1];
  const knots = s.knots.slice();
  const drag = `k${++dragSeq}`;
  const rect = ruler.getBoundingClientRect();
  followPointer(window, (e) => {
    const [mx] = local(e, rect);
    const u = clampKnot(knots, k, rulerU(mx, a, b, 20, rw - 20));
    drags.push({ op: "move_knot", args: { index: k, value: Number(u.toPrecision(12)), drag } });
  });
});

basis.addEventListener("click", (ev) => {
  const t = ev.target as SVGElement;
  if (t.dataset.i !== undefined) select(Number(t.dataset.i));
});

// --------------------------------------------------------------------------- table and controls

$("table").addEventListener("change", (ev) => {
  const s = curve();
  const input = ev.target as HTMLInputElement;
  if (!s || input.tagName !== "INPUT") return;
  const i = Number(input.dataset.i);
  const c = input.dataset.c!;
  const x = Number(input.value);
  if (!Number.isFinite(x)) {
    status(`${c} of point ${i} must be a number: got ${JSON.stringify(input.value)}`, true);
    return;
  }
  const k = ["x", "y", "z"].indexOf(c);
  if (k >= 0) {
    const p = s.control_points[i].slice();
    p[k] = x;
    void request("move_point", { index: i, point: p });
  } else {
    const coord = c === "w" ? null : ["wx", "wy", "wz"].indexOf(c);
    void request("set_weight", { index: i, coord, value: x });
  }
});
$("table").addEventListener("focusin", (ev) => {
  const i = (ev.target as HTMLElement).dataset.i;
  if (i !== undefined && Number(i) !== state.selected) select(Number(i));
});

function num(id: string): number {
  return Number(($(id) as HTMLInputElement).value);
}

function on(id: string, fn: () => void): void {
  $(id).addEventListener("click", fn);
}

on("undo", () => void request("undo"));
on("redo", () => void request("redo"));
on("save", () => void request("save"));
on("fit", () => { const s = curve(); if (s && s.dim === 2) { refitViews(s); drawCurve(s); } });
on("insert", () => void request("insert_knot", { u: num("knot-u"), times: num("knot-times") }));
on("remove", () => void request("remove_knot", { u: num("knot-u"), times: num("knot-times"), tol: num("knot-tol") }));
on("elevate", () => void request("elevate_degree", { times: 1 }));
on("apply-knots", () => {
  const ks = parseNumbers(($("knots-input") as HTMLInputElement).value);
  if (ks === null) status("knots must be numbers separated by commas or spaces", true);
  else void request("set_knots", { knots: ks });
});
on("apply-degree", () => void request("set_degree", { degree: num("degree-input") }));
on("delete-point", () => { if (state.selected !== null) void request("delete_point", { index: state.selected }); });
on("new", () => {
  state.newMode = !state.newMode;
  state.pending = [];
  $("new").classList.toggle("active", state.newMode);
  status(state.newMode ? "click in the view to place control points; press New again to finish" : "");
});
$("example").addEventListener("change", () => {
  const name = ($("example") as HTMLSelectElement).value;
  if (name) void request("load_example", { name }, true);
  ($("example") as HTMLSelectElement).value = "";
});
$("weight-mode").addEventListener("change", () => {
  void request("set_weight_mode", { mode: ($("weight-mode") as HTMLSelectElement).value });
});
$("constraint").addEventListener("change", () => {
  state.constraint = ($("constraint") as HTMLSelectElement).value as Constraint;
});
$("snap").addEventListener("change", () => { state.snap = ($("snap") as HTMLInputElement).checked; });
for (const input of document.querySelectorAll<HTMLInputElement>("input[data-overlay]")) {
  const key = input.dataset.overlay as keyof Overlays;
  input.checked = Boolean(state.overlays[key]);
  input.addEventListener("change", () => {
    (state.overlays as unknown as Record<string, boolean>)[key] = input.checked;
    if (key === "deboor") void request("scene");
    else redraw();
  });
}
$("labels").addEventListener("change", () => {
  state.overlays.labels = ($("labels") as HTMLSelectElement).value as Overlays["labels"];
  redraw();
});
$("deboor-t").addEventListener("input", () => {
  const s = curve();
  if (!s) return;
  const [a, b] = s.domain;
  state.deboorT = a + (b - a) * num("deboor-t");
  $("deboor-value").textContent = fmt(state.deboorT);
  if (state.overlays.deboor) drags.push({ op: "scene", args: {} });
});
$("open-file").addEventListener("change", async () => {
  const file = ($("open-file") as HTMLInputElement).files?.[0];
  if (!file) return;
  const doc = JSON.parse(await file.text());
  await request("replace", { document: doc }, true);
});

// --------------------------------------------------------------------------- export

function css(): string {
  return Array.from(document.styleSheets)
    .flatMap((sheet) => Array.from(sheet.cssRules).map((r) => r.cssText))
    .join("\n");
}

on("export-svg", () => {
  download("gnurbs-lab.svg", new Blob([svgDocument(main, css())], { type: "image/svg+xml" }));
});
on("export-png", async () => {
  const s = curve();
  if (s && s.dim === 3 && state.view3d) {
    state.view3d.render();
    download("gnurbs-lab.png", await canvasToPng(state.view3d.renderer.domElement));
    return;
  }
  const [w, h] = size(main);
  download("gnurbs-lab.png", await svgToPng(svgDocument(main, css()), w, h));
});
on("export-json", async () => {
  const r = await client.http("GET", "/api/export");
  download("gnurbs-lab.json", new Blob([await r.text()], { type: "application/json" }));
});

// --------------------------------------------------------------------------- sculpting

const tools = new SculptTools(
  client,
  () => state.view3d,
  () => state.scene,
  () => void request("scene"),
  status,
  (op, args) => void request(op, args),
);
tools.curveSelected = () => state.selected;
tools.onFrameScene = (s) => {
  state.scene = s;
  if (s.type === "curve" && s.dim === 2 && state.viewport) drawCurve(s);
};

/** The sample nearest to the CSS point (sx, sy) of the 2-D view, within 10 px (or null). */
function nearestSample(s: CurveScene, v: Viewport, sx: number, sy: number): number | null {
  let best: number | null = null;
  let dist = 100;
  s.points.forEach((p, k) => {
    const [x, y] = toScreen(v, p);
    const d = (x - sx) ** 2 + (y - sy) ** 2;
    if (d < dist) {
      dist = d;
      best = k;
    }
  });
  return best;
}

function drawSampleInfo(s: CurveScene): void {
  const r = s.samples;
  setText(
    $("samples-info"),
    r ? `${r.points.length} samples: distance to the curve max ${r.max.toExponential(3)}, rms ${r.rms.toExponential(3)}` : "",
  );
}

on("fair-curve", () =>
  tools.send({ op: "minimize", terms: [{ energy: "curvature_variation", coefficient: 1.0 }], free: tools.free(), max_iterations: 200 }),
);
on("fit-samples", () => {
  const samples = parseSamples(($("samples-text") as HTMLTextAreaElement).value);
  if (typeof samples === "string") {
    status(samples, true);
    return;
  }
  tools.send({ op: "fit", samples, degree: num("fit-degree"), n_ctrl: num("fit-n") });
});
$("samples-file").addEventListener("change", async () => {
  const file = ($("samples-file") as HTMLInputElement).files?.[0];
  if (file) ($("samples-text") as HTMLTextAreaElement).value = await file.text();
});

function surfacePointScreen(u: number, v: number): { x: number; y: number } {
  if (!state.scene || state.scene.type !== "surface" || !state.view3d) throw new Error("no surface is open");
  return state.view3d.screenOf(state.view3d.surfacePoint(u, v));
}

// --------------------------------------------------------------------------- boot

client.onChanged = (version) => {
  // someone else (a script, another tab) changed the document: show it; own edits come with
  // their reply, sculpting jobs with their frames (the document is fetched when they end)
  if (version !== state.version && !drags.inFlight && inFlight === 0 && !tools.sculptor.busy) void request("scene");
};
client.onPush = (msg) => {
  if (msg.type === "frame") tools.frame(msg, state.version);
  else if (msg.type === "warmup") tools.warmup(msg as never);
};
window.addEventListener("resize", () => {
  measure();
  const s = curve();
  if (s && s.dim === 2) { refitViews(s); drawCurve(s); }
  state.view3d?.resize();
});
document.addEventListener("keydown", (ev) => {
  if ((ev.target as HTMLElement).tagName === "INPUT") return;
  if ((ev.ctrlKey || ev.metaKey) && ev.key === "z") void request(ev.shiftKey ? "redo" : "undo");
  if (ev.key === "Delete" && state.selected !== null) void request("delete_point", { index: state.selected });
});

async function boot(): Promise<void> {
  const info = await (await client.http("GET", "/api/info")).json();
  const sel = $("example") as HTMLSelectElement;
  for (const [name, title] of Object.entries(info.examples as Record<string, string>)) {
    const o = document.createElement("option");
    o.value = name;
    o.textContent = title;
    sel.appendChild(o);
  }
  $("file").textContent = info.file ?? "(no file: export the JSON to keep it)";
  const ex = $("sculpt-example") as HTMLSelectElement;
  for (const [name, title] of Object.entries((info.sculpt_examples ?? {}) as Record<string, string>)) {
    const o = document.createElement("option");
    o.value = name;
    o.textContent = `${name}: ${title}`;
    ex.appendChild(o);
  }
  if (info.warmup) tools.warmup(info.warmup);
  const reply = await request("scene", {}, true);
  if (!reply.ok) throw new Error(reply.error);
  const s = state.scene;
  if (s && (s.type === "surface" || s.dim === 3)) (await ensure3d()).render();
}

function controlPointScreen(i: number): { x: number; y: number } {
  const s = curve();
  if (!s) throw new Error("no curve is open");
  if (!(i >= 0 && i < s.n_ctrl)) throw new Error(`control point ${i} does not exist`);
  const p = s.control_points[i];
  if (s.dim === 3) return state.view3d!.screenOf(p);
  const r = main.getBoundingClientRect();
  const [x, y] = toScreen(state.viewport!, p);
  return { x: r.left + x, y: r.top + y };
}

declare global {
  interface Window {
    gnurbsLab: {
      ready: Promise<void>;
      controlPointScreen: (i: number) => { x: number; y: number };
      surfacePointScreen: (u: number, v: number) => { x: number; y: number };
      surfacePick: (x: number, y: number) => [number, number] | null;
      sculptIdle: () => Promise<void>;
      lastSculpt: () => { request: object; job: string; sent: number } | null;
      frames: () => FrameRecord[];
      seamGap: (axis: 0 | 1) => { position: number; normal: number };
      netPointScreen: (i: number, j: number) => { x: number; y: number };
      idle: () => Promise<void>;
      version: () => number;
      scene: () => Scene | null;
      renderTimes: () => number[];
      mainMarkup: () => string;
      renders: () => number;
    };
  }
}

window.gnurbsLab = {
  ready: boot(),
  controlPointScreen,
  surfacePointScreen,
  surfacePick: (x: number, y: number) => state.view3d?.surfacePick(x, y) ?? null,
  sculptIdle: () => tools.sculptor.idle(),
  lastSculpt: () => tools.sculptor.last,
  frames: () => tools.frames.slice(),
  netPointScreen: (i: number, j: number) => {
    const s = state.scene;
    if (!s || s.type !== "surface" || !state.view3d) throw new Error("no surface is open");
    return state.view3d.screenOf(s.control_points[i][j]);
  },
  seamGap: (axis: 0 | 1) => {
    if (!state.view3d) throw new Error("no 3-D view");
    return state.view3d.seamGap(axis);
  },
  idle,
  version: () => state.version,
  scene: () => state.scene,
  renderTimes: () => renderTimes.slice(),
  mainMarkup: () => {
    // the main view's full markup for the current state (tests compare the patched DOM with it)
    const s = curve();
    if (!s || !state.viewport) return "";
    const [els, samples] = mainMarkup(s, state.viewport);
    return markup(els) + samples;
  },
  renders: () => state.view3d?.renders ?? 0,
};
