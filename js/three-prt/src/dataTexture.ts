// Float data textures that carry per-vertex, per-sample and per-cluster records to the PRT shaders.
import * as THREE from 'three';

/** Width in texels of every data texture (rows wrap): 4096 keeps 1M-vertex order-6 RGB bakes under 8192 rows. */
export const TEX_WIDTH = 4096;

/** GLSL: texel `t` of a data texture whose rows wrap at TEX_WIDTH. */
export const FETCH_GLSL = /* glsl */ `
vec4 prtFetch(highp sampler2D tex, int t) { return texelFetch(tex, ivec2(t % ${TEX_WIDTH}, t / ${TEX_WIDTH}), 0); }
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

/** Single-channel float texture of the (H, W) sample index of every texel of a texel bake (gutters filled). */
export function makeIndexTexture(index: Float32Array, width: number, height: number): THREE.DataTexture {
  const tex = new THREE.DataTexture(index, width, height, THREE.RedFormat, THREE.FloatType);
  tex.minFilter = tex.magFilter = THREE.NearestFilter;
  tex.generateMipmaps = false;
  tex.needsUpdate = true;
  return tex;
}
