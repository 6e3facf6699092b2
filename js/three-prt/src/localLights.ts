// Light maps of local lights through the CPCA shader (prtkit docs/lights.md, prtkit.viewer.payload_lights).
//
// The light-map shader is the compressed PRT shader: per cluster c_kj = sum_l B_kj[l] . s_l (the N lights'
// RGB scales s_l) where PRT has c_kj = sum_i B_kj[i] . L_i (SH coefficients L_i). So N maps travel as a
// compressed transfer of "order" n = ceil(sqrt(N)), padded with zero maps to n^2, and this vector of the
// scales takes the place of the SH light in `PRTShading.update` (it is never rotated).

/** The compressed transfer's "order" for N light maps: the smallest n with n^2 >= N. */
export function lightMapOrder(nLights: number): number {
  return Math.max(1, Math.ceil(Math.sqrt(nLights) - 1e-9));
}

/**
 * The "light" vector (order^2 * 3, map index major, RGB minor) of per-light RGB scales: `scales[l]` is
 * [s] (grey) or [r, g, b], multiplying light l's baked emission; lights past `scales` and the padding are 0.
 */
export function lightMapVector(scales: ArrayLike<number>[], order: number): Float64Array {
  const v = new Float64Array(order * order * 3);
  for (let l = 0; l < scales.length && l < order * order; l++) {
    const s = scales[l];
    for (let c = 0; c < 3; c++) v[3 * l + c] = s.length >= 3 ? s[c] : s[0];
  }
  return v;
}
