// The PRT shaders of the viewer (docs/shaders.md). Both compute the exit radiance per vertex, as in the talk:
//   full transfer:  L_o = sum_i T_pi . L_i                         (T fetched from a data texture)
//   compressed:     L_o = (M_c . L) + sum_j w_pj (B_cj . L)        (per-cluster constants from a data texture)
// The per-cluster constants are computed on the CPU side of the page whenever the light changes.
import * as THREE from 'three';

/** Width in texels of every data texture (rows wrap): 4096 keeps 1M-vertex order-6 RGB bakes under 8192 rows. */
export const TEX_WIDTH = 4096;

const FETCH = /* glsl */ `
vec4 fetchTexel(highp sampler2D tex, int t) { return texelFetch(tex, ivec2(t % ${TEX_WIDTH}, t / ${TEX_WIDTH}), 0); }
`;

const FRAGMENT = /* glsl */ `
precision highp float;
in vec3 vRadiance;
layout(location = 0) out highp vec4 fragColor;
void main() { fragColor = vec4(vRadiance, 1.0); }
`;

/** A float RGBA data texture of `texels` texels (rows of TEX_WIDTH), zero-padded. */
export function makeDataTexture(texels: number, data?: Float32Array): THREE.DataTexture {
  const rows = Math.max(1, Math.ceil(texels / TEX_WIDTH));
  let buf = data;
  if (!buf || buf.length !== rows * TEX_WIDTH * 4) {
    buf = new Float32Array(rows * TEX_WIDTH * 4);
    if (data) buf.set(data.subarray(0, Math.min(data.length, buf.length)));
  }
  const tex = new THREE.DataTexture(buf, TEX_WIDTH, rows, THREE.RGBAFormat, THREE.FloatType);
  tex.minFilter = THREE.NearestFilter;
  tex.magFilter = THREE.NearestFilter;
  tex.generateMipmaps = false;
  tex.needsUpdate = true;
  return tex;
}

/**
 * Material for an uncompressed transfer set: per vertex S = ceil(c * n2 / 4) RGBA texels holding
 * T[ch * n2 + i]; the light enters as 3*S vec4 weights so that channel k = sum_j dot(T_j, W_kj).
 */
export function fullTransferMaterial(texelsPerVertex: number, transfer: THREE.DataTexture): THREE.ShaderMaterial {
  const S = texelsPerVertex;
  return new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3,
    uniforms: {
      uTransfer: { value: transfer },
      uLW: { value: new Array(3 * S).fill(0).map(() => new THREE.Vector4()) },
      uAlbedoMul: { value: 0 },
    },
    vertexShader: /* glsl */ `
precision highp float;
precision highp sampler2D;
#define S ${S}
uniform highp sampler2D uTransfer;
uniform vec4 uLW[3 * S];
uniform float uAlbedoMul;
in vec3 albedo;
out vec3 vRadiance;
${FETCH}
void main() {
  int base = gl_VertexID * S;
  vec3 c = vec3(0.0);
  for (int j = 0; j < S; j++) {
    vec4 T = fetchTexel(uTransfer, base + j);
    c += vec3(dot(T, uLW[j]), dot(T, uLW[S + j]), dot(T, uLW[2 * S + j]));
  }
  vRadiance = c * mix(vec3(1.0), albedo, uAlbedoMul);
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`,
    fragmentShader: FRAGMENT,
  });
}

/**
 * Light weights for fullTransferMaterial: W[k*S + j][q] = L[i, k] where float 4j+q of the vertex record is
 * channel ch, coefficient i, and ch == k (RGB transfer) or the record is monochrome (c == 1).
 */
export function fillLightWeights(uLW: THREE.Vector4[], light: Float64Array, order: number, channels: number) {
  const n2 = order * order;
  const S = uLW.length / 3;
  for (let k = 0; k < 3; k++) {
    for (let j = 0; j < S; j++) {
      const w = [0, 0, 0, 0];
      for (let q = 0; q < 4; q++) {
        const f = 4 * j + q;
        if (f >= channels * n2) break;
        const ch = Math.floor(f / n2), i = f % n2;
        if (channels === 1 || ch === k) w[q] = light[3 * i + k];
      }
      uLW[k * S + j].set(w[0], w[1], w[2], w[3]);
    }
  }
}

/**
 * Material for the compressed (CPCA) form: attributes prtCluster (float) and prtW0..prtW{A-1} (vec4, the
 * weights, float or int16 with the scale folded into the constants); per cluster (1 + 4A) constant texels.
 */
export function compressedMaterial(nAttr: number, constants: THREE.DataTexture): THREE.ShaderMaterial {
  const NW = 4 * nAttr;
  let decl = '', unpack = '';
  for (let a = 0; a < nAttr; a++) {
    decl += `in vec4 prtW${a};\n`;
    unpack += `w[${4 * a}] = prtW${a}.x; w[${4 * a + 1}] = prtW${a}.y; w[${4 * a + 2}] = prtW${a}.z; w[${4 * a + 3}] = prtW${a}.w;\n`;
  }
  return new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3,
    uniforms: { uConst: { value: constants }, uAlbedoMul: { value: 0 } },
    vertexShader: /* glsl */ `
precision highp float;
precision highp sampler2D;
#define NW ${NW}
uniform highp sampler2D uConst;
uniform float uAlbedoMul;
in vec3 albedo;
in float prtCluster;
${decl}
out vec3 vRadiance;
${FETCH}
void main() {
  float w[NW];
  ${unpack}
  int base = int(prtCluster + 0.5) * (1 + NW);
  vec3 c = fetchTexel(uConst, base).rgb;               // M_c . L
  for (int j = 0; j < NW; j++) c += w[j] * fetchTexel(uConst, base + 1 + j).rgb;   // w_pj (B_cj . L)
  vRadiance = c * mix(vec3(1.0), albedo, uAlbedoMul);
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`,
    fragmentShader: FRAGMENT,
  });
}

/**
 * The per-cluster constants of the talk's PRT shader for light L (order^2 x 3):
 * texel k*(1+NW) + 0 = M_k . L, texel k*(1+NW) + 1 + j = scale_kj (B_kj . L), per RGB channel.
 * `basis` is (K, 1+N, c, n2) float32 with the mean at j = 0; `scale` (K, N) or null.
 */
export function fillClusterConstants(out: Float32Array, basis: Float32Array, scale: Float32Array | null,
                                     K: number, N: number, NW: number, channels: number,
                                     light: Float64Array, order: number) {
  const n2 = order * order;
  out.fill(0);
  for (let k = 0; k < K; k++) {
    for (let j = 0; j <= N; j++) {
      const s = j > 0 && scale ? scale[k * N + j - 1] : 1;
      const t = (k * (1 + NW) + j) * 4;
      const b = (k * (1 + N) + j) * channels * n2;
      for (let rgb = 0; rgb < 3; rgb++) {
        const o = b + (channels === 3 ? rgb : 0) * n2;
        let acc = 0;
        for (let i = 0; i < n2; i++) acc += basis[o + i] * light[3 * i + rgb];
        out[t + rgb] = acc * s;
      }
    }
  }
}

/** Sky background: the probe's small equirect image, looked up at R^T d so it turns with the light. */
export function backgroundMaterial(env: THREE.Texture): THREE.ShaderMaterial {
  return new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3,
    uniforms: { uEnv: { value: env }, uLightRot: { value: new THREE.Matrix3() } },
    vertexShader: /* glsl */ `
out vec3 vDir;
void main() {
  vDir = position;
  vec4 p = projectionMatrix * mat4(mat3(viewMatrix)) * vec4(position, 1.0);
  gl_Position = p.xyww;
}`,
    fragmentShader: /* glsl */ `
precision highp float;
uniform sampler2D uEnv;
uniform mat3 uLightRot;
in vec3 vDir;
layout(location = 0) out highp vec4 fragColor;
const float PI = 3.141592653589793;
void main() {
  vec3 d = normalize(normalize(vDir) * uLightRot);     // row vector: R^T d
  float u = atan(d.z, d.x) / (2.0 * PI) + 0.5;         // three.js equirect mapping (docs/conventions.md)
  float v = 0.5 - asin(clamp(d.y, -1.0, 1.0)) / PI;    // row 0 at the top
  fragColor = vec4(texture(uEnv, vec2(u, v)).rgb, 0.0);
}`,
    side: THREE.BackSide,
    depthWrite: false,
    depthTest: false,
  });
}

/** Final pass: exposure, then three.js tone mapping and sRGB encoding of the linear radiance buffer. */
export function outputMaterial(linear: THREE.Texture): THREE.ShaderMaterial {
  return new THREE.ShaderMaterial({
    uniforms: { tLinear: { value: linear }, uExposure: { value: 1 } },
    vertexShader: `varying vec2 vUv; void main() { vUv = uv; gl_Position = vec4(position.xy, 0.0, 1.0); }`,
    fragmentShader: /* glsl */ `
uniform sampler2D tLinear;
uniform float uExposure;
varying vec2 vUv;
void main() {
  gl_FragColor = vec4(texture2D(tLinear, vUv).rgb * uExposure, 1.0);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
}`,
    depthTest: false,
    depthWrite: false,
  });
}

// ---- texel bakes: the same sums per pixel, bilinear over the UV layout as prtkit.render does ----------------

/** Single-channel float texture of the (H, W) sample index of every texel (gutters filled). */
export function makeIndexTexture(index: Float32Array, width: number, height: number): THREE.DataTexture {
  const tex = new THREE.DataTexture(index, width, height, THREE.RedFormat, THREE.FloatType);
  tex.minFilter = tex.magFilter = THREE.NearestFilter;
  tex.generateMipmaps = false;
  tex.needsUpdate = true;
  return tex;
}

const TEXEL_VERTEX = /* glsl */ `
out vec2 vUv;
void main() {
  vUv = uv;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;

/**
 * Fragment code of a texel bake: texel (c, r) is centred at u = (c + 0.5) / W, v = 1 - (r + 0.5) / H; the pixel
 * blends its four nearest texels' exit radiance bilinearly (the CPU renderer's rule). `radiance` defines
 * `vec3 sampleRadiance(int s)`.
 */
function texelFragment(width: number, height: number, radiance: string, uniforms: string): string {
  return /* glsl */ `
precision highp float;
precision highp sampler2D;
uniform highp sampler2D uIndex;
uniform highp sampler2D uSampleAlbedo;
uniform float uAlbedoMul;
${uniforms}
in vec2 vUv;
layout(location = 0) out highp vec4 fragColor;
${FETCH}
${radiance}
vec3 radianceOf(int s) { return sampleRadiance(s) * mix(vec3(1.0), fetchTexel(uSampleAlbedo, s).rgb, uAlbedoMul); }
int indexAt(int x, int y) { return int(texelFetch(uIndex, ivec2(x, y), 0).r + 0.5); }
void main() {
  const int W = ${width}, H = ${height};
  float x = clamp(vUv.x * float(W) - 0.5, 0.0, float(W - 1));
  float y = clamp((1.0 - vUv.y) * float(H) - 0.5, 0.0, float(H - 1));
  int x0 = min(int(floor(x)), max(W - 2, 0)), y0 = min(int(floor(y)), max(H - 2, 0));
  float fx = x - float(x0), fy = y - float(y0);
  int x1 = min(x0 + 1, W - 1), y1 = min(y0 + 1, H - 1);
  vec3 c = (1.0 - fx) * (1.0 - fy) * radianceOf(indexAt(x0, y0)) + fx * (1.0 - fy) * radianceOf(indexAt(x1, y0))
         + (1.0 - fx) * fy * radianceOf(indexAt(x0, y1)) + fx * fy * radianceOf(indexAt(x1, y1));
  fragColor = vec4(c, 1.0);
}`;
}

/** Texel bake, uncompressed: per sample S RGBA texels of transfer, light weights as in fullTransferMaterial. */
export function fullTransferTexelMaterial(texelsPerVertex: number, transfer: THREE.DataTexture,
                                          index: THREE.DataTexture, albedo: THREE.DataTexture,
                                          width: number, height: number): THREE.ShaderMaterial {
  const S = texelsPerVertex;
  return new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3,
    uniforms: {
      uTransfer: { value: transfer }, uIndex: { value: index }, uSampleAlbedo: { value: albedo },
      uLW: { value: new Array(3 * S).fill(0).map(() => new THREE.Vector4()) }, uAlbedoMul: { value: 0 },
    },
    vertexShader: TEXEL_VERTEX,
    fragmentShader: texelFragment(width, height, /* glsl */ `
#define S ${S}
vec3 sampleRadiance(int s) {
  vec3 c = vec3(0.0);
  for (int j = 0; j < S; j++) {
    vec4 T = fetchTexel(uTransfer, s * S + j);
    c += vec3(dot(T, uLW[j]), dot(T, uLW[S + j]), dot(T, uLW[2 * S + j]));
  }
  return c;
}`, `uniform highp sampler2D uTransfer;\nuniform vec4 uLW[3 * ${S}];`),
  });
}

/**
 * Texel bake, compressed: per sample (1 + A) texels [cluster id, 0, 0, 0], then the weights by four; the
 * per-cluster constants as in compressedMaterial.
 */
export function compressedTexelMaterial(nAttr: number, records: THREE.DataTexture, constants: THREE.DataTexture,
                                        index: THREE.DataTexture, albedo: THREE.DataTexture,
                                        width: number, height: number): THREE.ShaderMaterial {
  const A = nAttr, NW = 4 * nAttr;
  return new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3,
    uniforms: {
      uRecords: { value: records }, uConst: { value: constants }, uIndex: { value: index },
      uSampleAlbedo: { value: albedo }, uAlbedoMul: { value: 0 },
    },
    vertexShader: TEXEL_VERTEX,
    fragmentShader: texelFragment(width, height, /* glsl */ `
vec3 sampleRadiance(int s) {
  int r = s * ${1 + A};
  int base = int(fetchTexel(uRecords, r).x + 0.5) * ${1 + NW};
  vec3 c = fetchTexel(uConst, base).rgb;
  for (int a = 0; a < ${A}; a++) {
    vec4 w = fetchTexel(uRecords, r + 1 + a);
    c += w.x * fetchTexel(uConst, base + 1 + 4 * a).rgb + w.y * fetchTexel(uConst, base + 2 + 4 * a).rgb
       + w.z * fetchTexel(uConst, base + 3 + 4 * a).rgb + w.w * fetchTexel(uConst, base + 4 + 4 * a).rgb;
  }
  return c;
}`, `uniform highp sampler2D uRecords;\nuniform highp sampler2D uConst;`),
  });
}
