// Loading: the payload's transfer sets (full or CPCA-compressed, per vertex or per texel) as three-prt
// PRT materials and the vertex attributes they read. Arrays are fetched the first time a set is shown.
import * as THREE from 'three';
import {
  PRTMaterial, compressedShading, compressedTexelShading, fullShading, fullTexelShading, makeDataTexture,
  makeIndexTexture, type TexelLayout,
} from 'three-prt';
import type { CompressedSet, FullSet, Loader, Manifest, TransferSet } from './data';
import { buildGlossySet, type GlossySet } from './glossySets';

/** GPU-side state of one transfer set. */
export interface ActiveSet {
  def: TransferSet;
  material: PRTMaterial;
  /** Vertex attributes the material reads (compressed vertex sets), set on the shared geometry. */
  attributes: Record<string, THREE.BufferAttribute>;
  gpuBytes: number;
}

/** The UV layout of a texel bake, fetched once. */
export async function loadTexelLayout(m: Manifest, loader: Loader): Promise<TexelLayout | null> {
  if (m.sampleKind !== 'texels' || !m.texels) return null;
  const [index, albedo] = await Promise.all([m.texels.index, m.texels.albedo].map((r) => loader.array(r)));
  const [W, H] = m.texels.resolution;
  return { width: W, height: H, index: makeIndexTexture(index as Float32Array, W, H),
           albedo: makeDataTexture(m.nSamples, albedo as Float32Array) };
}

export async function buildSet(def: TransferSet, m: Manifest, loader: Loader, layout: TexelLayout | null): Promise<ActiveSet> {
  const order = m.order;
  const n = layout ? m.nSamples : m.nVertices;
  if (def.kind === 'full') {
    const d = def as FullSet;
    const t = { order, channels: d.channels, texelsPerVertex: d.texelsPerVertex, samples: n,
                transfer: await loader.array(d.transfer) as Float32Array };
    const shading = layout ? fullTexelShading(t, layout) : fullShading(t);
    return { def, material: new PRTMaterial(shading, m.albedoApplied), attributes: {}, gpuBytes: shading.gpuBytes };
  }
  if (def.kind === 'glossy') return buildGlossySet(def as GlossySet, m, loader);
  const d = def as CompressedSet;
  const [ids, weights, basis, scale] = await Promise.all([
    loader.array(d.clusterIds), loader.array(d.weights), loader.array(d.basis),
    d.weightScale ? loader.array(d.weightScale) : Promise.resolve(null),
  ]);
  const A = d.weightAttributes, NW = 4 * A;
  const t = { order, channels: d.channels, clusters: d.clusters, vectors: d.vectors, weightAttributes: A,
              basis: basis as Float32Array, scale: scale as Float32Array | null };
  if (layout) {
    const shading = compressedTexelShading(t, n, ids, weights as Float32Array | Int16Array, layout);
    return { def, material: new PRTMaterial(shading, m.albedoApplied), attributes: {}, gpuBytes: shading.gpuBytes };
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
  const shading = compressedShading(t);
  let bytes = shading.gpuBytes;
  for (const a of Object.values(attributes)) bytes += (a.array as ArrayLike<number> & { byteLength: number }).byteLength;
  return { def, material: new PRTMaterial(shading, m.albedoApplied), attributes, gpuBytes: bytes };
}
