// PRT materials: three.js's MeshStandardMaterial whose diffuse sky term is the talk's PRT exit radiance.
//
// Why onBeforeCompile on MeshStandardMaterial and not a ShaderMaterial: the PRT sum only replaces one term of
// the standard shader (reflectedLight.indirectDiffuse, the light from the sky), so everything else three.js
// does stays intact: other lights and their shadow maps (a sun) add their direct light, fog, tone mapping and
// the output colour space are applied as for any mesh, the mesh casts and receives shadows, and three.js keeps
// the program cached per variant. A ShaderMaterial would have to re-implement each of these.
//
//   full transfer:  L_o = sum_i T_pi . L_i                         (T fetched from a data texture)
//   compressed:     L_o = (M_c . L) + sum_j w_pj (B_cj . L)        (per-cluster constants from a data texture)
// The constants (the light's part) are recomputed on the CPU once per light change (constants.ts).
import * as THREE from 'three';
import { fillClusterConstants, fillLightWeights } from './constants.js';
import { FETCH_GLSL, makeDataTexture } from './dataTexture.js';

/** One PRT shading variant: its GLSL, its uniforms, and how a new light refreshes them. */
export interface PRTShading {
  /** 'compressed' | 'full' (per vertex) or 'compressed-texel' | 'full-texel' (per pixel over a UV layout). */
  readonly kind: string;
  /** SH order (bands) of the transfer: the light needs order^2 RGB coefficients. */
  readonly order: number;
  /** Program cache key: equal keys mean equal GLSL. */
  readonly key: string;
  readonly uniforms: Record<string, THREE.IUniform>;
  /** GLSL after `#include <common>` of the vertex shader, and the statements after `#include <begin_vertex>`. */
  readonly vertexHead: string;
  readonly vertexBody: string;
  /** GLSL after `#include <common>` of the fragment shader; defines `vec3 prtRadiance(vec3 albedo)`. */
  readonly fragmentHead: string;
  /** Bytes of transfer data this variant keeps on the GPU. */
  readonly gpuBytes: number;
  /** Refresh the light-dependent constants for radiance SH `light` (order^2 * 3, SH index major, RGB minor). */
  update(light: ArrayLike<number>): void;
  dispose(): void;
}

/**
 * A MeshStandardMaterial whose diffuse sky light is PRT. `albedoApplied` false multiplies the PRT radiance by
 * the material's diffuse colour (`color` times vertex colours, the bake's albedo).
 */
export class PRTMaterial extends THREE.MeshStandardMaterial {
  readonly isPRTMaterial = true;
  /** The shading variant (shared by clones: they are lit together). */
  prt: PRTShading;
  private readonly albedoMul: THREE.IUniform<number>;

  constructor(shading: PRTShading, albedoApplied: boolean, parameters: THREE.MeshStandardMaterialParameters = {}) {
    super({ vertexColors: true, roughness: 1, metalness: 0, ...parameters });
    this.prt = shading;
    this.albedoMul = { value: albedoApplied ? 0 : 1 };
    this.onBeforeCompile = (shader) => {
      const shading = this.prt;
      Object.assign(shader.uniforms, shading.uniforms, { uPrtAlbedoMul: this.albedoMul });
      shader.vertexShader = shader.vertexShader
        .replace('#include <common>', `#include <common>\n${shading.vertexHead}`)
        .replace('#include <begin_vertex>', `#include <begin_vertex>\n${shading.vertexBody}`);
      shader.fragmentShader = shader.fragmentShader
        .replace('#include <common>', `#include <common>\nuniform float uPrtAlbedoMul;\n${shading.fragmentHead}`)
        // the PRT sum is the whole diffuse response to the sky (shadowed, interreflected): it replaces the
        // ambient / light-probe / environment irradiance, while direct lights keep adding to directDiffuse
        .replace('#include <lights_fragment_end>',
          '#include <lights_fragment_end>\n\treflectedLight.indirectDiffuse = prtRadiance(diffuseColor.rgb);');
    };
  }

  /** Whether the bake's transfer already holds the albedo. */
  get albedoApplied(): boolean { return this.albedoMul.value === 0; }
  set albedoApplied(v: boolean) { this.albedoMul.value = v ? 0 : 1; }

  override customProgramCacheKey(): string { return `prt:${this.prt.key}`; }

  /** `material.clone()` (three.js calls `new this.constructor().copy(this)`): the clone shares the shading. */
  override copy(source: PRTMaterial): this {
    super.copy(source);
    if (source.isPRTMaterial) {
      this.prt = source.prt;
      this.albedoMul.value = source.albedoMul.value;
    }
    return this;
  }

  override dispose(): void {
    this.prt.dispose();
    super.dispose();
  }
}

const VERTEX_OUT = 'varying vec3 vPrtRadiance;\n';
const FRAGMENT_VERTEX_RADIANCE = /* glsl */ `
varying vec3 vPrtRadiance;
vec3 prtRadiance(vec3 albedo) { return vPrtRadiance * mix(vec3(1.0), albedo, uPrtAlbedoMul); }
`;

/** Describes a CPCA-compressed vertex bake (the glTF extension's fields; `basis` is its table). */
export interface CompressedTransfer {
  order: number; channels: number; clusters: number; vectors: number; weightAttributes: number;
  /** (K, 1 + N, channels, order^2) float32: mean first, then the N basis vectors of each cluster. */
  basis: ArrayLike<number>;
  /** (K, N) scale of the weights, or null when folded into the basis (int16 glTF weights are). */
  scale?: ArrayLike<number> | null;
}

/**
 * Per-vertex CPCA shading. The geometry carries `prtCluster` (float) and `prtW0..prtW{A-1}` (vec4 weights,
 * float or normalised int16); per cluster (1 + 4A) constant texels are refreshed on each light change.
 */
export function compressedShading(t: CompressedTransfer): PRTShading {
  const A = t.weightAttributes, NW = 4 * A, K = t.clusters, N = t.vectors;
  const constantsTex = makeDataTexture(K * (1 + NW));
  const constants = constantsTex.image.data as Float32Array;
  let decl = '', unpack = '';
  for (let a = 0; a < A; a++) {
    decl += `attribute vec4 prtW${a};\n`;
    unpack += `w[${4 * a}] = prtW${a}.x; w[${4 * a + 1}] = prtW${a}.y; w[${4 * a + 2}] = prtW${a}.z; w[${4 * a + 3}] = prtW${a}.w;\n`;
  }
  return {
    kind: 'compressed', order: t.order, key: `compressed:${A}`, gpuBytes: constants.byteLength,
    uniforms: { uPrtConst: { value: constantsTex } },
    vertexHead: `uniform highp sampler2D uPrtConst;\nattribute float prtCluster;\n${decl}${VERTEX_OUT}${FETCH_GLSL}`,
    vertexBody: /* glsl */ `{
  float w[${NW}];
  ${unpack}
  int base = int(prtCluster + 0.5) * ${1 + NW};
  vec3 c = prtFetch(uPrtConst, base).rgb;                                            // M_c . L
  for (int j = 0; j < ${NW}; j++) c += w[j] * prtFetch(uPrtConst, base + 1 + j).rgb;   // w_pj (B_cj . L)
  vPrtRadiance = c;
}`,
    fragmentHead: FRAGMENT_VERTEX_RADIANCE,
    update(light) {
      fillClusterConstants(constants, t.basis, t.scale ?? null, K, N, NW, t.channels, light, t.order);
      constantsTex.needsUpdate = true;
    },
    dispose() { constantsTex.dispose(); },
  };
}

/** Describes an uncompressed bake: per sample S = ceil(c * order^2 / 4) RGBA texels of T[ch * n2 + i]. */
export interface FullTransfer {
  order: number; channels: number; texelsPerVertex: number; samples: number;
  /** samples * S * 4 float32 (the viewer payload's packing). */
  transfer: Float32Array;
}

/** Per-vertex full-transfer shading: the light enters as 3*S vec4 weights, channel k = sum_j dot(T_j, W_kj). */
export function fullShading(t: FullTransfer): PRTShading {
  const S = t.texelsPerVertex;
  const tex = makeDataTexture(t.samples * S, t.transfer);
  const uLW = new Array(3 * S).fill(0).map(() => new THREE.Vector4());
  return {
    kind: 'full', order: t.order, key: `full:${S}`, gpuBytes: (tex.image.data as Float32Array).byteLength,
    uniforms: { uPrtTransfer: { value: tex }, uPrtLW: { value: uLW } },
    vertexHead: `uniform highp sampler2D uPrtTransfer;\nuniform vec4 uPrtLW[${3 * S}];\n${VERTEX_OUT}${FETCH_GLSL}`,
    vertexBody: /* glsl */ `{
  int base = gl_VertexID * ${S};
  vec3 c = vec3(0.0);
  for (int j = 0; j < ${S}; j++) {
    vec4 T = prtFetch(uPrtTransfer, base + j);
    c += vec3(dot(T, uPrtLW[j]), dot(T, uPrtLW[${S} + j]), dot(T, uPrtLW[${2 * S} + j]));
  }
  vPrtRadiance = c;
}`,
    fragmentHead: FRAGMENT_VERTEX_RADIANCE,
    update(light) { fillLightWeights(uLW, light, t.order, t.channels); },
    dispose() { tex.dispose(); },
  };
}

/** The UV layout of a texel bake: (H, W) sample index per texel and (samples, 4) per-sample albedo. */
export interface TexelLayout { width: number; height: number; index: THREE.DataTexture; albedo: THREE.DataTexture }

/**
 * Fragment code of a texel bake: texel (c, r) is centred at u = (c + 0.5) / W, v = 1 - (r + 0.5) / H; the pixel
 * blends its four nearest texels' exit radiance bilinearly (prtkit.render's rule). `radiance` defines
 * `vec3 sampleRadiance(int s)`.
 */
function texelFragment(layout: TexelLayout, uniforms: string, radiance: string): string {
  const { width: W, height: H } = layout;
  return /* glsl */ `
uniform highp sampler2D uPrtIndex;
uniform highp sampler2D uPrtSampleAlbedo;
${uniforms}
varying vec2 vPrtUv;
${FETCH_GLSL}
${radiance}
vec3 prtSample(int s) { return sampleRadiance(s) * mix(vec3(1.0), prtFetch(uPrtSampleAlbedo, s).rgb, uPrtAlbedoMul); }
int prtIndexAt(int x, int y) { return int(texelFetch(uPrtIndex, ivec2(x, y), 0).r + 0.5); }
vec3 prtRadiance(vec3 albedo) {
  const int W = ${W}, H = ${H};
  float x = clamp(vPrtUv.x * float(W) - 0.5, 0.0, float(W - 1));
  float y = clamp((1.0 - vPrtUv.y) * float(H) - 0.5, 0.0, float(H - 1));
  int x0 = min(int(floor(x)), max(W - 2, 0)), y0 = min(int(floor(y)), max(H - 2, 0));
  float fx = x - float(x0), fy = y - float(y0);
  int x1 = min(x0 + 1, W - 1), y1 = min(y0 + 1, H - 1);
  return (1.0 - fx) * (1.0 - fy) * prtSample(prtIndexAt(x0, y0)) + fx * (1.0 - fy) * prtSample(prtIndexAt(x1, y0))
       + (1.0 - fx) * fy * prtSample(prtIndexAt(x0, y1)) + fx * fy * prtSample(prtIndexAt(x1, y1));
}`;
}

const TEXEL_VERTEX_HEAD = 'varying vec2 vPrtUv;\n';
const TEXEL_VERTEX_BODY = 'vPrtUv = uv;\n';

/** Texel bake, uncompressed: per sample S RGBA texels of transfer, light weights as in fullShading. */
export function fullTexelShading(t: FullTransfer, layout: TexelLayout): PRTShading {
  const S = t.texelsPerVertex;
  const tex = makeDataTexture(t.samples * S, t.transfer);
  const uLW = new Array(3 * S).fill(0).map(() => new THREE.Vector4());
  return {
    kind: 'full-texel', order: t.order, key: `full-texel:${S}:${layout.width}x${layout.height}`,
    gpuBytes: (tex.image.data as Float32Array).byteLength,
    uniforms: { uPrtTransfer: { value: tex }, uPrtLW: { value: uLW }, uPrtIndex: { value: layout.index },
                uPrtSampleAlbedo: { value: layout.albedo } },
    vertexHead: TEXEL_VERTEX_HEAD, vertexBody: TEXEL_VERTEX_BODY,
    fragmentHead: texelFragment(layout, `uniform highp sampler2D uPrtTransfer;\nuniform vec4 uPrtLW[${3 * S}];`, /* glsl */ `
vec3 sampleRadiance(int s) {
  vec3 c = vec3(0.0);
  for (int j = 0; j < ${S}; j++) {
    vec4 T = prtFetch(uPrtTransfer, s * ${S} + j);
    c += vec3(dot(T, uPrtLW[j]), dot(T, uPrtLW[${S} + j]), dot(T, uPrtLW[${2 * S} + j]));
  }
  return c;
}`),
    update(light) { fillLightWeights(uLW, light, t.order, t.channels); },
    dispose() { tex.dispose(); },
  };
}

/**
 * Texel bake, compressed: per sample (1 + A) texels [cluster id, 0, 0, 0], then the weights by four
 * (int16 q decoded to max(q / 32767, -1), as GL does for normalised shorts); constants as in compressedShading.
 */
export function compressedTexelShading(t: CompressedTransfer, samples: number, clusterIds: ArrayLike<number>,
                                       weights: Float32Array | Int16Array, layout: TexelLayout): PRTShading {
  const A = t.weightAttributes, NW = 4 * A, K = t.clusters, N = t.vectors;
  const rec = new Float32Array(samples * (1 + A) * 4);
  const int16 = weights instanceof Int16Array;
  for (let s = 0; s < samples; s++) {
    const o = s * (1 + A) * 4;
    rec[o] = clusterIds[s];
    for (let j = 0; j < NW; j++) {
      const w = weights[s * NW + j];
      rec[o + 4 + j] = int16 ? Math.max(w / 32767, -1) : w;
    }
  }
  const records = makeDataTexture(samples * (1 + A), rec);
  const constantsTex = makeDataTexture(K * (1 + NW));
  const constants = constantsTex.image.data as Float32Array;
  return {
    kind: 'compressed-texel', order: t.order, key: `compressed-texel:${A}:${layout.width}x${layout.height}`,
    gpuBytes: constants.byteLength + rec.byteLength,
    uniforms: { uPrtRecords: { value: records }, uPrtConst: { value: constantsTex }, uPrtIndex: { value: layout.index },
                uPrtSampleAlbedo: { value: layout.albedo } },
    vertexHead: TEXEL_VERTEX_HEAD, vertexBody: TEXEL_VERTEX_BODY,
    fragmentHead: texelFragment(layout, 'uniform highp sampler2D uPrtRecords;\nuniform highp sampler2D uPrtConst;', /* glsl */ `
vec3 sampleRadiance(int s) {
  int r = s * ${1 + A};
  int base = int(prtFetch(uPrtRecords, r).x + 0.5) * ${1 + NW};
  vec3 c = prtFetch(uPrtConst, base).rgb;
  for (int a = 0; a < ${A}; a++) {
    vec4 w = prtFetch(uPrtRecords, r + 1 + a);
    c += w.x * prtFetch(uPrtConst, base + 1 + 4 * a).rgb + w.y * prtFetch(uPrtConst, base + 2 + 4 * a).rgb
       + w.z * prtFetch(uPrtConst, base + 3 + 4 * a).rgb + w.w * prtFetch(uPrtConst, base + 4 + 4 * a).rgb;
  }
  return c;
}`),
    update(light) {
      fillClusterConstants(constants, t.basis, t.scale ?? null, K, N, NW, t.channels, light, t.order);
      constantsTex.needsUpdate = true;
    },
    dispose() { records.dispose(); constantsTex.dispose(); },
  };
}
