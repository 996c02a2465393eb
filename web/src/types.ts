// The scene the server sends (src/gnurbs/lab/scene.py); the page draws it and computes no geometry.

export type Vec = number[];

export interface CurvePart {
  kind: "B-spline" | "NURBS" | "GNURBS";
  degree: number;
  knots: number[];
  control_points: Vec[];
  weights: number[] | number[][] | null;
  points: Vec[];
  hull: number[] | null;
  bbox: [Vec, Vec];
}

export interface CurveScene extends CurvePart {
  type: "curve";
  dim: number;
  n_ctrl: number;
  domain: [number, number];
  u: number[];
  equivalent: CurvePart;
  joints: { u: number[]; points: Vec[] };
  comb: Vec[];
  hodograph: Vec[];
  basis: { u: number[]; columns: number[][][] };
  support: [number, number][];
  span_boxes: [Vec, Vec][]; // per non-empty knot span: the box of its p + 1 control points
  blossoms: number[][];
  deboor: { t: number; levels: Vec[][]; point: Vec } | null;
  /** Where a periodic curve closes (u = domain start) and its continuity C^r there. */
  seam: { u: number; point: Vec; continuity: number } | null;
  /** Sample points of a reverse-engineering fit and their distances to the curve. */
  samples?: { points: Vec[]; distances: number[]; max: number; rms: number } | null;
}

export interface SurfaceScene {
  type: "surface";
  kind: string;
  dim: number;
  degrees: number[];
  knots: number[][];
  control_points: Vec[][];
  weights: unknown;
  periodic: boolean[];
  u: number[];
  v: number[];
  grid: Vec[][];
  /** absent in streamed frames (the colour values are drawn) */
  gaussian?: (number | null)[][];
  mean?: (number | null)[][];
  gaussian_range: [number, number];
  mean_range: [number, number];
  normals?: Vec[][];
  colour?: { name: string; label: string; values: (number | null)[][]; range: [number, number] };
  knot_lines?: Vec[][];
}

export type Scene = CurveScene | SurfaceScene;

export interface Reply {
  type: "reply";
  id: number | null;
  ok: boolean;
  error?: string;
  status?: number;
  note?: string;
  scene?: Scene;
  undo?: number;
  redo?: number;
  version?: number;
}

export interface Overlays {
  polygon: boolean;
  equivalent: boolean;
  joints: boolean;
  comb: boolean;
  bbox: boolean;
  hulls: boolean;
  support: boolean;
  labels: "none" | "indices" | "weights" | "blossoms" | "spans";
  deboor: boolean;
  grid: boolean;
}

export const defaultOverlays: Overlays = {
  polygon: true,
  equivalent: true,
  joints: true,
  comb: false,
  bbox: false,
  hulls: false,
  support: true,
  labels: "indices",
  deboor: false,
  grid: true,
};
