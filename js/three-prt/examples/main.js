// three-prt example: a glb from `prtkit export --gltf` in a plain three.js scene, relit by PRT, with the
// viewer's sun + shadow map on top of the PRT sky. Read it top to bottom; each step is a few lines.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { PRTExtension, PRTLighting } from 'three-prt';

/** A sky for glbs exported without lighting: white above, dim below (order 2, prtkit's SH convention). */
const FALLBACK_SKY = [[2.0, 2.0, 2.0], [0, 0, 0], [1.0, 1.0, 1.0], [0, 0, 0]];

/**
 * Build the scene in `parent`. options: glb (URL), hdr (URL of an equirect .hdr, optional: else the lighting
 * recorded in the glb), sun (bool). Returns the pieces, so that you can play with them from the console.
 */
export async function start(parent, { glb, hdr = null, sun = false } = {}) {
  // 1. renderer, scene, camera, orbit controls: nothing PRT-specific
  const renderer = new THREE.WebGLRenderer({ antialias: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.toneMapping = THREE.ACESFilmicToneMapping;
  renderer.shadowMap.enabled = true;
  parent.prepend(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x202020);
  const camera = new THREE.PerspectiveCamera(35, window.innerWidth / window.innerHeight, 0.01, 100);
  const controls = new OrbitControls(camera, renderer.domElement);

  // 2. the glb: the plugin gives each prtkit mesh a PRTMaterial (a MeshStandardMaterial with PRT sky light)
  const loader = new GLTFLoader().register((parser) => new PRTExtension(parser));
  const gltf = await loader.loadAsync(glb);
  scene.add(gltf.scene);

  // 3. the light: SH coefficients (here those the export recorded), or an .hdr projected in the page
  const lighting = new PRTLighting(gltf.userData.prtkit?.lighting?.sh ?? FALLBACK_SKY);
  if (hdr) await lighting.loadHDR(hdr, gltf.scene.getObjectByProperty('isMesh', true)?.userData.prt?.order ?? 3);
  lighting.add(gltf.scene);                      // refreshes the cluster constants once, now

  // 4. the sun: an ordinary DirectionalLight with a shadow map; PRT meshes cast and receive its shadows
  const bounds = new THREE.Box3().setFromObject(gltf.scene).getBoundingSphere(new THREE.Sphere());
  const sunLight = new THREE.DirectionalLight(0xffffff, 3 * Math.PI * meanRadiance(lighting));
  sunLight.castShadow = true;
  sunLight.shadow.mapSize.set(2048, 2048);
  Object.assign(sunLight.shadow.camera, { left: -1.1 * bounds.radius, right: 1.1 * bounds.radius,
    top: 1.1 * bounds.radius, bottom: -1.1 * bounds.radius, near: 0.01 * bounds.radius, far: 4 * bounds.radius });
  sunLight.shadow.bias = -0.0005;
  sunLight.shadow.normalBias = 0.01 * bounds.radius;
  sunLight.target.position.copy(bounds.center);
  sunLight.visible = sun;
  scene.add(sunLight, sunLight.target);
  gltf.scene.traverse((o) => { if (o.isMesh) { o.castShadow = true; o.receiveShadow = true; } });
  const sunDir0 = dominantDirection(lighting);
  const placeSun = () => {
    const d = sunDir0.clone().applyQuaternion(lighting.rotation);
    sunLight.position.copy(bounds.center).addScaledVector(d, 2 * bounds.radius);
  };
  placeSun();

  // 5. frame the model as `prtkit render` does (azimuth 30, elevation 20, the sphere fits with 8% margin)
  const halfV = THREE.MathUtils.degToRad(camera.fov) / 2, halfH = Math.atan(Math.tan(halfV) * camera.aspect);
  const fit = 1.08 * bounds.radius / Math.sin(Math.min(halfV, halfH));
  camera.near = Math.max(1e-4, fit - 2 * bounds.radius, 0.01 * fit);
  camera.far = fit + 4 * bounds.radius;
  camera.updateProjectionMatrix();
  const az = THREE.MathUtils.degToRad(30), el = THREE.MathUtils.degToRad(20);
  camera.position.copy(bounds.center).add(new THREE.Vector3(Math.cos(el) * Math.sin(az), Math.sin(el), Math.cos(el) * Math.cos(az)).multiplyScalar(fit));
  controls.target.copy(bounds.center);
  controls.update();

  // 6. shift+drag turns the light: one setRotation per pointer move, which refreshes the constants once
  let last = null;
  const canvas = renderer.domElement;
  canvas.addEventListener('pointerdown', (e) => { if (e.shiftKey) { last = [e.clientX, e.clientY]; controls.enabled = false; } });
  canvas.addEventListener('pointermove', (e) => {
    if (!last) return;
    const yaw = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 1, 0), (e.clientX - last[0]) * 0.01);
    last = [e.clientX, e.clientY];
    lighting.setRotation(yaw.multiply(lighting.rotation));
    placeSun();
  });
  canvas.addEventListener('pointerup', () => { last = null; controls.enabled = true; });
  window.addEventListener('resize', () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
  });

  renderer.setAnimationLoop(() => renderer.render(scene, camera));
  return { renderer, scene, camera, controls, gltf, lighting, sun: sunLight, setSun: (on) => { sunLight.visible = on; } };
}

/** Mean radiance of the light (L00 Y00, luminance): the sun is scaled against it. */
function meanRadiance(lighting) {
  const c = lighting.coefficients;
  return Math.max(1e-6, (0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]) * 0.28209479177387814);
}

/** The light's dominant direction: its band-1 vector (prtkit's Y1-1 ~ -y, Y10 ~ z, Y11 ~ -x). */
function dominantDirection(lighting) {
  const c = lighting.coefficients;
  if (c.length < 12) return new THREE.Vector3(0, 1, 0);
  const lum = (i) => 0.2126 * c[3 * i] + 0.7152 * c[3 * i + 1] + 0.0722 * c[3 * i + 2];
  const d = new THREE.Vector3(-lum(3), -lum(1), lum(2));
  return d.lengthSq() > 1e-12 ? d.normalize() : new THREE.Vector3(0, 1, 0);
}
