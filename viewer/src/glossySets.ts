// Glossy sets: a matrix bake's CPCA-compressed transfer (prtkit.viewer.payload_glossy) as three-prt's
// GlossyPRTMaterial and the vertex attributes it reads (cluster id, BRDF index, weights by four).
// The shading itself (per-cluster M_k l and B_kj l on light change, lobe about the reflected view per vertex)
// is three-prt's, the page's copy of prtkit.render.glossy.
import * as THREE from 'three';
import { GlossyPRTMaterial, type GlossyLobe } from 'three-prt';
import type { ArrayRef, Loader, Manifest } from './data';
import type { ActiveSet } from './transferSets';

/** The manifest's glossy set (docs/glossy.md, "Viewer"). */
export interface GlossySet {
  id: string; label: string; kind: 'glossy'; orderOut: number; channels: number;
  clusters: number; vectors: number; weightAttributes: number;
  clusterIds: ArrayRef; weights: ArrayRef; basis: ArrayRef; lobeIds: ArrayRef;
  diffuseZH: number[]; lobes: GlossyLobe[];
}

export async function buildGlossySet(d: GlossySet, m: Manifest, loader: Loader): Promise<ActiveSet> {
  const [ids, weights, basis, lobeIds] = await Promise.all(
    [d.clusterIds, d.weights, d.basis, d.lobeIds].map((r) => loader.array(r)));
  const n = m.nVertices, A = d.weightAttributes, NW = 4 * A;
  const attributes: Record<string, THREE.BufferAttribute> = {};
  attributes.prtCluster = new THREE.BufferAttribute(Float32Array.from(ids), 1);
  attributes.prtLobe = new THREE.BufferAttribute(Float32Array.from(lobeIds), 1);
  for (let a = 0; a < A; a++) {
    const W = new Float32Array(n * 4);
    for (let i = 0; i < n; i++) for (let q = 0; q < 4; q++) W[4 * i + q] = weights[i * NW + 4 * a + q];
    attributes[`prtW${a}`] = new THREE.BufferAttribute(W, 4);
  }
  const material = new GlossyPRTMaterial({
    orderIn: m.order, orderOut: d.orderOut, channels: d.channels, clusters: d.clusters, vectors: d.vectors,
    basis: basis as Float32Array, diffuseZH: d.diffuseZH, lobes: d.lobes,
  });
  let bytes = material.prt.gpuBytes;
  for (const a of Object.values(attributes)) bytes += (a.array as Float32Array).byteLength;
  return { def: d, material, attributes, gpuBytes: bytes };
}
