// The viewer's volume mode (`prtkit view SCENE.prt --volume SCENE.vol --object OBJECT.prt`; docs/volume.md):
// the baked scene as usual, plus a rigid PRT object lit by the scene's probe volume, which the user drags
// through the scene (left-drag on the object moves it on the horizontal plane through its centre; arrow keys
// move it along x and z, PageUp/PageDown along y; shift+arrows in small steps), and an option that shows the
// probes. The shading (the GLSL volume query, the rotation into the object's frame, the object's transfer) is
// three-prt's ProbeVolume / ProbeVolumeShading; this module only loads the payload, builds the meshes and binds
// the controls. Both materials are lit by the viewer's PRTLighting, so the volume is relit with the scene.
import * as THREE from 'three';
import {
  PRTMaterial, ProbeGrid, ProbeQueryPass, ProbeTetra, movingObjectShading, probeDisplayShading, type BSplineVolume,
  type FullTransfer, type MovingObjectShading, type ProbeSource,
} from 'three-prt';
import type { ArrayRef, Loader } from './data';
import { controlPointSpheres, loadPrv, type PrvEntry } from './prvMode';
import type { Viewer } from './viewer';

/** The manifest's `volume` entry (prtkit.viewer.payload_volume): a grid, or tetrahedra (`tets`, `box`). */
export interface VolumeEntry {
  layout: 'grid' | 'tetrahedra'; origin: number[]; spacing: number[]; shape: number[]; orderIn: number; orderOut: number;
  tets?: ArrayRef; box?: number[][];
  channels: number; nProbes: number; nInvalid: number; transfer: ArrayRef; positions: ArrayRef; valid: ArrayRef;
  gradients: ArrayRef | null; gradientDirs: number[]; depth: ArrayRef | null; depthResolution: number;
  bounds: number[][]; name: string;
}

/** The manifest's `object` entry: the moving object's own vertex bake. */
export interface ObjectEntry {
  name: string; order: number; channels: number; albedoApplied: boolean; nVertices: number; nFaces: number;
  centre: number[]; scale: number; start: number[]; texelsPerVertex: number;
  bounds: { min: number[]; max: number[]; center: number[]; radius: number };
  positions: ArrayRef; normals: ArrayRef; albedo: ArrayRef; indices: ArrayRef; transfer: ArrayRef;
}

export class VolumeMode {
  readonly object: THREE.Mesh;
  /** The probes as spheres (a grid or tetrahedra; null for a PRV, which has control points, not probes). */
  readonly probes: THREE.InstancedMesh | null = null;
  /** A PRV's control points as spheres, one mesh per level (prvMode.ts; empty for a grid). */
  readonly controlPoints: THREE.InstancedMesh[] = [];
  readonly shading: MovingObjectShading;
  /** Object -> world rotation (row-major). */
  rotation: number[] = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  private dragging: { plane: THREE.Plane; offset: THREE.Vector3 } | null = null;
  private readonly objectTransfer: FullTransfer;

  constructor(private readonly viewer: Viewer, readonly grid: ProbeGrid | ProbeTetra | BSplineVolume,
              readonly entry: ObjectEntry, geometry: THREE.BufferGeometry, transfer: Float32Array) {
    this.objectTransfer = { order: entry.order, channels: entry.channels, texelsPerVertex: entry.texelsPerVertex,
                            samples: entry.nVertices, transfer };
    this.shading = movingObjectShading(this.objectTransfer, grid);
    this.object = new THREE.Mesh(geometry, new PRTMaterial(this.shading, entry.albedoApplied));
    this.object.scale.setScalar(entry.scale);
    this.object.frustumCulled = false;
    this.object.castShadow = true;
    // one volume query per frame at the centre (three-prt queries a grid on the CPU and passes it as uniforms;
    // a PRV's vertex shader queries it itself): refreshed before the object draws, so every change shows
    this.object.onBeforeRender = () => this.shading.refresh();
    viewer.stage.scene.add(this.object);
    viewer.lighting.add(this.object);
    if (grid instanceof ProbeGrid) this.probes = this.probeSpheres(grid, grid.spacing);
    else if (grid instanceof ProbeTetra) this.probes = this.probeSpheres(grid.probes, grid.spacing);
    else this.controlPoints = controlPointSpheres(viewer, grid);
    this.setPosition(entry.start);
  }

  private probeSpheres(grid: ProbeGrid, spacing: number): THREE.InstancedMesh {
    // the probes: small spheres, one instance each, radius a tenth of the spacing
    const sphere = new THREE.SphereGeometry(0.1 * spacing, 16, 12);
    sphere.setAttribute('color', new THREE.BufferAttribute(new Float32Array(sphere.attributes.position.count * 3).fill(1), 3));
    const n = grid.n;
    const index = new Float32Array(n);
    for (let i = 0; i < n; i++) index[i] = i;
    sphere.setAttribute('pvIndex', new THREE.InstancedBufferAttribute(index, 1));
    const probes = new THREE.InstancedMesh(sphere, new PRTMaterial(probeDisplayShading(grid), true), n);
    const m = new THREE.Matrix4(), pos = grid.data.positions;
    for (let i = 0; i < n; i++) probes.setMatrixAt(i, m.makeTranslation(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]));
    probes.instanceMatrix.needsUpdate = true;
    probes.frustumCulled = false;
    probes.visible = false;
    this.viewer.stage.scene.add(probes);
    this.viewer.lighting.add(probes);
    return probes;
  }

  /** The object's centre (world). */
  get position(): number[] { return this.object.position.toArray(); }

  /** Move the object's centre to `p` (world); the shading samples the volume there on the next frame. */
  setPosition(p: ArrayLike<number>) {
    this.object.position.set(p[0], p[1], p[2]);
    this.shading.setPose(p, this.rotation);
    this.viewer.requestRender();
  }

  /** Turn the object: row-major 3x3 object -> world rotation. */
  setRotation(R: number[]) {
    this.rotation = R.slice();
    const m = new THREE.Matrix4().set(R[0], R[1], R[2], 0, R[3], R[4], R[5], 0, R[6], R[7], R[8], 0, 0, 0, 0, 1);
    this.object.quaternion.setFromRotationMatrix(m);
    this.setPosition(this.position);
  }

  setProbesVisible(on: boolean) { if (this.probes) this.probes.visible = on; this.viewer.requestRender(); }

  /** Light across the object with the volume's gradients, or from its centre only. */
  setGradients(on: boolean) { this.shading.gradients = on; this.viewer.requestRender(); }

  /** Chebyshev visibility weights in the volume query (when the volume has depth moments). */
  setVisibility(on: boolean) {
    if (this.grid instanceof ProbeGrid || this.grid instanceof ProbeTetra) this.grid.visibility = on;
    this.viewer.requestRender();
  }

  /** GLSL queries of the grid at `points` (n * 3 numbers): `read(k)` gives coefficient k of each (tests). */
  queryPass(points: ArrayLike<number>, grid: ProbeSource = this.grid): ProbeQueryPass {
    return new ProbeQueryPass(this.viewer.stage.renderer, grid, Float32Array.from(points));
  }

  /**
   * Cost of one GLSL query (benchmarks/volume_glsl_bench.py): `n` points spread over the grid's box; passes of
   * plain trilinear, with the visibility test, with visibility and gradients, and without queries, interleaved
   * over `rounds` rounds of `reps` timed passes each (the machine is noisy), the best round of each kept.
   * Microseconds per query (the pass without queries subtracted) and the pass times in ms.
   */
  benchQuery(n: number, reps: number, rounds = 3) {
    if (!(this.grid instanceof ProbeGrid)) throw new Error('benchQuery: a probe grid only (a PRV: benchPrvQuery)');
    const grid0 = this.grid;
    const b = grid0.data, lo = b.origin, pts = new Float32Array(3 * n);
    let seed = 12345;
    const rnd = () => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 4294967296);
    for (let i = 0; i < n; i++) for (let a = 0; a < 3; a++) pts[3 * i + a] = lo[a] + rnd() * (b.shape[a] - 1) * b.spacing[a];
    const plain = new ProbeGrid({ ...b, gradients: null });
    const plainVis = new ProbeGrid({ ...b, gradients: null });
    plain.relight(this.viewer.light);
    plainVis.relight(this.viewer.light);
    plain.visibility = false;
    const vis = grid0.visibility;
    grid0.visibility = true;
    const variants: [string, ProbeSource][] = [['trilinear', plain]];
    if (b.depth) variants.push(['visibility', plainVis]);
    if (grid0.gradientCount) variants.push(['gradients', grid0]);
    const out = this.timeQueries(pts, variants, reps, rounds);
    grid0.visibility = vis;
    plain.dispose();
    plainVis.dispose();
    return out;
  }

  /**
   * Time GLSL query passes of each `[name, source]` at `pts`, interleaved over `rounds` rounds of `reps` passes,
   * the best round of each kept, and the pass without queries: microseconds per query (`${name}Us`) and ms.
   */
  timeQueries(pts: Float32Array, variants: [string, ProbeSource][], reps: number, rounds: number) {
    const n = pts.length / 3;
    const passes = variants.map(([name, grid]) => [name, this.queryPass(pts, grid)] as const);
    const best: Record<string, number> = {};
    for (let r = 0; r < rounds; r++) {
      for (const [name, pass] of passes) best[name] = Math.min(best[name] ?? Infinity, pass.time(reps));
      best.empty = Math.min(best.empty ?? Infinity, passes[0][1].time(reps, true));
    }
    const out: Record<string, number> = { queries: n, emptyPassMs: best.empty };
    for (const [name] of passes) {
      out[`${name}PassMs`] = best[name];
      out[`${name}Us`] = ((best[name] - best.empty) * 1000) / n;
    }
    for (const [, pass] of passes) pass.dispose();
    return out;
  }

  /**
   * Frame cost of lighting the object (benchmarks/volume_glsl_bench.py --object): frames with the object lit from
   * the CPU query's uniforms (one query per frame) against the same object whose vertex shader repeats the GLSL
   * query in every vertex, interleaved over `rounds` rounds of `reps` frames (each synced by a 1-pixel readback),
   * the best round of each kept. ms per frame, us per vertex of the difference, and the CPU query's own us.
   */
  benchObjectFrame(reps: number, rounds = 3) {
    const mine = this.object.material as PRTMaterial;
    const perVertex = movingObjectShading(this.objectTransfer, this.grid, { perVertexQuery: true });
    const other = new PRTMaterial(perVertex, this.entry.albedoApplied);
    perVertex.update(this.viewer.lighting.rotated(perVertex.order));
    perVertex.setPose(this.position, this.rotation);
    const gl = this.viewer.stage.renderer.getContext(), px = new Uint8Array(4);
    const frames = (m: PRTMaterial, k: number) => {
      this.object.material = m;
      const t0 = performance.now();
      for (let r = 0; r < k; r++) {
        this.viewer.renderOnce();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);           // waits for the GPU
      }
      return (performance.now() - t0) / k;
    };
    frames(mine, 1);                                                          // compile both outside the timing
    frames(other, 1);
    let cpu = Infinity, gpu = Infinity;
    for (let r = 0; r < rounds; r++) {
      cpu = Math.min(cpu, frames(mine, reps));
      gpu = Math.min(gpu, frames(other, reps));
    }
    this.object.material = mine;
    const t0 = performance.now();
    for (let i = 0; i < 1000; i++) this.shading.refresh();
    const queryUs = performance.now() - t0;                                   // ms for 1000 = us for one
    other.dispose();
    perVertex.dispose();
    const n = this.entry.nVertices;
    return { vertices: n, cpuQueryFrameMs: cpu, perVertexFrameMs: gpu, perVertexUs: ((gpu - cpu) * 1000) / n,
             cpuQueryUs: queryUs };
  }

  /** Pointer drag on the object (horizontal plane through its centre) and the arrow keys. */
  bindControls() {
    const v = this.viewer, canvas = v.stage.renderer.domElement, ray = new THREE.Raycaster();
    const pointer = (e: PointerEvent) => {
      const r = canvas.getBoundingClientRect();
      ray.setFromCamera(new THREE.Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1),
                        v.stage.camera);
      return ray;
    };
    // capture phase on the parent: runs before OrbitControls' own pointerdown on the canvas
    canvas.parentElement!.addEventListener('pointerdown', (e) => {
      if (e.target !== canvas || e.button !== 0 || e.shiftKey) return;
      const hit = pointer(e).intersectObject(this.object, false)[0];
      if (!hit) return;
      const plane = new THREE.Plane(new THREE.Vector3(0, 1, 0), -this.object.position.y);
      const at = ray.ray.intersectPlane(plane, new THREE.Vector3());
      if (!at) return;
      this.dragging = { plane, offset: this.object.position.clone().sub(at) };
      v.stage.controls.enabled = false;
      canvas.setPointerCapture(e.pointerId);
    }, { capture: true });
    canvas.addEventListener('pointermove', (e) => {
      if (!this.dragging) return;
      const at = pointer(e).ray.intersectPlane(this.dragging.plane, new THREE.Vector3());
      if (at) this.setPosition(at.add(this.dragging.offset).toArray());
    });
    const end = () => {
      if (!this.dragging) return;
      this.dragging = null;
      v.stage.controls.enabled = true;
    };
    canvas.addEventListener('pointerup', end);
    canvas.addEventListener('pointercancel', end);
    window.addEventListener('keydown', (e) => {
      const step = (e.shiftKey ? 0.05 : 0.25) * this.grid.spacing;
      const d: Record<string, number[]> = {
        ArrowLeft: [-step, 0, 0], ArrowRight: [step, 0, 0], ArrowUp: [0, 0, -step], ArrowDown: [0, 0, step],
        PageUp: [0, step, 0], PageDown: [0, -step, 0],
      };
      const m = d[e.key];
      if (!m) return;
      e.preventDefault();
      const p = this.position;
      this.setPosition([p[0] + m[0], p[1] + m[1], p[2] + m[2]]);
    });
  }

  /** The mode's rows in the page's panel: show probes, gradients, visibility. */
  addPanel() {
    const panel = document.getElementById('panel');
    if (!panel) return;
    const row = (label: string, checked: boolean, change: (on: boolean) => void, id: string) => {
      const l = document.createElement('label');
      l.textContent = label;
      const box = document.createElement('input');
      box.type = 'checkbox'; box.checked = checked; box.id = id;
      box.onchange = () => change(box.checked);
      l.appendChild(box);
      panel.insertBefore(l, panel.querySelector('.hint'));
    };
    if (this.probes) row('show probes', false, (on) => this.setProbesVisible(on), 'volumeProbes');
    this.controlPoints.forEach((mesh, i) => row(`show control points, level ${i}`, false, (on) => {
      mesh.visible = on; this.viewer.requestRender();
    }, `prvControlPoints${i}`));
    if (this.grid.gradientCount) row('object: SH gradients', true, (on) => this.setGradients(on), 'volumeGradients');
    const grid = this.grid;
    if ((grid instanceof ProbeGrid || grid instanceof ProbeTetra) && grid.data.depth) {
      row('probe visibility test', true, (on) => this.setVisibility(on), 'volumeVisibility');
    }
    const hint = document.createElement('div');
    hint.className = 'hint';
    const what = grid instanceof ProbeGrid ? `the volume (${grid.data.shape.join(' x ')} probes)`
      : grid instanceof ProbeTetra ? `the adaptive volume (${grid.n} probes, ${grid.nTets} tetrahedra)`
      : `the PRV (${grid.data.levels.length} B-spline levels, ${grid.n} control points)`;
    hint.textContent = `${this.entry.name} lit by ${what}: drag it, `
      + 'or arrow keys / PageUp / PageDown (shift: small steps)';
    panel.appendChild(hint);
  }
}

/** The manifest's grid `volume` entry as a ProbeGrid. */
async function loadGrid(L: Loader, ve: VolumeEntry): Promise<ProbeGrid> {
  const [transfer, positions, valid, gradients, depth] = await Promise.all([
    L.array(ve.transfer), L.array(ve.positions), L.array(ve.valid),
    ve.gradients ? L.array(ve.gradients) : Promise.resolve(null), ve.depth ? L.array(ve.depth) : Promise.resolve(null),
  ]);
  return new ProbeGrid({
    orderIn: ve.orderIn, orderOut: ve.orderOut, channels: ve.channels, origin: ve.origin, spacing: ve.spacing,
    shape: ve.shape, transfer: transfer as Float32Array, gradients: gradients as Float32Array | null,
    gradientDirs: ve.gradientDirs, positions: positions as Float32Array, valid: valid as Uint8Array,
    depth: depth as Float32Array | null, depthResolution: ve.depthResolution,
  });
}

/** The manifest's tetrahedral `volume` entry as a ProbeTetra (queried on the CPU, once per frame). */
async function loadTetra(L: Loader, ve: VolumeEntry): Promise<ProbeTetra> {
  const [tets, transfer, positions, valid, gradients, depth] = await Promise.all([
    L.array(ve.tets!), L.array(ve.transfer), L.array(ve.positions), L.array(ve.valid),
    ve.gradients ? L.array(ve.gradients) : Promise.resolve(null), ve.depth ? L.array(ve.depth) : Promise.resolve(null),
  ]);
  return new ProbeTetra({
    orderIn: ve.orderIn, orderOut: ve.orderOut, channels: ve.channels, tets: tets as Uint32Array, box: ve.box!,
    transfer: transfer as Float32Array, gradients: gradients as Float32Array | null, gradientDirs: ve.gradientDirs,
    positions: positions as Float32Array, valid: valid as Uint8Array, depth: depth as Float32Array | null,
    depthResolution: ve.depthResolution,
  });
}

/** Build the volume mode from the manifest's `volume` (a grid, tetrahedra or a PRV) and `object` entries (after `viewer.load`). */
export async function attachVolume(viewer: Viewer): Promise<VolumeMode | null> {
  const m = viewer.manifest as unknown as { volume?: VolumeEntry | PrvEntry; object?: ObjectEntry };
  const ve = m.volume, oe = m.object;
  if (!ve || !oe) return null;
  const L = viewer.loader;
  const source = ve.layout === 'prv' ? await loadPrv(L, ve)
    : ve.layout === 'tetrahedra' ? await loadTetra(L, ve) : await loadGrid(L, ve);
  const [pos, nrm, alb, idx, T] = await Promise.all([oe.positions, oe.normals, oe.albedo, oe.indices, oe.transfer].map((r) => L.array(r)));
  // the object's frame with its bounding-box centre at the origin (prtkit.render.dynamic.place_object)
  const p = Float32Array.from(pos as Float32Array);
  for (let i = 0; i < p.length; i++) p[i] -= oe.centre[i % 3];
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(p, 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(nrm as Float32Array, 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(alb as Float32Array, 3));
  geometry.setIndex(new THREE.BufferAttribute(idx as Uint32Array, 1));
  geometry.computeBoundingSphere();
  const mode = new VolumeMode(viewer, source, oe, geometry, T as Float32Array);
  mode.bindControls();
  mode.addPanel();
  return mode;
}
