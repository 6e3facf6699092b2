// A GLTFLoader plugin for prtkit's LDPRT glTF (`prtkit ldprt export`, prtkit docs/exports.md "LDPRT glTF"): every
// primitive with `_LDPRT_AXIS0` gets an LDPRTMaterial. The file's skin and animations load as for any glTF
// (a THREE.SkinnedMesh and AnimationClips), so an AnimationMixer poses it and the lobes follow on the GPU.
//
//   const loader = new GLTFLoader().register((parser) => new LDPRTExtension(parser));
//   const gltf = await loader.loadAsync('character.glb');
//   const lighting = new PRTLighting(probeSH).add(gltf.scene);      // light and rotate it as for PRT
//   const mixer = new THREE.AnimationMixer(gltf.scene); mixer.clipAction(gltf.animations[0]).play();
//
// The attributes (GLTFLoader lower-cases custom names): `_LDPRT_AXIS{k}` (VEC3) becomes `ldprtAxis{k}`, TANGENT is
// also bound as `ldprtTangent` (the frame the lobes live in, needed without a normal map), and the
// `_LDPRT_ZH{k}_C{ch}_{j}` / `_LDPRT_LINEAR_C{ch}` VEC4s are packed into the material's coefficient texture and
// removed from the geometry (more than WebGL2's 16 attributes otherwise).
import type * as THREE from 'three';
import type { GLTF, GLTFLoaderPlugin, GLTFParser } from 'three/addons/loaders/GLTFLoader.js';
import { LDPRTMaterial, ldprtShading, ldprtTexelsPerVertex, type LDPRTEvaluation, type LDPRTFilter, type LDPRTModel } from './LDPRTMaterial.js';

/** asset.extras.prtkit_ldprt of an LDPRT glTF. */
export interface LDPRTAssetInfo {
  order: number; lobes: number; channels: number; explicitLinear: boolean; albedoApplied: boolean; shConvention?: string;
}

export interface LDPRTExtensionOptions {
  evaluation?: LDPRTEvaluation;
  /** Least-squares table bases (prtkit.ldprt.evaluate.basis_tables), texels x order^2 float32; point samples if absent. */
  basis?: { latlong?: Float32Array | null; cube?: Float32Array | null };
  /** Table filtering (default 'auto': the texture unit where the context filters float textures). */
  filter?: LDPRTFilter;
}

/** Pack an LDPRT primitive's coefficient attributes into the coefficient texture's texels (and remove them). */
export function packLDPRTAttributes(g: THREE.BufferGeometry, info: LDPRTAssetInfo, where = 'the primitive'): LDPRTModel {
  const NJ = Math.ceil(info.order / 4), NT = ldprtTexelsPerVertex(info);
  const names: string[] = [];
  for (let k = 0; k < info.lobes; k++) for (let ch = 0; ch < info.channels; ch++) for (let j = 0; j < NJ; j++) names.push(`_ldprt_zh${k}_c${ch}_${j}`);
  if (info.explicitLinear) for (let ch = 0; ch < info.channels; ch++) names.push(`_ldprt_linear_c${ch}`);
  const n = g.getAttribute('position').count;
  const coefficients = new Float32Array(n * NT * 4);
  names.forEach((name, t) => {
    const a = g.getAttribute(name) as THREE.BufferAttribute | undefined;
    if (!a || a.itemSize !== 4 || a.count !== n) throw new Error(`three-prt: ${where}: ${name.toUpperCase()} is missing or not a VEC4`);
    for (let v = 0; v < n; v++) for (let e = 0; e < 4; e++) coefficients[(v * NT + t) * 4 + e] = a.getComponent(v, e);
    g.deleteAttribute(name);
  });
  for (let k = 0; k < info.lobes; k++) {
    const a = g.getAttribute(`_ldprt_axis${k}`);
    if (!a || a.itemSize !== 3) throw new Error(`three-prt: ${where}: _LDPRT_AXIS${k} is missing or not a VEC3`);
    g.setAttribute(`ldprtAxis${k}`, a);
    g.deleteAttribute(`_ldprt_axis${k}`);
  }
  const t = g.getAttribute('tangent');
  if (!t || !g.getAttribute('normal')) throw new Error(`three-prt: ${where}: an LDPRT primitive needs NORMAL and TANGENT`);
  g.setAttribute('ldprtTangent', t);
  return { ...info, vertices: n, coefficients };
}

export class LDPRTExtension implements GLTFLoaderPlugin {
  readonly name = 'prtkit_ldprt';
  constructor(readonly parser: GLTFParser, readonly options: LDPRTExtensionOptions = {}) {}

  async afterRoot(result: GLTF): Promise<void> {
    const json = this.parser.json as { asset?: { extras?: { prtkit_ldprt?: LDPRTAssetInfo } } };
    const info = json.asset?.extras?.prtkit_ldprt;
    if (!info) return;                                   // not an LDPRT file: leave it to other plugins
    result.userData.prtkitLdprt = info;
    for (const scene of result.scenes) {
      scene.traverse((o) => {
        const mesh = o as THREE.Mesh;
        if (!mesh.isMesh || !mesh.geometry.getAttribute('_ldprt_axis0')) return;
        const model = packLDPRTAttributes(mesh.geometry, info, `mesh ${JSON.stringify(mesh.name)}`);
        const old = mesh.material as THREE.Material;
        const shading = ldprtShading(model, this.options.evaluation ?? 'full', this.options.basis ?? {}, this.options.filter ?? 'auto');
        mesh.material = new LDPRTMaterial(shading, info.albedoApplied, { name: old?.name ?? '', vertexColors: !!mesh.geometry.getAttribute('color') });
        old?.dispose();
        mesh.userData.ldprt = { order: info.order, lobes: info.lobes, channels: info.channels };
      });
    }
  }
}
