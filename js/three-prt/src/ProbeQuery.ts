// A full-screen pass of volume queries: one `incidentSH` per texel of a float render target, at points given in a
// data texture. It reads the GLSL query back (tests compare it with prtkit's Python query) and times it
// (benchmarks/volume_glsl_bench.py: the cost of one query on the GPU).
import * as THREE from 'three';
import { FETCH_GLSL, TEX_WIDTH, makeDataTexture } from './dataTexture.js';
import type { ProbeSource } from './ProbeVolume.js';

/** Queries `source` at `points` ((n, 3) float32) on `renderer`'s GPU. */
export class ProbeQueryPass {
  readonly n: number;
  readonly width: number;
  readonly height: number;
  private readonly target: THREE.WebGLRenderTarget;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);
  private readonly material: THREE.ShaderMaterial;
  private readonly pointsTex: THREE.DataTexture;

  constructor(private readonly renderer: THREE.WebGLRenderer, readonly source: ProbeSource, points: Float32Array) {
    this.n = points.length / 3;
    this.width = Math.min(this.n, TEX_WIDTH);
    this.height = Math.ceil(this.n / this.width);
    const rec = new Float32Array(this.n * 4);
    for (let i = 0; i < this.n; i++) rec.set(points.subarray(3 * i, 3 * i + 3), 4 * i);
    this.pointsTex = makeDataTexture(this.n, rec);
    this.target = new THREE.WebGLRenderTarget(this.width, this.height, { type: THREE.FloatType, depthBuffer: false });
    this.material = new THREE.ShaderMaterial({
      uniforms: { ...source.uniforms, uPoints: { value: this.pointsTex }, uCoeff: { value: -1 }, uEmpty: { value: 0 } },
      vertexShader: 'void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }',
      fragmentShader: /* glsl */ `
${source.glsl}
uniform highp sampler2D uPoints;
uniform int uCoeff;
uniform float uEmpty;
${FETCH_GLSL}
void main() {
  int t = int(gl_FragCoord.y) * ${this.width} + int(gl_FragCoord.x);
  if (t >= ${this.n}) discard;
  vec3 x = prtFetch(uPoints, t).xyz;
  if (uEmpty > 0.5) { gl_FragColor = vec4(x, 1.0); return; }      // the pass without the query (its overhead)
  vec3 L[PV_NO2]; vec3 dL[PV_NG];
  incidentSH(x, L, dL);
  vec3 s = vec3(0.0);
  if (uCoeff < 0) {                                                 // every coefficient stays live (timing)
    for (int i = 0; i < PV_NO2; i++) s += L[i];
    for (int i = 0; i < PV_NG; i++) s += dL[i];
  } else s = uCoeff < PV_NO2 ? L[uCoeff] : dL[uCoeff - PV_NO2];
  gl_FragColor = vec4(s, 1.0);
}`,
    });
    const quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), this.material);
    quad.frustumCulled = false;
    this.scene.add(quad);
  }

  private render() {
    const prev = this.renderer.getRenderTarget();
    this.renderer.setRenderTarget(this.target);
    this.renderer.render(this.scene, this.camera);
    this.renderer.setRenderTarget(prev);
  }

  /**
   * (n, 3) float32: coefficient `k` of every point's query, k < n_out^2 the incident SH L_k, then the blended
   * gradients (direction a, coefficient i at n_out^2 (1 + a) + i).
   */
  read(k: number): Float32Array {
    this.material.uniforms.uCoeff.value = k;
    this.material.uniforms.uEmpty.value = 0;
    this.render();
    const buf = new Float32Array(this.width * this.height * 4);
    this.renderer.readRenderTargetPixels(this.target, 0, 0, this.width, this.height, buf);
    const out = new Float32Array(this.n * 3);
    for (let i = 0; i < this.n; i++) out.set(buf.subarray(4 * i, 4 * i + 3), 3 * i);
    return out;
  }

  /** Mean synced time (ms) of one pass of n queries over `reps` passes; `empty`: the same pass without them. */
  time(reps: number, empty = false): number {
    this.material.uniforms.uCoeff.value = -1;
    this.material.uniforms.uEmpty.value = empty ? 1 : 0;
    const px = new Float32Array(4);
    this.render();                                                  // compile and upload outside the timing
    this.renderer.readRenderTargetPixels(this.target, 0, 0, 1, 1, px);
    const t0 = performance.now();
    for (let r = 0; r < reps; r++) {
      this.render();
      this.renderer.readRenderTargetPixels(this.target, 0, 0, 1, 1, px);   // waits for the GPU
    }
    return (performance.now() - t0) / reps;
  }

  dispose() { this.target.dispose(); this.material.dispose(); this.pointsTex.dispose(); }
}
