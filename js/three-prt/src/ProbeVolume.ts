// A probe volume on the GPU: prtkit's volume samples (transfer matrices from the distant light to the incident
// radiance at points in space, `prtkit volume bake`) on a regular grid, queried in GLSL (docs/volume.md).
//
// Once per light change (on the CPU, for all probes):   L_p = T_p l,   dL_p/ds_a = G_pa l
// stored per probe as (1 + g) * n_out^2 RGB texels of a data texture. Per query x (GLSL `incidentSH`), as
// prtkit.volume.Volume.transfer_at / gradient_at:
//   x clamped onto the grid's box; trilinear weights w_c of its 8 probes (prtkit.volume.grid);
//   w_c *= valid_c * chebyshev_c(x)  (DDGI's depth-moment test, cubed; prtkit.volume.leaks), renormalised, or
//   the plain w_c where all vanish (prtkit.volume.interpolate.normalise_weights);
//   L(x)  = sum_c w_c (L_c + 1/2 sum_a ((x - x_c) . s_a) dL_c/ds_a)   (Hermite-like blend, interpolate.py)
//   dL(x) = sum_c w_c dL_c/ds_a                                          (the blended gradients)
// `ProbeSource` is the interface a shading variant needs: GLSL that defines incidentSH, its uniforms and a
// relight hook, so other sources of light in space (a B-spline radiance volume) can stand in for the grid.
// A source may also answer the same query on the CPU (`query`; the grid does, from its relit probes): a moving
// object is lit from one point per frame, so its shading asks once there and passes the result as uniforms
// instead of repeating the query in every vertex.
import * as THREE from 'three';
import { FETCH_GLSL, makeDataTexture } from './dataTexture.js';

/** A source of incident radiance at points in space: `incidentSH(position) -> SH coefficients + gradient`. */
export interface ProbeSource {
  /** Bands of the incident radiance (n_out) and of the distant light it is lit by (n_in). */
  readonly orderOut: number;
  readonly orderIn: number;
  /** Gradient directions (0 to 3): the `dL` the query returns, along `gradientDirs`. */
  readonly gradientCount: number;
  /** Row-major (gradientCount, 3) unit directions s_a. */
  readonly gradientDirs: number[];
  /** Program cache key: equal keys mean equal GLSL. */
  readonly key: string;
  /**
   * GLSL defining `void incidentSH(vec3 x, out vec3 L[PV_NO2], out vec3 dL[PV_NG])` (PV_NO2 = n_out^2,
   * PV_NG = max(g, 1) * n_out^2, dL[a * PV_NO2 + i] along direction a) and `uniform vec3 uPvDirs[...]`.
   */
  readonly glsl: string;
  readonly uniforms: Record<string, THREE.IUniform>;
  /** Relight every probe for the distant light (order^2 * 3, SH index major, RGB minor; extra bands ignored). */
  relight(light: ArrayLike<number>): void;
  /**
   * Optional: `incidentSH` at x on the CPU, from the last relight (the same clamping, weights and blend):
   * L (n_out^2 * 3, RGB minor) and dL (max(g, 1) * n_out^2 * 3, direction a at a * n_out^2 * 3).
   */
  query?(x: ArrayLike<number>, L: Float32Array, dL: Float32Array): void;
  dispose(): void;
}

/** A regular probe grid as `prtkit view --volume` sends it (prtkit.viewer.payload_volume). */
export interface ProbeGridData {
  orderIn: number; orderOut: number; channels: number;
  origin: number[]; spacing: number[]; shape: number[];
  /** (n, c, n_out^2, n_in^2) float32. */
  transfer: Float32Array;
  /** (n, g, c, n_out^2, n_in^2) float32, or null. */
  gradients: Float32Array | null;
  /** (g, 3) unit directions, row-major. */
  gradientDirs: number[];
  /** (n, 3) probe positions (moved ones where the bake relocated them). */
  positions: Float32Array;
  /** (n,) 1 valid, 0 inside geometry. */
  valid: ArrayLike<number>;
  /** (n, r, r, 2) depth moments (mean, mean square) in an octahedral map, or null (no visibility test). */
  depth: Float32Array | null;
  depthResolution: number;
}

/** DDGI's Chebyshev variance floor as a fraction of d^2 (prtkit.volume.leaks.VARIANCE_FLOOR). */
const VARIANCE_FLOOR = 1e-4;

const f = (x: number) => (Number.isInteger(x) ? `${x}.0` : String(x));

/** The GLSL of the grid query (module comment); the constants are baked in. */
function gridGLSL(no2: number, g: number, r: number, hasDepth: boolean): string {
  const B = (1 + g) * no2, PT = 1 + r * r;
  return /* glsl */ `
uniform highp sampler2D uPvSH;
uniform highp sampler2D uPvProbe;
uniform vec3 uPvOrigin;
uniform vec3 uPvSpacing;
uniform ivec3 uPvShape;
uniform float uPvVisibility;
uniform vec3 uPvDirs[${Math.max(g, 1)}];
#define PV_NO2 ${no2}
#define PV_G ${g}
#define PV_NG ${Math.max(g, 1) * no2}
${FETCH_GLSL.replace(/prtFetch/g, 'pvFetch')}
// octahedral map, +Y at the centre (prtkit.volume.octahedral)
vec2 pvOctEncode(vec3 d) {
  float s = abs(d.x) + abs(d.y) + abs(d.z);
  vec2 uv = vec2(d.x, d.z) / s;
  if (d.y < 0.0) uv = (1.0 - abs(uv.yx)) * vec2(uv.x >= 0.0 ? 1.0 : -1.0, uv.y >= 0.0 ? 1.0 : -1.0);
  return uv;
}
// Chebyshev visibility of x from probe p at xp (prtkit.volume.leaks._visibility; bilinear, clamped map)
float pvVisibility(int p, vec3 xp, vec3 x) {
${hasDepth ? `  vec3 dv = x - xp;
  float d = length(dv);
  if (d < 1e-12) return 1.0;
  vec2 uv = pvOctEncode(dv / d);
  const int R = ${r};
  float tx = clamp((uv.x + 1.0) * 0.5 * float(R) - 0.5, 0.0, float(R - 1));
  float ty = clamp((uv.y + 1.0) * 0.5 * float(R) - 0.5, 0.0, float(R - 1));
  int i0 = ${r > 1 ? 'min(int(tx), R - 2)' : '0'}, j0 = ${r > 1 ? 'min(int(ty), R - 2)' : '0'};
  int i1 = min(i0 + 1, R - 1), j1 = min(j0 + 1, R - 1);
  float fx = tx - float(i0), fy = ty - float(j0);
  int b = p * ${PT} + 1;
  vec2 m = mix(mix(pvFetch(uPvProbe, b + j0 * R + i0).xy, pvFetch(uPvProbe, b + j0 * R + i1).xy, fx),
               mix(pvFetch(uPvProbe, b + j1 * R + i0).xy, pvFetch(uPvProbe, b + j1 * R + i1).xy, fx), fy);
  if (d <= m.x) return 1.0;
  float var = max(m.y - m.x * m.x, ${f(VARIANCE_FLOOR)} * d * d);
  float w = var / (var + (d - m.x) * (d - m.x));
  return w * w * w;` : '  return 1.0;'}
}
// one probe's own values (no interpolation): incident SH coefficient i, and whether it is valid
vec3 pvProbeSH(int p, int i) { return pvFetch(uPvSH, p * ${B} + i).rgb; }
bool pvProbeValid(int p) { return pvFetch(uPvProbe, p * ${PT}).w > 0.5; }
void incidentSH(vec3 x, out vec3 L[PV_NO2], out vec3 dL[PV_NG]) {
  for (int i = 0; i < PV_NO2; i++) L[i] = vec3(0.0);
  for (int i = 0; i < PV_NG; i++) dL[i] = vec3(0.0);
  vec3 hi = vec3(uPvShape - 1);
  vec3 t = clamp((x - uPvOrigin) / uPvSpacing, vec3(0.0), hi);           // clamp onto the box
  vec3 xq = uPvOrigin + t * uPvSpacing;
  ivec3 base = min(ivec3(t), max(uPvShape - 2, ivec3(0)));
  vec3 fr = (t - vec3(base)) * step(0.5, hi);
  int idx[8]; float w[8], ww[8];
  vec3 xp[8];
  float sum = 0.0;
  for (int c = 0; c < 8; c++) {
    ivec3 o = ivec3(c >> 2, (c >> 1) & 1, c & 1);
    ivec3 ijk = min(base + o, uPvShape - 1);
    idx[c] = (ijk.x * uPvShape.y + ijk.y) * uPvShape.z + ijk.z;
    vec3 fw = mix(1.0 - fr, fr, vec3(o));
    w[c] = fw.x * fw.y * fw.z;
    vec4 pr = pvFetch(uPvProbe, idx[c] * ${PT});                       // position, valid
    xp[c] = pr.xyz;
    float vis = uPvVisibility > 0.5 ? pvVisibility(idx[c], pr.xyz, xq) : 1.0;
    ww[c] = w[c] * pr.w * vis;
    sum += ww[c];
  }
  if (sum <= 1e-12) { sum = 1.0; for (int c = 0; c < 8; c++) ww[c] = w[c]; }
  for (int c = 0; c < 8; c++) {
    float wc = ww[c] / sum;
    if (wc == 0.0) continue;
    int b = idx[c] * ${B};
#if PV_G > 0
    float s[PV_G];
    for (int a = 0; a < PV_G; a++) s[a] = 0.5 * dot(xq - xp[c], uPvDirs[a]);
#endif
    for (int i = 0; i < PV_NO2; i++) {
      vec3 v = pvFetch(uPvSH, b + i).rgb;
#if PV_G > 0
      for (int a = 0; a < PV_G; a++) {
        vec3 g = pvFetch(uPvSH, b + (1 + a) * PV_NO2 + i).rgb;
        v += s[a] * g;
        dL[a * PV_NO2 + i] += wc * g;
      }
#endif
      L[i] += wc * v;
    }
  }
}
`;
}

/** A regular probe grid (`ProbeGridData`) as a ProbeSource: per-probe incident SH in a data texture. */
export class ProbeGrid implements ProbeSource {
  readonly orderOut: number;
  readonly orderIn: number;
  readonly gradientCount: number;
  readonly gradientDirs: number[];
  readonly key: string;
  readonly glsl: string;
  readonly uniforms: Record<string, THREE.IUniform>;
  readonly n: number;
  /** Incident SH of every probe after the last relight: (n, 1 + g, n_out^2, 3). */
  readonly incident: Float32Array;
  /** How many times the probes were relit (a light change relights once, however many materials use it). */
  relights = 0;
  private readonly shTex: THREE.DataTexture;
  private readonly probeTex: THREE.DataTexture;
  private lastLight: Float64Array | null = null;

  constructor(readonly data: ProbeGridData) {
    const { orderIn, orderOut, shape } = data;
    const no2 = orderOut * orderOut, g = data.gradients ? data.gradientDirs.length / 3 : 0;
    this.orderIn = orderIn;
    this.orderOut = orderOut;
    this.gradientCount = g;
    this.gradientDirs = g ? data.gradientDirs.slice() : [0, 1, 0];
    this.n = shape[0] * shape[1] * shape[2];
    const B = (1 + g) * no2;
    this.shTex = makeDataTexture(this.n * B);
    this.incident = new Float32Array(this.n * B * 3);
    const r = data.depth ? data.depthResolution : 1, PT = 1 + r * r;
    const rec = new Float32Array(this.n * PT * 4);
    for (let p = 0; p < this.n; p++) {
      const o = p * PT * 4;
      rec[o] = data.positions[3 * p]; rec[o + 1] = data.positions[3 * p + 1]; rec[o + 2] = data.positions[3 * p + 2];
      rec[o + 3] = data.valid[p] ? 1 : 0;
      if (data.depth) {
        for (let k = 0; k < r * r; k++) {
          rec[o + 4 * (1 + k)] = data.depth[(p * r * r + k) * 2];
          rec[o + 4 * (1 + k) + 1] = data.depth[(p * r * r + k) * 2 + 1];
        }
      }
    }
    this.probeTex = makeDataTexture(this.n * PT, rec);
    this.key = `grid:${orderOut}:${g}:${data.depth ? r : 0}`;
    this.glsl = gridGLSL(no2, g, r, !!data.depth);
    const dirs = [];
    for (let a = 0; a < Math.max(g, 1); a++) dirs.push(new THREE.Vector3(...this.gradientDirs.slice(3 * a, 3 * a + 3)));
    this.uniforms = {
      uPvSH: { value: this.shTex }, uPvProbe: { value: this.probeTex },
      uPvOrigin: { value: new THREE.Vector3(...data.origin) }, uPvSpacing: { value: new THREE.Vector3(...data.spacing) },
      uPvShape: { value: Int32Array.from(shape) }, uPvVisibility: { value: data.depth ? 1 : 0 },
      uPvDirs: { value: dirs },
    };
  }

  /** Grid spacing (the smallest of the three). */
  get spacing(): number { return Math.min(...this.data.spacing); }

  /** Use the depth-moment visibility test (when the volume has depth moments). */
  set visibility(on: boolean) { this.uniforms.uPvVisibility.value = on && this.data.depth ? 1 : 0; }
  get visibility(): boolean { return this.uniforms.uPvVisibility.value > 0.5; }

  relight(light: ArrayLike<number>): void {
    const { orderIn, orderOut, channels } = this.data;
    const ni2 = orderIn * orderIn, no2 = orderOut * orderOut, g = this.gradientCount;
    const l = new Float64Array(ni2 * 3);
    for (let i = 0; i < Math.min(l.length, light.length); i++) l[i] = light[i];
    if (this.lastLight && this.lastLight.every((x, i) => x === l[i])) return;
    this.lastLight = l;
    const out = this.incident, tex = this.shTex.image.data as Float32Array;
    const B = (1 + g) * no2, mat = channels * no2 * ni2;
    for (let p = 0; p < this.n; p++) {
      for (let j = 0; j <= g; j++) {
        const src = j === 0 ? this.data.transfer : this.data.gradients!;
        const off = j === 0 ? p * mat : (p * g + j - 1) * mat;
        for (let o = 0; o < no2; o++) {
          for (let k = 0; k < 3; k++) {
            const row = off + ((channels === 3 ? k : 0) * no2 + o) * ni2;
            let acc = 0;
            for (let i = 0; i < ni2; i++) acc += src[row + i] * l[3 * i + k];
            out[((p * B) + j * no2 + o) * 3 + k] = acc;
            tex[((p * B) + j * no2 + o) * 4 + k] = acc;
          }
        }
      }
    }
    this.shTex.needsUpdate = true;
    this.relights++;
  }

  /**
   * `incidentSH` at x on the CPU (module comment; the GLSL's steps in the same order, in double precision) from
   * the probes' last relight: L (n_out^2 * 3) and dL (max(g, 1) * n_out^2 * 3), RGB minor.
   */
  query(x: ArrayLike<number>, L: Float32Array, dL: Float32Array): void {
    const { origin, spacing, shape, valid } = this.data;
    L.fill(0);
    dL.fill(0);
    const xq = [0, 0, 0], base = [0, 0, 0], fr = [0, 0, 0];
    for (let a = 0; a < 3; a++) {                                              // clamp onto the box
      const hi = shape[a] - 1, t = Math.min(Math.max((x[a] - origin[a]) / spacing[a], 0), hi);
      xq[a] = origin[a] + t * spacing[a];
      base[a] = Math.min(Math.floor(t), Math.max(hi - 1, 0));
      fr[a] = hi > 0 ? t - base[a] : 0;
    }
    const idx = [0, 0, 0, 0, 0, 0, 0, 0], w = idx.slice(), ww = idx.slice();
    let sum = 0;
    for (let c = 0; c < 8; c++) {
      const o = [c >> 2, (c >> 1) & 1, c & 1];
      const ijk = o.map((v, a) => Math.min(base[a] + v, shape[a] - 1));
      idx[c] = (ijk[0] * shape[1] + ijk[1]) * shape[2] + ijk[2];
      w[c] = o.reduce((acc, v, a) => acc * (v ? fr[a] : 1 - fr[a]), 1);
      ww[c] = w[c] * (valid[idx[c]] ? 1 : 0) * (this.visibility ? this.visibilityAt(idx[c], xq) : 1);
      sum += ww[c];
    }
    if (sum <= 1e-12) { sum = 1; for (let c = 0; c < 8; c++) ww[c] = w[c]; }
    this.blendAt(xq, idx, ww, sum, L, dL);
  }

  /**
   * Add the Hermite-like blend of probes `idx` with weights `ww / sum` at the clamped point xq (module comment)
   * to L and dL, from the last relight (the grid's query, and ProbeTetra's on its tetrahedra).
   */
  blendAt(xq: number[], idx: number[], ww: number[], sum: number, L: Float32Array, dL: Float32Array): void {
    const positions = this.data.positions, inc = this.incident;
    const no2 = this.orderOut * this.orderOut, g = this.gradientCount, B = (1 + g) * no2;
    const s = new Array(Math.max(g, 1)).fill(0), dirs = this.gradientDirs;
    for (let c = 0; c < idx.length; c++) {
      const wc = ww[c] / sum, p = idx[c];
      if (wc === 0) continue;
      for (let a = 0; a < g; a++) {
        s[a] = 0;
        for (let k = 0; k < 3; k++) s[a] += 0.5 * (xq[k] - positions[3 * p + k]) * dirs[3 * a + k];
      }
      for (let i = 0; i < no2; i++) {
        for (let k = 0; k < 3; k++) {
          let v = inc[(p * B + i) * 3 + k];
          for (let a = 0; a < g; a++) {
            const gr = inc[(p * B + (1 + a) * no2 + i) * 3 + k];
            v += s[a] * gr;
            dL[(a * no2 + i) * 3 + k] += wc * gr;
          }
          L[i * 3 + k] += wc * v;
        }
      }
    }
  }

  /** Chebyshev visibility of x from probe p (the GLSL `pvVisibility`: bilinear in the clamped octahedral map). */
  visibilityAt(p: number, x: number[]): number {
    const depth = this.data.depth;
    if (!depth) return 1;
    const R = this.data.depthResolution, pos = this.data.positions;
    const dv = [x[0] - pos[3 * p], x[1] - pos[3 * p + 1], x[2] - pos[3 * p + 2]];
    const d = Math.hypot(dv[0], dv[1], dv[2]);
    if (d < 1e-12) return 1;
    // octahedral map, +Y at the centre (prtkit.volume.octahedral)
    const n = Math.abs(dv[0]) + Math.abs(dv[1]) + Math.abs(dv[2]);
    let u = dv[0] / n, v = dv[2] / n;
    if (dv[1] < 0) [u, v] = [(1 - Math.abs(v)) * (u >= 0 ? 1 : -1), (1 - Math.abs(u)) * (v >= 0 ? 1 : -1)];
    const tx = Math.min(Math.max((u + 1) * 0.5 * R - 0.5, 0), R - 1);
    const ty = Math.min(Math.max((v + 1) * 0.5 * R - 0.5, 0), R - 1);
    const i0 = R > 1 ? Math.min(Math.floor(tx), R - 2) : 0, j0 = R > 1 ? Math.min(Math.floor(ty), R - 2) : 0;
    const i1 = Math.min(i0 + 1, R - 1), j1 = Math.min(j0 + 1, R - 1), fx = tx - i0, fy = ty - j0;
    const m = [0, 1].map((e) => {
      const at = (i: number, j: number) => depth[(p * R * R + j * R + i) * 2 + e];
      return (at(i0, j0) * (1 - fx) + at(i1, j0) * fx) * (1 - fy) + (at(i0, j1) * (1 - fx) + at(i1, j1) * fx) * fy;
    });
    if (d <= m[0]) return 1;
    const variance = Math.max(m[1] - m[0] * m[0], VARIANCE_FLOOR * d * d);
    const wv = variance / (variance + (d - m[0]) * (d - m[0]));
    return wv * wv * wv;
  }

  dispose(): void { this.shTex.dispose(); this.probeTex.dispose(); }
}
