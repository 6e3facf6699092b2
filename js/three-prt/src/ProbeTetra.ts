// An adaptive probe volume: prtkit's volume samples joined by a tetrahedral mesh (`prtkit volume bake --adaptive`,
// prtkit.volume.tetra.TetLayout), queried on the CPU as Unity's light probes are: the moving object's centre is
// looked up in the mesh once per frame and the result goes to the shader as uniforms (docs/volume.md).
//
// Once per light change (for all probes, as the grid):   L_p = T_p l,   dL_p/ds_a = G_pa l
// Per query x (`query`, as prtkit.volume.Volume.transfer_at / gradient_at on a TetLayout):
//   x clamped onto the layout's box; the tetrahedron holding it (the last one found first, then the tets of x's
//   cell of a uniform bucket grid built once), its barycentric weights b = M^-1 (x - x_3), 1 - sum b, clipped
//   at 0 and renormalised (TetLayout.corners);
//   w_c *= valid_c * chebyshev_c(x), renormalised, or the plain w_c where all vanish (as the grid);
//   L(x)  = sum_c w_c (L_c + 1/2 sum_a ((x - x_c) . s_a) dL_c/ds_a),   dL(x) = sum_c w_c dL_c/ds_a.
// The GLSL side is the uniforms path only: `glsl` gives the probes' own values (pvProbeSH, for the probe
// display) but its `incidentSH` returns zero, so a shading must use `query` (movingObjectShading does, as it
// does for the grid, unless asked for perVertexQuery).
import * as THREE from 'three';
import { ProbeGrid, type ProbeGridData, type ProbeSource } from './ProbeVolume.js';

/**
 * A tetrahedral probe layout as `prtkit view --volume` sends it (prtkit.viewer.payload_volume): the grid's probe
 * records (transfer, gradients, positions, validity, depth moments; `ProbeGridData`) without the grid, plus the
 * tetrahedra and the box.
 */
export interface ProbeTetraData extends Omit<ProbeGridData, 'origin' | 'spacing' | 'shape'> {
  /** (t, 4) probe indices of each tetrahedron (the Delaunay tetrahedralisation of `positions`). */
  tets: Int32Array | Uint32Array;
  /** (2, 3) the box queries are clamped to. */
  box: number[][];
}

/** Barycentric coordinates within which a point counts as inside a tetrahedron (scipy's find_simplex tol). */
const INSIDE_TOL = 1e-9;

/** A tetrahedral probe layout (`ProbeTetraData`) as a ProbeSource with a CPU query. */
export class ProbeTetra implements ProbeSource {
  readonly orderOut: number;
  readonly orderIn: number;
  readonly gradientCount: number;
  readonly gradientDirs: number[];
  readonly key: string;
  readonly glsl: string;
  readonly uniforms: Record<string, THREE.IUniform>;
  readonly n: number;
  readonly nTets: number;
  /**
   * The probes as a one-row grid: it relights them and holds their incident SH and depth moments (the same
   * records and texture layout), and its GLSL's pvProbeSH draws them (the probe display).
   */
  readonly probes: ProbeGrid;
  /** Per tetrahedron: the inverse of [x_0 - x_3, x_1 - x_3, x_2 - x_3] (row-major 3x3) and x_3, float64. */
  private readonly inv: Float64Array;
  private readonly origin: Float64Array;
  /** Uniform bucket grid over the box: tets whose bounding box meets each cell (CSR). */
  private readonly res: number[];
  private readonly cellStart: Int32Array;
  private readonly cellTets: Int32Array;
  private last = 0;

  constructor(readonly data: ProbeTetraData) {
    const { tets, positions, box } = data;
    this.n = positions.length / 3;
    this.nTets = tets.length / 4;
    this.probes = new ProbeGrid({ ...data, origin: [0, 0, 0], spacing: [1, 1, 1], shape: [this.n, 1, 1] });
    this.orderIn = data.orderIn;
    this.orderOut = data.orderOut;
    this.gradientCount = this.probes.gradientCount;
    this.gradientDirs = this.probes.gradientDirs;
    this.key = `tetra:${this.probes.key}`;
    this.glsl = `${this.probes.glsl.replace('void incidentSH(', 'void pvGridRowSH(')}
// the tetrahedral layout is queried on the CPU only (ProbeTetra.query, passed as uniforms)
void incidentSH(vec3 x, out vec3 L[PV_NO2], out vec3 dL[PV_NG]) {
  for (int i = 0; i < PV_NO2; i++) L[i] = vec3(0.0);
  for (int i = 0; i < PV_NG; i++) dL[i] = vec3(0.0);
}
`;
    this.uniforms = this.probes.uniforms;
    // barycentric maps, in double precision (scipy's Delaunay.transform)
    const T = this.nTets;
    this.inv = new Float64Array(9 * T);
    this.origin = new Float64Array(3 * T);
    const P = (i: number, a: number) => positions[3 * i + a];
    for (let t = 0; t < T; t++) {
      const v3 = tets[4 * t + 3];
      const m: number[] = [];                                       // columns x_j - x_3
      for (let a = 0; a < 3; a++) for (let j = 0; j < 3; j++) m.push(P(tets[4 * t + j], a) - P(v3, a));
      const [a, b, c, d, e, f, g, h, k] = m;
      const A = e * k - f * h, B = -(d * k - f * g), C = d * h - e * g;
      const det = a * A + b * B + c * C;
      // a flat tet (Qhull's triangulation of a regular grid's co-spherical probes makes some) holds no point:
      // NaN weights, which every comparison rejects (scipy's transform is NaN there too)
      const size = Math.max(...m.map(Math.abs));
      const r = Math.abs(det) > 1e-10 * size * size * size ? 1 / det : NaN;
      this.inv.set([A * r, -(b * k - c * h) * r, (b * f - c * e) * r,
                    B * r, (a * k - c * g) * r, -(a * f - c * d) * r,
                    C * r, -(a * h - b * g) * r, (a * e - b * d) * r], 9 * t);
      for (let q = 0; q < 3; q++) this.origin[3 * t + q] = P(v3, q);
    }
    // bucket grid: about two tets per cell, cells cubical-ish over the box
    const ext = [0, 1, 2].map((a) => Math.max(box[1][a] - box[0][a], 1e-12));
    const side = Math.cbrt((ext[0] * ext[1] * ext[2]) / Math.max(T / 2, 1));
    this.res = ext.map((e) => Math.max(1, Math.min(256, Math.round(e / side))));
    const cellsOf = (t: number) => {
      const lo = [0, 0, 0], hi = [0, 0, 0];
      for (let a = 0; a < 3; a++) {
        let mn = Infinity, mx = -Infinity;
        for (let j = 0; j < 4; j++) { const v = P(tets[4 * t + j], a); mn = Math.min(mn, v); mx = Math.max(mx, v); }
        lo[a] = this.cell(mn, a);
        hi[a] = this.cell(mx, a);
      }
      return [lo, hi];
    };
    const nc = this.res[0] * this.res[1] * this.res[2];
    const count = new Int32Array(nc + 1);
    const visit = (t: number, f: (c: number) => void) => {
      const [lo, hi] = cellsOf(t);
      for (let i = lo[0]; i <= hi[0]; i++) for (let j = lo[1]; j <= hi[1]; j++) for (let k = lo[2]; k <= hi[2]; k++) {
        f((i * this.res[1] + j) * this.res[2] + k);
      }
    };
    for (let t = 0; t < T; t++) visit(t, (c) => count[c + 1]++);
    for (let c = 0; c < nc; c++) count[c + 1] += count[c];
    this.cellStart = count;
    this.cellTets = new Int32Array(count[nc]);
    const fill = count.slice(0, nc);
    for (let t = 0; t < T; t++) visit(t, (c) => { this.cellTets[fill[c]++] = t; });
  }

  private cell(v: number, a: number): number {
    const b = this.data.box, r = this.res[a];
    return Math.min(Math.max(Math.floor(((v - b[0][a]) / Math.max(b[1][a] - b[0][a], 1e-12)) * r), 0), r - 1);
  }

  /** Incident SH of every probe after the last relight: (n, 1 + g, n_out^2, 3). */
  get incident(): Float32Array { return this.probes.incident; }

  get relights(): number { return this.probes.relights; }

  /** A typical probe spacing: the layout's box volume per probe, as a cube side. */
  get spacing(): number {
    const b = this.data.box;
    return Math.cbrt(((b[1][0] - b[0][0]) * (b[1][1] - b[0][1]) * (b[1][2] - b[0][2])) / this.n);
  }

  set visibility(on: boolean) { this.probes.visibility = on; }
  get visibility(): boolean { return this.probes.visibility; }

  relight(light: ArrayLike<number>): void { this.probes.relight(light); }

  /** Barycentric weights of x in tet t (4 numbers, summing to 1) into `b`; returns the smallest. */
  private barycentric(t: number, x: number[], b: number[]): number {
    const M = this.inv, o = this.origin, d0 = x[0] - o[3 * t], d1 = x[1] - o[3 * t + 1], d2 = x[2] - o[3 * t + 2];
    b[0] = M[9 * t] * d0 + M[9 * t + 1] * d1 + M[9 * t + 2] * d2;
    b[1] = M[9 * t + 3] * d0 + M[9 * t + 4] * d1 + M[9 * t + 5] * d2;
    b[2] = M[9 * t + 6] * d0 + M[9 * t + 7] * d1 + M[9 * t + 8] * d2;
    b[3] = 1 - b[0] - b[1] - b[2];
    return Math.min(b[0], b[1], b[2], b[3]);
  }

  /**
   * The tetrahedron holding x (already clamped onto the box) and its barycentric weights in `b`: the last one
   * found if it still holds x, else the first of x's bucket that does, else (x on the hull within rounding) the
   * bucket's tet with the largest smallest weight (every tet's, if the bucket has only flat ones).
   */
  locate(x: number[], b: number[]): number {
    if (this.barycentric(this.last, x, b) >= -INSIDE_TOL) return this.last;
    const c = (this.cell(x[0], 0) * this.res[1] + this.cell(x[1], 1)) * this.res[2] + this.cell(x[2], 2);
    let best = -1, bestMin = -Infinity;
    for (let s = this.cellStart[c]; s < this.cellStart[c + 1]; s++) {
      const t = this.cellTets[s], m = this.barycentric(t, x, b);
      if (m >= -INSIDE_TOL) { this.last = t; return t; }
      if (m > bestMin) { bestMin = m; best = t; }
    }
    for (let t = 0; best < 0 && t < this.nTets; t++) {                 // rounding at a cell's edge: all tets
      const m = this.barycentric(t, x, b);
      if (m > bestMin) { bestMin = m; best = t; }
    }
    this.barycentric(best, x, b);
    this.last = best;
    return best;
  }

  /**
   * Incident SH at x from the probes' last relight (module comment): L (n_out^2 * 3) and dL
   * (max(g, 1) * n_out^2 * 3), RGB minor, as the grid's `query`.
   */
  query(x: ArrayLike<number>, L: Float32Array, dL: Float32Array): void {
    const { box, valid, tets } = this.data;
    L.fill(0);
    dL.fill(0);
    const xq = [0, 1, 2].map((a) => Math.min(Math.max(x[a], box[0][a]), box[1][a]));   // clamp onto the box
    const b = [0, 0, 0, 0];
    const t = this.locate(xq, b);
    let bs = 0;
    for (let c = 0; c < 4; c++) { b[c] = Math.max(b[c], 0); bs += b[c]; }
    const idx = [0, 1, 2, 3].map((c) => tets[4 * t + c]), w = b.map((v) => v / bs), ww = [0, 0, 0, 0];
    let sum = 0;
    const vis = this.visibility;
    for (let c = 0; c < 4; c++) {
      ww[c] = w[c] * (valid[idx[c]] ? 1 : 0) * (vis ? this.probes.visibilityAt(idx[c], xq) : 1);
      sum += ww[c];
    }
    if (sum <= 1e-12) { sum = 1; for (let c = 0; c < 4; c++) ww[c] = w[c]; }
    this.probes.blendAt(xq, idx, ww, sum, L, dL);
  }

  dispose(): void { this.probes.dispose(); }
}
