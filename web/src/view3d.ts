// The 3-D view of curves and surfaces: three.js with orbit, pan and zoom; surfaces shaded
// and coloured by a curvature (the server computes it), a surface point dragged in the plane
// facing the camera.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { followPointer } from "./pointer";
import type { CurveScene, Overlays, SurfaceScene, Vec } from "./types";

export interface SurfaceOptions {
  net: boolean;
  knots: boolean;
  selected: Set<string>;
  fixed: Set<string>;
}

export const defaultSurfaceOptions: SurfaceOptions = { net: true, knots: false, selected: new Set(), fixed: new Set() };

export class View3D {
  readonly renderer: THREE.WebGLRenderer;
  readonly camera: THREE.PerspectiveCamera;
  readonly controls: OrbitControls;
  private scene = new THREE.Scene();
  private group = new THREE.Group(); // a curve's objects (rebuilt per scene)
  private surfGroup = new THREE.Group(); // a surface's objects (updated in place)
  private fitted = false;
  /** Whether WebGL runs on a software rasterizer (then without multisampling). */
  readonly software: boolean;

  constructor(private readonly host: HTMLElement) {
    // multisampling costs a software rasterizer (SwiftShader, llvmpipe: no GPU) about 2.5x
    // per frame (48 vs 19 ms of CPU for the torus at 896 x 560 in SwiftShader); a GPU does it
    // for nearly nothing
    this.software = softwareRenderer();
    this.renderer = new THREE.WebGLRenderer({ antialias: !this.software, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    this.renderer.setClearColor(0xffffff);
    host.appendChild(this.renderer.domElement);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.001, 1e5);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener("change", () => this.requestRender());
    this.scene.add(this.group);
    this.scene.add(this.surfGroup);
    this.installDrag();
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.7));
    const light = new THREE.DirectionalLight(0xffffff, 0.8);
    light.position.set(3, -2, 5);
    this.scene.add(light);
    this.resize();
  }

  private size = "";

  /** Fit the canvas to its host (nothing when the size is the same: setting a canvas's size
   * reallocates its drawing buffer). */
  resize(): void {
    const w = this.host.clientWidth || 600;
    const h = this.host.clientHeight || 400;
    if (`${w}x${h}` === this.size) return;
    this.size = `${w}x${h}`;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  private line(pts: Vec[], color: number, dashed = false): void {
    const g = new THREE.BufferGeometry().setFromPoints(pts.map((p) => new THREE.Vector3(p[0], p[1], p[2] ?? 0)));
    const m = dashed
      ? new THREE.LineDashedMaterial({ color, dashSize: 0.05, gapSize: 0.03 })
      : new THREE.LineBasicMaterial({ color });
    const l = new THREE.Line(g, m);
    if (dashed) l.computeLineDistances();
    this.group.add(l);
  }

  private ctrl: THREE.Mesh[] = [];
  private surfaceMesh: THREE.Mesh | null = null;
  private surfaceScene: SurfaceScene | null = null;
  /** Called with (u, v, target, drag id) while a surface point is dragged; (u, v) is where
   * the pointer went down, the target the pointer's point in the plane facing the camera. */
  onSurfaceDrag: (u: number, v: number, target: Vec, drag: string, last: boolean) => void = () => {};
  /** Called with (u, v) when the surface is picked. */
  onSurfacePick: (u: number, v: number) => void = () => {};
  /** Called with (index, new world point, drag id) while a control point is dragged. */
  onDrag: (i: number, p: Vec, drag: string) => void = () => {};
  onSelect: (i: number) => void = () => {};
  private dragSeq = 0;

  /** Dragging a control point: it moves in the plane through it facing the camera. */
  private installDrag(): void {
    const el = this.renderer.domElement;
    const ray = new THREE.Raycaster();
    const ndc = (ev: PointerEvent): THREE.Vector2 => {
      const r = el.getBoundingClientRect();
      return new THREE.Vector2(((ev.clientX - r.left) / r.width) * 2 - 1, 1 - ((ev.clientY - r.top) / r.height) * 2);
    };
    // on the host, capturing: runs before OrbitControls' listener on the canvas and stops it
    this.host.addEventListener("pointerdown", (ev) => {
      ray.setFromCamera(ndc(ev), this.camera);
      if (this.surfaceMesh && this.selectMode) {
        ev.stopPropagation();
        ev.preventDefault();
        const net = this.surf && this.surf.ctrl.visible ? ray.intersectObject(this.surf.ctrl, false)[0] : undefined;
        if (net && net.instanceId !== undefined) this.onSurfaceCtrl(net.instanceId, ev.shiftKey);
        else this.boxSelect(ev);
        return;
      }
      const hit = ray.intersectObjects(this.ctrl, false)[0];
      if (this.surfaceMesh) {  // outside select mode the net's points do not catch the pointer
        if (!ev.shiftKey) this.surfacePointerDown(ev, ray, ndc);
        return;
      }
      if (!hit) {
        if (this.surfaceMesh && !ev.shiftKey) this.surfacePointerDown(ev, ray, ndc);
        return;
      }
      const i = this.ctrl.indexOf(hit.object as THREE.Mesh);
      this.onSelect(i);
      ev.stopPropagation();
      ev.preventDefault();
      this.controls.enabled = false;
      const start = (hit.object as THREE.Mesh).position.clone();
      const normal = this.camera.getWorldDirection(new THREE.Vector3());
      const plane = new THREE.Plane().setFromNormalAndCoplanarPoint(normal, start);
      const drag = `3d${++this.dragSeq}`;
      const move = (e: PointerEvent): void => {
        ray.setFromCamera(ndc(e), this.camera);
        const q = ray.ray.intersectPlane(plane, new THREE.Vector3());
        if (q) this.onDrag(i, [q.x, q.y, q.z], drag);
      };
      followPointer(window, move, () => {
        this.controls.enabled = true;
      });
    }, { capture: true });
  }

  /** Selecting control points: click one (shift: add), or drag a box on the background. */
  selectMode = false;
  /** Called with the flat index of a clicked control point of a surface (row-major). */
  onSurfaceCtrl: (flat: number, add: boolean) => void = () => {};
  /** Called with a CSS-pixel box (client coordinates) dragged in select mode. */
  onBox: (x0: number, y0: number, x1: number, y1: number, add: boolean) => void = () => {};

  private boxSelect(ev: PointerEvent): void {
    const box = document.createElement("div");
    box.className = "select-box";
    document.body.appendChild(box);
    const x0 = ev.clientX;
    const y0 = ev.clientY;
    const place = (e: PointerEvent): void => {
      box.style.left = `${Math.min(x0, e.clientX) + window.scrollX}px`;
      box.style.top = `${Math.min(y0, e.clientY) + window.scrollY}px`;
      box.style.width = `${Math.abs(e.clientX - x0)}px`;
      box.style.height = `${Math.abs(e.clientY - y0)}px`;
    };
    place(ev);
    followPointer(window, place, (e) => {
      box.remove();
      this.onBox(Math.min(x0, e.clientX), Math.min(y0, e.clientY), Math.max(x0, e.clientX), Math.max(y0, e.clientY), ev.shiftKey);
    });
  }

  /** A drag on the surface: the hit's (u, v) (interpolated from the mesh's parameters). */
  private surfacePointerDown(
    ev: PointerEvent,
    ray: THREE.Raycaster,
    ndc: (e: PointerEvent) => THREE.Vector2,
  ): void {
    const hit = ray.intersectObject(this.surfaceMesh!, false)[0];
    if (!hit || !hit.uv) return;
    const u = hit.uv.x;
    const v = hit.uv.y;
    this.onSurfacePick(u, v);
    ev.stopPropagation();
    ev.preventDefault();
    this.controls.enabled = false;
    const normal = this.camera.getWorldDirection(new THREE.Vector3());
    const plane = new THREE.Plane().setFromNormalAndCoplanarPoint(normal, hit.point.clone());
    const drag = `surface${++this.dragSeq}`;
    let last: Vec | null = null;
    const move = (e: PointerEvent): void => {
      ray.setFromCamera(ndc(e), this.camera);
      const q = ray.ray.intersectPlane(plane, new THREE.Vector3());
      if (q) {
        last = [q.x, q.y, q.z];
        this.onSurfaceDrag(u, v, last, drag, false);
      }
    };
    followPointer(window, move, (e) => {
      this.controls.enabled = true;
      if (!last) return; // a click picks; only a drag moves the surface
      ray.setFromCamera(ndc(e), this.camera);
      const q = ray.ray.intersectPlane(plane, new THREE.Vector3());
      if (q) last = [q.x, q.y, q.z];
      this.onSurfaceDrag(u, v, last, drag, true);
    });
  }

  private points(pts: Vec[], color: number, size: number, selected: number | null = null, pick = false): void {
    pts.forEach((p, i) => {
      const mesh = new THREE.Mesh(
        new THREE.SphereGeometry(i === selected ? size * 1.6 : size, 12, 8),
        new THREE.MeshBasicMaterial({ color: i === selected ? 0xd62728 : color }),
      );
      mesh.position.set(p[0], p[1], p[2] ?? 0);
      this.group.add(mesh);
      if (pick) this.ctrl.push(mesh);
    });
  }

  /** Remove the curve's objects (a surface's are kept: see showSurface). */
  private clear(): void {
    for (const child of [...this.group.children]) {
      this.group.remove(child);
      const any = child as THREE.Mesh;
      any.geometry?.dispose();
      (any.material as THREE.Material | undefined)?.dispose?.();
    }
  }

  private fit(pts: Vec[], refit: boolean): void {
    if (this.fitted && !refit) return;
    const box = new THREE.Box3().setFromPoints(pts.map((p) => new THREE.Vector3(p[0], p[1], p[2] ?? 0)));
    const c = box.getCenter(new THREE.Vector3());
    const r = Math.max(box.getSize(new THREE.Vector3()).length(), 1e-6);
    this.controls.target.copy(c);
    this.camera.position.set(c.x + r * 1.2, c.y - r * 1.4, c.z + r * 0.9);
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.fitted = true;
  }

  showCurve(s: CurveScene, ov: Overlays, selected: number | null, refit: boolean): void {
    this.dropSurface();
    this.surfaceScene = null;
    this.clear();
    this.fit([...s.control_points, ...s.points], refit);
    const [lo, hi] = s.bbox;
    const size = Math.max(1e-3, 0.012 * Math.hypot(hi[0] - lo[0], hi[1] - lo[1], (hi[2] ?? 0) - (lo[2] ?? 0)));
    this.line(s.points, 0x1f77b4);
    if (ov.polygon) this.line(s.control_points, 0x7f7f7f, true);
    this.ctrl = [];
    this.points(s.control_points, 0x333333, size * 1.4, selected, true);
    if (ov.equivalent && s.kind === "GNURBS") {
      this.line(s.equivalent.control_points, 0xff7f0e, true);
      this.points(s.equivalent.control_points, 0xff7f0e, size * 0.6);
    }
    if (ov.joints) this.points(s.joints.points, 0x000000, size * 0.5);
    if (ov.deboor && s.deboor) for (const lev of s.deboor.levels) this.line(lev, 0x2ca02c);
    this.requestRender();
  }

  /** Draw a surface scene. The three.js objects are built once per topology (grid, net and
   * knot-line sizes) and updated in place afterwards: a streamed frame writes the vertex
   * positions, normals and colours, the net's segments and the instanced control points into
   * the existing buffers (no allocation, no shader compile); the render waits for the next
   * animation frame (one per frame however many scenes came). */
  showSurface(s: SurfaceScene, refit: boolean, opts: SurfaceOptions = defaultSurfaceOptions): void {
    if (this.group.children.length > 0) this.clear(); // a curve was shown
    this.ctrl = [];
    const topo = surfaceTopology(s);
    if (!this.surf || this.surf.topo !== topo) this.buildSurface(s, topo);
    const d = this.surf!;
    fillSurface(d, s);
    d.mesh.geometry.computeBoundingSphere();
    d.mesh.geometry.boundingBox = null;
    this.fillNet(d, s, opts);
    this.fillKnots(d, s, opts);
    this.surfaceMesh = d.mesh;
    this.surfaceScene = s;
    this.fit(s.control_points.flat(), refit);
    this.requestRender();
  }

  private surf: SurfaceDraw | null = null;

  private buildSurface(s: SurfaceScene, topo: string): void {
    this.dropSurface();
    const nu = s.grid.length;
    const nv = s.grid[0].length;
    const g = new THREE.BufferGeometry();
    const attr = (k: number): THREE.BufferAttribute =>
      new THREE.BufferAttribute(new Float32Array(nu * nv * k), k).setUsage(THREE.DynamicDrawUsage);
    g.setAttribute("position", attr(3));
    g.setAttribute("normal", attr(3));
    g.setAttribute("color", attr(3));
    g.setAttribute("uv", new THREE.BufferAttribute(new Float32Array(nu * nv * 2), 2));
    const idx: number[] = [];
    for (let i = 0; i + 1 < nu; i++)
      for (let j = 0; j + 1 < nv; j++) {
        const a = i * nv + j;
        idx.push(a, a + nv, a + 1, a + 1, a + nv, a + nv + 1);
      }
    g.setIndex(idx);
    const mesh = new THREE.Mesh(g, new THREE.MeshStandardMaterial({ vertexColors: true, side: THREE.DoubleSide, roughness: 0.8 }));
    const cu = s.control_points.length;
    const cv = s.control_points[0].length;
    const segments = (cu * (cv - 1) + cv * (cu - 1)) * 2;
    const net = new THREE.LineSegments(lineGeometry(segments), new THREE.LineBasicMaterial({ color: 0x7f7f7f }));
    const knotPts = (s.knot_lines ?? []).reduce((n, l) => n + 2 * Math.max(0, l.length - 1), 0);
    const knots = new THREE.LineSegments(lineGeometry(knotPts), new THREE.LineBasicMaterial({ color: 0x222222 }));
    const ctrl = new THREE.InstancedMesh(
      new THREE.SphereGeometry(1, 10, 6),
      new THREE.MeshBasicMaterial({ color: 0xffffff }),
      cu * cv,
    );
    ctrl.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
    ctrl.setColorAt(0, new THREE.Color(0x333333)); // creates instanceColor
    for (const o of [mesh, net, knots, ctrl]) this.surfGroup.add(o);
    this.surf = { topo, nu, nv, cu, cv, mesh, net, knots, ctrl, knotSegments: knotPts / 2 };
  }

  /** The net's segments and the control points (an InstancedMesh: one draw call). */
  private fillNet(d: SurfaceDraw, s: SurfaceScene, opts: SurfaceOptions): void {
    d.net.visible = d.ctrl.visible = opts.net;
    if (!opts.net) return;
    const cp = s.control_points;
    writeLines(d.net.geometry, (function* () {
      for (let i = 0; i < d.cu; i++)
        for (let j = 0; j + 1 < d.cv; j++) yield* [cp[i][j], cp[i][j + 1]];
      for (let j = 0; j < d.cv; j++)
        for (let i = 0; i + 1 < d.cu; i++) yield* [cp[i][j], cp[i + 1][j]];
    })());
    let lo = [Infinity, Infinity, Infinity];
    let hi = [-Infinity, -Infinity, -Infinity];
    for (const row of cp)
      for (const p of row) {
        lo = lo.map((x, c) => Math.min(x, p[c]));
        hi = hi.map((x, c) => Math.max(x, p[c]));
      }
    const size = Math.max(1e-3, 0.008 * Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]));
    const m = new THREE.Matrix4();
    const colour = new THREE.Color();
    for (let i = 0; i < d.cu; i++)
      for (let j = 0; j < d.cv; j++) {
        const key = `${i},${j}`;
        const r = opts.selected.has(key) ? size * 1.5 : size;
        const p = cp[i][j];
        m.makeScale(r, r, r).setPosition(p[0], p[1], p[2]);
        d.ctrl.setMatrixAt(i * d.cv + j, m);
        colour.setHex(opts.fixed.has(key) ? 0xd62728 : opts.selected.has(key) ? 0xffb000 : 0x333333);
        d.ctrl.setColorAt(i * d.cv + j, colour);
      }
    d.ctrl.instanceMatrix.needsUpdate = true;
    d.ctrl.instanceColor!.needsUpdate = true;
    d.ctrl.computeBoundingSphere();
  }

  private fillKnots(d: SurfaceDraw, s: SurfaceScene, opts: SurfaceOptions): void {
    d.knots.visible = opts.knots;
    if (!opts.knots) return;
    writeLines(d.knots.geometry, (function* () {
      for (const line of s.knot_lines ?? [])
        for (let t = 0; t + 1 < line.length; t++) yield* [line[t], line[t + 1]];
    })());
  }

  private dropSurface(): void {
    const d = this.surf;
    this.surf = null;
    this.surfaceMesh = null;
    if (!d) return;
    for (const o of [d.mesh, d.net, d.knots, d.ctrl]) {
      this.surfGroup.remove(o);
      o.geometry.dispose();
      (o.material as THREE.Material).dispose();
    }
    d.ctrl.dispose();
  }

  /** Largest difference of position and of normal between the drawn mesh's first and last
   * rows (``axis`` 0) or columns (1): 0 on a periodic direction's seam (browser tests). */
  seamGap(axis: 0 | 1): { position: number; normal: number } {
    const s = this.surfaceScene;
    if (!s || !this.surfaceMesh) throw new Error("no surface is shown");
    const g = this.surfaceMesh.geometry;
    const P = g.getAttribute("position");
    const N = g.getAttribute("normal");
    const nu = s.grid.length;
    const nv = s.grid[0].length;
    let dp = 0;
    let dn = 0;
    const m = axis === 0 ? nv : nu;
    for (let t = 0; t < m; t++) {
      const a = axis === 0 ? t : t * nv;
      const b = axis === 0 ? (nu - 1) * nv + t : t * nv + nv - 1;
      for (let k = 0; k < 3; k++) {
        dp = Math.max(dp, Math.abs(P.getComponent(a, k) - P.getComponent(b, k)));
        dn = Math.max(dn, Math.abs(N.getComponent(a, k) - N.getComponent(b, k)));
      }
    }
    return { position: dp, normal: dn };
  }

  /** The (u, v) of the surface under the CSS-pixel point (x, y), or null. */
  surfacePick(x: number, y: number): [number, number] | null {
    if (!this.surfaceMesh) return null;
    const r = this.renderer.domElement.getBoundingClientRect();
    const ray = new THREE.Raycaster();
    ray.setFromCamera(new THREE.Vector2(((x - r.left) / r.width) * 2 - 1, 1 - ((y - r.top) / r.height) * 2), this.camera);
    const hit = ray.intersectObject(this.surfaceMesh, false)[0];
    return hit && hit.uv ? [hit.uv.x, hit.uv.y] : null;
  }

  /** The drawn surface's point at (u, v): the mesh's own (linear) interpolation of its
   * triangle, so it is where the page shows that parameter. */
  surfacePoint(u: number, v: number): Vec {
    const s = this.surfaceScene;
    if (!s) throw new Error("no surface is shown");
    const cell = (t: number, ts: number[]): [number, number] => {
      const m = ts.length - 1;
      if (!(t >= ts[0] && t <= ts[m])) throw new Error(`parameter ${t} is outside [${ts[0]}, ${ts[m]}]`);
      const i = Math.min(m - 1, Math.max(0, Math.floor(((t - ts[0]) / (ts[m] - ts[0])) * m)));
      return [i, (t - ts[i]) / (ts[i + 1] - ts[i])];
    };
    const [i, fu] = cell(u, s.u);
    const [j, fv] = cell(v, s.v);
    const P = (a: number, b: number): Vec => s.grid[i + a][j + b];
    const mix = (o: Vec, a: Vec, b: Vec, ta: number, tb: number): Vec =>
      [0, 1, 2].map((k) => o[k] + ta * (a[k] - o[k]) + tb * (b[k] - o[k])) as Vec;
    return fu + fv <= 1 ? mix(P(0, 0), P(1, 0), P(0, 1), fu, fv) : mix(P(1, 1), P(0, 1), P(1, 0), 1 - fu, 1 - fv);
  }

  /** CSS-pixel position of a world point in the page. */
  screenOf(p: Vec): { x: number; y: number } {
    const v = new THREE.Vector3(p[0], p[1], p[2] ?? 0).project(this.camera);
    const r = this.renderer.domElement.getBoundingClientRect();
    return { x: r.left + ((v.x + 1) / 2) * r.width, y: r.top + ((1 - v.y) / 2) * r.height };
  }

  private pendingRender = 0;
  /** Renders done (tests and benchmarks read it: one per animation frame at most). */
  renders = 0;

  /** Render now (exports, boot). */
  render(): void {
    if (this.pendingRender) cancelAnimationFrame(this.pendingRender);
    this.pendingRender = 0;
    this.renderer.render(this.scene, this.camera);
    this.renders++;
  }

  /** Render at the next animation frame (once, however many requests come before it). */
  requestRender(): void {
    if (!this.pendingRender) this.pendingRender = requestAnimationFrame(() => this.render());
  }
}

/** Whether the browser's WebGL is a software rasterizer (SwiftShader, llvmpipe, ...). */
function softwareRenderer(): boolean {
  try {
    const gl = document.createElement("canvas").getContext("webgl2") ?? document.createElement("canvas").getContext("webgl");
    if (!gl) return false;
    const info = gl.getExtension("WEBGL_debug_renderer_info");
    const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    gl.getExtension("WEBGL_lose_context")?.loseContext();
    return /swiftshader|llvmpipe|softpipe|software/i.test(name);
  } catch {
    return false;
  }
}

/** The three.js objects of a shown surface (built per topology, updated in place). */
interface SurfaceDraw {
  topo: string;
  nu: number;
  nv: number;
  cu: number;
  cv: number;
  mesh: THREE.Mesh;
  net: THREE.LineSegments;
  knots: THREE.LineSegments;
  ctrl: THREE.InstancedMesh;
  knotSegments: number;
}

/** What fixes the buffers' sizes: the sample grid, the control net and the knot lines. */
function surfaceTopology(s: SurfaceScene): string {
  const lines = (s.knot_lines ?? []).map((l) => l.length).join(",");
  return `${s.grid.length}x${s.grid[0].length}:${s.control_points.length}x${s.control_points[0].length}:${lines}`;
}

function lineGeometry(vertices: number): THREE.BufferGeometry {
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.BufferAttribute(new Float32Array(Math.max(1, vertices) * 3), 3).setUsage(THREE.DynamicDrawUsage));
  g.setDrawRange(0, vertices);
  return g;
}

/** Write the first three coordinates of `p` at vertex `k` of a packed xyz buffer. */
function put3(a: Float32Array, k: number, p: ArrayLike<number>): void {
  a[3 * k] = p[0];
  a[3 * k + 1] = p[1];
  a[3 * k + 2] = p[2];
}

/** Write the segments' ends (two points a segment) into a {@link lineGeometry}'s positions. */
function writeLines(g: THREE.BufferGeometry, points: Iterable<Vec>): void {
  const P = g.getAttribute("position") as THREE.BufferAttribute;
  const a = P.array as Float32Array;
  let k = 0;
  for (const p of points) put3(a, k++, p);
  P.needsUpdate = true;
  g.computeBoundingSphere();
}

/** Write the scene's points, normals, parameters and colours into the mesh's buffers. */
function fillSurface(d: SurfaceDraw, s: SurfaceScene): void {
  const g = d.mesh.geometry;
  const P = g.getAttribute("position") as THREE.BufferAttribute;
  const N = g.getAttribute("normal") as THREE.BufferAttribute;
  const C = g.getAttribute("color") as THREE.BufferAttribute;
  const T = g.getAttribute("uv") as THREE.BufferAttribute;
  const pa = P.array as Float32Array;
  const na = N.array as Float32Array;
  const ca = C.array as Float32Array;
  const ta = T.array as Float32Array;
  const values = s.colour ? s.colour.values : (s.gaussian ?? []);
  const [lo, hi] = s.colour ? s.colour.range : s.gaussian_range;
  let k = 0;
  for (let i = 0; i < d.nu; i++) {
    const row = s.grid[i];
    const nrow = s.normals ? s.normals[i] : null;
    for (let j = 0; j < d.nv; j++, k++) {
      put3(pa, k, row[j]);
      if (nrow) put3(na, k, nrow[j]);
      put3(ca, k, colourOf(values[i]?.[j] ?? null, lo, hi));
      ta[2 * k] = s.u[i];
      ta[2 * k + 1] = s.v[j];
    }
  }
  P.needsUpdate = C.needsUpdate = T.needsUpdate = true;
  // the server's exact unit normals: a closed (periodic) direction's seam rows are equal,
  // so the shading has no seam (computeVertexNormals would see two open edges there)
  if (s.normals) N.needsUpdate = true;
  else g.computeVertexNormals();
}

const STOPS: [number, number, number][] = [
  [0x3b, 0x4c, 0xc0],
  [0x8d, 0xb0, 0xfe],
  [0xdd, 0xdd, 0xdd],
  [0xf4, 0x9a, 0x7b],
  [0xb4, 0x04, 0x26],
];

/** Linear RGB (0..1) of ``value`` on the legend's five stops from ``lo`` to ``hi`` (grey when
 * the value is missing). */
export function colourOf(value: number | null, lo: number, hi: number): [number, number, number] {
  if (value === null || !Number.isFinite(value)) return [0.5, 0.5, 0.5];
  const t = hi > lo ? Math.min(1, Math.max(0, (value - lo) / (hi - lo))) : 0.5;
  const x = t * (STOPS.length - 1);
  const k = Math.min(STOPS.length - 2, Math.floor(x));
  const f = x - k;
  const c = [0, 1, 2].map((m) => (STOPS[k][m] + f * (STOPS[k + 1][m] - STOPS[k][m])) / 255);
  const lin = (x: number): number => (x <= 0.04045 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4);
  return [lin(c[0]), lin(c[1]), lin(c[2])];
}
