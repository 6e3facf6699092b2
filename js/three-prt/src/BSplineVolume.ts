// A parameterised radiance volume (PRV) on the GPU: prtkit's multi-level quadratic B-spline of transfer matrices
// (`prtkit volume fit`, prtkit.volume.prv; docs/prv.md), as a ProbeSource that a moving PRT object is lit from.
//
// Once per light change (on the CPU, for every control point of every level, as prtkit.volume.prv.PRV.relight):
//   L_i = T_i l       (a luminance-only level: its one matrix times each colour channel of the light)
//   S_i = S_i^T l     (a slice's derivative out of the slice, when there is one)
// stored per control point as (1 + slice) * n_out^2 RGB texels of a data texture; sparse levels keep their sorted
// control-point indices in a second texture. Per query x (GLSL `incidentSH`, as PRV.transfer_and_gradient_at):
//   x clamped onto the box (and y onto a slice's slab); per level, per axis (prtkit.volume.prv.bspline._axis):
//   u = clamp((x - lo) / h, 0, n), j = min(floor u, n - 1), t = u - j (a flat axis: weight 1, derivative 0),
//     b0 = (1 - t)^2 / 2,  b1 = (-2 t^2 + 2 t + 1) / 2,  b2 = t^2 / 2,    b' = -(1 - t) / h, (1 - 2 t) / h, t / h
//   L(x)  = sum_levels sum_27 B_i(x) (L_i + (y - H) S_i)                 (a sparse level: only its stored points)
//   dL/dx_a = sum_levels sum_27 dB_i/dx_a (L_i + (y - H) S_i)  + [a = y] B_i(x) S_i
// The gradient directions are x, y, z (PRV.gradient_dirs), so the moving object's Taylor term is the same as the
// grid's. The payload sends PCA-coded levels decoded (the page gains nothing from the code: it relights every
// control point anyway) and half floats as float32.
//
// prvControlPointShading draws a level's control points as instanced spheres (the viewer's "show control points"),
// each shaded as a white diffuse sphere lit by the spline at its centre, E(n) / pi = sum_lm A_l L_lm(c) Y_lm(n) / pi
// (Ramamoorthi and Hanrahan 2001, eq. 7), with L(c) from the same `incidentSH` as the moving object.
import * as THREE from 'three';
import { FETCH_GLSL, makeDataTexture } from './dataTexture.js';
import type { PRTShading } from './PRTMaterial.js';
import type { ProbeSource } from './ProbeVolume.js';
import { evalSHGLSL, lambertianBands } from './ProbeVolumeShading.js';

/** One B-spline level as `prtkit view --volume X.prv` sends it (prtkit.viewer.payload_prv). */
export interface BSplineLevelData {
  lo: number[]; cell: number[];
  /** Cells per axis; 0 makes the axis flat (one control point, a slice's y). */
  cells: number[];
  /** Control points per axis: cells + 2, or 1 on a flat axis. */
  shape: number[];
  /** The rows hold a luminance-only correction added to every channel. */
  luma: boolean;
  /** (m, k, n_out^2, n_in^2) float32, k = 1 if luma else channels. */
  coeffs: Float32Array;
  /** Sorted control-point indices of the m rows of a sparse level, or null (dense: m = prod(shape)). */
  active: ArrayLike<number> | null;
  /** The slice's derivative out of the slice, same layout as coeffs, or null. */
  slope: Float32Array | null;
}

export interface BSplineVolumeData {
  orderIn: number; orderOut: number; channels: number;
  /** (2, 3): the box queries are clamped to. */
  bounds: number[][];
  /** The slice height H, or null; queries clamp y to [H - slab, H + slab]. */
  sliceY: number | null;
  slab: number;
  /** Coarse first. */
  levels: BSplineLevelData[];
}

/** The GLSL of the PRV query (module comment); `nl` levels, their grids in uniform arrays. */
function prvGLSL(no2: number, nl: number, slice: boolean): string {
  return /* glsl */ `
uniform highp sampler2D uPrvSH;
uniform highp sampler2D uPrvActive;
uniform vec3 uPrvBoxLo;
uniform vec3 uPrvBoxHi;
uniform vec3 uPrvLo[${nl}];
uniform vec3 uPrvCell[${nl}];
uniform ivec3 uPrvCells[${nl}];
uniform ivec3 uPrvShape[${nl}];
uniform ivec4 uPrvRows[${nl}];      // first texel, first active index, active count (-1: dense), texels per row
uniform float uPrvSliceY;
uniform vec3 uPvDirs[3];
#define PV_NO2 ${no2}
#define PV_G 3
#define PV_NG ${3 * no2}
${FETCH_GLSL.replace(/prtFetch/g, 'prvFetch')}
// one axis of one level (prtkit.volume.prv.bspline._axis): base index, weights and x-derivatives, clamped
void prvAxis(float x, float lo, float h, int n, out int j, out vec3 w, out vec3 d) {
  if (n == 0) { j = 0; w = vec3(1.0, 0.0, 0.0); d = vec3(0.0); return; }
  float u = clamp((x - lo) / h, 0.0, float(n));
  j = min(int(u), n - 1);
  float t = u - float(j);
  w = vec3(0.5 * (1.0 - t) * (1.0 - t), 0.5 * (-2.0 * t * t + 2.0 * t + 1.0), 0.5 * t * t);
  d = vec3(-(1.0 - t), 1.0 - 2.0 * t, t) / h;
}
// row of control point \`key\` in a sparse level's sorted indices, or -1 (prtkit.volume.prv.bspline._find)
int prvFind(int off, int m, int key) {
  int a = 0, b = m;
  while (a < b) {
    int mid = (a + b) / 2;
    if (int(prvFetch(uPrvActive, off + mid).x + 0.5) < key) a = mid + 1; else b = mid;
  }
  return (a < m && int(prvFetch(uPrvActive, off + a).x + 0.5) == key) ? a : -1;
}
void incidentSH(vec3 x, out vec3 L[PV_NO2], out vec3 dL[PV_NG]) {
  for (int i = 0; i < PV_NO2; i++) L[i] = vec3(0.0);
  for (int i = 0; i < PV_NG; i++) dL[i] = vec3(0.0);
  vec3 p = clamp(x, uPrvBoxLo, uPrvBoxHi);                               // PRV.clamp (box, then the slab)
  float dy = p.y - uPrvSliceY;
  for (int l = 0; l < ${nl}; l++) {
    ivec3 n = uPrvCells[l], sh = uPrvShape[l];
    ivec4 rows = uPrvRows[l];
    int jx, jy, jz; vec3 wx, wy, wz, gx, gy, gz;
    prvAxis(p.x, uPrvLo[l].x, uPrvCell[l].x, n.x, jx, wx, gx);
    prvAxis(p.y, uPrvLo[l].y, uPrvCell[l].y, n.y, jy, wy, gy);
    prvAxis(p.z, uPrvLo[l].z, uPrvCell[l].z, n.z, jz, wz, gz);
    int na = n.x > 0 ? 3 : 1, nb = n.y > 0 ? 3 : 1, nc = n.z > 0 ? 3 : 1;
    for (int a = 0; a < na; a++) for (int b = 0; b < nb; b++) for (int c = 0; c < nc; c++) {
      int key = ((jx + a) * sh.y + (jy + b)) * sh.z + (jz + c);
      int row = rows.z < 0 ? key : prvFind(rows.y, rows.z, key);
      if (row < 0) continue;
      float w = wx[a] * wy[b] * wz[c];
      vec3 g = vec3(gx[a] * wy[b] * wz[c], wx[a] * gy[b] * wz[c], wx[a] * wy[b] * gz[c]);
      int t = rows.x + row * rows.w;
      for (int i = 0; i < PV_NO2; i++) {
        vec3 v = prvFetch(uPrvSH, t + i).rgb;
${slice ? `        if (rows.w > PV_NO2) {                                         // the slice's (y - H) S term
          vec3 s = prvFetch(uPrvSH, t + PV_NO2 + i).rgb;
          v += dy * s;
          dL[PV_NO2 + i] += w * s;
        }
` : ''}        L[i] += w * v;
        dL[i] += g.x * v;
        dL[PV_NO2 + i] += g.y * v;
        dL[2 * PV_NO2 + i] += g.z * v;
      }
    }
  }
}
`;
}

/** A PRV (`BSplineVolumeData`) as a ProbeSource: every level's relit control points in a data texture. */
export class BSplineVolume implements ProbeSource {
  readonly orderOut: number;
  readonly orderIn: number;
  readonly gradientCount = 3;
  readonly gradientDirs = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  readonly key: string;
  readonly glsl: string;
  readonly uniforms: Record<string, THREE.IUniform>;
  /** Control points stored, all levels. */
  readonly n: number;
  /** How many times the control points were relit. */
  relights = 0;
  private readonly shTex: THREE.DataTexture;
  private readonly activeTex: THREE.DataTexture;
  private readonly first: number[] = [];
  private lastLight: Float64Array | null = null;

  constructor(readonly data: BSplineVolumeData) {
    const { orderIn, orderOut, levels } = data;
    const no2 = orderOut * orderOut, ni2 = orderIn * orderIn;
    this.orderIn = orderIn;
    this.orderOut = orderOut;
    const slice = data.sliceY !== null;
    let texels = 0, nActive = 0, n = 0;
    const rows: number[][] = [];
    for (const lv of levels) {
      const k = lv.luma ? 1 : data.channels;
      const m = lv.coeffs.length / (k * no2 * ni2);
      const per = (lv.slope ? 2 : 1) * no2;
      rows.push([texels, nActive, lv.active ? lv.active.length : -1, per]);
      this.first.push(texels);
      texels += m * per;
      nActive += lv.active ? lv.active.length : 0;
      n += m;
    }
    this.n = n;
    this.shTex = makeDataTexture(texels);
    const act = new Float32Array(Math.max(nActive, 1) * 4);
    let o = 0;
    for (const lv of levels) if (lv.active) for (let i = 0; i < lv.active.length; i++) act[4 * o++] = lv.active[i];
    this.activeTex = makeDataTexture(Math.max(nActive, 1), act);
    const nl = levels.length;
    this.key = `prv:${orderOut}:${nl}:${slice ? 1 : 0}`;
    this.glsl = prvGLSL(no2, nl, slice);
    const lo = [...data.bounds[0]], hi = [...data.bounds[1]];
    if (slice) { lo[1] = Math.max(lo[1], data.sliceY! - data.slab); hi[1] = Math.min(hi[1], data.sliceY! + data.slab); }
    const v3 = (a: number[]) => new THREE.Vector3(a[0], a[1], a[2]);
    this.uniforms = {
      uPrvSH: { value: this.shTex }, uPrvActive: { value: this.activeTex },
      uPrvBoxLo: { value: v3(lo) }, uPrvBoxHi: { value: v3(hi) },
      uPrvLo: { value: levels.map((lv) => v3(lv.lo)) }, uPrvCell: { value: levels.map((lv) => v3(lv.cell)) },
      uPrvCells: { value: Int32Array.from(levels.flatMap((lv) => lv.cells)) },
      uPrvShape: { value: Int32Array.from(levels.flatMap((lv) => lv.shape)) },
      uPrvRows: { value: Int32Array.from(rows.flat()) },
      uPrvSliceY: { value: slice ? data.sliceY : 0 },
      uPvDirs: { value: [v3([1, 0, 0]), v3([0, 1, 0]), v3([0, 0, 1])] },
    };
  }

  /** The finest level's cell size (the smallest of its axes that are not flat). */
  get spacing(): number {
    const lv = this.data.levels[this.data.levels.length - 1];
    return Math.min(...lv.cell.filter((_, a) => lv.cells[a] > 0));
  }

  /**
   * (m * 3) world positions of level `li`'s stored control points (a sparse level: its active ones), in row
   * order: the Greville abscissae g_i = lo + (i - 1/2) h of each axis (prtkit.volume.prv.bspline.BSplineGrid
   * .greville); a flat axis (a slice's y) at the slice height.
   */
  controlPoints(li: number): Float32Array {
    const lv = this.data.levels[li];
    const [, sy, sz] = lv.shape;
    const m = lv.active ? lv.active.length : lv.shape[0] * sy * sz;
    const out = new Float32Array(3 * m);
    const at = (a: number, i: number) => (lv.cells[a] === 0
      ? (a === 1 && this.data.sliceY !== null ? this.data.sliceY : lv.lo[a]) : lv.lo[a] + (i - 0.5) * lv.cell[a]);
    for (let r = 0; r < m; r++) {
      const key = lv.active ? lv.active[r] : r;
      const ix = Math.floor(key / (sy * sz)), iy = Math.floor(key / sz) % sy, iz = key % sz;
      out[3 * r] = at(0, ix); out[3 * r + 1] = at(1, iy); out[3 * r + 2] = at(2, iz);
    }
    return out;
  }

  relight(light: ArrayLike<number>): void {
    const { orderIn, orderOut, channels } = this.data;
    const ni2 = orderIn * orderIn, no2 = orderOut * orderOut;
    const l = new Float64Array(ni2 * 3);
    for (let i = 0; i < Math.min(l.length, light.length); i++) l[i] = light[i];
    if (this.lastLight && this.lastLight.every((x, i) => x === l[i])) return;
    this.lastLight = l;
    const tex = this.shTex.image.data as Float32Array;
    this.data.levels.forEach((lv, li) => {
      const k = lv.luma ? 1 : channels, mat = k * no2 * ni2, m = lv.coeffs.length / mat;
      const parts = lv.slope ? [lv.coeffs, lv.slope] : [lv.coeffs];
      const per = parts.length * no2;
      for (let r = 0; r < m; r++) {
        parts.forEach((src, j) => {
          for (let o = 0; o < no2; o++) {
            for (let ch = 0; ch < 3; ch++) {
              // PRV.relight: channel ch's matrix (a luminance level's one matrix) times channel ch of the light
              const row = r * mat + ((k === 3 ? ch : 0) * no2 + o) * ni2;
              let acc = 0;
              for (let i = 0; i < ni2; i++) acc += src[row + i] * l[3 * i + ch];
              tex[(this.first[li] + r * per + j * no2 + o) * 4 + ch] = acc;
            }
          }
        });
      }
    });
    this.shTex.needsUpdate = true;
    this.relights++;
  }

  dispose(): void { this.shTex.dispose(); this.activeTex.dispose(); }
}

/**
 * Control points of a PRV as instanced spheres (instance attribute `prvCentre`, world): the exit radiance
 * E(n) / pi of a white diffuse sphere lit by the spline's incident SH at its centre (module comment). The
 * volume is relit in `update`, once per light change (shared with the moving object's shading).
 */
export function prvControlPointShading(volume: BSplineVolume): PRTShading {
  const no = volume.orderOut, no2 = no * no;
  const A = lambertianBands(no).map((x) => x.toPrecision(9)).join(', ');
  return {
    kind: 'prv-control-points', order: volume.orderIn, key: `prv-control-points:${volume.key}`, gpuBytes: 0,
    uniforms: { ...volume.uniforms },
    vertexHead: `${volume.glsl}\n${evalSHGLSL(no)}\nattribute vec3 prvCentre;\nvarying vec3 vPrtRadiance;
const float PRV_A[${no}] = float[](${A});`,
    vertexBody: /* glsl */ `{
  vec3 L[PV_NO2]; vec3 dL[PV_NG];
  incidentSH(prvCentre, L, dL);
  float Y[${no2}];
  pvEvalSH(normalize(normal), Y);
  vec3 e = vec3(0.0);
  for (int l = 0; l < ${no}; l++) for (int m = -l; m <= l; m++) e += PRV_A[l] * Y[l * l + l + m] * L[l * l + l + m];
  vPrtRadiance = max(e, vec3(0.0)) / 3.14159265358979;
}`,
    fragmentHead: /* glsl */ `
varying vec3 vPrtRadiance;
vec3 prtRadiance(vec3 albedo) { return vPrtRadiance * mix(vec3(1.0), albedo, uPrtAlbedoMul); }
`,
    update(light) { volume.relight(light); },
    dispose() {},
  };
}
