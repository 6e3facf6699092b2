// Parameterised models (the talk's "Parameterized Models"; prtkit docs/params.md): a vertex carries a few
// intuitive parameters and its LDPRT lobes are made from them whenever an artist's value changes, then shaded by
// LDPRTMaterial (one implementation of the lobe formula, the LDPRT chunks).
//
//   translucency (prtkit.params.translucency.TranslucencyModel): per vertex a thickness d (mm), times a scale;
//     two zonal lobes per channel, front about n and back about -n, from a table over thickness interpolated
//     linearly in log d and held constant beyond its ends:  t(d) = zh(z_front(d), n) + zh(z_back(d), -n)   (1)
//   wrinkles (prtkit.params.wrinkles.WrinkleTexture): per vertex a phase and an amplitude; a bilinear lookup in
//     an R_a x R_p texture (phase texel centres at (k + 1/2) / R_p, wrapping; amplitude rows at A_max r / (R_a - 1))
//     gives DC + linear terms and N lobes (theta, phi_a, z_0..) in the wrinkle frame [t, n, t x n].
//
// Lobes are made on the CPU (a few ms for 30k vertices) into the coefficient texture and the ldprtAxis
// attributes; the shading runs in the vertex shader.
import * as THREE from 'three';
import { LDPRTMaterial, ldprtShading, ldprtTexelsPerVertex, type LDPRTModel } from './LDPRTMaterial.js';

/** A translucency table: thicknessMm (k), front and back (k * channels * order, thickness major). */
export interface TranslucencyTable {
  kind: 'translucency'; order: number; channels: number;
  thicknessMm: ArrayLike<number>; front: ArrayLike<number>; back: ArrayLike<number>;
}

/** A wrinkle texture: linear (ra * rp * 4), lobes (ra * rp * lobes * (2 + order)), amplitude rows first. */
export interface WrinkleTable {
  kind: 'wrinkles'; order: number; ra: number; rp: number; lobes: number; amplitudeMax: number;
  linear: ArrayLike<number>; lobeParams: ArrayLike<number>;
}

export type ParamsTable = TranslucencyTable | WrinkleTable;

/** The (log-thickness) interpolation of eq. (1): index j and weight w between table rows j and j + 1. */
export function thicknessTap(x: ArrayLike<number>, d: number): [number, number] {
  const k = x.length;
  const q = Math.min(Math.max(Math.log(Math.max(d, 1e-300)), x[0]), x[k - 1]);
  let j = 0;
  while (j < k - 2 && x[j + 1] < q) j++;
  return [j, (q - x[j]) / (x[j + 1] - x[j])];
}

/** The four texels and weights of the bilinear lookup at (phase, amplitude) (prtkit bilinear_weights). */
export function wrinkleTaps(t: Pick<WrinkleTable, 'ra' | 'rp' | 'amplitudeMax'>, phase: number, amplitude: number):
    [number[], number[]] {
  const u = (phase - Math.floor(phase)) * t.rp - 0.5;
  const k = Math.floor(u), fu = u - k;
  const k0 = ((k % t.rp) + t.rp) % t.rp, k1 = (k0 + 1) % t.rp;
  const v = Math.min(Math.max(amplitude / t.amplitudeMax, 0), 1) * (t.ra - 1);
  const r0 = Math.min(Math.floor(v), t.ra - 2), fv = v - r0;
  return [[r0 * t.rp + k0, r0 * t.rp + k1, (r0 + 1) * t.rp + k0, (r0 + 1) * t.rp + k1],
    [(1 - fu) * (1 - fv), fu * (1 - fv), (1 - fu) * fv, fu * fv]];
}

function lobeCount(t: ParamsTable): number { return t.kind === 'translucency' ? 2 : t.lobes; }

/** A unit vector perpendicular to n (the tangent a translucency vertex's frame needs; its lobes lie along +-n). */
function perpendicular(x: number, y: number, z: number): [number, number, number] {
  const [a, b, c] = Math.abs(x) < 0.9 ? [0, -z, y] : [z, 0, -x];          // e_x cross n, or e_y cross n
  const l = Math.hypot(a, b, c) || 1;
  return [a / l, b / l, c / l];
}

/**
 * The lobes of a parameterised model on a mesh, as an LDPRTMaterial and the geometry's LDPRT attributes.
 * `geometry` has position and normal (and, for wrinkles, `inputs.tangents`, the direction of increasing phase);
 * `set(value)` remakes every vertex's lobes: the thickness scale (translucency) or the amplitude (wrinkles, times
 * `inputs.falloff`).
 */
export class ParamsLobes {
  readonly material: LDPRTMaterial;
  readonly model: LDPRTModel;
  value = NaN;
  /** Milliseconds the last `set` took. */
  updateMs = 0;
  private readonly axes: THREE.BufferAttribute[] = [];
  /** Wrinkles: the slider value times the falloff, per vertex (reused between moves). */
  private amplitudes: Float32Array | null = null;

  constructor(readonly table: ParamsTable, readonly geometry: THREE.BufferGeometry,
              readonly inputs: { thickness?: ArrayLike<number>; phase?: ArrayLike<number>; falloff?: ArrayLike<number>; tangents?: ArrayLike<number> },
              parameters: THREE.MeshStandardMaterialParameters = {}) {
    const n = geometry.getAttribute('position').count, lobes = lobeCount(table);
    const wrinkles = table.kind === 'wrinkles';
    const info = { order: table.order, lobes, channels: wrinkles ? 1 : table.channels, explicitLinear: wrinkles };
    const need = wrinkles ? ['phase', 'falloff', 'tangents'] : ['thickness'];
    for (const k of need) {
      const a = (inputs as Record<string, ArrayLike<number> | undefined>)[k];
      if (!a || a.length !== n * (k === 'tangents' ? 3 : 1)) throw new Error(`three-prt: ParamsLobes needs ${k} for ${n} vertices`);
    }
    this.model = { ...info, albedoApplied: !wrinkles, vertices: n, coefficients: new Float32Array(n * ldprtTexelsPerVertex(info) * 4) };
    const nrm = geometry.getAttribute('normal');
    const tan = new Float32Array(4 * n);
    for (let v = 0; v < n; v++) {
      const t = wrinkles ? [inputs.tangents![3 * v], inputs.tangents![3 * v + 1], inputs.tangents![3 * v + 2]]
        : perpendicular(nrm.getX(v), nrm.getY(v), nrm.getZ(v));
      tan.set([t[0], t[1], t[2], 1], 4 * v);
    }
    geometry.setAttribute('ldprtTangent', new THREE.BufferAttribute(tan, 4));
    for (let k = 0; k < lobes; k++) {
      const a = new THREE.BufferAttribute(new Float32Array(3 * n), 3);
      if (!wrinkles) for (let v = 0; v < n; v++) a.setZ(v, k === 0 ? 1 : -1);    // +-n in the tangent frame
      if (wrinkles) a.setUsage(THREE.DynamicDrawUsage);
      geometry.setAttribute(`ldprtAxis${k}`, a);
      this.axes.push(a);
    }
    // no colour attribute: the albedo is `color` alone (PRTMaterial defaults to vertex colours)
    this.material = new LDPRTMaterial(ldprtShading(this.model, 'full'), !wrinkles, { vertexColors: false, ...parameters });
  }

  /** Remake the lobes for a thickness scale (translucency) or an amplitude (wrinkles). */
  set(value: number): void {
    if (!Number.isFinite(value) || value < 0) throw new Error(`three-prt: the parameter must be finite and >= 0, got ${value}`);
    const t0 = performance.now();
    const coef = this.material.prt.uniforms.uCoef.value as THREE.DataTexture;
    const out = coef.image.data as Float32Array;
    if (this.table.kind === 'translucency') this.translucency(this.table, value, out);
    else {
      const fall = this.inputs.falloff!, amp = this.amplitudes ??= new Float32Array(this.model.vertices);
      for (let v = 0; v < amp.length; v++) amp[v] = value * fall[v];
      this.wrinkles(this.table, amp, out);
    }
    coef.needsUpdate = true;
    this.value = value;
    this.updateMs = performance.now() - t0;
  }

  /**
   * Wrinkles: remake the lobes for one amplitude per vertex (wavelengths; e.g. from how much a deforming mesh
   * compresses locally, prtkit compression_amplitude), in place of the slider value times the falloff.
   * `value` becomes the largest of them.
   */
  setAmplitudes(amplitudes: ArrayLike<number>): void {
    if (this.table.kind !== 'wrinkles') throw new Error('three-prt: per-vertex amplitudes are for a wrinkle table');
    if (amplitudes.length !== this.model.vertices) throw new Error(`three-prt: ${amplitudes.length} amplitudes for ${this.model.vertices} vertices`);
    const t0 = performance.now();
    const coef = this.material.prt.uniforms.uCoef.value as THREE.DataTexture;
    let top = 0;
    for (let v = 0; v < amplitudes.length; v++) {
      const a = amplitudes[v];
      if (!Number.isFinite(a) || a < 0) throw new Error(`three-prt: amplitude ${a} at vertex ${v} must be finite and >= 0`);
      top = Math.max(top, a);
    }
    this.wrinkles(this.table, amplitudes, coef.image.data as Float32Array);
    coef.needsUpdate = true;
    this.value = top;
    this.updateMs = performance.now() - t0;
  }

  private translucency(t: TranslucencyTable, scale: number, out: Float32Array) {
    const { order, channels: C } = t, NJ = Math.ceil(order / 4), NT = 2 * C * NJ;
    const x = Array.from(t.thicknessMm, Math.log), d = this.inputs.thickness!;
    for (let v = 0; v < this.model.vertices; v++) {
      const [j, w] = thicknessTap(x, d[v] * scale);
      for (let k = 0; k < 2; k++) {
        const tab = k === 0 ? t.front : t.back;
        for (let ch = 0; ch < C; ch++) {
          const a = (j * C + ch) * order, b = ((j + 1) * C + ch) * order, o = (v * NT + (k * C + ch) * NJ) * 4;
          for (let l = 0; l < order; l++) out[o + l] = (1 - w) * tab[a + l] + w * tab[b + l];
        }
      }
    }
  }

  private wrinkles(t: WrinkleTable, amplitude: ArrayLike<number>, out: Float32Array) {
    const { order, lobes: N } = t, NJ = Math.ceil(order / 4), NT = N * NJ + 1, P = 2 + order;
    const ph = this.inputs.phase!;
    const lin = [0, 0, 0, 0], par = new Float64Array(N * P);
    for (let v = 0; v < this.model.vertices; v++) {
      const [idx, wt] = wrinkleTaps(t, ph[v], amplitude[v]);
      lin.fill(0); par.fill(0);
      for (let q = 0; q < 4; q++) {
        const s = idx[q], w = wt[q];
        for (let i = 0; i < 4; i++) lin[i] += w * t.linear[4 * s + i];
        for (let i = 0; i < N * P; i++) par[i] += w * t.lobeParams[N * P * s + i];
      }
      for (let k = 0; k < N; k++) {
        const th = par[k * P], pa = par[k * P + 1], o = (v * NT + k * NJ) * 4;
        // wrinkle frame (x = t, y = n, z = t x n) to the LDPRT tangent frame (t, n x t, n): (x, -z, y)
        this.axes[k].setXYZ(v, Math.sin(th) * Math.cos(pa), -Math.cos(th), Math.sin(th) * Math.sin(pa));
        for (let l = 0; l < 4 * NJ; l++) out[o + l] = l < order ? par[k * P + 2 + l] : 0;
      }
      // band 1 as the vector w = (-t_11, -t_1-1, t_10) (prtkit band1_to_vector), turned like the axes
      const o = (v * NT + N * NJ) * 4;
      out[o] = lin[0]; out[o + 1] = lin[2]; out[o + 2] = -lin[1]; out[o + 3] = lin[3];
    }
    for (const a of this.axes) a.needsUpdate = true;
  }

  dispose(): void { this.material.prt.dispose?.(); this.material.dispose(); }
}
