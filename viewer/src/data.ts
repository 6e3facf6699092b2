// The payload the Python side writes (prtkit.viewer.payload; docs/viewer.md "Payload"): a manifest.json and
// raw little-endian arrays. Each fetch is counted so the page can show the bytes it received.
import type { GlossySet } from './glossySets';
import type { SunSplitDef } from './sunSplit';

export interface ArrayRef { url: string; dtype: 'float32' | 'int16' | 'uint16' | 'uint8' | 'uint32'; shape: number[] }

export interface FullSet {
  id: string; label: string; kind: 'full'; channels: number; texelsPerVertex: number; transfer: ArrayRef;
}
export interface CompressedSet {
  id: string; label: string; kind: 'compressed'; of: string | null; channels: number;
  clusters: number; vectors: number; weightAttributes: number;
  clusterIds: ArrayRef; weights: ArrayRef; basis: ArrayRef; weightScale: ArrayRef | null;
}
export type TransferSet = FullSet | CompressedSet | GlossySet;

export interface Probe {
  id: string; label: string; sh: number[][]; background: ArrayRef | null;
  /** The probe minus its sun, and the sun (prtkit.viewer.payload_sun); absent when no sun was found. */
  sunSplit?: SunSplitDef | null;
}

/** The day's sky and sun tables (prtkit.viewer.daylight; docs/sky.md). */
export interface Daylight {
  start: string; latitude: number; longitude: number; turbidity: number; albedo: number; stepMinutes: number;
  /** First elevation, step (degrees) and count of the rows of `sky`. */
  elevations: [number, number, number];
  /** (n_times, 6): elevation, azimuth (degrees), sun RGB illuminance (klx), padding. */
  sun: ArrayRef;
  /** (n_elevations, order^2, 3): the sky's SH for a sun due north. */
  sky: ArrayRef;
  /** With a `sunIndirect` set: 1 / S_N, the SH of a sun of irradiance E along s is Y(s) E / S_N. */
  sunShScale?: number;
}

export interface Manifest {
  format: 'prtkit.view'; version: number; name: string; order: number; albedoApplied: boolean;
  nVertices: number; nFaces: number;
  bounds: { min: number[]; max: number[]; center: number[]; radius: number };
  geometry: { positions: ArrayRef; normals: ArrayRef; albedo: ArrayRef; indices: ArrayRef; uvs?: ArrayRef };
  sampleKind: 'vertices' | 'texels'; nSamples: number;
  /** Texel bakes: layout size, (H, W) sample index per texel, (n, 4) per-sample albedo. */
  texels: { resolution: [number, number]; index: ArrayRef; albedo: ArrayRef } | null;
  sets: TransferSet[]; defaultSet: string;
  probes: Probe[]; defaultProbe: string;
  server?: { probeApi: string };
  /** How a dropped .hdr is windowed (`--window`: auto | none | hanning[:W] | lanczos[:W]); absent: auto. */
  window?: string;
  daylight?: Daylight;
  /** The bake's bounces >= 1, lit by a probe's sun (prtkit.viewer.payload_sun); absent without bounce parts. */
  sunIndirect?: TransferSet;
  /** Light maps of local lights (prtkit.viewer.payload_lights): one slider each. */
  localLights?: { name: string; kind: string; color: number[]; power: number }[];
  metadata: Record<string, unknown>;
}

const CTORS = {
  float32: Float32Array, int16: Int16Array, uint16: Uint16Array, uint8: Uint8Array, uint32: Uint32Array,
} as const;

export class Loader {
  bytes = 0;
  constructor(public base: URL) {}

  async json<T>(url: string): Promise<T> {
    const r = await fetch(new URL(url, this.base));
    if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
    const text = await r.text();
    this.bytes += text.length;
    return JSON.parse(text) as T;
  }

  async array(ref: ArrayRef): Promise<Float32Array | Int16Array | Uint16Array | Uint8Array | Uint32Array> {
    const r = await fetch(new URL(ref.url, this.base));
    if (!r.ok) throw new Error(`${ref.url}: HTTP ${r.status}`);
    const buf = await r.arrayBuffer();
    this.bytes += buf.byteLength;
    const Ctor = CTORS[ref.dtype];
    if (!Ctor) throw new Error(`${ref.url}: unknown dtype ${ref.dtype}`);
    const n = ref.shape.reduce((a, b) => a * b, 1);
    if (buf.byteLength !== n * Ctor.BYTES_PER_ELEMENT) {
      throw new Error(`${ref.url}: ${buf.byteLength} bytes, expected ${n * Ctor.BYTES_PER_ELEMENT} for shape ${ref.shape}`);
    }
    return new Ctor(buf);
  }
}
