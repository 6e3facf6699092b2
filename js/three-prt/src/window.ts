// three-prt: windowing (deringing) of projected SH lighting, the TypeScript twin of prtkit.sh.windowing
// (prtkit docs/conventions.md sec. 8, docs/lighting.md "Windowing for relighting").
//
// A probe with a small bright source truncated to a few bands rings: its reconstruction goes negative, and
// relighting shows the negative lobes as stains of the complementary colour. Scaling band l by a factor w_l
// that falls towards 0 at the cut-off trades sharpness for less ringing (Sloan, "Stupid Spherical Harmonics
// (SH) Tricks", GDC 2008, "Windowing"). With the width w in bands (default `order`):
//
//   Hanning:  w_l = (1 + cos(pi l / w)) / 2      for l < w, else 0
//   Lanczos:  w_l = sin(pi l / w) / (pi l / w)   for 0 < l < w, w_0 = 1, else 0
//
// The automatic window bisects t = 1 / width in [0, 1] (24 steps) for the gentlest Hanning window whose
// reconstruction is non-negative everywhere, one width shared by the three channels (colours stay in
// proportion); the minimum over the sphere is found by dense Fibonacci sampling (max(2000, 64 order^2)
// directions) and a local refinement of the lowest samples. A probe that does not ring is left as it is.
// Coefficients are flat (order^2 * 3, SH index major, RGB minor), as everywhere in three-prt.
import { evalSH } from './sh.js';

/** How projected lighting is windowed: 'auto' (the default), 'none', or a Hanning / Lanczos window of `width` bands. */
export type SHWindow = 'auto' | 'none' | { kind: 'hanning' | 'lanczos'; width?: number };

/** What `windowSH` did: the kind, the width in bands (null: no window was applied) and the lowest
 * reconstructed radiance over the sphere and the three channels, before and after. */
export interface WindowInfo { kind: 'auto' | 'none' | 'hanning' | 'lanczos'; width: number | null; minBefore: number; minAfter: number }

function checkWidth(order: number, width?: number): number {
  if (width === undefined) return order;
  if (!(Number.isFinite(width) && width > 0)) throw new Error(`three-prt: window width must be a positive number of bands, got ${width}`);
  return width;
}

function orderOf(coeffs: ArrayLike<number>, channels: number): number {
  const order = Math.round(Math.sqrt(coeffs.length / channels));
  if (order < 1 || order * order * channels !== coeffs.length) {
    throw new Error(`three-prt: ${coeffs.length} numbers are not order^2 * ${channels} SH coefficients`);
  }
  return order;
}

/** Hanning factors (order,): w_l = (1 + cos(pi l / width)) / 2 for l < width, else 0 (width default `order`). */
export function hanningWindow(order: number, width?: number): Float64Array {
  const w = checkWidth(order, width);
  const f = new Float64Array(order);
  for (let l = 0; l < order; l++) f[l] = l < w ? 0.5 * (1 + Math.cos(Math.PI * l / w)) : 0;
  return f;
}

/** Lanczos sigma factors (order,): sin(pi l / width) / (pi l / width) for l < width, 1 at l = 0, else 0. */
export function lanczosWindow(order: number, width?: number): Float64Array {
  const w = checkWidth(order, width);
  const f = new Float64Array(order);
  for (let l = 0; l < order; l++) {
    const x = Math.PI * l / w;
    f[l] = l >= w ? 0 : (l === 0 ? 1 : Math.sin(x) / x);
  }
  return f;
}

/** Scale band l of flat coefficients (order^2 * channels, SH index major) by factors[l]. */
export function applyWindow(coeffs: ArrayLike<number>, factors: ArrayLike<number>, channels = 3): Float64Array {
  const order = orderOf(coeffs, channels);
  if (factors.length !== order) throw new Error(`three-prt: ${factors.length} window factors for ${order} bands`);
  const out = new Float64Array(coeffs.length);
  for (let l = 0; l < order; l++) {
    for (let i = l * l; i < (l + 1) * (l + 1); i++) {
      for (let k = 0; k < channels; k++) out[i * channels + k] = coeffs[i * channels + k] * factors[l];
    }
  }
  return out;
}

/** Hanning factors of width 1 / t (t = 0: no window), the variable the automatic window bisects. */
function hannByT(order: number, t: number): Float64Array {
  const f = new Float64Array(order);
  for (let l = 0; l < order; l++) {
    const x = l * t;
    f[l] = x < 1 ? 0.5 * (1 + Math.cos(Math.PI * x)) : 0;
  }
  return f;
}

interface SampleBasis { n: number; dirs: Float64Array; Y: Float64Array }
const basisCache = new Map<number, SampleBasis>();

/** Near-uniform (Fibonacci) directions, dense enough for `order` (spacing << 1 / order), and Y there
 * (n * order^2, direction major); the same directions as prtkit.sh.windowing. */
function sampleBasis(order: number): SampleBasis {
  let b = basisCache.get(order);
  if (b) return b;
  const n = Math.max(2000, 64 * order * order);
  const n2 = order * order;
  const dirs = new Float64Array(3 * n);
  const Y = new Float64Array(n * n2);
  const row = new Float64Array(n2);
  for (let k = 0; k < n; k++) {
    const z = 1 - 2 * (k + 0.5) / n;
    const phi = Math.PI * (1 + Math.sqrt(5)) * (k + 0.5);
    const s = Math.sqrt(1 - z * z);
    dirs[3 * k] = s * Math.cos(phi); dirs[3 * k + 1] = s * Math.sin(phi); dirs[3 * k + 2] = z;
    evalSH(dirs[3 * k], dirs[3 * k + 1], z, order, row);
    Y.set(row, k * n2);
  }
  b = { n, dirs, Y };
  basisCache.set(order, b);
  return b;
}

/** Reconstruction of channel `ch` at direction (x, y, z) (need not be unit). */
function reconstruct(coeffs: ArrayLike<number>, order: number, channels: number, ch: number,
                     x: number, y: number, z: number, scratch: Float64Array): number {
  evalSH(x, y, z, order, scratch);
  let v = 0;
  for (let i = 0; i < order * order; i++) v += scratch[i] * coeffs[i * channels + ch];
  return v;
}

/** Local minimum of channel `ch` near the unit direction d0, by a compass search in the tangent plane at d0
 * (steps from the sample spacing down to 1e-9 rad): it needs no gradient, and the function is smooth. */
function refine(coeffs: ArrayLike<number>, order: number, channels: number, ch: number, d0: number[],
                h0: number, scratch: Float64Array): number {
  const [x, y, z] = d0;
  const a = Math.abs(x) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  let e1 = [y * a[2] - z * a[1], z * a[0] - x * a[2], x * a[1] - y * a[0]];
  const l1 = Math.hypot(e1[0], e1[1], e1[2]);
  e1 = e1.map((c) => c / l1);
  const e2 = [y * e1[2] - z * e1[1], z * e1[0] - x * e1[2], x * e1[1] - y * e1[0]];
  const at = (u: number, v: number) => reconstruct(coeffs, order, channels, ch, x + u * e1[0] + v * e2[0],
    y + u * e1[1] + v * e2[1], z + u * e1[2] + v * e2[2], scratch);
  let u = 0, v = 0, best = at(0, 0), h = h0;
  const moves = [[1, 0], [-1, 0], [0, 1], [0, -1], [1, 1], [-1, -1], [1, -1], [-1, 1]];
  while (h > 1e-9) {
    let moved = false;
    for (const [du, dv] of moves) {
      const val = at(u + h * du, v + h * dv);
      if (val < best) { best = val; u += h * du; v += h * dv; moved = true; break; }
    }
    if (!moved) h *= 0.5;
  }
  return best;
}

/**
 * Minimum over the sphere of the function each channel of `coeffs` reconstructs: the `candidates` lowest of
 * the dense samples, each refined locally; returns one value per channel.
 */
export function reconstructionMinimum(coeffs: ArrayLike<number>, channels = 3, candidates = 4): Float64Array {
  const order = orderOf(coeffs, channels);
  const n2 = order * order;
  const { n, dirs, Y } = sampleBasis(order);
  const out = new Float64Array(channels);
  const scratch = new Float64Array(n2);
  const h0 = Math.sqrt(4 * Math.PI / n);
  for (let ch = 0; ch < channels; ch++) {
    const vals = new Float64Array(n);
    for (let k = 0; k < n; k++) {
      let v = 0;
      for (let i = 0; i < n2; i++) v += Y[k * n2 + i] * coeffs[i * channels + ch];
      vals[k] = v;
    }
    const idx = Array.from(vals.keys()).sort((p, q) => vals[p] - vals[q]).slice(0, candidates);
    let best = Infinity;
    for (const k of idx) {
      const d = [dirs[3 * k], dirs[3 * k + 1], dirs[3 * k + 2]];
      best = Math.min(best, vals[k], order === 1 ? vals[k] : refine(coeffs, order, channels, ch, d, h0, scratch));
    }
    out[ch] = best;
  }
  return out;
}

/** Lowest value of the dense samples over all channels (a quick test before the refinement). */
function sampledMinimum(coeffs: ArrayLike<number>, order: number, channels: number): number {
  const n2 = order * order;
  const { n, Y } = sampleBasis(order);
  let m = Infinity;
  for (let k = 0; k < n; k++) {
    for (let ch = 0; ch < channels; ch++) {
      let v = 0;
      for (let i = 0; i < n2; i++) v += Y[k * n2 + i] * coeffs[i * channels + ch];
      if (v < m) m = v;
    }
  }
  return m;
}

/**
 * The gentlest Hanning window that makes the reconstruction non-negative (minimum >= -tol), one width for
 * all channels: bisection on t = 1 / width in [0, 1], `iterations` steps, keeping the non-negative end.
 * Returns the windowed coefficients and the width in bands (Infinity: no window was needed).
 */
export function autoWindow(coeffs: ArrayLike<number>, channels = 3, tol = 0, iterations = 24):
    { coefficients: Float64Array; width: number } {
  const order = orderOf(coeffs, channels);
  const ok = (t: number): boolean => {
    const w = applyWindow(coeffs, hannByT(order, t), channels);
    if (sampledMinimum(w, order, channels) < -tol) return false;
    return reconstructionMinimum(w, channels, 2).every((m) => m >= -tol);
  };
  if (ok(0)) return { coefficients: Float64Array.from(coeffs), width: Infinity };
  let lo = 0, hi = 1; // lo rings; hi (width 1) keeps only the constant band
  for (let i = 0; i < iterations; i++) {
    const mid = 0.5 * (lo + hi);
    if (ok(mid)) hi = mid; else lo = mid;
  }
  return { coefficients: applyWindow(coeffs, hannByT(order, hi), channels), width: 1 / hi };
}

/**
 * Window RGB lighting coefficients (order^2 * 3) by `window` ('auto' by default, as prtkit's
 * relighting_coeffs): the one entry point of three-prt's projected probes.
 */
export function windowSH(coeffs: ArrayLike<number>, window: SHWindow = 'auto'): { coefficients: Float64Array; info: WindowInfo } {
  const order = orderOf(coeffs, 3);
  const minOf = (c: ArrayLike<number>) => Math.min(...reconstructionMinimum(c, 3));
  const minBefore = minOf(coeffs);
  if (window === 'none') {
    return { coefficients: Float64Array.from(coeffs), info: { kind: 'none', width: null, minBefore, minAfter: minBefore } };
  }
  let out: Float64Array;
  let width: number | null;
  let kind: WindowInfo['kind'];
  if (window === 'auto') {
    const r = autoWindow(coeffs);
    out = r.coefficients;
    width = Number.isFinite(r.width) ? r.width : null;
    kind = 'auto';
  } else if (typeof window === 'object' && (window.kind === 'hanning' || window.kind === 'lanczos')) {
    width = checkWidth(order, window.width);
    out = applyWindow(coeffs, window.kind === 'hanning' ? hanningWindow(order, width) : lanczosWindow(order, width));
    kind = window.kind;
  } else {
    throw new Error(`three-prt: window must be 'auto', 'none' or {kind: 'hanning' | 'lanczos', width}, got ${JSON.stringify(window)}`);
  }
  return { coefficients: out, info: { kind, width, minBefore, minAfter: minOf(out) } };
}
