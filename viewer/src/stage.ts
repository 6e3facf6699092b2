// Scene setup: renderer, camera and orbit controls, the linear radiance buffer and the output pass.
// The scene renders into a half-float target (linear radiance); the output pass tone maps it to the canvas.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { outputMaterial } from './output';

export interface Bounds { min: number[]; max: number[]; center: number[]; radius: number }

export class Stage {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera: THREE.PerspectiveCamera;
  readonly controls: OrbitControls;
  readonly rt: THREE.WebGLRenderTarget;
  readonly output: THREE.Mesh;
  private readonly outputScene = new THREE.Scene();
  private readonly outputCamera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);
  bounds: Bounds = { min: [-1, -1, -1], max: [1, 1, 1], center: [0, 0, 0], radius: 1 };

  constructor(canvas: HTMLCanvasElement, msaaParam: string | null) {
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
    // MSAA costs ~3x per frame in software WebGL (SwiftShader): off there unless asked for
    const gl = this.renderer.getContext();
    const dbg = gl.getExtension('WEBGL_debug_renderer_info');
    const software = /swiftshader|llvmpipe|software/i.test(String(dbg ? gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL) : ''));
    const msaa = Number(msaaParam ?? (software ? 0 : 4));
    this.rt = new THREE.WebGLRenderTarget(w, h, { type: THREE.HalfFloatType, samples: msaa, depthBuffer: true });
    this.output = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), outputMaterial(this.rt.texture));
    this.output.frustumCulled = false;
    this.outputScene.add(this.output);
  }

  get outputUniforms() { return (this.output.material as THREE.ShaderMaterial).uniforms; }

  /** Orbit camera about the bounds centre: azimuth/elevation in degrees, +Y up (as prtkit render). */
  setOrbit(azDeg: number, elDeg: number, dist: number) {
    const az = THREE.MathUtils.degToRad(azDeg), el = THREE.MathUtils.degToRad(elDeg);
    const t = this.controls.target;
    this.camera.position.set(t.x + dist * Math.cos(el) * Math.sin(az), t.y + dist * Math.sin(el), t.z + dist * Math.cos(el) * Math.cos(az));
    this.camera.near = Math.max(1e-4, dist - 2 * this.bounds.radius, 0.01 * dist);
    this.camera.far = dist + 4 * this.bounds.radius;
    this.camera.lookAt(t);
    this.camera.updateProjectionMatrix();
    this.controls.update();
  }

  /** prtkit render's auto-framing: the bounding sphere fits the narrower field of view, with 8% margin. */
  framingDistance(): number {
    const halfV = THREE.MathUtils.degToRad(this.camera.fov) / 2;
    const halfH = Math.atan(Math.tan(halfV) * this.camera.aspect);
    return 1.08 * this.bounds.radius / Math.sin(Math.min(halfV, halfH));
  }

  /** Explicit camera: eye, target, up and vertical field of view in degrees. */
  setCamera(eye: number[], target: number[], up: number[], fovYDeg: number, near?: number, far?: number) {
    this.camera.up.set(up[0], up[1], up[2]);
    this.camera.position.set(eye[0], eye[1], eye[2]);
    this.controls.target.set(target[0], target[1], target[2]);
    this.camera.fov = fovYDeg;
    const d = this.camera.position.distanceTo(this.controls.target);
    this.camera.near = near ?? Math.max(1e-4, 0.01 * d);
    this.camera.far = far ?? d + 4 * this.bounds.radius;
    this.camera.lookAt(this.controls.target);
    this.camera.updateProjectionMatrix();
  }

  /** Follow the canvas size; false when it has none (hidden). */
  resize(): boolean {
    const c = this.renderer.domElement;
    const w = c.clientWidth, h = c.clientHeight;
    if (!w || !h) return false;
    this.renderer.setSize(w, h, false);
    this.rt.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    return true;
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
}
