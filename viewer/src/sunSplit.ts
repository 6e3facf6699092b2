// The talk's sun split (prtkit docs/viewer.md "Sun split", prtkit.viewer.payload_sun): with the sun on and a
// probe whose sun was found and cut out in Python, the light is split so that the sun is counted once:
//   shown set      lit by the probe minus its sun          (probe.sunSplit.sh, through the viewer's PRTLighting)
//   sunIndirect    lit by the sun as an SH directional light (probe.sunSplit.sunSh, bounces >= 1 only)
//   DirectionalLight + shadow map at the sun's direction and irradiance (its direct light)
// The sun's indirect set is a second draw of the same geometry with three-prt's PRTMaterial (the one PRT
// formula), added to the frame; its direct lights are zeroed so that the sun's direct term is drawn once.
import * as THREE from 'three';
import { PRTLighting, evalSH } from 'three-prt';
import type { Probe, TransferSet } from './data';
import { buildSet, type ActiveSet } from './transferSets';
import type { TexelLayout } from 'three-prt';
import type { Viewer } from './viewer';

/** A probe's sun, cut out in Python (prtkit.viewer.payload_sun.sun_split). */
export interface SunSplitDef {
  /** order^2 rows of RGB: the probe without its sun. */
  sh: number[][];
  /** Towards the sun; the RGB irradiance of its disk; the disk's solid angle (sr). */
  direction: number[]; irradiance: number[]; solidAngle: number;
  /** order^2 rows of RGB: the sun as a directional light of radiance E / pi. */
  sunSh: number[][];
}

/** The slider position at which the sun of a split probe has its captured irradiance. */
export const CAPTURED_SUN_SCALE = 3;

export class SunSplit {
  /** The sun's SH light of the indirect set (rotated with the viewer's light). */
  readonly lighting = new PRTLighting();
  mesh: THREE.Mesh | null = null;
  private set: ActiveSet | null = null;
  /** Whether the split is in use now (sun on, a split probe, no daylight). */
  active = false;

  constructor(private readonly viewer: Viewer, private readonly def: TransferSet | undefined) {}

  /** Whether the bake carries its bounce parts (the sun's indirect light). */
  get hasIndirect(): boolean { return !!this.def; }

  /** Build the indirect set's material and its mesh (shares the viewer's geometry buffers). */
  async load(layout: TexelLayout | null) {
    if (!this.def) return;
    const v = this.viewer;
    const s = this.set = await buildSet(this.def, v.manifest, v.loader, layout);
    const g = new THREE.BufferGeometry();
    for (const [name, attr] of Object.entries(v.geometry.attributes)) g.setAttribute(name, attr);
    g.setIndex(v.geometry.index);
    for (const [name, attr] of Object.entries(s.attributes)) g.setAttribute(name, attr);
    g.boundingSphere = v.geometry.boundingSphere;
    const mat = s.material;
    const prtCompile = mat.onBeforeCompile;
    mat.onBeforeCompile = (shader, renderer) => {
      prtCompile.call(mat, shader, renderer);
      // only the PRT term: the shown mesh already has the sun's direct light (and its specular)
      shader.fragmentShader = shader.fragmentShader.replace('#include <aomap_fragment>',
        'reflectedLight.directDiffuse = vec3(0.0);\n\treflectedLight.directSpecular = vec3(0.0);\n' +
        '\treflectedLight.indirectSpecular = vec3(0.0);\n\t#include <aomap_fragment>');
    };
    mat.customProgramCacheKey = () => `prt-sun-indirect:${mat.prt.key}`;
    mat.blending = THREE.AdditiveBlending;        // added to the shown set's frame, in linear radiance
    mat.transparent = true;                       // drawn after the opaque mesh
    mat.depthWrite = false;
    mat.polygonOffset = true;                     // the same triangles: pass the depth test of the first draw
    mat.polygonOffsetFactor = -1;
    mat.polygonOffsetUnits = -1;
    this.mesh = new THREE.Mesh(g, mat);
    this.mesh.visible = false;
    this.mesh.renderOrder = 1;
    this.lighting.add(this.mesh);
    v.stage.scene.add(this.mesh);
  }

  /** The split of `probe`, or null when it has none (no sun found, a probe projected in the page). */
  static of(probe: Probe): SunSplitDef | null { return probe.sunSplit ?? null; }

  /**
   * Light the viewer for its probe, sun state and slider: with the sun on and a split probe, the shown set
   * takes the sky minus the sun, the sun is placed at the disk's direction with its irradiance times
   * scale / CAPTURED_SUN_SCALE, and the indirect set is lit by the same sun. Returns whether it split.
   * `probe` null (the daylight sky, which has no sun in it) only hides the indirect set.
   */
  apply(probe: Probe | null, sunOn: boolean, scale: number): boolean {
    const v = this.viewer;
    const split = probe ? SunSplit.of(probe) : null;
    const was = this.active;
    this.active = sunOn && !!split;
    if (this.mesh) this.mesh.visible = this.active;
    if (!this.active || !split || !probe) {
      if (was && probe) v.lighting.setCoefficients(probe.sh.slice(0, v.manifest.order * v.manifest.order));
      return false;
    }
    const k = scale / CAPTURED_SUN_SCALE;
    v.lighting.setCoefficients(split.sh);
    v.sun.dir0.set(split.direction[0], split.direction[1], split.direction[2]).normalize();
    const E = split.irradiance.map((c) => c * k) as [number, number, number];
    v.sun.setColor(E);
    v.sun.set(true, 0.2126 * E[0] + 0.7152 * E[1] + 0.0722 * E[2]);
    if (this.mesh) this.lighting.setCoefficients(split.sunSh.map((row) => row.map((c) => c * k)));
    this.lighting.setRotation(v.lighting.rotation);
    return true;
  }

  /**
   * The day's sun (the Preetham sky has no disk to cut: the PRT sky is already the sky minus the sun): light
   * the indirect set with the sun along `dir0` (before the light rotation) of RGB irradiance `rgb`,
   * c = Y(dir0) rgb `scale` (the manifest's daylight.sunShScale, 1 / S_N); hidden with the sun off or down.
   */
  applyDaylight(dir0: THREE.Vector3, rgb: number[], sunOn: boolean, scale: number | undefined) {
    const on = sunOn && !!this.mesh && scale !== undefined && rgb.some((c) => c > 0);
    if (this.mesh) this.mesh.visible = on;
    if (!on || scale === undefined) return;
    const order = this.viewer.manifest.order;
    const Y = evalSH(dir0.x, dir0.y, dir0.z, order);
    const sh = new Float64Array(order * order * 3);
    for (let i = 0; i < order * order; i++) for (let c = 0; c < 3; c++) sh[3 * i + c] = Y[i] * rgb[c] * scale;
    this.lighting.setCoefficients(sh);
    this.lighting.setRotation(this.viewer.lighting.rotation);
  }

  /** Follow the viewer's light rotation. */
  setRotation(q: THREE.Quaternion) { if (this.mesh) this.lighting.setRotation(q); }

  /** The note the page shows for the current state ('' when there is nothing to say). */
  note(probe: Probe, sunOn: boolean): string {
    if (!sunOn) return '';
    if (!SunSplit.of(probe)) return `${probe.label}: no sun found to cut out; the sun is a light added to the probe`;
    if (!this.hasIndirect) {
      return "this bake has no bounce parts (bake --mode interreflected): the sun's indirect light is left out";
    }
    return '';
  }
}
