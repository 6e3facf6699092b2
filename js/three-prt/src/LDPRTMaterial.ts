// LDPRT (local deformable PRT, Sloan, Luna & Snyder 2005; prtkit docs/ldprt.md): zonal-harmonic lobes per vertex,
// stored in the vertex's tangent frame, so a skinned mesh only turns its lobe axes. The material is a PRTMaterial
// (MeshStandardMaterial whose sky light is the PRT sum) whose shading evaluates the lobes in the vertex shader,
// after three.js's skinning: the frame follows the SkinnedMesh's blended bone matrix on the GPU.
//
//   full:     L_o = sum_k sum_l z_kl s_l sum_m Y_lm(a_k) L_lm        O(n^2) per lobe
//   latlong:  L_o = sum_k sum_l z_kl f_l(a_k), f_l from a 64x32 lat-long table per band     O(n) per lobe
//   cube:     the same from a 16x16 cube with a one-texel border
// with s_l = sqrt(4 pi / (2l + 1)) and the band tables f_l(d) = s_l sum_m Y_lm(d) L_lm refilled on each light
// change (LDPRTTables). The GLSL is prtkit's exported ldprt.vert.glsl (ldprtChunks.ts, generated from it).
// The tables' bands 0-1 are exact in closed form; bands 2.. are one hardware-filtered fetch each where the context
// filters float textures (OES_texture_float_linear: filter 'auto' asks the renderer on the first draw), else four
// texelFetch and a manual bilinear mix ('manual').
import * as THREE from 'three';
import { makeDataTexture } from './dataTexture.js';
import { LDPRT_GLSL } from './ldprtChunks.js';
import { PRTMaterial, type PRTShading } from './PRTMaterial.js';
import { evalSH } from './sh.js';

export type LDPRTEvaluation = 'full' | 'latlong' | 'cube';
/** Bilinear lookup of the band tables: the texture unit ('hardware', float32 LINEAR filtering), four texelFetch and
 * mixes ('manual'), or 'auto': hardware where the renderer has OES_texture_float_linear. */
export type LDPRTFilter = 'auto' | 'hardware' | 'manual';

/** An LDPRT vertex model: the glTF's asset.extras.prtkit_ldprt and its packed coefficients. */
export interface LDPRTModel {
  order: number; lobes: number; channels: number; explicitLinear: boolean; albedoApplied: boolean;
  vertices: number;
  /** vertices * NT * 4 float32: per vertex NT RGBA texels, `_LDPRT_ZH{k}_C{ch}_{j}` at (k C + ch) NJ + j, then
   * `_LDPRT_LINEAR_C{ch}` (prtkit.export.gltf_ldprt.coefficient_texels). */
  coefficients: Float32Array;
}

/** Texels per vertex of the coefficient texture. */
export function ldprtTexelsPerVertex(m: Pick<LDPRTModel, 'order' | 'lobes' | 'channels' | 'explicitLinear'>): number {
  return m.lobes * m.channels * Math.ceil(m.order / 4) + (m.explicitLinear ? m.channels : 0);
}

/** Table shapes: lat-long 64 x 32 (rows on the poles included), cube faces 16 x 16 stored 18 x 18. */
export const LATLONG_SIZE: [number, number] = [64, 32];
export const CUBE_SIZE = 16;

/** Cube faces (+X, -X, +Y, -Y, +Z, -Z): major axis, u axis, v axis (prtkit.ldprt.evaluate._FACES). */
const FACES = [
  [[1, 0, 0], [0, 0, -1], [0, -1, 0]], [[-1, 0, 0], [0, 0, 1], [0, -1, 0]],
  [[0, 1, 0], [1, 0, 0], [0, 0, 1]], [[0, -1, 0], [1, 0, 0], [0, 0, -1]],
  [[0, 0, 1], [1, 0, 0], [0, -1, 0]], [[0, 0, -1], [-1, 0, 0], [0, -1, 0]]];

/** (texels * 3) unit directions of a table's texels, in the order of its basis rows (see LDPRTTables). */
export function tableDirections(kind: 'latlong' | 'cube'): Float64Array {
  if (kind === 'latlong') {
    const [W, H] = LATLONG_SIZE;
    const d = new Float64Array(W * H * 3);
    for (let j = 0; j < H; j++) {
      const th = (Math.PI * j) / (H - 1);
      for (let i = 0; i < W; i++) {
        const ph = (2 * Math.PI * i) / W, o = 3 * (j * W + i);
        d[o] = Math.sin(th) * Math.cos(ph); d[o + 1] = Math.cos(th); d[o + 2] = Math.sin(th) * Math.sin(ph);
      }
    }
    return d;
  }
  const R = CUBE_SIZE + 2;
  const d = new Float64Array(6 * R * R * 3);
  for (let f = 0; f < 6; f++) {
    const [a, u, v] = FACES[f];
    for (let j = 0; j < R; j++) for (let i = 0; i < R; i++) {
      const cu = -1 + ((i - 0.5) * 2) / CUBE_SIZE, cv = -1 + ((j - 0.5) * 2) / CUBE_SIZE;
      const x = a[0] + cu * u[0] + cv * v[0], y = a[1] + cu * u[1] + cv * v[1], z = a[2] + cu * u[2] + cv * v[2];
      const n = Math.hypot(x, y, z), o = 3 * ((f * R + j) * R + i);
      d[o] = x / n; d[o + 1] = y / n; d[o + 2] = z / n;
    }
  }
  return d;
}

/**
 * The light-specialised band tables as float textures, refilled per light change: texel t of band l holds
 * f_l = s_l sum_m T[t, lm] L_lm with T the table's basis (texels x order^2). The best basis is prtkit's
 * least-squares one for bilinear lookup (prtkit.ldprt.evaluate.basis_tables; the viewer's payload carries it):
 * without it the table holds point samples, T = Y_lm(texel direction), whose bilinear lookup is biased by about
 * -h^2 l (l + 1) / 12 per band (2.6x the error at 64 x 32, docs/ldprt.md).
 * Layout (the shader's): lat-long 64 x (32 order), band l in rows 32 l ..; cube 18 x (6 18 order), face f of band
 * l in rows (6 l + f) 18 ...
 */
export class LDPRTTables {
  readonly texture: THREE.DataTexture;
  readonly texels: number;
  private basis: Float32Array | Float64Array;
  /** Milliseconds the last fill took (CPU). */
  fillMs = 0;

  constructor(readonly kind: 'latlong' | 'cube', readonly order: number, basis?: Float32Array | null) {
    const n2 = order * order;
    const [w, rowsPerBand] = kind === 'latlong' ? [LATLONG_SIZE[0], LATLONG_SIZE[1]] : [CUBE_SIZE + 2, 6 * (CUBE_SIZE + 2)];
    this.texels = w * rowsPerBand;
    if (basis) {
      if (basis.length !== this.texels * n2) {
        throw new Error(`three-prt: the ${kind} table basis holds ${basis.length} values, expected ${this.texels} x ${n2}`);
      }
      this.basis = basis;
    } else {
      const dirs = tableDirections(kind), Y = new Float64Array(this.texels * n2), y = new Float64Array(n2);
      for (let t = 0; t < this.texels; t++) {
        evalSH(dirs[3 * t], dirs[3 * t + 1], dirs[3 * t + 2], order, y);
        Y.set(y, t * n2);
      }
      this.basis = Y;
    }
    const data = new Float32Array(this.texels * order * 4);
    this.texture = new THREE.DataTexture(data, w, rowsPerBand * order, THREE.RGBAFormat, THREE.FloatType);
    this.texture.minFilter = this.texture.magFilter = THREE.NearestFilter;
    this.texture.generateMipmaps = false;
  }

  /** Refill every band for radiance SH `light` (order^2 * 3, SH index major, RGB minor). */
  fill(light: ArrayLike<number>): void {
    const t0 = performance.now();
    const n2 = this.order * this.order, T = this.basis, out = this.texture.image.data as Float32Array;
    for (let l = 0; l < this.order; l++) {
      const s = Math.sqrt((4 * Math.PI) / (2 * l + 1)), lo = l * l, hi = (l + 1) * (l + 1);
      for (let t = 0; t < this.texels; t++) {
        let r = 0, g = 0, b = 0;
        for (let i = lo; i < hi; i++) {
          const y = T[t * n2 + i];
          r += y * light[3 * i]; g += y * light[3 * i + 1]; b += y * light[3 * i + 2];
        }
        const o = 4 * (l * this.texels + t);
        out[o] = s * r; out[o + 1] = s * g; out[o + 2] = s * b; out[o + 3] = 1;
      }
    }
    this.texture.needsUpdate = true;
    this.fillMs = performance.now() - t0;
  }

  /** Texture-unit bilinear filtering (LINEAR, the lat-long wrapping in S) or none (NEAREST, for texelFetch). */
  setFiltering(linear: boolean): void {
    const f = linear ? THREE.LinearFilter : THREE.NearestFilter;
    const wrap = linear && this.kind === 'latlong' ? THREE.RepeatWrapping : THREE.ClampToEdgeWrapping;
    if (this.texture.magFilter === f && this.texture.wrapS === wrap) return;
    this.texture.minFilter = this.texture.magFilter = f;
    this.texture.wrapS = wrap;
    this.texture.needsUpdate = true;
  }

  dispose(): void { this.texture.dispose(); }
}

const TABLE_DEFINE: Record<LDPRTEvaluation, number> = { full: 0, latlong: 1, cube: 2 };

/** The PRTShading of an LDPRT model, with its evaluation switchable (`evaluation`; recompiles the material). */
export interface LDPRTShading extends PRTShading {
  evaluation: LDPRTEvaluation;
  /** The requested table filtering (switching it recompiles the material). */
  filter: LDPRTFilter;
  /** Whether the tables are filtered by the texture unit now ('auto' resolves on the first draw). */
  readonly hardwareFilter: boolean;
  /** Resolve 'auto' for a context that has (or lacks) OES_texture_float_linear; true if the GLSL changed. */
  resolveFilter(floatLinear: boolean): boolean;
  readonly tables: { latlong: LDPRTTables; cube: LDPRTTables };
}

/**
 * Per-vertex LDPRT shading. The geometry carries `normal`, `ldprtTangent` (vec4, the rest tangent),
 * `ldprtAxis0..N-1` (vec3 axes in the tangent frame) and, on a SkinnedMesh, three.js's skinIndex/skinWeight;
 * the coefficients live in a data texture indexed by gl_VertexID.
 */
export function ldprtShading(m: LDPRTModel, evaluation: LDPRTEvaluation = 'full',
                             basis: { latlong?: Float32Array | null; cube?: Float32Array | null } = {},
                             filter: LDPRTFilter = 'auto'): LDPRTShading {
  const NT = ldprtTexelsPerVertex(m);
  if (m.coefficients.length !== m.vertices * NT * 4) {
    throw new Error(`three-prt: LDPRT coefficients hold ${m.coefficients.length} values, expected ${m.vertices} x ${NT} x 4`);
  }
  if (!(m.lobes >= 1 && m.lobes <= 4) || !(m.channels === 1 || m.channels === 3) || !(m.order >= 1 && m.order <= 8)) {
    throw new Error(`three-prt: unsupported LDPRT model (lobes ${m.lobes}, channels ${m.channels}, order ${m.order})`);
  }
  const coef = makeDataTexture(m.vertices * NT, m.coefficients);
  const tables = { latlong: new LDPRTTables('latlong', m.order, basis.latlong), cube: new LDPRTTables('cube', m.order, basis.cube) };
  const uL = new Array(m.order * m.order).fill(0).map(() => new THREE.Vector3());
  const uniforms = { uL: { value: uL }, uCoef: { value: coef }, uBands: { value: tables.latlong.texture as THREE.Texture } };
  let last: ArrayLike<number> | null = null;
  let axesDecl = '', axesSet = '';
  for (let k = 0; k < m.lobes; k++) {
    axesDecl += `attribute vec3 ldprtAxis${k};\n`;
    axesSet += `  ldprtAxes[${k}] = ldprtAxis${k};\n`;
  }
  let hw = filter === 'hardware', floatLinear: boolean | null = null;
  const applyFilter = () => { tables.latlong.setFiltering(hw); tables.cube.setFiltering(hw); };
  applyFilter();
  const shading: LDPRTShading = {
    kind: 'ldprt', order: m.order, evaluation, filter,
    get hardwareFilter() { return hw; },
    resolveFilter(has: boolean) {
      floatLinear = has;
      const want = this.filter === 'hardware' || (this.filter === 'auto' && has);
      if (want === hw) return false;
      hw = want;
      applyFilter();
      return true;
    },
    get key() { return `ldprt:${m.order}:${m.lobes}:${m.channels}:${+m.explicitLinear}:${this.evaluation}:${+hw}`; },
    uniforms,
    get vertexHead() {
      return `#define LDPRT_ORDER ${m.order}\n#define LDPRT_LOBES ${m.lobes}\n#define LDPRT_CHANNELS ${m.channels}\n` +
        `#define LDPRT_LINEAR ${+m.explicitLinear}\n#define LDPRT_TABLE ${TABLE_DEFINE[this.evaluation]}\n` +
        `#define LDPRT_FILTER ${+hw}\n` +
        `attribute vec4 ldprtTangent;\n${axesDecl}varying vec3 vPrtRadiance;\n${LDPRT_GLSL}`;
    },
    // after <begin_vertex>: skinMatrix (three.js's blended bone matrix, <skinnormal_vertex>) is in scope
    vertexBody: /* glsl */ `{
  mat4 ldprtB = modelMatrix;
#ifdef USE_SKINNING
  ldprtB = modelMatrix * skinMatrix;
#endif
  vec3 ldprtAxes[LDPRT_LOBES];
${axesSet}  vPrtRadiance = ldprtRadiance(mat3(ldprtB), normal, ldprtTangent.xyz, ldprtAxes);
}`,
    fragmentHead: /* glsl */ `
varying vec3 vPrtRadiance;
vec3 prtRadiance(vec3 albedo) { return vPrtRadiance * mix(vec3(1.0), albedo, uPrtAlbedoMul); }
`,
    gpuBytes: (coef.image.data as Float32Array).byteLength,
    update(light) {
      last = light;
      for (let i = 0; i < uL.length; i++) uL[i].set(light[3 * i] ?? 0, light[3 * i + 1] ?? 0, light[3 * i + 2] ?? 0);
      if (this.evaluation !== 'full') {
        const t = tables[this.evaluation];
        t.fill(light);
        uniforms.uBands.value = t.texture;
      }
    },
    dispose() { coef.dispose(); tables.latlong.dispose(); tables.cube.dispose(); },
    tables,
  };
  // refill the newly chosen table with the current light when the evaluation changes
  let ev = evaluation;
  Object.defineProperty(shading, 'evaluation', {
    get: () => ev,
    set: (v: LDPRTEvaluation) => {
      if (!(v in TABLE_DEFINE)) throw new Error(`three-prt: evaluation must be full, latlong or cube, got ${v}`);
      ev = v;
      if (last) shading.update(last);
    },
  });
  let fm = filter;
  Object.defineProperty(shading, 'filter', {
    get: () => fm,
    set: (v: LDPRTFilter) => {
      if (!['auto', 'hardware', 'manual'].includes(v)) throw new Error(`three-prt: filter must be auto, hardware or manual, got ${v}`);
      fm = v;
      if (v !== 'auto') shading.resolveFilter(floatLinear ?? false);
      else if (floatLinear !== null) shading.resolveFilter(floatLinear);
    },
  });
  return shading;
}

/** A PRTMaterial shading an LDPRT model; `evaluation` switches full / latlong / cube (one recompile). */
export class LDPRTMaterial extends PRTMaterial {
  readonly isLDPRTMaterial = true;
  declare prt: LDPRTShading;

  constructor(shading: LDPRTShading, albedoApplied: boolean, parameters: THREE.MeshStandardMaterialParameters = {}) {
    super(shading, albedoApplied, parameters);
  }

  get evaluation(): LDPRTEvaluation { return this.prt.evaluation; }

  /** Table filtering: 'auto' (hardware where the context filters float textures), 'hardware' or 'manual'. */
  get filter(): LDPRTFilter { return this.prt.filter; }
  set filter(v: LDPRTFilter) {
    const was = this.prt.hardwareFilter;
    this.prt.filter = v;
    if (this.prt.hardwareFilter !== was) this.needsUpdate = true;
  }

  // 'auto' filtering needs the renderer's extensions, known only at the draw; resolved before the program is chosen.
  override onBeforeRender(renderer: THREE.WebGLRenderer): void {
    if (this.prt.resolveFilter(renderer.extensions.has('OES_texture_float_linear'))) this.needsUpdate = true;
  }
  set evaluation(v: LDPRTEvaluation) {
    if (v === this.prt.evaluation) return;
    this.prt.evaluation = v;
    this.needsUpdate = true;
  }
}
