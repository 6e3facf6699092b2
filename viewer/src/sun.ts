// The sun: a DirectionalLight with a shadow map, on top of the PRT sky. PRT materials are three.js standard
// materials, so the sun's direct light and shadows add to the PRT sky term without a second pass.
import * as THREE from 'three';
import type { Bounds } from './stage';

export class Sun {
  readonly light = new THREE.DirectionalLight(0xffffff, 0);
  /** The sun's direction before the light rotation: the probe's dominant direction. */
  readonly dir0 = new THREE.Vector3(0, 1, 0);
  private bounds: Bounds = { min: [], max: [], center: [0, 0, 0], radius: 1 };

  constructor() { this.light.visible = false; }

  /** Fit the shadow camera around the model's bounding sphere. */
  fit(b: Bounds) {
    this.bounds = b;
    const s = this.light.shadow;
    s.mapSize.set(2048, 2048);
    const cam = s.camera as THREE.OrthographicCamera;
    cam.left = cam.bottom = -b.radius * 1.1; cam.right = cam.top = b.radius * 1.1;
    cam.near = 0.01 * b.radius; cam.far = 4 * b.radius;
    s.bias = -0.0005;
    s.normalBias = 0.01 * b.radius;
    this.light.castShadow = true;
    this.light.target.position.set(b.center[0], b.center[1], b.center[2]);
  }

  /** Start at the light's dominant direction: the band-1 vector (Y1-1 ~ -y, Y10 ~ z, Y11 ~ -x), luminance. */
  aimAt(sh: ArrayLike<number>, order: number) {
    const lum = (i: number) => 0.2126 * sh[3 * i] + 0.7152 * sh[3 * i + 1] + 0.0722 * sh[3 * i + 2];
    if (order > 1) this.dir0.set(-lum(3), -lum(1), lum(2));
    if (this.dir0.lengthSq() < 1e-12) this.dir0.set(0, 1, 0);
    this.dir0.normalize();
  }

  /** Place the sun along R dir0 (row-major light rotation R). */
  place(R: number[]) {
    const d = this.dir0.clone().applyMatrix3(new THREE.Matrix3().set(R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8]));
    const b = this.bounds;
    this.light.position.set(b.center[0] + 2 * b.radius * d.x, b.center[1] + 2 * b.radius * d.y, b.center[2] + 2 * b.radius * d.z);
  }

  /** On or off, with irradiance `irradiance` (W/m^2 in the probe's units). */
  set(on: boolean, irradiance: number) {
    this.light.visible = on;
    this.light.intensity = on ? irradiance : 0;
  }
}
