// The 3-D view of curves (and, later, surfaces): three.js with orbit, pan and zoom.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import type { CurveScene, Overlays, SurfaceScene, Vec } from "./types";

export class View3D {
  readonly renderer: THREE.WebGLRenderer;
  readonly camera: THREE.PerspectiveCamera;
  readonly controls: OrbitControls;
  private scene = new THREE.Scene();
  private group = new THREE.Group();
  private fitted = false;

  constructor(private readonly host: HTMLElement) {
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    this.renderer.setClearColor(0xffffff);
    host.appendChild(this.renderer.domElement);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.001, 1e5);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener("change", () => this.render());
    this.scene.add(this.group);
    this.installDrag();
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.7));
    const light = new THREE.DirectionalLight(0xffffff, 0.8);
    light.position.set(3, -2, 5);
    this.scene.add(light);
    this.resize();
  }

  resize(): void {
    const w = this.host.clientWidth || 600;
    const h = this.host.clientHeight || 400;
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
      const hit = ray.intersectObjects(this.ctrl, false)[0];
      if (!hit) return;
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
      const up = (): void => {
        window.removeEventListener("pointermove", move);
        window.removeEventListener("pointerup", up);
        this.controls.enabled = true;
      };
      window.addEventListener("pointermove", move);
      window.addEventListener("pointerup", up);
    }, { capture: true });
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
    this.render();
  }

  showSurface(s: SurfaceScene, refit: boolean): void {
    this.clear();
    const rows = s.grid;
    const pos: number[] = [];
    const idx: number[] = [];
    const n = rows[0].length;
    for (const row of rows) for (const p of row) pos.push(p[0], p[1], p[2]);
    for (let i = 0; i + 1 < rows.length; i++)
      for (let j = 0; j + 1 < n; j++) {
        const a = i * n + j;
        idx.push(a, a + n, a + 1, a + 1, a + n, a + n + 1);
      }
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.Float32BufferAttribute(pos, 3));
    g.setIndex(idx);
    g.computeVertexNormals();
    this.group.add(
      new THREE.Mesh(g, new THREE.MeshStandardMaterial({ color: 0x8fb3d9, side: THREE.DoubleSide })),
    );
    for (const row of s.control_points) this.line(row, 0x7f7f7f);
    this.fit(s.control_points.flat(), refit);
    this.render();
  }

  /** CSS-pixel position of a world point in the page. */
  screenOf(p: Vec): { x: number; y: number } {
    const v = new THREE.Vector3(p[0], p[1], p[2] ?? 0).project(this.camera);
    const r = this.renderer.domElement.getBoundingClientRect();
    return { x: r.left + ((v.x + 1) / 2) * r.width, y: r.top + ((1 - v.y) / 2) * r.height };
  }

  render(): void {
    this.renderer.render(this.scene, this.camera);
  }
}
