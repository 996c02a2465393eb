// Sample points for reverse engineering a curve: pasted or loaded CSV text parsed into
// points (view logic only: the fit and the distances are computed by the server), and the
// samples drawn over the 2-D view with their distance to the curve.
import type { CurveScene } from "./types";
import { toScreen, type Viewport } from "./viewport";

/** Points from CSV text (one point per line, numbers separated by commas, semicolons or
 * blanks; a header line or '#' comments skipped); a message when it is not such text. */
export function parseSamples(text: string): number[][] | string {
  const out: number[][] = [];
  const lines = text.split(/\r?\n/);
  for (let n = 0; n < lines.length; n++) {
    const line = lines[n].trim();
    if (line === "" || line.startsWith("#")) continue;
    const cells = line.split(/[\s,;]+/).filter((c) => c !== "");
    const xs = cells.map(Number);
    if (xs.some((x) => !Number.isFinite(x))) {
      if (out.length === 0 && n === lines.findIndex((l) => l.trim() !== "")) continue; // a header
      return `line ${n + 1} of the samples is not numbers: ${JSON.stringify(line.slice(0, 60))}`;
    }
    out.push(xs);
  }
  if (out.length < 2) return "give at least 2 sample points, one per line (x, y[, z])";
  const dim = out[0].length;
  if (dim < 2 || dim > 3 || out.some((p) => p.length !== dim))
    return `every sample needs the same 2 or 3 coordinates: got ${[...new Set(out.map((p) => p.length))].join(", ")}`;
  return out;
}

/** SVG of the samples (dots) and their distance to the curve (the dot's radius grows). */
export function renderSamples(s: CurveScene, v: Viewport): string {
  const r = s.samples;
  if (!r) return "";
  let out = "";
  r.points.forEach((p, k) => {
    const [x, y] = toScreen(v, p);
    const d = r.distances[k];
    out += `<circle class="sample" cx="${x.toFixed(1)}" cy="${y.toFixed(1)}" r="3"><title>distance ${d.toExponential(3)}</title></circle>`;
  });
  return out;
}
