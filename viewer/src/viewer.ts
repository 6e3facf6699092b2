// The viewer: one PRT mesh on the stage, its transfer sets and probes, the light rotation, the sun.
// Lighting goes through three-prt's PRTLighting: one SH rotation and one constants refresh per light change.
import * as THREE from 'three';
import { PRTLighting, axisAngle } from 'three-prt';
import { Loader, type CompressedSet, type Manifest, type Probe } from './data';
import { DaylightTables, type DaylightState } from './daylight';
import { Background } from './output';
import { Sun } from './sun';
import { Stage } from './stage';
import { benchFrames, emptyStats, infoText, type Stats } from './stats';
import { buildSet, loadTexelLayout, type ActiveSet } from './transferSets';
import { LocalLights } from './localLights';
import { SunSplit } from './sunSplit';
import type { TexelLayout } from 'three-prt';

/** What the page's controls need to hear from the viewer. */
export interface ViewerEvents {
  message(text: string, isError?: boolean): void;
  probesChanged(probes: Probe[], selected: string): void;
  selected(kind: 'set' | 'probe', id: string): void;
  info(text: string): void;
}

export class Viewer {
  readonly stage: Stage;
  readonly loader: Loader;
  readonly lighting = new PRTLighting();
  readonly background = new Background();
  readonly sun = new Sun();
  manifest!: Manifest;
  readonly geometry = new THREE.BufferGeometry();
  prtMesh!: THREE.Mesh;
  sets = new Map<string, ActiveSet>();
  active: ActiveSet | null = null;
  probes: Probe[] = [];
  probe!: Probe;
  /** Row-major 3x3 light rotation R: the light becomes g(d) = f(R^T d). */
  lightRot: number[] = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  stats: Stats = emptyStats();
  showBackground = true;
  sunOn = false;
  /** Sun irradiance in units of the sky's mean irradiance (pi x mean radiance). */
  sunScale = 3;
  meanRadiance = 1;
  /** The day's tables when the manifest has them, and the state the time slider last set (null: a probe). */
  daylight: DaylightTables | null = null;
  daylightState: DaylightState | null = null;
  /** Light maps of local lights (the manifest's `localLights`): their sliders set the shown set's light. */
  localLights: LocalLights | null = null;
  /** The sun split (sunSplit.ts): sky minus sun + the sun's indirect PRT + the shadow-mapped sun. */
  sunSplit!: SunSplit;
  private sunNote = '';
  private layout: TexelLayout | null = null;
  private dirty = false;

  constructor(canvas: HTMLCanvasElement, base: URL, private readonly events: ViewerEvents, msaa: string | null) {
    this.loader = new Loader(base);
    this.stage = new Stage(canvas, msaa);
    this.stage.controls.addEventListener('change', () => this.requestRender());
  }

  get bgMesh(): THREE.Mesh { return this.background.mesh; }

  async load(manifestUrl: string, initial: { probe?: string | null; set?: string | null } = {}) {
    const m = this.manifest = await this.loader.json<Manifest>(manifestUrl);
    if (m.format !== 'prtkit.view') throw new Error(`${manifestUrl}: not a prtkit viewer manifest`);
    this.loader.base = new URL(manifestUrl, this.loader.base);  // arrays are relative to the manifest
    const g = m.geometry;
    const [pos, nrm, alb, idx] = await Promise.all([g.positions, g.normals, g.albedo, g.indices].map((r) => this.loader.array(r)));
    this.geometry.setAttribute('position', new THREE.BufferAttribute(pos as Float32Array, 3));
    this.geometry.setAttribute('normal', new THREE.BufferAttribute(nrm as Float32Array, 3));
    this.geometry.setAttribute('color', new THREE.BufferAttribute(alb as Float32Array, 3));  // the albedo
    this.geometry.setIndex(new THREE.BufferAttribute(idx as Uint32Array, 1));
    if (g.uvs) this.geometry.setAttribute('uv', new THREE.BufferAttribute(await this.loader.array(g.uvs) as Float32Array, 2));
    this.layout = await loadTexelLayout(m, this.loader);
    this.geometry.boundingSphere = new THREE.Sphere(new THREE.Vector3(...m.bounds.center), m.bounds.radius);
    this.stats.vertices = m.nVertices;
    this.stats.triangles = m.nFaces;

    this.prtMesh = new THREE.Mesh(this.geometry);
    this.prtMesh.castShadow = true;
    this.prtMesh.receiveShadow = true;
    this.stage.bounds = m.bounds;
    this.sun.fit(m.bounds);
    this.stage.scene.add(this.background.mesh, this.prtMesh, this.sun.light, this.sun.light.target);
    this.sunSplit = new SunSplit(this, m.sunIndirect);
    await this.sunSplit.load(this.layout);
    this.stage.controls.target.set(m.bounds.center[0], m.bounds.center[1], m.bounds.center[2]);
    this.stage.setOrbit(30, 20, this.stage.framingDistance());

    if (m.daylight) this.daylight = await DaylightTables.load(m.daylight, this.loader, m.order);
    if (m.localLights) this.localLights = new LocalLights(this, m.localLights);
    this.probes = m.probes.slice();
    this.events.probesChanged(this.probes, m.defaultProbe);
    await this.setProbe(initial.probe ?? m.defaultProbe);
    await this.setSet(initial.set ?? m.defaultSet);
    this.requestRender();
  }

  async setSet(id: string) {
    const def = this.manifest.sets.find((s) => s.id === id);
    if (!def) throw new Error(`no transfer set ${id}`);
    let s = this.sets.get(id);
    if (!s) { s = await buildSet(def, this.manifest, this.loader, this.layout); this.sets.set(id, s); }
    if (this.active) {
      for (const name of Object.keys(this.active.attributes)) this.geometry.deleteAttribute(name);
      this.lighting.remove(this.prtMesh);
    }
    for (const [name, attr] of Object.entries(s.attributes)) this.geometry.setAttribute(name, attr);
    this.active = s;
    this.prtMesh.material = s.material;
    this.stats.set = id;
    this.stats.gpuBytes = s.gpuBytes;
    this.events.selected('set', id);
    if (this.localLights) this.localLights.apply();   // lit by its sliders, not by the SH light
    else this.timeLightChange(() => this.lighting.add(this.prtMesh));
  }

  /** The other form of the current set: compressed <-> its uncompressed source (the c key). */
  otherForm(): string | undefined {
    const cur = this.active?.def;
    if (!cur) return undefined;
    return cur.kind === 'compressed' ? (cur as CompressedSet).of ?? undefined
      : this.manifest.sets.find((s) => s.kind === 'compressed' && (s as CompressedSet).of === cur.id)?.id;
  }

  async setProbe(id: string) {
    const p = this.probes.find((q) => q.id === id);
    if (!p) throw new Error(`no probe ${id}`);
    const order = this.manifest.order;
    const base = new Float64Array(order * order * 3);
    for (let i = 0; i < order * order && i < p.sh.length; i++) for (let k = 0; k < 3; k++) base[3 * i + k] = p.sh[i][k];
    this.probe = p;
    this.daylightState = null;
    if (p.background) {
      const arr = await this.loader.array(p.background) as Float32Array;
      this.background.setImage(arr, p.background.shape[1], p.background.shape[0], 3);
    }
    this.background.mesh.visible = !!p.background && this.showBackground;
    this.sun.aimAt(base, order);
    // mean radiance of the probe (L00 Y00, luminance): sets the sun's scale and the first exposure
    this.meanRadiance = Math.max(1e-6, (0.2126 * base[0] + 0.7152 * base[1] + 0.0722 * base[2]) * 0.28209479177387814);
    this.stats.probe = id;
    this.events.selected('probe', id);
    this.timeLightChange(() => this.lighting.setCoefficients(base));
    this.updateSun();
  }

  /** Light with the day's sky `minutes` after the daylight tables' start; the sun is the shadow-mapped light. */
  setTimeOfDay(minutes: number) {
    if (!this.daylight) throw new Error('this payload has no daylight tables (prtkit view --daylight)');
    const st = this.daylightState = this.daylight.at(minutes);
    const e = (st.elevation * Math.PI) / 180;
    this.sun.dir0.set(0, Math.sin(e), -Math.cos(e));      // due north; R turns it to the azimuth
    const b = st.sh;
    this.meanRadiance = Math.max(1e-6, (0.2126 * b[0] + 0.7152 * b[1] + 0.0722 * b[2]) * 0.28209479177387814);
    this.background.mesh.visible = false;                 // the probe's picture is not this sky
    const hh = Math.floor(minutes / 60), mm = Math.round(minutes % 60);
    this.stats.probe = `daylight +${hh}:${String(mm).padStart(2, '0')} (sun ${st.elevation.toFixed(1)} deg)`;
    this.timeLightChange(() => this.lighting.setCoefficients(b));
    this.setLightRotation(st.R);
    this.updateSun();
  }

  /** Add a user's probe (and its image, when projected in the page) and light with it. */
  async addProbe(probe: Probe, image: { data: Float32Array; width: number; height: number } | null) {
    this.probes.push(probe);
    this.events.probesChanged(this.probes, probe.id);
    await this.setProbe(probe.id);
    if (image) {
      this.background.setImage(image.data, image.width, image.height, 4);
      this.background.mesh.visible = this.showBackground;
    }
  }

  /** Row-major 3x3 light rotation R: the light becomes g(d) = f(R^T d). */
  setLightRotation(R: number[]) {
    this.lightRot = R.slice();
    const m = new THREE.Matrix4().set(R[0], R[1], R[2], 0, R[3], R[4], R[5], 0, R[6], R[7], R[8], 0, 0, 0, 0, 1);
    this.timeLightChange(() => this.lighting.setRotation(new THREE.Quaternion().setFromRotationMatrix(m)));
    this.sunSplit.setRotation(this.lighting.rotation);
    this.background.setRotation(R);
    this.sun.place(R);
    this.requestRender();
  }

  setBackgroundVisible(on: boolean) {
    this.showBackground = on;
    this.background.mesh.visible = on && !!this.probe.background && !this.daylightState;
    this.requestRender();
  }

  setSun(on: boolean, scale = this.sunScale) {
    this.sunOn = on;
    this.sunScale = scale;
    this.updateSun();
  }

  private updateSun() {
    const d = this.daylightState;
    if (d) this.sun.setColor(d.sunRGB);                   // the day's sun: its own illuminance and colour
    else this.sun.setColor([1, 1, 1]);
    const lum = d ? 0.2126 * d.sunRGB[0] + 0.7152 * d.sunRGB[1] + 0.0722 * d.sunRGB[2] : 0;
    this.sun.set(this.sunOn && (!d || lum > 0), d ? lum : this.sunScale * Math.PI * this.meanRadiance);
    // a probe with its sun cut out: the sun is not counted twice (sunSplit.ts)
    this.timeLightChange(() => this.sunSplit.apply(d ? null : this.probe, this.sunOn, this.sunScale));
    if (d) this.sunSplit.applyDaylight(this.sun.dir0, d.sunRGB, this.sunOn, this.daylight?.def.sunShScale);
    const note = d ? '' : this.sunSplit.note(this.probe, this.sunOn);
    if (note || this.sunNote) this.events.message(note, false);
    this.sunNote = note;
    this.sun.place(this.lightRot);
    this.requestRender();
  }

  /** Run a light change (SH rotation + constants of the shown set) and record its CPU time. */
  private timeLightChange(change: () => void) {
    const t0 = performance.now();
    change();
    this.stats.lightChangeMs = performance.now() - t0;
    this.requestRender();
  }

  /** Orbit camera about the bounds centre: azimuth/elevation in degrees, +Y up (as prtkit render). */
  setOrbit(azDeg: number, elDeg: number, dist: number) {
    this.stage.setOrbit(azDeg, elDeg, dist);
    this.requestRender();
  }

  framingDistance(): number { return this.stage.framingDistance(); }

  /** Redo the light change for the current light (one SH rotation and one constants refresh). */
  lightChanged() { this.timeLightChange(() => this.lighting.refresh()); }

  /** The rotated light the shown set is lit with (order^2 * 3). */
  get light(): Float64Array { return this.lighting.rotated(this.manifest.order); }

  setCamera(eye: number[], target: number[], up: number[], fovYDeg: number, near?: number, far?: number) {
    this.stage.setCamera(eye, target, up, fovYDeg, near, far);
    this.requestRender();
  }

  renderOnce(target: THREE.WebGLRenderTarget | null = null): number { return this.stage.renderOnce(target); }

  readLinear(w: number, h: number) { return this.stage.readLinear(w, h); }

  resize() { if (this.stage.resize()) this.requestRender(); }

  requestRender() {
    if (this.dirty) return;
    this.dirty = true;
    requestAnimationFrame(() => this.frame());
  }

  private frame() {
    this.dirty = false;
    if (!this.manifest || !this.active) return;
    this.stats.frameMs = this.renderOnce();
    this.stats.bytesReceived = this.loader.bytes;
    this.events.info(infoText(this.stats, this.manifest.order, this.manifest.texels, this.manifest.nSamples));
  }

  /** Mean synced frame time over `frames` renders (ms). */
  benchFrames(frames: number): number { return benchFrames(() => this.renderOnce(), frames); }

  /** Mean CPU cost of one light change (SH rotation + constants + upload + one synced frame) and without frame. */
  benchLightChange(n: number): { cpuMs: number; withFrameMs: number } {
    let cpu = 0;
    const t0 = performance.now();
    for (let i = 0; i < n; i++) {
      this.setLightRotation(axisAngle(0, 1, 0, (2 * Math.PI * i) / n));
      cpu += this.stats.lightChangeMs;
      this.renderOnce();
    }
    return { cpuMs: cpu / n, withFrameMs: (performance.now() - t0) / n };
  }
}
