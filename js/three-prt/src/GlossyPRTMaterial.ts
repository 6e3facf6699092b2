// Glossy PRT from CPCA-compressed transfer matrices (Sloan, Kautz and Snyder 2002; Sloan, Hall, Hart and Snyder
// 2003): the page's half of prtkit.render.glossy, one implementation for three.js.
//
// Per sample p of cluster k the incident radiance SH (order n_out, RGB) is
//     L_in(p) = (M_k l) + sum_j w_pj (B_kj l)                      (CPCA of the matrices T_p ~ M_k + sum_j w_pj B_kj)
// and its exit radiance toward the eye (v = unit(eye - p), R = 2 (n.v) n - v)
//     L_o = rho_d / pi  c(n) . L_in  +  F(n.v) / rho_s  g(R) . L_in
// with c the clamped cosine's ZH and g the object's lobe ZH (Ramamoorthi and Hanrahan 2002), each turned to its
// axis by zh_to_sh: y_lm = sqrt(4 pi / (2l + 1)) z_l Y_lm(axis). F / rho_s is Schlick's
// (F0 + (1 - F0)(1 - n.v)^5) / F0 with F0 = rho_s when the BRDF asks for Fresnel, else 1.
// The light-dependent products M_k l and B_kj l ((K, 1 + N, n_out^2) RGB) are computed on the CPU once per light
// change (`fillMatrixConstants`) and uploaded as a float texture; per vertex only the cluster id, the N weights
// and the BRDF index travel, and the vertex shader evaluates Y(n) and Y(R) and sums (per-vertex shading, as
// prtkit render interpolates vertex radiance over the triangles).
import * as THREE from 'three';
import { FETCH_GLSL, makeDataTexture } from './dataTexture.js';
import { PRTMaterial, type PRTShading } from './PRTMaterial.js';

/** Most BRDF lobes one glossy mesh may use (one per scene object). */
export const MAX_GLOSSY_LOBES = 8;
/** Highest n_out the shader evaluates (its per-vertex SH arrays hold n_out^2 floats). */
export const MAX_GLOSSY_ORDER = 10;

/** One BRDF's lobe as prtkit.scene.brdf gives it: ZH z_l of the lobe (l < n_out) times sqrt(4 pi / (2l + 1)). */
export interface GlossyLobe {
  /** n_out numbers: sqrt(4 pi / (2l + 1)) g_l of the specular lobe (zeros for a Lambertian object). */
  zh: ArrayLike<number>;
  /** Schlick's F0 (= rho_s) when the lobe is scaled by Fresnel, 0 when it is not. */
  fresnelF0: number;
}

/** A CPCA-compressed matrix bake (prtkit.compress.matrices; the viewer payload's "glossy" set). */
export interface GlossyTransfer {
  /** n_in: bands of the light. */
  orderIn: number;
  /** n_out: bands of the incident radiance. */
  orderOut: number;
  channels: number; clusters: number; vectors: number;
  /** (K, 1 + N, channels, n_out^2, n_in^2) float32: each cluster's mean matrix first, then its N basis matrices. */
  basis: ArrayLike<number>;
  /** n_out numbers: sqrt(4 pi / (2l + 1)) c_l / pi of the clamped cosine (c_l: prtkit.sh.clamped_cosine_zh). */
  diffuseZH: ArrayLike<number>;
  lobes: GlossyLobe[];
}

/**
 * The light's part of the glossy shader for light `light` (n_in^2 x 3, SH index major): texel
 * (k (1 + N) + j) n_out^2 + o holds (A_kj l)_o per RGB channel, A_k0 = M_k and A_kj = B_kj, per channel of the
 * matrices (a monochrome bake's one matrix for all three).
 */
export function fillMatrixConstants(out: Float32Array, t: GlossyTransfer, light: ArrayLike<number>): void {
  const ni = t.orderIn * t.orderIn, no = t.orderOut * t.orderOut, c = t.channels;
  const mats = t.clusters * (1 + t.vectors);
  for (let m = 0; m < mats; m++) {
    for (let o = 0; o < no; o++) {
      const texel = (m * no + o) * 4;
      for (let rgb = 0; rgb < 3; rgb++) {
        const row = ((m * c + (c === 3 ? rgb : 0)) * no + o) * ni;
        let acc = 0;
        for (let i = 0; i < ni; i++) acc += t.basis[row + i] * light[3 * i + rgb];
        out[texel + rgb] = acc;
      }
      out[texel + 3] = 0;
    }
  }
}

/**
 * GLSL `void prtShEval(vec3 d, out float Y[n^2])`: the real SH of prtkit's convention (orthonormal,
 * Condon-Shortley phase, index l*l + l + m, z the polar axis of the world frame) by the recurrence of
 * prtkit.sh.basis (Sloan, "Efficient Spherical Harmonic Evaluation", JCGT 2013).
 */
export function shEvalGLSL(order: number): string {
  return /* glsl */ `
void prtShEval(vec3 d, out float Y[${order * order}]) {
  float c = 1.0, s = 0.0, pmm = 0.28209479177387814;
  for (int m = 0; m < ${order}; ++m) {
    if (m > 0) {
      float cn = d.x * c - d.y * s;
      s = d.x * s + d.y * c;
      c = cn;
      pmm *= -sqrt((2.0 * float(m) + 1.0) / (2.0 * float(m)));
    }
    float k = (m == 0) ? 1.0 : 1.4142135623730951;
    float p2 = 0.0, p1 = 0.0;
    for (int l = m; l < ${order}; ++l) {
      float p;
      if (l == m) p = pmm;
      else if (l == m + 1) p = sqrt(2.0 * float(m) + 3.0) * d.z * pmm;
      else {
        float fl = float(l), fm = float(m);
        float a = sqrt((4.0 * fl * fl - 1.0) / (fl * fl - fm * fm));
        float b = sqrt(((fl - 1.0) * (fl - 1.0) - fm * fm) / (4.0 * (fl - 1.0) * (fl - 1.0) - 1.0));
        p = a * (d.z * p1 - b * p2);
      }
      p2 = p1; p1 = p;
      int base = l * l + l;
      if (m == 0) Y[base] = p;
      else { Y[base + m] = k * p * c; Y[base - m] = k * p * s; }
    }
  }
}
`;
}

/**
 * Per-vertex glossy shading (module comment). The geometry carries `prtCluster` (float), `prtLobe` (float: the
 * index into `t.lobes`) and `prtW0..prtW{A-1}` (vec4 float weights, A = ceil(N / 4), zero-padded).
 */
export function glossyShading(t: GlossyTransfer): PRTShading {
  const no = t.orderOut * t.orderOut, N = t.vectors, A = Math.max(1, Math.ceil(N / 4)), NW = 4 * A;
  if (t.orderOut > MAX_GLOSSY_ORDER) throw new Error(`three-prt: glossy n_out ${t.orderOut} is above ${MAX_GLOSSY_ORDER}`);
  if (t.lobes.length < 1 || t.lobes.length > MAX_GLOSSY_LOBES) {
    throw new Error(`three-prt: a glossy mesh needs 1..${MAX_GLOSSY_LOBES} BRDF lobes, got ${t.lobes.length}`);
  }
  const constantsTex = makeDataTexture(t.clusters * (1 + N) * no);
  const constants = constantsTex.image.data as Float32Array;
  // per band l: the lobe factors of every BRDF (a vec4 per lobe pair would save little; arrays stay readable)
  const lobeZH = new Float32Array(MAX_GLOSSY_LOBES * t.orderOut);
  const f0 = new Float32Array(MAX_GLOSSY_LOBES);
  t.lobes.forEach((lobe, b) => {
    for (let l = 0; l < t.orderOut; l++) lobeZH[b * t.orderOut + l] = lobe.zh[l] ?? 0;
    f0[b] = lobe.fresnelF0;
  });
  const diffuse = Float32Array.from({ length: t.orderOut }, (_, l) => t.diffuseZH[l] ?? 0);
  let decl = '', unpack = '';
  for (let a = 0; a < A; a++) {
    decl += `attribute vec4 prtW${a};\n`;
    unpack += `w[${4 * a}] = prtW${a}.x; w[${4 * a + 1}] = prtW${a}.y; w[${4 * a + 2}] = prtW${a}.z; w[${4 * a + 3}] = prtW${a}.w;\n`;
  }
  return {
    kind: 'glossy', order: t.orderIn, key: `glossy:${t.orderOut}:${N}:${A}`, gpuBytes: constants.byteLength,
    uniforms: {
      uPrtConst: { value: constantsTex }, uPrtDiffuseZH: { value: Array.from(diffuse) },
      uPrtLobeZH: { value: Array.from(lobeZH) }, uPrtLobeF0: { value: Array.from(f0) },
    },
    vertexHead: /* glsl */ `
uniform highp sampler2D uPrtConst;
uniform float uPrtDiffuseZH[${t.orderOut}];
uniform float uPrtLobeZH[${MAX_GLOSSY_LOBES * t.orderOut}];
uniform float uPrtLobeF0[${MAX_GLOSSY_LOBES}];
attribute float prtCluster;
attribute float prtLobe;
${decl}varying vec3 vPrtDiffuse;
varying vec3 vPrtSpecular;
${FETCH_GLSL}${shEvalGLSL(t.orderOut)}`,
    vertexBody: /* glsl */ `{
  vec3 pw = (modelMatrix * vec4(transformed, 1.0)).xyz;
  vec3 nw = normalize(mat3(modelMatrix) * objectNormal);
  vec3 v = normalize(cameraPosition - pw);
  float nv = dot(nw, v);
  vec3 R = 2.0 * nv * nw - v;                                            // mirror of the view about n
  float Yn[${no}], YR[${no}];
  prtShEval(nw, Yn);
  prtShEval(normalize(R), YR);
  float w[${NW}];
  ${unpack}
  int lobe = int(prtLobe + 0.5);
  int base = int(prtCluster + 0.5) * ${(1 + N) * no};
  vec3 d = vec3(0.0), s = vec3(0.0);
  for (int l = 0; l < ${t.orderOut}; l++) {
    float cd = uPrtDiffuseZH[l], cs = uPrtLobeZH[lobe * ${t.orderOut} + l];
    for (int o = l * l; o < (l + 1) * (l + 1); o++) {
      vec3 Lin = prtFetch(uPrtConst, base + o).rgb;                    // (M_k l)_o
      for (int j = 0; j < ${N}; j++) Lin += w[j] * prtFetch(uPrtConst, base + (1 + j) * ${no} + o).rgb;
      d += cd * Yn[o] * Lin;
      s += cs * YR[o] * Lin;
    }
  }
  float F0 = uPrtLobeF0[lobe];
  if (F0 > 0.0) s *= (F0 + (1.0 - F0) * pow(1.0 - clamp(nv, 0.0, 1.0), 5.0)) / F0;   // Schlick / rho_s
  vPrtDiffuse = d;
  vPrtSpecular = s;
}`,
    fragmentHead: /* glsl */ `
varying vec3 vPrtDiffuse;
varying vec3 vPrtSpecular;
vec3 prtRadiance(vec3 albedo) { return vPrtDiffuse * mix(vec3(1.0), albedo, uPrtAlbedoMul) + vPrtSpecular; }
`,
    update(light) {
      fillMatrixConstants(constants, t, light);
      constantsTex.needsUpdate = true;
    },
    dispose() { constantsTex.dispose(); },
  };
}

/**
 * A PRTMaterial shaded by `glossyShading`: the bake keeps the albedo apart (the Lambert term is multiplied by
 * the vertex colours), the lobe is added on top; three.js's direct lights (a sun) add as for PRTMaterial.
 */
export class GlossyPRTMaterial extends PRTMaterial {
  readonly isGlossyPRTMaterial = true;

  /** `t` may be left out only by three.js's `clone()`, whose `copy()` then shares the source's shading. */
  constructor(t?: GlossyTransfer, parameters: THREE.MeshStandardMaterialParameters = {}) {
    super(t ? glossyShading(t) : (undefined as unknown as PRTShading), false, parameters);
  }
}
