#version 300 es
// prtkit: glossy PRT from CPCA-compressed transfer matrices, per-vertex exit radiance toward the eye
// (docs/shaders.md, docs/exports.md "Glossy glTF"). GLSL ES 3.00 (WebGL2). The same sums as three-prt's
// GlossyPRTMaterial (js/three-prt/src/GlossyPRTMaterial.ts) and prtkit.render.glossy, with the attribute names of
// the .glb export (PRTKIT_glossy_transfer):
//
//   L_in[o] = (M_k l)_o + sum_j w_j (B_kj l)_o                     incident radiance SH, order ORDER_OUT
//   L_o     = COLOR_0 sum_o uDiffuseZH[l(o)] Y_o(n) L_in[o]  +  F sum_o uLobeZH[b][l(o)] Y_o(R) L_in[o]
//   R = 2 (n.v) n - v,  F = (F0 + (1 - F0)(1 - n.v)^5) / F0 for F0 = uLobeF0[b] > 0, else 1
//
// The CPU computes, each time the light changes, the RGB constants
//   uConst texel (k (1 + N) + j) ORDER_OUT^2 + o = (A_kj l)_o,  A_k0 = M_k, A_kj = B_k(j-1)  (prtkit.export.shading
//   .matrix_constants), in an RGBA32F texture of TEX_WIDTH texels per row.
// SH: prtkit's convention (real orthonormal, Condon-Shortley phase, index l*l + l + m) of world directions.
precision highp float;
precision highp sampler2D;

#ifndef ORDER_OUT
#define ORDER_OUT 6       // the extension's orderOut
#endif
#ifndef N
#define N 8               // the extension's vectors
#endif
#ifndef MAX_LOBES
#define MAX_LOBES 8       // >= the number of the extension's lobes
#endif
#define NW (4 * ((N + 3) / 4))
#define NO (ORDER_OUT * ORDER_OUT)
#define TEX_WIDTH 4096

uniform mat4 modelMatrix;         // the mesh's world transform (rigid)
uniform mat4 viewProjectionMatrix;
uniform vec3 uEye;                // camera position, world space
uniform highp sampler2D uConst;   // per-cluster constants
uniform float uDiffuseZH[ORDER_OUT];
uniform float uLobeZH[MAX_LOBES * ORDER_OUT];
uniform float uLobeF0[MAX_LOBES];

in vec3 POSITION;
in vec3 NORMAL;
in vec3 COLOR_0;                  // albedo
in float _PRT_CLUSTER;
in float _PRT_LOBE;
in vec4 _PRT_WEIGHTS0;
#if N > 4
in vec4 _PRT_WEIGHTS1;
#endif
#if N > 8
in vec4 _PRT_WEIGHTS2;
#endif
#if N > 12
in vec4 _PRT_WEIGHTS3;
#endif

out vec3 vRadiance;

vec4 fetchTexel(int t) { return texelFetch(uConst, ivec2(t % TEX_WIDTH, t / TEX_WIDTH), 0); }

// Y_lm(d), l < ORDER_OUT, by the recurrence of prtkit.sh.basis (Sloan, JCGT 2013).
void shEval(vec3 d, out float Y[NO]) {
  float c = 1.0, s = 0.0, pmm = 0.28209479177387814;
  for (int m = 0; m < ORDER_OUT; ++m) {
    if (m > 0) {
      float cn = d.x * c - d.y * s;
      s = d.x * s + d.y * c;
      c = cn;
      pmm *= -sqrt((2.0 * float(m) + 1.0) / (2.0 * float(m)));
    }
    float k = (m == 0) ? 1.0 : 1.4142135623730951;
    float p2 = 0.0, p1 = 0.0;
    for (int l = m; l < ORDER_OUT; ++l) {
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

void main() {
  float w[NW];
  w[0] = _PRT_WEIGHTS0.x; w[1] = _PRT_WEIGHTS0.y; w[2] = _PRT_WEIGHTS0.z; w[3] = _PRT_WEIGHTS0.w;
#if N > 4
  w[4] = _PRT_WEIGHTS1.x; w[5] = _PRT_WEIGHTS1.y; w[6] = _PRT_WEIGHTS1.z; w[7] = _PRT_WEIGHTS1.w;
#endif
#if N > 8
  w[8] = _PRT_WEIGHTS2.x; w[9] = _PRT_WEIGHTS2.y; w[10] = _PRT_WEIGHTS2.z; w[11] = _PRT_WEIGHTS2.w;
#endif
#if N > 12
  w[12] = _PRT_WEIGHTS3.x; w[13] = _PRT_WEIGHTS3.y; w[14] = _PRT_WEIGHTS3.z; w[15] = _PRT_WEIGHTS3.w;
#endif
  vec4 pw = modelMatrix * vec4(POSITION, 1.0);
  vec3 n = normalize(mat3(modelMatrix) * NORMAL);
  vec3 v = normalize(uEye - pw.xyz);
  float nv = dot(n, v);
  vec3 R = normalize(2.0 * nv * n - v);
  float Yn[NO], YR[NO];
  shEval(n, Yn);
  shEval(R, YR);
  int lobe = int(_PRT_LOBE + 0.5);
  int base = int(_PRT_CLUSTER + 0.5) * (1 + N) * NO;
  vec3 d = vec3(0.0), s = vec3(0.0);
  for (int l = 0; l < ORDER_OUT; l++) {
    float cd = uDiffuseZH[l], cs = uLobeZH[lobe * ORDER_OUT + l];
    for (int o = l * l; o < (l + 1) * (l + 1); o++) {
      vec3 Lin = fetchTexel(base + o).rgb;                                   // (M_k l)_o
      for (int j = 0; j < N; j++) Lin += w[j] * fetchTexel(base + (1 + j) * NO + o).rgb;
      d += cd * Yn[o] * Lin;
      s += cs * YR[o] * Lin;
    }
  }
  float F0 = uLobeF0[lobe];
  if (F0 > 0.0) s *= (F0 + (1.0 - F0) * pow(1.0 - clamp(nv, 0.0, 1.0), 5.0)) / F0;
  vRadiance = COLOR_0 * d + s;
  gl_Position = viewProjectionMatrix * pw;
}
