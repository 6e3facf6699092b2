// The light of every PRT mesh: radiance SH coefficients (or a three.js LightProbe, or a projected .hdr) and a
// rotation. Each change rotates the coefficients once and refreshes the constants of every PRT material it
// serves; nothing is done per frame.
import * as THREE from 'three';
import { projectHDR, type ProjectedHDR } from './hdr.js';
import { PRTMaterial } from './PRTMaterial.js';
import { fromThreeSH3, quaternionToMat3, rotateSH } from './sh.js';
import type { SHWindow } from './window.js';

/** SH coefficients as a flat array (order^2 * 3, SH index major, RGB minor) or as order^2 rows of [r, g, b]. */
export type SHCoefficients = ArrayLike<number> | ArrayLike<ArrayLike<number>>;

function flatten(sh: SHCoefficients): Float64Array {
  const first = sh[0] as unknown;
  if (sh.length && typeof first === 'object' && first !== null) {
    const rows = sh as ArrayLike<ArrayLike<number>>;
    const out = new Float64Array(rows.length * 3);
    for (let i = 0; i < rows.length; i++) for (let k = 0; k < 3; k++) out[3 * i + k] = rows[i][k];
    return out;
  }
  return Float64Array.from(sh as ArrayLike<number>);
}

function isSquareOrder(n: number): number {
  const order = Math.round(Math.sqrt(n / 3));
  if (order < 1 || order * order * 3 !== n) throw new Error(`three-prt: ${n} numbers are not order^2 RGB SH coefficients`);
  return order;
}

export class PRTLighting {
  /** The unrotated radiance coefficients, prtkit's convention (docs/conventions.md). */
  coefficients: Float64Array = new Float64Array(3);
  /** Bands of `coefficients`. */
  order = 1;
  /** The light's rotation: the light becomes g(d) = f(R^T d). */
  readonly rotation = new THREE.Quaternion();
  /** PRT materials lit by this object. */
  readonly materials = new Set<PRTMaterial>();
  /** How many times the constants were refreshed (once per change; tests and profiling). */
  updates = 0;

  constructor(source?: SHCoefficients | THREE.LightProbe) {
    if (source) {
      if ((source as THREE.LightProbe).isLightProbe) this.setLightProbe(source as THREE.LightProbe);
      else this.setCoefficients(source as SHCoefficients);
    }
  }

  /** New radiance coefficients (order^2 * 3 numbers, or order^2 rows of RGB). */
  setCoefficients(sh: SHCoefficients): this {
    const flat = flatten(sh);
    this.order = isSquareOrder(flat.length);
    this.coefficients = flat;
    return this.refresh();
  }

  /** The light of a three.js LightProbe (order 3), times its intensity. */
  setLightProbe(probe: THREE.LightProbe): this {
    return this.setCoefficients(fromThreeSH3(probe.sh.coefficients, probe.intensity));
  }

  /** Rotate the light (world frame). */
  setRotation(q: THREE.Quaternion): this {
    this.rotation.copy(q);
    return this.refresh();
  }

  /** Fetch an equirect .hdr, project it onto `order` bands in the page, window it (default 'auto': the gentlest
   * window without negative light; 'none' to keep the raw projection) and light with it; returns the image. */
  async loadHDR(url: string, order = 3, window: SHWindow = 'auto'): Promise<ProjectedHDR> {
    const r = await fetch(url);
    if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
    const img = projectHDR(await r.arrayBuffer(), order, url, window);
    this.setCoefficients(img.sh);
    return img;
  }

  /** Light every PRT mesh under `object` (and refresh them now). */
  add(object: THREE.Object3D): this {
    object.traverse((o) => {
      const m = (o as THREE.Mesh).material;
      for (const mat of Array.isArray(m) ? m : [m]) {
        if (mat && (mat as PRTMaterial).isPRTMaterial) this.materials.add(mat as PRTMaterial);
      }
    });
    return this.refresh();
  }

  /** Stop lighting the PRT meshes under `object`. */
  remove(object: THREE.Object3D): this {
    object.traverse((o) => {
      const m = (o as THREE.Mesh).material;
      for (const mat of Array.isArray(m) ? m : [m]) this.materials.delete(mat as PRTMaterial);
    });
    return this;
  }

  /** Row-major 3x3 matrix of `rotation`. */
  rotationMatrix(): number[] {
    const q = this.rotation;
    return quaternionToMat3(q.x, q.y, q.z, q.w);
  }

  /** The rotated coefficients at `order` bands (zero beyond the light's own bands). */
  rotated(order = this.order): Float64Array {
    const c = new Float64Array(order * order * 3);
    c.set(this.coefficients.subarray(0, Math.min(c.length, this.coefficients.length)));
    return rotateSH(c, this.rotationMatrix(), order);
  }

  /** Rotate once (at the highest order any material needs) and refresh every material's constants. */
  refresh(): this {
    if (!this.materials.size) return this;
    let order = 1;
    for (const m of this.materials) order = Math.max(order, m.prt.order);
    const light = this.rotated(order);
    for (const m of this.materials) m.prt.update(light);
    this.updates++;
    return this;
  }
}
