// The LDPRT viewer (prtkit view X.ldprt): the model's glTF, loaded by three-prt's LDPRTExtension, played by a
// three.js AnimationMixer on a SkinnedMesh (skinning and lobe shading on the GPU), lit by a probe that can turn.
// The payload is prtkit.viewer.payload_ldprt: model.glb, the table bases, the probes.
import * as THREE from 'three';
import { GLTFLoader, type GLTF } from 'three/addons/loaders/GLTFLoader.js';
import { LDPRTExtension, LDPRTMaterial, PRTLighting, axisAngle, mat3Mul, type LDPRTEvaluation, type LDPRTFilter } from 'three-prt';
import { Loader, type ArrayRef, type Probe } from './data';
import { Background } from './output';
import { Stage } from './stage';
import { benchFrames, fmtBytes } from './stats';

export interface LDPRTManifest {
  format: 'prtkit.view.ldprt'; version: number; name: string; order: number; lobes: number; channels: number;
  explicitLinear: boolean; albedoApplied: boolean; nVertices: number; nFaces: number;
  bounds: { min: number[]; max: number[]; center: number[]; radius: number };
  glb: { url: string; bytes: number }; animations: { name: string; duration: number }[];
  tables: { latlong: ArrayRef; cube: ArrayRef };
  probes: Probe[]; defaultProbe: string; server?: { probeApi: string };
}

export interface LDPRTEvents { info(text: string): void; changed(): void }

/** Light spin speed of the "rotate light" switch, radians per second about +Y. */
const SPIN = 0.5;

export class LDPRTViewer {
  readonly stage: Stage;
  readonly loader: Loader;
  readonly lighting = new PRTLighting();
  readonly background = new Background();
  manifest!: LDPRTManifest;
  gltf!: GLTF;
  mesh!: THREE.Mesh;
  material!: LDPRTMaterial;
  readonly mixer: THREE.AnimationMixer;
  private readonly root = new THREE.Group();
  action: THREE.AnimationAction | null = null;
  animation: string | null = null;
  /** Animation time (s) shown. */
  time = 0;
  playing = false;
  spinning = false;
  probe!: Probe;
  lightRot: number[] = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  meanRadiance = 1;
  frameMs = 0;
  lightChangeMs = 0;
  private dirty = false;
  private last = 0;

  constructor(canvas: HTMLCanvasElement, base: URL, msaa: string | null, protected readonly events: LDPRTEvents) {
    this.loader = new Loader(base);
    this.stage = new Stage(canvas, msaa);
    this.mixer = new THREE.AnimationMixer(this.root);
    this.stage.controls.addEventListener('change', () => this.requestRender());
  }

  get bgMesh(): THREE.Mesh { return this.background.mesh; }

  async load(manifestUrl: string, initial: { probe?: string | null; evaluation?: string | null; animation?: string | null } = {}) {
    const m = this.manifest = await this.loader.json<LDPRTManifest>(manifestUrl);
    if (m.format !== 'prtkit.view.ldprt') throw new Error(`${manifestUrl}: not an LDPRT viewer manifest`);
    this.loader.base = new URL(manifestUrl, this.loader.base);
    const [latlong, cube] = await Promise.all([this.loader.array(m.tables.latlong), this.loader.array(m.tables.cube)]);
    const r = await fetch(new URL(m.glb.url, this.loader.base));
    if (!r.ok) throw new Error(`${m.glb.url}: HTTP ${r.status}`);
    const glb = await r.arrayBuffer();
    this.loader.bytes += glb.byteLength;
    const basis = { latlong: latlong as Float32Array, cube: cube as Float32Array };
    const gltfLoader = new GLTFLoader().register((parser) => new LDPRTExtension(parser, { basis }));
    this.gltf = await gltfLoader.parseAsync(glb, '');
    this.gltf.scene.traverse((o) => {
      const mesh = o as THREE.Mesh;
      if (mesh.isMesh && (mesh.material as LDPRTMaterial).isLDPRTMaterial) {
        this.mesh = mesh;
        this.material = mesh.material as LDPRTMaterial;
        mesh.frustumCulled = false;           // the rest pose's bounds do not hold the animated poses
      }
    });
    if (!this.mesh) throw new Error(`${m.glb.url}: no LDPRT mesh in the glTF`);
    this.root.add(this.gltf.scene);
    this.stage.bounds = m.bounds;
    this.stage.scene.add(this.background.mesh, this.root);
    this.stage.controls.target.set(m.bounds.center[0], m.bounds.center[1], m.bounds.center[2]);
    this.stage.setOrbit(30, 20, this.stage.framingDistance());
    this.lighting.add(this.root);
    await this.setProbe(initial.probe ?? m.defaultProbe);
    if (initial.evaluation) this.setEvaluation(initial.evaluation as LDPRTEvaluation);
    const anim = initial.animation ?? m.animations[0]?.name ?? null;
    if (anim) this.setAnimation(anim);
    this.requestRender();
  }

  get evaluation(): LDPRTEvaluation { return this.material.evaluation; }

  /** Full evaluation or a light-specialised table (recompiles once; the table is filled for the current light). */
  setEvaluation(e: LDPRTEvaluation) {
    if (!['full', 'latlong', 'cube'].includes(e)) throw new Error(`evaluation must be full, latlong or cube, got ${e}`);
    this.timeLightChange(() => { this.material.evaluation = e; });
    this.events.changed();
  }

  /** Table filtering: 'auto' (the texture unit where the context filters float textures), 'hardware', 'manual'. */
  setFilter(f: LDPRTFilter) {
    if (!['auto', 'hardware', 'manual'].includes(f)) throw new Error(`filter must be auto, hardware or manual, got ${f}`);
    this.material.filter = f;
    this.requestRender();
    this.events.changed();
  }

  /** Whether the band tables are filtered by the texture unit (after the first draw for 'auto'). */
  get hardwareFilter(): boolean { return this.material.prt.hardwareFilter; }

  /** Table fill time of the last light change (ms; 0 for full evaluation). */
  get tableFillMs(): number { return this.evaluation === 'full' ? 0 : this.material.prt.tables[this.evaluation].fillMs; }

  async setProbe(id: string) {
    const p = this.manifest.probes.find((q) => q.id === id);
    if (!p) throw new Error(`no probe ${id}`);
    const order = this.manifest.order;
    const sh = new Float64Array(order * order * 3);
    for (let i = 0; i < order * order && i < p.sh.length; i++) for (let k = 0; k < 3; k++) sh[3 * i + k] = p.sh[i][k];
    this.probe = p;
    if (p.background) {
      const arr = await this.loader.array(p.background) as Float32Array;
      this.background.setImage(arr, p.background.shape[1], p.background.shape[0], 3);
    }
    this.background.mesh.visible = !!p.background;
    this.meanRadiance = Math.max(1e-6, (0.2126 * sh[0] + 0.7152 * sh[1] + 0.0722 * sh[2]) * 0.28209479177387814);
    this.timeLightChange(() => this.lighting.setCoefficients(sh));
    this.events.changed();
  }

  /** Row-major 3x3 light rotation R: the light becomes g(d) = f(R^T d). */
  setLightRotation(R: number[]) {
    this.lightRot = R.slice();
    const m = new THREE.Matrix4().set(R[0], R[1], R[2], 0, R[3], R[4], R[5], 0, R[6], R[7], R[8], 0, 0, 0, 0, 1);
    this.timeLightChange(() => this.lighting.setRotation(new THREE.Quaternion().setFromRotationMatrix(m)));
    this.background.setRotation(R);
  }

  /** Play `name` from the glTF's animations (null: the rest pose). */
  setAnimation(name: string | null) {
    this.mixer.stopAllAction();
    this.action = null;
    this.animation = name;
    if (name !== null) {
      const clip = this.gltf.animations.find((a) => a.name === name);
      if (!clip) throw new Error(`no animation ${name}; the model has ${this.gltf.animations.map((a) => a.name).join(', ') || 'none'}`);
      this.action = this.mixer.clipAction(clip).play();
    }
    this.setTime(0);
    this.events.changed();
  }

  get duration(): number { return this.action?.getClip().duration ?? 0; }

  /** Pose the mesh at `t` seconds of the current animation (wrapped into its duration). */
  setTime(t: number) {
    const d = this.duration;
    this.time = d > 0 ? ((t % d) + d) % d : 0;
    if (this.action) this.mixer.setTime(this.time);
    else this.resetPose();
    this.requestRender();
  }

  private resetPose() {
    this.gltf.scene.traverse((o) => { if ((o as THREE.SkinnedMesh).isSkinnedMesh) (o as THREE.SkinnedMesh).skeleton.pose(); });
  }

  play(on: boolean) { this.playing = on && !!this.action; this.last = performance.now(); this.requestRender(); this.events.changed(); }

  spin(on: boolean) { this.spinning = on; this.last = performance.now(); this.requestRender(); this.events.changed(); }

  private timeLightChange(change: () => void) {
    const t0 = performance.now();
    change();
    this.lightChangeMs = performance.now() - t0;
    this.requestRender();
  }

  setOrbit(azDeg: number, elDeg: number, dist: number) { this.stage.setOrbit(azDeg, elDeg, dist); this.requestRender(); }

  framingDistance(): number { return this.stage.framingDistance(); }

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
    requestAnimationFrame((now) => this.frame(now));
  }

  private frame(now: number) {
    this.dirty = false;
    if (!this.manifest) return;
    const dt = Math.min(0.1, Math.max(0, (now - this.last) / 1000));
    this.last = now;
    if (this.playing) this.setTime(this.time + dt);
    if (this.spinning) this.setLightRotation(mat3Mul(axisAngle(0, 1, 0, SPIN * dt), this.lightRot));
    this.frameMs = this.renderOnce();
    this.events.info(this.infoText());
    if (this.playing || this.spinning) this.requestRender();
  }

  infoText(): string {
    const m = this.manifest;
    const fill = this.evaluation === 'full' ? '' : ` · table fill ${this.tableFillMs.toFixed(2)} ms · ` +
      `${this.hardwareFilter ? 'hardware' : 'manual'} bilinear`;
    return `frame ${this.frameMs.toFixed(1)} ms · light change ${this.lightChangeMs.toFixed(2)} ms${fill}\n` +
      `LDPRT ${m.lobes} lobe${m.lobes > 1 ? 's' : ''} · order ${m.order} · ${m.channels === 3 ? 'RGB' : 'mono'} · ` +
      `${this.evaluation} · ${m.nVertices.toLocaleString()} vertices\n` +
      `${this.animation ?? 'rest pose'} ${this.time.toFixed(2)} / ${this.duration.toFixed(2)} s · received ${fmtBytes(this.loader.bytes)}`;
  }

  /** Mean synced frame time over `frames` renders (ms). */
  benchFrames(frames: number): number { return benchFrames(() => this.renderOnce(), frames); }
}
