// A GLTFLoader plugin for prtkit's glTF export (`prtkit export --gltf`, docs/exports.md): every primitive with
// the PRTKIT_cpca_transfer extension gets a PRTMaterial that shades its _PRT_CLUSTER / _PRT_WEIGHTS* attributes.
//
//   const loader = new GLTFLoader().register((parser) => new PRTExtension(parser));
//   const gltf = await loader.loadAsync('bake.glb');
//   const lighting = new PRTLighting(gltf.userData.prtkit?.lighting.sh).add(gltf.scene);
import type * as THREE from 'three';
import type { GLTF, GLTFLoaderPlugin, GLTFParser } from 'three/addons/loaders/GLTFLoader.js';
import { PRTMaterial, compressedShading } from './PRTMaterial.js';

/** The extension's name in the glTF file. */
export const PRT_EXTENSION = 'PRTKIT_cpca_transfer';
/** The newest version of the extension's layout this package reads (absent in a file means 1). */
export const PRT_FORMAT_VERSION = 1;

interface ExtensionDef {
  version?: number; order: number; channels: number; clusters: number; vectors: number;
  weights: 'float32' | 'int16'; weightAttributes: number; table: number; albedoApplied: boolean;
}

export class PRTExtension implements GLTFLoaderPlugin {
  readonly name = PRT_EXTENSION;
  constructor(readonly parser: GLTFParser) {}

  async afterRoot(result: GLTF): Promise<void> {
    const json = this.parser.json as { extensionsUsed?: string[]; asset?: { extras?: { prtkit?: unknown } };
                                       meshes?: { primitives: { extensions?: Record<string, ExtensionDef> }[] }[] };
    if (!json.extensionsUsed?.includes(PRT_EXTENSION)) {
      console.warn(`three-prt: this glTF has no ${PRT_EXTENSION} extension (not a prtkit export); its meshes are left as they are`);
      return;
    }
    if (json.asset?.extras?.prtkit) result.userData.prtkit = json.asset.extras.prtkit;
    const jobs: Promise<void>[] = [];
    for (const scene of result.scenes) {
      scene.traverse((o) => {
        const mesh = o as THREE.Mesh;
        if (!mesh.isMesh) return;
        const assoc = this.parser.associations.get(mesh) as { meshes?: number; primitives?: number } | undefined;
        if (assoc?.meshes === undefined) return;
        const def = json.meshes?.[assoc.meshes]?.primitives?.[assoc.primitives ?? 0]?.extensions?.[PRT_EXTENSION];
        if (def) jobs.push(this.attach(mesh, def));
      });
    }
    await Promise.all(jobs);
  }

  private async attach(mesh: THREE.Mesh, def: ExtensionDef): Promise<void> {
    const where = `${PRT_EXTENSION} of mesh ${JSON.stringify(mesh.name)}`;
    const version = def.version ?? 1;
    if (!(version <= PRT_FORMAT_VERSION)) {
      throw new Error(`three-prt: ${where} has format version ${version}, newer than the ${PRT_FORMAT_VERSION} this ` +
                      'three-prt reads; update three-prt to the version of prtkit that wrote the file');
    }
    const g = mesh.geometry;
    const A = def.weightAttributes;
    // GLTFLoader lower-cases custom attribute names; the shader reads prtCluster / prtW{a}
    const cluster = g.getAttribute('_prt_cluster');
    if (!cluster) throw new Error(`three-prt: ${where}: the primitive has no _PRT_CLUSTER attribute`);
    g.setAttribute('prtCluster', cluster);
    g.deleteAttribute('_prt_cluster');
    for (let a = 0; a < A; a++) {
      const w = g.getAttribute(`_prt_weights${a}`);
      if (!w || w.itemSize !== 4) throw new Error(`three-prt: ${where}: _PRT_WEIGHTS${a} is missing or not a VEC4`);
      g.setAttribute(`prtW${a}`, w);
      g.deleteAttribute(`_prt_weights${a}`);
    }
    const table = (await this.parser.getDependency('accessor', def.table)) as THREE.BufferAttribute;
    const n2 = def.order * def.order;
    const expected = def.clusters * (1 + def.vectors) * def.channels * n2;
    if (table.array.length !== expected) {
      throw new Error(`three-prt: ${where}: the table holds ${table.array.length} values, expected ${expected}`);
    }
    const old = mesh.material as THREE.Material;
    const shading = compressedShading({ order: def.order, channels: def.channels, clusters: def.clusters,
                                        vectors: def.vectors, weightAttributes: A, basis: table.array });
    mesh.material = new PRTMaterial(shading, def.albedoApplied, { name: old?.name ?? '', vertexColors: !!g.getAttribute('color') });
    old?.dispose();
    mesh.userData.prt = { order: def.order, clusters: def.clusters, vectors: def.vectors, version };
  }
}
