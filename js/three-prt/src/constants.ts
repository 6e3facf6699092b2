// The CPU half of the talk's PRT shader: what the light contributes per cluster (compressed transfer) or per
// transfer float (full transfer), recomputed once per light change and uploaded as a texture or uniforms.
import type * as THREE from 'three';

/**
 * The per-cluster constants of the CPCA shader for light L (order^2 x 3, SH index major):
 * texel k*(1+NW) + 0 = M_k . L, texel k*(1+NW) + 1 + j = scale_kj (B_kj . L), per RGB channel.
 * `basis` is (K, 1+N, c, n2) float32 with the mean at j = 0 (the glTF table layout); `scale` (K, N) or null.
 */
export function fillClusterConstants(out: Float32Array, basis: ArrayLike<number>, scale: ArrayLike<number> | null,
                                     K: number, N: number, NW: number, channels: number,
                                     light: ArrayLike<number>, order: number): void {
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

/**
 * Light weights of the full-transfer shader: W[k*S + j][q] = L[i, k] where float 4j+q of the vertex record is
 * channel ch, coefficient i, and ch == k (RGB transfer) or the record is monochrome (c == 1).
 */
export function fillLightWeights(uLW: THREE.Vector4[], light: ArrayLike<number>, order: number,
                                 channels: number): void {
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
