// three-prt: spherical harmonics of the PRT lighting (moved here from prtkit's viewer, one implementation for both).
// Real spherical harmonics in prtkit's convention (docs/conventions.md): orthonormal, Condon-Shortley phase
// included (as DirectX XMSHEvalDirection), index l*l + l + m, "order" = number of bands.
// Coefficient arrays are flat Float64Array of order^2 * 3 (SH index major, RGB minor), matching Python's
// (order**2, 3) float64 lighting arrays.

/** Number of coefficients of an order-`order` SH expansion. */
export const nCoeffs = (order: number): number => order * order;

/**
 * Evaluate every basis function at the unit direction (x, y, z) into `out` (length order^2).
 *
 * Y_lm = sqrt(2) K_lm P~_l^|m|(z) Re/Im((x + i y)^|m|), with P~ = P_l^m / sin^m(theta) from the standard
 * three-term recurrence (Condon-Shortley phase in P_m^m = (-1)^m (2m-1)!!), so no trigonometry is needed.
 */
export function evalSH(x: number, y: number, z: number, order: number, out?: Float64Array): Float64Array {
  const n2 = order * order;
  const res = out ?? new Float64Array(n2);
  const len = Math.hypot(x, y, z);
  if (!(len > 0)) throw new Error('evalSH: zero or NaN direction');
  x /= len; y /= len; z /= len;
  let cr = 1, ci = 0; // (x + i y)^m
  let pmm = 1; // P~_m^m
  for (let m = 0; m < order; m++) {
    if (m > 0) {
      pmm *= -(2 * m - 1);
      const nr = cr * x - ci * y; ci = cr * y + ci * x; cr = nr;
    }
    let pPrev2 = 0, pPrev1 = 0; // P~_{l-2}^m, P~_{l-1}^m
    for (let l = m; l < order; l++) {
      let p: number;
      if (l === m) p = pmm;
      else if (l === m + 1) p = z * (2 * m + 1) * pmm;
      else p = ((2 * l - 1) * z * pPrev1 - (l + m - 1) * pPrev2) / (l - m);
      pPrev2 = pPrev1; pPrev1 = p;
      // K_lm = sqrt((2l+1)/(4 pi) * (l-m)!/(l+m)!)
      let ratio = 1;
      for (let k = l - m + 1; k <= l + m; k++) ratio /= k;
      const K = Math.sqrt((2 * l + 1) / (4 * Math.PI) * ratio);
      if (m === 0) res[l * l + l] = K * p;
      else {
        res[l * l + l + m] = Math.SQRT2 * K * p * cr;
        res[l * l + l - m] = Math.SQRT2 * K * p * ci;
      }
    }
  }
  return res;
}

/** A 3x3 rotation as row-major nine numbers: R[3*i + j]. */
export type Mat3 = ArrayLike<number>;

/**
 * Block-diagonal SH rotation matrices (one (2l+1)^2 block per band) for the 3x3 rotation R, by the
 * Ivanic-Ruedenberg recurrence (J. Phys. Chem. 100, 6342 (1996); errata 102, 9099 (1998)).
 *
 * Rotating coefficients c by R gives the coefficients of g(d) = f(R^T d) (prtkit's convention):
 * c'_l = D_l c_l. Band 1 is the permuted rotation with the Condon-Shortley signs: D1_ij = s_i s_j R[p_i][p_j],
 * p = (y, z, x), s = (-1, +1, -1).
 */
export function shRotationBlocks(R: Mat3, order: number): Float64Array[] {
  const blocks: Float64Array[] = [Float64Array.of(1)];
  if (order < 2) return blocks;
  const p = [1, 2, 0];
  const s = [-1, 1, -1];
  const r1 = new Float64Array(9);
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) r1[3 * i + j] = s[i] * s[j] * R[3 * p[i] + p[j]];
  blocks.push(r1);
  // r1 indexed by (i, j) in -1..1
  const R1 = (i: number, j: number) => r1[3 * (i + 1) + (j + 1)];
  for (let l = 2; l < order; l++) {
    const prev = blocks[l - 1];
    const w1 = 2 * l - 1; // width of prev
    const M = (a: number, b: number) => prev[(a + l - 1) * w1 + (b + l - 1)];
    const P = (i: number, a: number, b: number): number => {
      if (b === l) return R1(i, 1) * M(a, l - 1) - R1(i, -1) * M(a, -l + 1);
      if (b === -l) return R1(i, 1) * M(a, -l + 1) + R1(i, -1) * M(a, l - 1);
      return R1(i, 0) * M(a, b);
    };
    const w = 2 * l + 1;
    const D = new Float64Array(w * w);
    for (let m = -l; m <= l; m++) {
      for (let n = -l; n <= l; n++) {
        const d0 = m === 0 ? 1 : 0;
        const am = Math.abs(m);
        const denom = Math.abs(n) === l ? (2 * l) * (2 * l - 1) : (l + n) * (l - n);
        const u = Math.sqrt((l + m) * (l - m) / denom);
        const v = 0.5 * Math.sqrt((1 + d0) * (l + am - 1) * (l + am) / denom) * (1 - 2 * d0);
        const ww = -0.5 * Math.sqrt((l - am - 1) * (l - am) / denom) * (1 - d0);
        let val = 0;
        if (u !== 0) val += u * P(0, m, n);
        if (v !== 0) {
          let V: number;
          if (m === 0) V = P(1, 1, n) + P(-1, -1, n);
          else if (m > 0) V = P(1, m - 1, n) * Math.sqrt(1 + (m === 1 ? 1 : 0)) - P(-1, -m + 1, n) * (m === 1 ? 0 : 1);
          else V = P(1, m + 1, n) * (m === -1 ? 0 : 1) + P(-1, -m - 1, n) * Math.sqrt(1 + (m === -1 ? 1 : 0));
          val += v * V;
        }
        if (ww !== 0) {
          let W: number;
          if (m > 0) W = P(1, m + 1, n) + P(-1, -m - 1, n);
          else W = P(1, m - 1, n) - P(-1, -m + 1, n);
          val += ww * W;
        }
        D[(m + l) * w + (n + l)] = val;
      }
    }
    blocks.push(D);
  }
  return blocks;
}

/**
 * Rotate RGB coefficients (flat, order^2 * channels, SH index major) by R: result describes g(d) = f(R^T d).
 */
export function rotateSH(coeffs: ArrayLike<number>, R: Mat3, order: number, channels = 3,
                         out?: Float64Array): Float64Array {
  const res = out ?? new Float64Array(order * order * channels);
  const blocks = shRotationBlocks(R, order);
  for (let l = 0; l < order; l++) {
    const D = blocks[l];
    const w = 2 * l + 1;
    const o = l * l;
    for (let i = 0; i < w; i++) {
      for (let k = 0; k < channels; k++) {
        let acc = 0;
        for (let j = 0; j < w; j++) acc += D[i * w + j] * coeffs[(o + j) * channels + k];
        res[(o + i) * channels + k] = acc;
      }
    }
  }
  return res;
}

/**
 * Project an equirectangular RGB radiance image (row 0 at the top, three.js mapping) onto SH:
 * c_i = sum_pixels L(d) Y_i(d) dOmega, dOmega = (2 pi / W)(pi / H) cos(e) (midpoint rule in (phi, e)).
 * Pixel (c, r) centre: u = (c+0.5)/W, v = (r+0.5)/H, phi = 2 pi (u - 0.5), e = pi (0.5 - v),
 * d = (cos e cos phi, sin e, cos e sin phi). `rgb` holds width*height*stride floats.
 */
export function projectEquirect(rgb: ArrayLike<number>, width: number, height: number, order: number,
                                stride = 3): Float64Array {
  const n2 = order * order;
  const acc = new Float64Array(n2 * 3);
  const Y = new Float64Array(n2);
  const dA = (2 * Math.PI / width) * (Math.PI / height);
  for (let r = 0; r < height; r++) {
    const e = Math.PI * (0.5 - (r + 0.5) / height);
    const ce = Math.cos(e), se = Math.sin(e);
    const dw = dA * ce;
    for (let c = 0; c < width; c++) {
      const phi = 2 * Math.PI * ((c + 0.5) / width - 0.5);
      evalSH(ce * Math.cos(phi), se, ce * Math.sin(phi), order, Y);
      const o = (r * width + c) * stride;
      const R = rgb[o] * dw, G = rgb[o + 1] * dw, B = rgb[o + 2] * dw;
      for (let i = 0; i < n2; i++) {
        acc[3 * i] += R * Y[i]; acc[3 * i + 1] += G * Y[i]; acc[3 * i + 2] += B * Y[i];
      }
    }
  }
  return acc;
}

/** Row-major 3x3 product a * b. */
export function mat3Mul(a: Mat3, b: Mat3): number[] {
  const r = new Array<number>(9).fill(0);
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) {
    let s = 0;
    for (let k = 0; k < 3; k++) s += a[3 * i + k] * b[3 * k + j];
    r[3 * i + j] = s;
  }
  return r;
}

/** Row-major rotation by `angle` radians about the unit axis (x, y, z) (Rodrigues). */
export function axisAngle(x: number, y: number, z: number, angle: number): number[] {
  const c = Math.cos(angle), s = Math.sin(angle), t = 1 - c;
  return [t * x * x + c, t * x * y - s * z, t * x * z + s * y,
          t * x * y + s * z, t * y * y + c, t * y * z - s * x,
          t * x * z - s * y, t * y * z + s * x, t * z * z + c];
}

/** Row-major 3x3 rotation matrix of the unit quaternion (x, y, z, w). */
export function quaternionToMat3(x: number, y: number, z: number, w: number): number[] {
  const n = Math.hypot(x, y, z, w) || 1;
  x /= n; y /= n; z /= n; w /= n;
  return [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
          2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
          2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)];
}

/**
 * prtkit radiance coefficients (9 * 3, SH index major) from three.js SphericalHarmonics3 coefficients
 * (`LightProbe.sh.coefficients`, times its intensity). three.js's basis (`getBasisAt`) has no Condon-Shortley
 * phase, so coefficients with odd m change sign; the frame (+Y up, right-handed) is the same
 * (prtkit.sh.conventions.from_threejs_sh3).
 */
export function fromThreeSH3(coefficients: ArrayLike<{ x: number; y: number; z: number }>, scale = 1): Float64Array {
  const out = new Float64Array(27);
  for (let l = 0, i = 0; l < 3; l++) {
    for (let m = -l; m <= l; m++, i++) {
      const s = (Math.abs(m) % 2 === 1 ? -1 : 1) * scale;
      const c = coefficients[i];
      out[3 * i] = s * c.x; out[3 * i + 1] = s * c.y; out[3 * i + 2] = s * c.z;
    }
  }
  return out;
}
