// The parameterised-model viewer (prtkit view X.prtp; prtkit docs/params.md): a translucent mesh with a
// thickness-scale slider, or a wrinkled forehead with an amplitude slider and a time curve. three-prt's
// ParamsLobes makes each vertex's LDPRT lobes from its parameters at every change and LDPRTMaterial shades them;
// probes, light rotation, spin and the frame loop are the LDPRT viewer's (ldprtViewer.ts).
// The payload is prtkit.viewer.payload_params.
import * as THREE from 'three';
import { ParamsLobes, type ParamsTable } from 'three-prt';
import { type ArrayRef, type Probe } from './data';
import { LDPRTViewer, type LDPRTManifest } from './ldprtViewer';

export interface ParamsManifest {
  format: 'prtkit.view.params'; version: number; name: string; model: 'translucency' | 'wrinkles'; order: number;
  nVertices: number; nFaces: number; bounds: { min: number[]; max: number[]; center: number[]; radius: number };
  camera: { az: number; el: number }; albedo: number[];
  geometry: { positions: ArrayRef; normals: ArrayRef; indices: ArrayRef; tangents?: ArrayRef };
  params: { thickness?: ArrayRef; phase?: ArrayRef; falloff?: ArrayRef;
            deform?: { frames: number; positions: ArrayRef; amplitude: ArrayRef } };
  table: { thicknessMm?: ArrayRef; front?: ArrayRef; back?: ArrayRef; linear?: ArrayRef; lobes?: ArrayRef; amplitudeMax?: number };
  probes: Probe[]; defaultProbe: string;
}

/** The amplitude's time curve (prtkit.render.params.breathing): A_max (1 - cos 2 pi t) / 2, one unit long. */
export function breathing(t: number, amplitudeMax: number): number { return amplitudeMax * 0.5 * (1 - Math.cos(2 * Math.PI * t)); }

/** Where the wrinkles' amplitude comes from: the slider (or its time curve) times the falloff, or the skinned
 * mesh's local compression (prtkit compression_amplitude at the payload's keyframes) while it deforms. */
export type AmplitudeDrive = 'slider' | 'compression';

export class ParamsViewer extends LDPRTViewer {
  params!: ParamsManifest;
  lobes!: ParamsLobes;
  drive: AmplitudeDrive = 'slider';
  /** The deforming mesh's keyframes (params.deform): posed positions (K x V x 3) and amplitudes (K x V). */
  private deform: { frames: number; positions: Float32Array; amplitude: Float32Array; rest: Float32Array } | null = null;

  /** The slider's range: thickness scale (log slider, 1/10..10) or amplitude (0..A_max). */
  get range(): [number, number] { return this.params.model === 'translucency' ? [0.1, 10] : [0, this.params.table.amplitudeMax!]; }

  get value(): number { return this.lobes.value; }

  async load(manifestUrl: string, initial: { probe?: string | null; value?: string | null; drive?: string | null } = {}) {
    const m = this.params = await this.loader.json<ParamsManifest>(manifestUrl);
    if (m.format !== 'prtkit.view.params') throw new Error(`${manifestUrl}: not a parameterised-model manifest`);
    this.manifest = m as unknown as LDPRTManifest;           // probes and order, what the LDPRT viewer's lighting reads
    this.loader.base = new URL(manifestUrl, this.loader.base);
    const a = (r: ArrayRef | undefined) => (r ? this.loader.array(r) : Promise.resolve(undefined));
    const g = m.geometry, p = m.params, t = m.table;
    const [pos, nrm, idx, tan, thick, phase, fall, t0, t1, t2, dPos, dAmp] = await Promise.all([
      a(g.positions), a(g.normals), a(g.indices), a(g.tangents), a(p.thickness), a(p.phase), a(p.falloff),
      a(t.thicknessMm ?? t.linear), a(t.front ?? t.lobes), a(t.back), a(p.deform?.positions), a(p.deform?.amplitude)]);
    if (p.deform) this.deform = { frames: p.deform.frames, positions: dPos as Float32Array, amplitude: dAmp as Float32Array,
                                  rest: Float32Array.from(pos as Float32Array) };
    const geom = new THREE.BufferGeometry();
    geom.setAttribute('position', new THREE.BufferAttribute(pos as Float32Array, 3));
    geom.setAttribute('normal', new THREE.BufferAttribute(nrm as Float32Array, 3));
    geom.setIndex(new THREE.BufferAttribute(idx as Uint32Array, 1));
    let table: ParamsTable;
    if (m.model === 'translucency') {
      const front = t.front!.shape;
      table = { kind: 'translucency', order: front[2], channels: front[1], thicknessMm: t0!, front: t1!, back: t2! };
    } else {
      const s = t.lobes!.shape;
      table = { kind: 'wrinkles', order: s[3] - 2, ra: s[0], rp: s[1], lobes: s[2], amplitudeMax: t.amplitudeMax!,
                linear: t0!, lobeParams: t1! };
    }
    const color = new THREE.Color().setRGB(m.albedo[0], m.albedo[1], m.albedo[2], THREE.LinearSRGBColorSpace);
    this.lobes = new ParamsLobes(table, geom, { thickness: thick, phase, falloff: fall, tangents: tan }, { color });
    this.material = this.lobes.material;
    this.mesh = new THREE.Mesh(geom, this.material);
    this.stage.bounds = m.bounds;
    this.stage.scene.add(this.background.mesh, this.mesh);
    this.stage.controls.target.set(m.bounds.center[0], m.bounds.center[1], m.bounds.center[2]);
    this.stage.setOrbit(m.camera.az, m.camera.el, this.stage.framingDistance());
    this.lighting.add(this.mesh);
    await this.setProbe(initial.probe ?? m.defaultProbe);
    this.setValue(initial.value != null ? Number(initial.value) : m.model === 'translucency' ? 1 : this.range[1]);
    if (initial.drive === 'compression' && this.deform) this.setDrive('compression');
    this.requestRender();
  }

  /** Whether the payload has a deforming mesh for the compression drive. */
  get canCompress(): boolean { return this.deform !== null; }

  /** Switch the amplitude between the slider and the compression of the deforming mesh (which then plays its
   * keyframes with the time; back on the slider the mesh returns to rest). */
  setDrive(d: AmplitudeDrive) {
    if (d === 'compression' && !this.deform) throw new Error('this payload has no deforming mesh (prtkit view X.prtp --amplitude-from compression)');
    this.drive = d;
    if (d === 'compression') this.setTime(this.time);
    else { this.pose(this.deform?.rest ?? null); this.setValue(Math.min(this.value, this.range[1])); }
    this.events.changed();
  }

  private pose(positions: Float32Array | null) {
    if (!positions) return;
    const attr = this.mesh.geometry.getAttribute('position') as THREE.BufferAttribute;
    (attr.array as Float32Array).set(positions);
    attr.needsUpdate = true;
    this.mesh.geometry.computeBoundingSphere();
  }

  /** The compression drive at time t (one unit per cycle): the keyframes blended linearly, looping. */
  private compressAt(t: number) {
    const d = this.deform!, n = d.rest.length / 3, K = d.frames;
    const x = t * K, k0 = Math.floor(x) % K, k1 = (k0 + 1) % K, w = x - Math.floor(x);
    const pos = new Float32Array(3 * n), amp = new Float32Array(n);
    for (let i = 0; i < 3 * n; i++) pos[i] = (1 - w) * d.positions[3 * n * k0 + i] + w * d.positions[3 * n * k1 + i];
    for (let i = 0; i < n; i++) amp[i] = (1 - w) * d.amplitude[n * k0 + i] + w * d.amplitude[n * k1 + i];
    this.pose(pos);
    this.lobes.setAmplitudes(amp);
  }

  /** The thickness scale (translucency) or the amplitude (wrinkles, wavelengths); out of range: an error. */
  setValue(x: number) {
    if (this.drive === 'compression') this.setDrive('slider');
    const [lo, hi] = this.range;
    if (!(x >= lo && x <= hi)) throw new Error(`${this.params.model === 'translucency' ? 'thickness scale' : 'amplitude'} ${x} is outside [${lo}, ${hi}]`);
    this.lobes.set(x);
    this.requestRender();
    this.events.changed();
  }

  // the time curve: wrinkles deepen and relax over one unit of time (translucency has none)
  override get duration(): number { return this.params?.model === 'wrinkles' ? 1 : 0; }

  override setTime(t: number) {
    this.time = ((t % 1) + 1) % 1;
    if (this.params?.model === 'wrinkles' && this.lobes) {
      if (this.drive === 'compression') { this.compressAt(this.time); this.events.changed(); }
      else this.setValue(breathing(this.time, this.params.table.amplitudeMax!));
    }
    this.requestRender();
  }

  override play(on: boolean) { super.play(false); this.playing = on && this.duration > 0; this.requestRender(); this.events.changed(); }

  override setAnimation(_name: string | null) { /* no skeleton: the time curve is the animation */ }

  override setEvaluation() { /* full evaluation: the lobes change with the parameter, not the light */ }

  override infoText(): string {
    const m = this.params, what = m.model === 'translucency' ? `thickness scale ${this.value.toFixed(2)}`
      : this.drive === 'compression' ? `amplitude from skin compression (deepest ${this.value.toFixed(3)} / ${m.table.amplitudeMax}) at t ${this.time.toFixed(2)}`
      : `amplitude ${this.value.toFixed(3)} / ${m.table.amplitudeMax} wavelengths`;
    return `frame ${this.frameMs.toFixed(1)} ms · lobes remade in ${this.lobes.updateMs.toFixed(1)} ms · ` +
      `light change ${this.lightChangeMs.toFixed(2)} ms\n${m.model} (${m.name}) · ${what} · order ${m.order} · ` +
      `${m.nVertices.toLocaleString()} vertices`;
  }
}
