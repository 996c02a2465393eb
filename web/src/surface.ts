// Sculpting tools of the page (surface mode, and the curve tools that share the job panel):
// colour map and legend, control net and knot lines, pick readout (from GET /api/pick),
// selecting and fixing control points, the free set, set normal / curvature / area, a
// linear combination of energies with run / pause / resume / stop, the live plot, the knot
// table, the gnurbs sculpt examples and the background compilation status. Every number
// shown comes from the server.
import type { Client } from "./client";
import { renderPlot, type PlotRow } from "./plot";
import { fmt } from "./render2d";
import { Sculptor, type JobState, type SculptRequest } from "./sculpt";
import { boundary, inBox, indices, key, lines, type Key } from "./selection";
import type { Scene, SurfaceScene } from "./types";
import type { View3D } from "./view3d";

const $ = <T extends HTMLElement = HTMLElement>(id: string): T => document.getElementById(id) as T;

export interface Pick {
  u: number;
  v?: number;
  point: number[];
  normal?: number[] | null;
  gaussian?: number | null;
  mean?: number | null;
  tangent?: number[] | null;
  curvature?: number | null;
}

export interface FrameRecord {
  job: string;
  iteration: number;
  at: number;
  clock: Record<string, number>;
  drawn?: number;
  draw?: number;
}

const PLOT_MS = 200;

export class SculptTools {
  readonly sculptor: Sculptor;
  colour = "gaussian";
  selected = new Set<Key>();
  fixed = new Set<Key>();
  picked: Pick | null = null;
  plot: PlotRow[] = [];
  plotJob = "";
  private knotKey = "";
  /** Frames received (benchmarks and tests read them): job, iteration, time received
   * (``performance.now()``), the server's clock stamps (epoch seconds: request posted, job
   * began, iterate accepted, scene drawn) and, for a frame drawn, when its drawing ended
   * and how long it took (ms). */
  frames: FrameRecord[] = [];

  constructor(
    private readonly client: Client,
    private readonly view3d: () => View3D | null,
    private readonly scene: () => Scene | null,
    private readonly refresh: () => void,
    private readonly status: (text: string, error?: boolean) => void,
    private readonly op: (op: string, args: object) => void,
  ) {
    this.sculptor = new Sculptor(client);
    this.sculptor.onState = (j) => this.jobState(j);
    this.sculptor.onError = (m) => status(m, true);
    this.sculptor.onIdle = () => refresh();
    this.wire();
  }

  // ------------------------------------------------------------------ requests

  free(): string[] {
    const w = ($("free-w") as HTMLInputElement).checked;
    const k = ($("free-k") as HTMLInputElement).checked;
    return ["control_points", ...(w ? ["weights"] : []), ...(k ? ["knots"] : [])];
  }

  fixedIndices(): [number, number][] | number[] | undefined {
    if (this.fixed.size === 0) return undefined;
    const s = this.scene();
    if (s && s.type === "curve") return indices(this.fixed).map((p) => p[0]);
    return indices(this.fixed);
  }

  view(): object {
    return { colour: this.colour };
  }

  send(request: SculptRequest): void {
    const fixed = this.fixedIndices();
    const withFixed = fixed && request.op !== "example" && !("fixed" in request) ? { ...request, fixed } : request;
    this.sculptor.push({ ...withFixed, view: this.view() });
  }

  drag(u: number, v: number | null, target: number[], drag: string): void {
    const keep = ($("keep-area") as HTMLInputElement).checked;
    this.send({
      op: "move_point", u, ...(v === null ? {} : { v }), target, drag, free: this.free(),
      max_iterations: 500, ...(keep ? { keep_area: true } : {}),
    });
  }

  // ------------------------------------------------------------------ drawing

  /** Draw a surface scene (the document's or a streamed frame's) with the page's options. */
  show(s: SurfaceScene, refit: boolean): void {
    const v = this.view3d();
    if (!v) return;
    v.showSurface(s, refit, {
      net: ($("show-net") as HTMLInputElement).checked,
      knots: ($("show-knots") as HTMLInputElement).checked,
      selected: this.selected,
      fixed: this.fixed,
    });
    const c = s.colour;
    const [lo, hi] = c ? c.range : s.gaussian_range;
    $("legend-lo").textContent = fmt(lo);
    $("legend-hi").textContent = fmt(hi);
    $("legend-name").textContent = c ? c.label : "K";
    const gn = s.kind === "GNURBS";
    for (const o of ($("surface-colour") as HTMLSelectElement).options)
      if (o.value.startsWith("weight_")) o.hidden = !gn;
    this.knotTable(s);
  }

  private knotTable(s: SurfaceScene): void {
    const k = JSON.stringify(s.knots);
    if (k === this.knotKey || document.activeElement?.closest("#knot-table")) return;
    this.knotKey = k;
    $("knot-table").innerHTML = s.knots
      .map(
        (ks, d) =>
          `<div><b>${"uv"[d]}</b> (degree ${s.degrees[d]}${s.periodic[d] ? ", periodic" : ""}) ` +
          `<input data-dir="${d}" class="knots" size="60" value="${ks.map(String).join(", ")}"> ` +
          `<button data-apply="${d}">set</button></div>`,
      )
      .join("");
  }

  private drawn: { scene: Scene; job: string; stats: (number | null)[][]; record: FrameRecord } | null = null;

  /** A frame of a running job: recorded at once, drawn at the next animation frame (only
   * the newest one when several came meanwhile), the plot extended by every iterate. */
  frame(msg: Record<string, unknown>, version: number): void {
    const job = String(msg.job);
    const record: FrameRecord = {
      job, iteration: Number(msg.iteration), at: performance.now(), clock: (msg.clock as Record<string, number>) ?? {},
    };
    this.frames.push(record);
    if (this.frames.length > 5000) this.frames.splice(0, 1000);
    const stats = (msg.stats as (number | null)[][]) ?? [];
    const s = msg.scene as Scene | null;
    const pending = this.drawn;
    const carried = pending && pending.job === job ? pending.stats : [];
    if (pending && pending.job !== job) this.addStats(pending.job, pending.stats);
    if (!s || (msg.version as number) < version) {
      this.addStats(job, [...carried, ...stats]);
      this.drawn = null;
      return;
    }
    this.drawn = { scene: s, job, stats: [...carried, ...stats], record };
    if (!pending) requestAnimationFrame(() => this.drawFrame());
  }

  private drawFrame(): void {
    const d = this.drawn;
    this.drawn = null;
    if (!d) return;
    const t0 = performance.now();
    this.addStats(d.job, d.stats);
    if (d.scene.type === "surface") this.show(d.scene, false);
    this.onFrameScene(d.scene);
    d.record.drawn = performance.now();
    d.record.draw = d.record.drawn - t0;
  }

  /** Called with the scene of every drawn frame (main.ts keeps it for its own views). */
  onFrameScene: (s: Scene) => void = () => {};

  private addStats(job: string, stats: (number | null)[][]): void {
    if (job !== this.plotJob) {
      this.plotJob = job;
      this.plot = [];
    }
    for (const [iteration, energy, gradient_norm, violation] of stats)
      this.plot.push({ iteration: iteration ?? 0, energy, gradient_norm, violation });
    if (this.plot.length > 5000) this.plot.splice(0, this.plot.length - 5000);
    // redrawn at most every PLOT_MS (frames come up to 30 times a second): each redraw of the
    // SVG is style, layout and paint on the page's main thread, where the next frame waits
    if (!this.plotTimer) this.plotTimer = window.setTimeout(() => {
      this.plotTimer = 0;
      this.drawPlot();
    }, PLOT_MS);
  }

  private plotTimer = 0;

  private drawPlot(): void {
    const svg = $("energy-plot") as unknown as SVGSVGElement;
    const r = svg.getBoundingClientRect();
    const w = Math.max(200, Math.round(r.width));
    const h = Math.max(80, Math.round(r.height));
    svg.setAttribute("viewBox", `0 0 ${w} ${h}`);
    svg.innerHTML = renderPlot(this.plot, w, h);
  }

  private jobState(j: JobState): void {
    const running = !j.done;
    ($("stop-job") as HTMLButtonElement).disabled = !running;
    ($("pause-job") as HTMLButtonElement).disabled = !running || Boolean(j.paused);
    ($("resume-job") as HTMLButtonElement).disabled = !running || !j.paused;
    const e = j.energy === undefined || j.energy === null ? "" : `, energy ${fmt(j.energy)}`;
    const g = j.gradient_norm === undefined || j.gradient_norm === null ? "" : `, |grad| ${j.gradient_norm.toExponential(2)}`;
    const c = j.violation === undefined || j.violation === null ? "" : `, violation ${j.violation.toExponential(2)}`;
    const end = j.done ? (j.stopped ? " (stopped)" : " (done)") : j.paused ? " (paused)" : " ...";
    $("job-status").textContent = `job ${j.id}: ${j.iterations ?? 0} iterations${e}${g}${c}${end}`;
    if (j.id !== this.plotJob && j.energy !== undefined && j.energy !== null) {
      this.addStats(j.id, [[j.iterations ?? 0, j.energy, j.gradient_norm ?? null, j.violation ?? null]]);
    }
  }

  warmup(w: { state: string; seconds?: number | null; what?: string; error?: string | null }): void {
    const el = $("warmup");
    el.dataset.state = w.state;
    el.textContent =
      w.state === "compiling" ? `compiling the ${w.what} in the background…`
      : w.state === "ready" ? `compiled: ${w.what} (${w.seconds} s)`
      : w.state === "failed" ? `background compilation failed: ${w.error}`
      : "";
  }

  // ------------------------------------------------------------------ picking, selection

  async pick(u: number, v: number | null): Promise<void> {
    const q = v === null ? `u=${u}` : `u=${u}&v=${v}`;
    const r = await this.client.http("GET", `/api/pick?${q}`);
    const p = (await r.json()) as Pick & { error?: string };
    if (!r.ok) {
      this.status(p.error ?? "pick failed", true);
      return;
    }
    this.picked = p;
    const vec = (x: number[] | null | undefined): string => (x ? `(${x.map(fmt).join(", ")})` : "undefined");
    const num = (x: number | null | undefined): string => (x === null || x === undefined ? "undefined" : fmt(x));
    $("pick-info").textContent = p.v === undefined
      ? `picked u = ${fmt(p.u)}: point ${vec(p.point)}, tangent ${vec(p.tangent)}, curvature ${num(p.curvature)}`
      : `picked (u, v) = (${fmt(p.u)}, ${fmt(p.v)}): point ${vec(p.point)}, normal ${vec(p.normal)}, ` +
        `K ${num(p.gaussian)}, H ${num(p.mean)}`;
    if (p.normal) ["normal-x", "normal-y", "normal-z"].forEach((id, k) => { ($(id) as HTMLInputElement).value = fmt(p.normal![k]); });
  }

  private net(): [number, number, boolean[]] | null {
    const s = this.scene();
    if (!s || s.type !== "surface") return null;
    return [s.control_points.length, s.control_points[0].length, s.periodic];
  }

  select(keys: Set<Key>, add: boolean): void {
    if (!add) this.selected = new Set(keys);
    else for (const k of keys) this.selected.has(k) ? this.selected.delete(k) : this.selected.add(k);
    this.redraw();
  }

  ctrlClicked(flat: number, add: boolean): void {
    const n = this.net();
    if (!n) return;
    this.select(new Set([key(Math.floor(flat / n[1]), flat % n[1])]), add || ($("select-mode") as HTMLInputElement).checked);
  }

  box(x0: number, y0: number, x1: number, y1: number, add: boolean): void {
    const s = this.scene();
    const v = this.view3d();
    if (!s || s.type !== "surface" || !v) return;
    const screen = s.control_points.flat().map((p) => v.screenOf(p));
    const inside = inBox(screen, s.control_points[0].length, [x0, y0, x1, y1]);
    if (add) for (const k of inside) this.selected.add(k);
    else this.selected = inside;
    this.redraw();
  }

  private redraw(): void {
    const s = this.scene();
    if (s && s.type === "surface") this.show(s, false);
    $("fixed-info").textContent = `${this.selected.size} selected, ${this.fixed.size} fixed`;
  }

  resetSelection(): void {
    this.selected.clear();
    this.fixed.clear();
    $("fixed-info").textContent = "";
    $("curve-fixed-info").textContent = "";
  }

  /** The curve control point selected in the page (main.ts sets it). */
  curveSelected: () => number | null = () => null;

  // ------------------------------------------------------------------ controls

  private terms(): object[] {
    const out: object[] = [];
    for (const input of document.querySelectorAll<HTMLInputElement>("input[data-energy]")) {
      const c = Number(input.value);
      if (!Number.isFinite(c) || c === 0) continue;
      const energy = input.dataset.energy!;
      if (energy === "point_curvature") {
        const p = this.picked;
        if (!p || p.v === undefined) {
          this.status("pick a surface point first: the curvature term acts there", true);
          return [];
        }
        out.push({ energy, coefficient: c, u: p.u, v: p.v, kind: ($("point-kind") as HTMLSelectElement).value });
      } else out.push({ energy, coefficient: c });
    }
    return out;
  }

  private needPick(): Pick | null {
    if (!this.picked || this.picked.v === undefined) {
      this.status("pick a surface point first (click it)", true);
      return null;
    }
    return this.picked;
  }

  private wire(): void {
    const on = (id: string, fn: () => void): void => $(id).addEventListener("click", fn);
    const val = (id: string): number => Number(($(id) as HTMLInputElement).value);
    $("surface-colour").addEventListener("change", () => {
      this.colour = ($("surface-colour") as HTMLSelectElement).value;
      this.refresh();
    });
    for (const id of ["show-net", "show-knots"]) $(id).addEventListener("change", () => this.redraw());
    ($("select-mode") as HTMLInputElement).addEventListener("change", () => {
      const v = this.view3d();
      if (v) v.selectMode = ($("select-mode") as HTMLInputElement).checked;
    });
    on("sel-row", () => { const n = this.net(); if (n) this.select(lines(this.selected, n[0], n[1], 0), false); });
    on("sel-col", () => { const n = this.net(); if (n) this.select(lines(this.selected, n[0], n[1], 1), false); });
    on("sel-boundary", () => { const n = this.net(); if (n) this.select(boundary(n[0], n[1], n[2]), false); });
    on("sel-clear", () => this.select(new Set(), false));
    on("fix-sel", () => { for (const k of this.selected) this.fixed.add(k); this.redraw(); });
    on("free-sel", () => { for (const k of this.selected) this.fixed.delete(k); this.redraw(); });
    on("free-all", () => { this.fixed.clear(); this.redraw(); });
    on("set-normal", () => {
      const p = this.needPick();
      if (p) this.send({ op: "set_normal", u: p.u, v: p.v, normal: ["normal-x", "normal-y", "normal-z"].map(val), free: this.free(), max_iterations: 500 });
    });
    on("set-curvature", () => {
      const p = this.needPick();
      if (p) this.send({ op: "set_curvature", u: p.u, v: p.v, kind: ($("curv-kind") as HTMLSelectElement).value, value: val("curv-value"), free: this.free(), max_iterations: 500 });
    });
    on("change-area", () => this.send({ op: "change_area", value: val("area-value"), free: this.free(), max_iterations: 500 }));
    on("run-energy", () => {
      const terms = this.terms();
      if (terms.length === 0) {
        this.status("give at least one energy a non-zero coefficient", true);
        return;
      }
      this.send({ op: "minimize", terms, free: this.free(), max_iterations: Math.round(val("energy-iterations")) });
    });
    on("fair-surface", () =>
      this.send({ op: "minimize", terms: [{ energy: "curvature_variation", coefficient: 1.0 }], free: this.free(), max_iterations: 200 }),
    );
    const curveFix = (fix: boolean | null): void => {
      const s = this.scene();
      if (!s || s.type !== "curve") return;
      const i = this.curveSelected();
      if (fix === null) this.fixed.clear();
      else if (i === null) {
        this.status("select a control point first (click it)", true);
        return;
      } else if (fix) this.fixed.add(key(i, 0));
      else this.fixed.delete(key(i, 0));
      const list = indices(this.fixed).map((p) => p[0]);
      $("curve-fixed-info").textContent = list.length ? `fixed: ${list.join(", ")}` : "";
    };
    on("curve-fix", () => curveFix(true));
    on("curve-free", () => curveFix(false));
    on("curve-free-all", () => curveFix(null));
    on("stop-job", () => void this.sculptor.stop());
    on("pause-job", () => void this.sculptor.hold(false));
    on("resume-job", () => void this.sculptor.hold(true));
    $("sculpt-example").addEventListener("change", () => {
      const sel = $("sculpt-example") as HTMLSelectElement;
      if (sel.value) this.send({ op: "example", name: sel.value });
      sel.value = "";
    });
    $("knot-table").addEventListener("click", (ev) => {
      const d = (ev.target as HTMLElement).dataset.apply;
      if (d === undefined) return;
      const input = document.querySelector<HTMLInputElement>(`#knot-table input[data-dir="${d}"]`)!;
      const knots = input.value.split(/[\s,]+/).filter((t) => t !== "").map(Number);
      this.knotKey = "";
      this.op("set_surface_knots", { direction: Number(d), knots });
    });
  }
}
