// prtkit viewer: relight a PRT bake in real time (docs/viewer.md).
// Orbit with the left mouse button; rotate the lighting with shift+drag or right-drag; drop a .hdr to light
// with it. The page exposes window.prtViewer for tests and benchmarks.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { HDRLoader } from 'three/addons/loaders/HDRLoader.js';
import { Loader, type CompressedSet, type FullSet, type Manifest, type Probe, type TransferSet } from './data';
import {
  TEX_WIDTH, backgroundMaterial, compressedMaterial, compressedTexelMaterial, fillClusterConstants,
  fillLightWeights, fullTransferMaterial, fullTransferTexelMaterial, makeDataTexture, makeIndexTexture,
  outputMaterial,
} from './prtMaterials';
import { axisAngle, evalSH, mat3Mul, projectEquirect, rotateSH, shRotationBlocks } from './sh';

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
const params = new URLSearchParams(location.search);

interface Stats {
  frameMs: number; lightChangeMs: number; vertices: number; triangles: number; bytesReceived: number;
  gpuBytes: number; set: string; probe: string;
}

/** GPU-side state of one transfer set, built on first use (its arrays are fetched only then). */
interface ActiveSet {
  def: TransferSet; material: THREE.ShaderMaterial; gpuBytes: number;
  update(light: Float64Array): void;
  attributes: Record<string, THREE.BufferAttribute>;
}

function showMessage(text: string, isError = true) {
  const el = $('message');
  el.textContent = text;
  el.className = isError ? 'error' : 'note';
  el.style.display = text ? 'block' : 'none';
  if (isError && text) console.warn(`prtkit viewer: ${text}`);
}

function fmtBytes(n: number): string {
  if (n < 1024) return `${n} B`;
  if (n < 1 << 20) return `${(n / 1024).toFixed(1)} KiB`;
  return `${(n / (1 << 20)).toFixed(2)} MiB`;
}

class Viewer {
  renderer: THREE.WebGLRenderer;
  scene = new THREE.Scene();
  camera: THREE.PerspectiveCamera;
  controls: OrbitControls;
  loader: Loader;
  manifest!: Manifest;
  geometry = new THREE.BufferGeometry();
  prtMesh!: THREE.Mesh;
  sunMesh!: THREE.Mesh;
  sun = new THREE.DirectionalLight(0xffffff, 0);
  bgMesh!: THREE.Mesh;
  bgMaterial!: THREE.ShaderMaterial;
  rt: THREE.WebGLRenderTarget;
  output: THREE.Mesh;
  outputScene = new THREE.Scene();
  outputCamera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);
  sets = new Map<string, ActiveSet>();
  texelIndex: THREE.DataTexture | null = null;
  sampleAlbedo: THREE.DataTexture | null = null;
  active: ActiveSet | null = null;
  probes: Probe[] = [];
  probe!: Probe;
  lightBase: Float64Array = new Float64Array(0);
  lightRot: number[] = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  light: Float64Array = new Float64Array(0);
  sunDir0 = new THREE.Vector3(0, 1, 0);
  stats: Stats = { frameMs: 0, lightChangeMs: 0, vertices: 0, triangles: 0, bytesReceived: 0, gpuBytes: 0, set: '', probe: '' };
  errors: string[] = [];
  private dirty = false;
  private meanRadiance = 1;
  private exposureSet = params.has('exposure');

  constructor(canvas: HTMLCanvasElement, base: URL) {
    this.loader = new Loader(base);
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: false, alpha: false });
    this.renderer.setPixelRatio(1);
    this.renderer.toneMapping = THREE.ACESFilmicToneMapping;
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    const w = canvas.clientWidth || 800, h = canvas.clientHeight || 600;
    this.renderer.setSize(w, h, false);
    this.camera = new THREE.PerspectiveCamera(35, w / h, 0.01, 100);  // prtkit render's default fov
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.mouseButtons = { LEFT: THREE.MOUSE.ROTATE, MIDDLE: THREE.MOUSE.DOLLY, RIGHT: null as unknown as THREE.MOUSE };
    this.controls.addEventListener('change', () => this.requestRender());
    // MSAA costs ~3x per frame in software WebGL (SwiftShader): off there unless asked for
    const gl = this.renderer.getContext();
    const dbg = gl.getExtension('WEBGL_debug_renderer_info');
    const software = /swiftshader|llvmpipe|software/i.test(String(dbg ? gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL) : ''));
    const msaa = Number(params.get('msaa') ?? (software ? 0 : 4));
    this.rt = new THREE.WebGLRenderTarget(w, h, { type: THREE.HalfFloatType, samples: msaa, depthBuffer: true });
    this.output = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), outputMaterial(this.rt.texture));
    this.output.frustumCulled = false;
    this.outputScene.add(this.output);
  }

  async load(manifestUrl: string) {
    const m = this.manifest = await this.loader.json<Manifest>(manifestUrl);
    if (m.format !== 'prtkit.view') throw new Error(`${manifestUrl}: not a prtkit viewer manifest`);
    this.loader.base = new URL(manifestUrl, this.loader.base);  // arrays are relative to the manifest
    const g = m.geometry;
    const [pos, nrm, alb, idx] = await Promise.all([g.positions, g.normals, g.albedo, g.indices].map((r) => this.loader.array(r)));
    this.geometry.setAttribute('position', new THREE.BufferAttribute(pos as Float32Array, 3));
    this.geometry.setAttribute('normal', new THREE.BufferAttribute(nrm as Float32Array, 3));
    this.geometry.setAttribute('albedo', new THREE.BufferAttribute(alb as Float32Array, 3));
    this.geometry.setAttribute('color', new THREE.BufferAttribute(alb as Float32Array, 3));
    this.geometry.setIndex(new THREE.BufferAttribute(idx as Uint32Array, 1));
    if (m.sampleKind === 'texels' && m.texels && g.uvs) {
      const [uvs, index, salb] = await Promise.all([g.uvs, m.texels.index, m.texels.albedo].map((r) => this.loader.array(r)));
      this.geometry.setAttribute('uv', new THREE.BufferAttribute(uvs as Float32Array, 2));
      const [W, H] = m.texels.resolution;
      this.texelIndex = makeIndexTexture(index as Float32Array, W, H);
      this.sampleAlbedo = makeDataTexture(m.nSamples, salb as Float32Array);
    }
    this.geometry.boundingSphere = new THREE.Sphere(new THREE.Vector3(...m.bounds.center), m.bounds.radius);
    this.stats.vertices = m.nVertices;
    this.stats.triangles = m.nFaces;

    this.prtMesh = new THREE.Mesh(this.geometry);
    this.sunMesh = new THREE.Mesh(this.geometry, new THREE.MeshLambertMaterial({
      vertexColors: true, blending: THREE.AdditiveBlending, depthFunc: THREE.LessEqualDepth, depthWrite: false,
      polygonOffset: true, polygonOffsetFactor: -1, polygonOffsetUnits: -1, transparent: true,
    }));
    this.sunMesh.castShadow = true;
    this.sunMesh.receiveShadow = true;
    this.sunMesh.renderOrder = 1;
    this.sunMesh.visible = false;
    this.bgMaterial = backgroundMaterial(new THREE.DataTexture(new Float32Array(4), 1, 1, THREE.RGBAFormat, THREE.FloatType));
    this.bgMesh = new THREE.Mesh(new THREE.BoxGeometry(1, 1, 1), this.bgMaterial);
    this.bgMesh.frustumCulled = false;
    this.bgMesh.renderOrder = -1;
    this.scene.add(this.bgMesh, this.prtMesh, this.sunMesh, this.sun, this.sun.target);
    this.setupSun();

    const c = new THREE.Vector3(...m.bounds.center);
    this.controls.target.copy(c);
    this.setOrbit(30, 20, this.framingDistance());

    this.probes = m.probes.slice();
    this.fillSelect('probe', this.probes.map((p) => [p.id, p.label]), m.defaultProbe);
    this.fillSelect('set', m.sets.map((s) => [s.id, s.label]), m.defaultSet);
    this.bindUi();
    if (params.has('exposure')) {
      const slider = $<HTMLInputElement>('exposure');
      slider.value = params.get('exposure')!;
      slider.dispatchEvent(new Event('input'));
    }
    await this.setProbe(params.get('probe') ?? m.defaultProbe);
    await this.setSet(params.get('set') ?? m.defaultSet);
    this.requestRender();
  }

  fillSelect(id: string, items: [string, string][], value: string) {
    const sel = $<HTMLSelectElement>(id);
    sel.innerHTML = '';
    for (const [v, label] of items) {
      const o = document.createElement('option');
      o.value = v; o.textContent = label; sel.appendChild(o);
    }
    sel.value = value;
  }

  setupSun() {
    const b = this.manifest.bounds;
    const s = this.sun.shadow;
    s.mapSize.set(2048, 2048);
    const cam = s.camera as THREE.OrthographicCamera;
    cam.left = cam.bottom = -b.radius * 1.1; cam.right = cam.top = b.radius * 1.1;
    cam.near = 0.01 * b.radius; cam.far = 4 * b.radius;
    s.bias = -0.0005;
    s.normalBias = 0.01 * b.radius;
    this.sun.castShadow = true;
    this.sun.target.position.set(...(b.center as [number, number, number]));
  }

  /** Orbit camera about the bounds centre: azimuth/elevation in degrees, +Y up (as prtkit render). */
  setOrbit(azDeg: number, elDeg: number, dist: number) {
    const az = THREE.MathUtils.degToRad(azDeg), el = THREE.MathUtils.degToRad(elDeg);
    const t = this.controls.target;
    this.camera.position.set(t.x + dist * Math.cos(el) * Math.sin(az), t.y + dist * Math.sin(el), t.z + dist * Math.cos(el) * Math.cos(az));
    this.camera.near = Math.max(1e-4, dist - 2 * this.manifest.bounds.radius, 0.01 * dist);
    this.camera.far = dist + 4 * this.manifest.bounds.radius;
    this.camera.lookAt(t);
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.requestRender();
  }

  /** prtkit render's auto-framing: the bounding sphere fits the narrower field of view, with 8% margin. */
  framingDistance(): number {
    const halfV = THREE.MathUtils.degToRad(this.camera.fov) / 2;
    const halfH = Math.atan(Math.tan(halfV) * this.camera.aspect);
    return 1.08 * this.manifest.bounds.radius / Math.sin(Math.min(halfV, halfH));
  }

  /** Explicit camera (tests): eye, target, up and vertical field of view in degrees. */
  setCamera(eye: number[], target: number[], up: number[], fovYDeg: number, near?: number, far?: number) {
    this.camera.up.set(up[0], up[1], up[2]);
    this.camera.position.set(eye[0], eye[1], eye[2]);
    this.controls.target.set(target[0], target[1], target[2]);
    this.camera.fov = fovYDeg;
    const d = this.camera.position.distanceTo(this.controls.target);
    this.camera.near = near ?? Math.max(1e-4, 0.01 * d);
    this.camera.far = far ?? d + 4 * this.manifest.bounds.radius;
    this.camera.lookAt(this.controls.target);
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  async buildSet(def: TransferSet): Promise<ActiveSet> {
    const order = this.manifest.order;
    const texels = this.manifest.sampleKind === 'texels' ? this.manifest.texels : null;
    const n = texels ? this.manifest.nSamples : this.manifest.nVertices;
    if (def.kind === 'full') {
      const d = def as FullSet;
      const data = await this.loader.array(d.transfer) as Float32Array;
      const tex = makeDataTexture(n * d.texelsPerVertex, data);
      const material = texels
        ? fullTransferTexelMaterial(d.texelsPerVertex, tex, this.texelIndex!, this.sampleAlbedo!, texels.resolution[0], texels.resolution[1])
        : fullTransferMaterial(d.texelsPerVertex, tex);
      const uLW = material.uniforms.uLW.value as THREE.Vector4[];
      return {
        def, material, attributes: {}, gpuBytes: (tex.image.data as Float32Array).byteLength,
        update: (light) => fillLightWeights(uLW, light, order, d.channels),
      };
    }
    const d = def as CompressedSet;
    const [ids, weights, basis, scale] = await Promise.all([
      this.loader.array(d.clusterIds), this.loader.array(d.weights), this.loader.array(d.basis),
      d.weightScale ? this.loader.array(d.weightScale) : Promise.resolve(null),
    ]);
    const A = d.weightAttributes, NW = 4 * A, N = d.vectors, K = d.clusters;
    if (texels) {
      // per sample (1 + A) texels: [id, 0, 0, 0], then the weights (int16 q decoded to q / 32767, as GL does)
      const rec = new Float32Array(n * (1 + A) * 4);
      const int16 = weights instanceof Int16Array;
      for (let s = 0; s < n; s++) {
        const o = s * (1 + A) * 4;
        rec[o] = ids[s];
        for (let j = 0; j < NW; j++) {
          const w = weights[s * NW + j];
          rec[o + 4 + j] = int16 ? Math.max(w / 32767, -1) : w;
        }
      }
      const records = makeDataTexture(n * (1 + A), rec);
      const tex = makeDataTexture(K * (1 + NW));
      const material = compressedTexelMaterial(A, records, tex, this.texelIndex!, this.sampleAlbedo!,
        texels.resolution[0], texels.resolution[1]);
      const constants = tex.image.data as Float32Array;
      return {
        def, material, attributes: {}, gpuBytes: constants.byteLength + (records.image.data as Float32Array).byteLength,
        update: (light) => {
          fillClusterConstants(constants, basis as Float32Array, scale as Float32Array | null, K, N, NW, d.channels, light, order);
          tex.needsUpdate = true;
        },
      };
    }
    const attributes: Record<string, THREE.BufferAttribute> = {};
    const idF = new Float32Array(n);
    for (let i = 0; i < n; i++) idF[i] = ids[i];
    attributes.prtCluster = new THREE.BufferAttribute(idF, 1);
    // weights arrive as (n, 4A), padded by the server; int16 q means q / 32767 (scale folded into the basis)
    for (let a = 0; a < A; a++) {
      const W = weights instanceof Int16Array ? new Int16Array(n * 4) : new Float32Array(n * 4);
      for (let i = 0; i < n; i++) for (let q = 0; q < 4; q++) W[4 * i + q] = weights[i * NW + 4 * a + q];
      attributes[`prtW${a}`] = new THREE.BufferAttribute(W, 4, W instanceof Int16Array);  // int16: q / 32767
    }
    const tex = makeDataTexture(K * (1 + NW));
    const material = compressedMaterial(A, tex);
    const constants = tex.image.data as Float32Array;
    let attrBytes = idF.byteLength;
    for (const a of Object.values(attributes)) attrBytes += (a.array as ArrayLike<number> & { byteLength: number }).byteLength;
    return {
      def, material, attributes, gpuBytes: constants.byteLength + attrBytes,
      update: (light) => {
        fillClusterConstants(constants, basis as Float32Array, scale as Float32Array | null, K, N, NW, d.channels, light, order);
        tex.needsUpdate = true;
      },
    };
  }

  async setSet(id: string) {
    const def = this.manifest.sets.find((s) => s.id === id);
    if (!def) throw new Error(`no transfer set ${id}`);
    let s = this.sets.get(id);
    if (!s) { s = await this.buildSet(def); this.sets.set(id, s); }
    if (this.active) for (const name of Object.keys(this.active.attributes)) this.geometry.deleteAttribute(name);
    for (const [name, attr] of Object.entries(s.attributes)) this.geometry.setAttribute(name, attr);
    this.active = s;
    s.material.uniforms.uAlbedoMul.value = this.manifest.albedoApplied ? 0 : 1;
    this.prtMesh.material = s.material;
    this.stats.set = id;
    this.stats.gpuBytes = s.gpuBytes;
    $<HTMLSelectElement>('set').value = id;
    this.lightChanged();
  }

  async setProbe(id: string) {
    const p = this.probes.find((q) => q.id === id);
    if (!p) throw new Error(`no probe ${id}`);
    const order = this.manifest.order;
    const base = new Float64Array(order * order * 3);
    for (let i = 0; i < order * order && i < p.sh.length; i++) for (let k = 0; k < 3; k++) base[3 * i + k] = p.sh[i][k];
    this.lightBase = base;
    this.probe = p;
    if (p.background) {
      const arr = await this.loader.array(p.background) as Float32Array;
      this.setBackground(arr, p.background.shape[1], p.background.shape[0], 3);
    }
    this.bgMesh.visible = !!p.background && $<HTMLInputElement>('background').checked;
    // the sun starts at the probe's dominant direction: the band-1 vector (Y1-1 ~ -y, Y10 ~ z, Y11 ~ -x)
    const lum = (i: number) => 0.2126 * base[3 * i] + 0.7152 * base[3 * i + 1] + 0.0722 * base[3 * i + 2];
    if (order > 1) this.sunDir0.set(-lum(3), -lum(1), lum(2));
    if (this.sunDir0.lengthSq() < 1e-12) this.sunDir0.set(0, 1, 0);
    this.sunDir0.normalize();
    // mean radiance of the probe (L00 Y00, luminance): sets the sun's scale and the first exposure
    this.meanRadiance = Math.max(1e-6, lum(0) * 0.28209479177387814);
    if (!this.exposureSet) {
      this.exposureSet = true;
      const ev = Math.max(-8, Math.min(8, Math.round(10 * Math.log2(0.5 / this.meanRadiance)) / 10));
      const slider = $<HTMLInputElement>('exposure');
      slider.value = String(ev);
      slider.dispatchEvent(new Event('input'));
    }
    this.updateSun();
    this.stats.probe = id;
    $<HTMLSelectElement>('probe').value = id;
    this.lightChanged();
  }

  setBackground(data: ArrayLike<number>, width: number, height: number, stride: number) {
    const rgba = new Float32Array(width * height * 4);
    for (let i = 0; i < width * height; i++) {
      rgba[4 * i] = data[stride * i]; rgba[4 * i + 1] = data[stride * i + 1]; rgba[4 * i + 2] = data[stride * i + 2]; rgba[4 * i + 3] = 1;
    }
    const tex = new THREE.DataTexture(rgba, width, height, THREE.RGBAFormat, THREE.FloatType);
    tex.wrapS = THREE.RepeatWrapping;
    tex.minFilter = tex.magFilter = THREE.LinearFilter;
    tex.needsUpdate = true;
    const old = this.bgMaterial.uniforms.uEnv.value as THREE.Texture;
    this.bgMaterial.uniforms.uEnv.value = tex;
    old.dispose();
  }

  /** Row-major 3x3 light rotation R: the light becomes g(d) = f(R^T d). */
  setLightRotation(R: number[]) {
    this.lightRot = R.slice();
    this.lightChanged();
  }

  /** Rotate the SH light (Ivanic-Ruedenberg, in the page) and refresh the shader constants. */
  lightChanged() {
    if (!this.active || !this.lightBase.length) return;
    const t0 = performance.now();
    this.light = rotateSH(this.lightBase, this.lightRot, this.manifest.order);
    this.active.update(this.light);
    this.stats.lightChangeMs = performance.now() - t0;
    const R = this.lightRot;
    (this.bgMaterial.uniforms.uLightRot.value as THREE.Matrix3).set(R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8]);
    const d = this.sunDir0.clone().applyMatrix3(new THREE.Matrix3().set(R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8]));
    const b = this.manifest.bounds;
    this.sun.position.set(b.center[0] + 2 * b.radius * d.x, b.center[1] + 2 * b.radius * d.y, b.center[2] + 2 * b.radius * d.z);
    this.requestRender();
  }

  bindUi() {
    $<HTMLSelectElement>('set').onchange = (e) => this.guard(this.setSet((e.target as HTMLSelectElement).value));
    $<HTMLSelectElement>('probe').onchange = (e) => this.guard(this.setProbe((e.target as HTMLSelectElement).value));
    $<HTMLSelectElement>('tonemap').onchange = (e) => {
      const v = (e.target as HTMLSelectElement).value;
      const map: Record<string, THREE.ToneMapping> = {
        none: THREE.NoToneMapping, linear: THREE.LinearToneMapping, reinhard: THREE.ReinhardToneMapping,
        aces: THREE.ACESFilmicToneMapping, agx: THREE.AgXToneMapping, neutral: THREE.NeutralToneMapping,
      };
      this.renderer.toneMapping = map[v];
      (this.output.material as THREE.Material).needsUpdate = true;
      this.requestRender();
    };
    $<HTMLInputElement>('exposure').oninput = (e) => {
      const ev = Number((e.target as HTMLInputElement).value);
      (this.output.material as THREE.ShaderMaterial).uniforms.uExposure.value = Math.pow(2, ev);
      $('exposureValue').textContent = `${ev >= 0 ? '+' : ''}${ev.toFixed(1)} EV`;
      this.requestRender();
    };
    $<HTMLInputElement>('background').onchange = (e) => {
      this.bgMesh.visible = (e.target as HTMLInputElement).checked && !!this.probe.background;
      this.requestRender();
    };
    $<HTMLInputElement>('sun').onchange = (e) => { this.sunMesh.visible = (e.target as HTMLInputElement).checked; this.updateSun(); };
    $<HTMLInputElement>('sunIntensity').oninput = () => this.updateSun();
    $<HTMLButtonElement>('resetLight').onclick = () => this.setLightRotation([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    window.addEventListener('keydown', (e) => {
      if (e.key === 'c') {  // flip between the compressed set and its source
        const cur = this.active?.def;
        if (!cur) return;
        const other = cur.kind === 'compressed' ? (cur as CompressedSet).of
          : this.manifest.sets.find((s) => s.kind === 'compressed' && (s as CompressedSet).of === cur.id)?.id;
        if (other) this.guard(this.setSet(other));
      }
    });
    this.bindLightDrag();
    this.bindDrop();
    window.addEventListener('resize', () => this.resize());
    this.resize();
  }

  updateSun() {
    // slider = sun irradiance in units of the sky's mean irradiance (pi x mean radiance)
    const k = Number($<HTMLInputElement>('sunIntensity').value) * Math.PI * this.meanRadiance;
    this.sun.intensity = this.sunMesh?.visible ? k : 0;
    this.requestRender();
  }

  bindLightDrag() {
    const canvas = this.renderer.domElement;
    canvas.addEventListener('contextmenu', (e) => e.preventDefault());
    let last: [number, number] | null = null;
    canvas.addEventListener('pointerdown', (e) => {
      if (e.shiftKey || e.button === 2) {
        last = [e.clientX, e.clientY];
        this.controls.enabled = false;
        canvas.setPointerCapture(e.pointerId);
      }
    });
    canvas.addEventListener('pointermove', (e) => {
      if (!last) return;
      const dx = e.clientX - last[0], dy = e.clientY - last[1];
      last = [e.clientX, e.clientY];
      // yaw about world +Y, pitch about the camera's right axis
      const right = new THREE.Vector3().setFromMatrixColumn(this.camera.matrixWorld, 0).normalize();
      const yaw = axisAngle(0, 1, 0, dx * 0.01);
      const pitch = axisAngle(right.x, right.y, right.z, dy * 0.01);
      this.setLightRotation(mat3Mul(yaw, mat3Mul(pitch, this.lightRot)));
    });
    const end = () => { last = null; this.controls.enabled = true; };
    canvas.addEventListener('pointerup', end);
    canvas.addEventListener('pointercancel', end);
  }

  bindDrop() {
    window.addEventListener('dragover', (e) => { e.preventDefault(); });
    window.addEventListener('drop', (e) => {
      e.preventDefault();
      const f = e.dataTransfer?.files?.[0];
      if (f) this.guard(this.addProbeFile(f.name, new Uint8Array(0), f));
    });
  }

  /** A user's .hdr: projected by the local server when there is one (`prtkit view`), else in the page. */
  async addProbeFile(name: string, bytes: Uint8Array, file?: File) {
    if (file) bytes = new Uint8Array(await file.arrayBuffer());
    const head = new TextDecoder().decode(bytes.subarray(0, 16));
    if (!head.startsWith('#?')) {
      showMessage(`${name}: not a Radiance .hdr image (it does not start with "#?RADIANCE"); drop an .hdr file`);
      return null;
    }
    showMessage(`projecting ${name} ...`, false);
    const order = this.manifest.order;
    let probe: Probe;
    if (this.manifest.server) {
      const r = await fetch(`${this.manifest.server.probeApi}?order=${order}&name=${encodeURIComponent(name)}`,
        { method: 'POST', body: bytes as BodyInit, headers: {
          'Content-Type': 'application/octet-stream',
          // the per-server token of index.html: the server refuses uploads without it (cross-site writes)
          'X-Prtkit-Token': document.querySelector<HTMLMetaElement>('meta[name="prtkit-token"]')?.content ?? '' } });
      const j = await r.json();
      if (!r.ok) { showMessage(j.error ?? `${name}: the server could not read it (HTTP ${r.status})`); return null; }
      probe = j as Probe;
    } else {
      let img: { width: number; height: number; data: Float32Array };
      try {
        const loader = new HDRLoader().setDataType(THREE.FloatType);
        img = loader.parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer) as unknown as typeof img;
        if (!img || !img.width) throw new Error('no image');
      } catch (err) {
        showMessage(`${name}: not a readable Radiance .hdr image (${(err as Error).message})`);
        return null;
      }
      // three.js decodes RGBE as m / 255 * 2^(e-128); Radiance (and prtkit.io.images) use m / 256 * 2^(e-128)
      for (let i = 0; i < img.data.length; i++) img.data[i] *= 255 / 256;
      const sh = projectEquirect(img.data, img.width, img.height, order, 4);
      const rows: number[][] = [];
      for (let i = 0; i < order * order; i++) rows.push([sh[3 * i], sh[3 * i + 1], sh[3 * i + 2]]);
      probe = { id: `user:${name}`, label: name, sh: rows, background: null };
      this.probes.push(probe);
      this.fillSelect('probe', this.probes.map((p) => [p.id, p.label]), probe.id);
      await this.setProbe(probe.id);
      this.setBackground(img.data, img.width, img.height, 4);
      this.bgMesh.visible = $<HTMLInputElement>('background').checked;
      showMessage('');
      return probe.id;
    }
    this.probes.push(probe);
    this.fillSelect('probe', this.probes.map((p) => [p.id, p.label]), probe.id);
    await this.setProbe(probe.id);
    showMessage('');
    return probe.id;
  }

  guard(p: Promise<unknown>) {
    p.catch((err) => showMessage(String((err as Error).message ?? err)));
  }

  resize() {
    const c = this.renderer.domElement;
    const w = c.clientWidth, h = c.clientHeight;
    if (!w || !h) return;
    this.renderer.setSize(w, h, false);
    this.rt.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    if (this.dirty) return;
    this.dirty = true;
    requestAnimationFrame(() => this.frame());
  }

  /** Render the linear radiance into `target`, then (on screen) tone map it. Returns the synced time in ms. */
  renderOnce(target: THREE.WebGLRenderTarget | null = null): number {
    const t0 = performance.now();
    this.renderer.setRenderTarget(target ?? this.rt);
    this.renderer.setClearColor(0x000000, 0);
    this.renderer.clear();
    this.renderer.render(this.scene, this.camera);
    if (!target) {
      this.renderer.setRenderTarget(null);
      this.renderer.render(this.outputScene, this.outputCamera);
    }
    // one-pixel readback waits for the GPU (software WebGL here), so the figure is the whole frame
    const px = new Uint8Array(4);
    const gl = this.renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return performance.now() - t0;
  }

  frame() {
    this.dirty = false;
    if (!this.manifest || !this.active) return;
    this.stats.frameMs = this.renderOnce();
    this.stats.bytesReceived = this.loader.bytes;
    const s = this.stats;
    $('info').textContent =
      `frame ${s.frameMs.toFixed(1)} ms · light change ${s.lightChangeMs.toFixed(2)} ms\n` +
      `${s.vertices.toLocaleString()} vertices · ${s.triangles.toLocaleString()} triangles · order ${this.manifest.order}` +
      (this.manifest.texels ? ` · ${this.manifest.nSamples.toLocaleString()} texel samples (${this.manifest.texels.resolution.join('x')})` : '') + '\n' +
      `received ${fmtBytes(s.bytesReceived)} · transfer on GPU ${fmtBytes(s.gpuBytes)}`;
  }

  /** Linear radiance (no exposure, no tone map) for the current view at w x h: RGBA float32, bottom row first. */
  readLinear(w: number, h: number): { width: number; height: number; base64: string } {
    const rt = new THREE.WebGLRenderTarget(w, h, { type: THREE.FloatType, samples: 0, depthBuffer: true });
    const aspect = this.camera.aspect;
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.renderOnce(rt);
    const buf = new Float32Array(w * h * 4);
    this.renderer.readRenderTargetPixels(rt, 0, 0, w, h, buf);
    rt.dispose();
    this.camera.aspect = aspect;
    this.camera.updateProjectionMatrix();
    const bytes = new Uint8Array(buf.buffer);
    let s = '';
    for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    return { width: w, height: h, base64: btoa(s) };
  }

  /** Mean synced frame time over `frames` renders (ms). */
  benchFrames(frames: number): number {
    this.renderOnce();
    const t0 = performance.now();
    for (let i = 0; i < frames; i++) this.renderOnce();
    return (performance.now() - t0) / frames;
  }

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

declare global { interface Window { prtViewer: unknown } }

async function start() {
  const canvas = $<HTMLCanvasElement>('view');
  const errors: string[] = [];
  const viewer = new Viewer(canvas, new URL('.', location.href));
  const api = {
    ready: false, errors, viewer,
    sh: { evalSH: (d: number[], order: number) => Array.from(evalSH(d[0], d[1], d[2], order)),
          rotateSH: (c: number[], R: number[], order: number) => Array.from(rotateSH(c, R, order)),
          rotationBlocks: (R: number[], order: number) => shRotationBlocks(R, order).map((b) => Array.from(b)),
          projectEquirect: (rgb: number[], w: number, h: number, order: number) => Array.from(projectEquirect(rgb, w, h, order)) },
    texWidth: TEX_WIDTH,
    /** Load a .glb with three.js's GLTFLoader and describe what it found (tests of the glTF export). */
    inspectGLTF: async (url: string) => {
      const { GLTFLoader } = await import('three/addons/loaders/GLTFLoader.js');
      const gltf = await new GLTFLoader().loadAsync(url);
      const meshes: unknown[] = [];
      gltf.scene.traverse((o) => {
        const m = o as THREE.Mesh;
        if (!m.isMesh) return;
        const g = m.geometry as THREE.BufferGeometry;
        const attrs: Record<string, { count: number; itemSize: number; normalized: boolean; first: number[] }> = {};
        for (const [name, a] of Object.entries(g.attributes)) {
          const ba = a as THREE.BufferAttribute;
          attrs[name] = { count: ba.count, itemSize: ba.itemSize, normalized: ba.normalized,
                          first: Array.from((ba.array as ArrayLike<number> & Iterable<number>)).slice(0, 8) };
        }
        meshes.push({ name: m.name, attributes: attrs, indexCount: g.index?.count ?? 0 });
      });
      return { meshes, asset: gltf.asset, parserExtensions: gltf.parser.json.extensionsUsed ?? [],
               primitiveExtensions: gltf.parser.json.meshes?.[0]?.primitives?.[0]?.extensions ?? {} };
    },
    /** Parse three.js LightProbe JSON with ObjectLoader; irradiance at the given normals (tests). */
    lightProbeIrradiance: (json: unknown, normals: number[][]) => {
      const obj = new THREE.ObjectLoader().parse(json as Record<string, unknown>) as unknown as THREE.LightProbe;
      return { type: (obj as THREE.Object3D).type,
               irradiance: normals.map((n) => obj.sh.getIrradianceAt(new THREE.Vector3(n[0], n[1], n[2]), new THREE.Vector3()).toArray()) };
    },
  };
  window.prtViewer = api;
  try {
    await viewer.load(params.get('data') ?? 'data/manifest.json');
    api.ready = true;
  } catch (err) {
    const msg = `could not load the data: ${(err as Error).message}`;
    errors.push(msg);
    showMessage(msg);
    console.error(msg);
  }
}

start();
