#version 300 es
// prtkit: CPCA-compressed PRT, per-vertex exit radiance (docs/shaders.md). GLSL ES 3.00 (WebGL2).
// This is three-prt's compressed PRT shader (js/three-prt/src/PRTMaterial.ts, compressedShading; the prtkit viewer
// uses the same) with the attribute names of the .glb export.
//
//   L_o = (M_k . L) + sum_j w_j (B_kj . L)          (Sloan, Hall, Hart, Snyder 2003; the talk's PRT shader)
//
// The CPU computes, each time the light changes, per cluster k the RGB constants
//   uConst texel k*(1+NW) + 0     = M_k . L      = sum_i M_k[c(ch), i] L[i, ch]
//   uConst texel k*(1+NW) + 1 + j = B_kj . L     (zero for j >= N)
// in an RGBA32F texture of TEX_WIDTH texels per row. Per vertex only the cluster id and the weights travel.
// int16 weights: bind the attribute normalized (q / 32767); the scale is folded into the basis by prtkit.
precision highp float;
precision highp sampler2D;

#ifndef NW
#define NW 8              // 4 * number of _PRT_WEIGHTS attributes
#endif
#define TEX_WIDTH 4096

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform highp sampler2D uConst;   // per-cluster constants
uniform float uAlbedoMul;         // 1 when the bake keeps albedo apart (albedoApplied false), else 0

in vec3 POSITION;
in vec3 COLOR_0;                  // albedo
in float _PRT_CLUSTER;
in vec4 _PRT_WEIGHTS0;
#if NW > 4
in vec4 _PRT_WEIGHTS1;
#endif

out vec3 vRadiance;

vec4 fetchTexel(int t) { return texelFetch(uConst, ivec2(t % TEX_WIDTH, t / TEX_WIDTH), 0); }

void main() {
  float w[NW];
  w[0] = _PRT_WEIGHTS0.x; w[1] = _PRT_WEIGHTS0.y; w[2] = _PRT_WEIGHTS0.z; w[3] = _PRT_WEIGHTS0.w;
#if NW > 4
  w[4] = _PRT_WEIGHTS1.x; w[5] = _PRT_WEIGHTS1.y; w[6] = _PRT_WEIGHTS1.z; w[7] = _PRT_WEIGHTS1.w;
#endif
  int base = int(_PRT_CLUSTER + 0.5) * (1 + NW);
  vec3 c = fetchTexel(base).rgb;                                    // M_k . L
  for (int j = 0; j < NW; j++) c += w[j] * fetchTexel(base + 1 + j).rgb;   // w_j (B_kj . L)
  vRadiance = c * mix(vec3(1.0), COLOR_0, uAlbedoMul);
  gl_Position = projectionMatrix * modelViewMatrix * vec4(POSITION, 1.0);
}
