// The viewer's two extra passes around the PRT mesh: the probe as a background that turns with the light, and
// the final pass that applies exposure, three.js tone mapping and sRGB to the linear radiance buffer.
import * as THREE from 'three';

/** The tone maps of the page's menu. */
export const TONE_MAPS: Record<string, THREE.ToneMapping> = {
  none: THREE.NoToneMapping, linear: THREE.LinearToneMapping, reinhard: THREE.ReinhardToneMapping,
  aces: THREE.ACESFilmicToneMapping, agx: THREE.AgXToneMapping, neutral: THREE.NeutralToneMapping,
};

/** Sky background: the probe's small equirect image, looked up at R^T d so it turns with the light. */
export function backgroundMaterial(env: THREE.Texture): THREE.ShaderMaterial {
  return new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3,
    uniforms: { uEnv: { value: env }, uLightRot: { value: new THREE.Matrix3() } },
    vertexShader: /* glsl */ `
out vec3 vDir;
void main() {
  vDir = position;
  vec4 p = projectionMatrix * mat4(mat3(viewMatrix)) * vec4(position, 1.0);
  gl_Position = p.xyww;
}`,
    fragmentShader: /* glsl */ `
precision highp float;
uniform sampler2D uEnv;
uniform mat3 uLightRot;
in vec3 vDir;
layout(location = 0) out highp vec4 fragColor;
const float PI = 3.141592653589793;
void main() {
  vec3 d = normalize(normalize(vDir) * uLightRot);     // row vector: R^T d
  float u = atan(d.z, d.x) / (2.0 * PI) + 0.5;         // three.js equirect mapping (docs/conventions.md)
  float v = 0.5 - asin(clamp(d.y, -1.0, 1.0)) / PI;    // row 0 at the top
  fragColor = vec4(texture(uEnv, vec2(u, v)).rgb, 0.0);
}`,
    side: THREE.BackSide,
    depthWrite: false,
    depthTest: false,
  });
}

/** The background box: set its image (any stride of RGB floats) and the light rotation it follows. */
export class Background {
  readonly material = backgroundMaterial(new THREE.DataTexture(new Float32Array(4), 1, 1, THREE.RGBAFormat, THREE.FloatType));
  readonly mesh = new THREE.Mesh(new THREE.BoxGeometry(1, 1, 1), this.material);

  constructor() {
    this.mesh.frustumCulled = false;
    this.mesh.renderOrder = -1;
  }

  setImage(data: ArrayLike<number>, width: number, height: number, stride: number) {
    const rgba = new Float32Array(width * height * 4);
    for (let i = 0; i < width * height; i++) {
      rgba[4 * i] = data[stride * i]; rgba[4 * i + 1] = data[stride * i + 1]; rgba[4 * i + 2] = data[stride * i + 2]; rgba[4 * i + 3] = 1;
    }
    const tex = new THREE.DataTexture(rgba, width, height, THREE.RGBAFormat, THREE.FloatType);
    tex.wrapS = THREE.RepeatWrapping;
    tex.minFilter = tex.magFilter = THREE.LinearFilter;
    tex.needsUpdate = true;
    const old = this.material.uniforms.uEnv.value as THREE.Texture;
    this.material.uniforms.uEnv.value = tex;
    old.dispose();
  }

  /** Row-major light rotation R. */
  setRotation(R: number[]) {
    (this.material.uniforms.uLightRot.value as THREE.Matrix3).set(R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8]);
  }
}

/** Final pass: exposure, then three.js tone mapping and sRGB encoding of the linear radiance buffer. */
export function outputMaterial(linear: THREE.Texture): THREE.ShaderMaterial {
  return new THREE.ShaderMaterial({
    uniforms: { tLinear: { value: linear }, uExposure: { value: 1 } },
    vertexShader: `varying vec2 vUv; void main() { vUv = uv; gl_Position = vec4(position.xy, 0.0, 1.0); }`,
    fragmentShader: /* glsl */ `
uniform sampler2D tLinear;
uniform float uExposure;
varying vec2 vUv;
void main() {
  gl_FragColor = vec4(texture2D(tLinear, vUv).rgb * uExposure, 1.0);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
}`,
    depthTest: false,
    depthWrite: false,
  });
}
