// The live plot of a sculpting job: energy, gradient norm and constraint violation per
// iteration, on one log10 axis (SVG string; values <= 0 or missing are skipped).

export interface PlotRow {
  iteration: number;
  energy: number | null;
  gradient_norm: number | null;
  violation: number | null;
}

const SERIES: [keyof PlotRow, string, string][] = [
  ["energy", "#1f77b4", "energy"],
  ["gradient_norm", "#ff7f0e", "|grad|"],
  ["violation", "#d62728", "violation"],
];

/** log10 range [lo, hi] of the positive values of every series (a decade at least). */
export function logRange(rows: PlotRow[]): [number, number] | null {
  let lo = Infinity;
  let hi = -Infinity;
  for (const r of rows)
    for (const [k] of SERIES) {
      const x = r[k] as number | null;
      if (x !== null && x > 0 && Number.isFinite(x)) {
        lo = Math.min(lo, Math.log10(x));
        hi = Math.max(hi, Math.log10(x));
      }
    }
  if (!Number.isFinite(lo)) return null;
  if (hi - lo < 1) {
    const m = (hi + lo) / 2;
    return [m - 0.5, m + 0.5];
  }
  return [Math.floor(lo), Math.ceil(hi)];
}

export function renderPlot(rows: PlotRow[], width: number, height: number): string {
  const left = 44;
  const right = width - 8;
  const top = 8;
  const bottom = height - 18;
  let out = `<rect class="bg" x="0" y="0" width="${width}" height="${height}"/>`;
  const range = logRange(rows);
  if (!range || rows.length === 0) return out + `<text class="panel-title" x="${left}" y="${top + 12}">no iterations yet</text>`;
  const [lo, hi] = range;
  const n0 = rows[0].iteration;
  const n1 = Math.max(n0 + 1, rows[rows.length - 1].iteration);
  const X = (it: number): number => left + ((it - n0) / (n1 - n0)) * (right - left);
  const Y = (x: number): number => bottom - ((Math.log10(x) - lo) / (hi - lo)) * (bottom - top);
  out += `<path class="axes" d="M${left} ${top}V${bottom}H${right}"/>`;
  out += `<text class="panel-title" x="2" y="${top + 8}">1e${hi}</text><text class="panel-title" x="2" y="${bottom}">1e${lo}</text>`;
  out += `<text class="panel-title" x="${left}" y="${height - 4}">iteration ${n0}</text>`;
  out += `<text class="panel-title" x="${right - 80}" y="${height - 4}">${n1}</text>`;
  SERIES.forEach(([k, colour, label], s) => {
    let d = "";
    for (const r of rows) {
      const x = r[k] as number | null;
      if (x === null || !(x > 0) || !Number.isFinite(x)) continue;
      d += `${d ? "L" : "M"}${X(r.iteration).toFixed(1)} ${Y(x).toFixed(1)}`;
    }
    if (d) out += `<path class="series" data-series="${k}" stroke="${colour}" fill="none" d="${d}"/>`;
    out += `<text x="${left + 8 + 90 * s}" y="${top + 10}" fill="${colour}" class="panel-title">${label}</text>`;
  });
  return out;
}
