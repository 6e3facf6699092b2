// Stats: what the info line shows, and the timing loops benchmarks/viewer_bench.py calls.
export interface Stats {
  frameMs: number; lightChangeMs: number; vertices: number; triangles: number; bytesReceived: number;
  gpuBytes: number; set: string; probe: string;
}

export const emptyStats = (): Stats => ({ frameMs: 0, lightChangeMs: 0, vertices: 0, triangles: 0, bytesReceived: 0,
  gpuBytes: 0, set: '', probe: '' });

export function fmtBytes(n: number): string {
  if (n < 1024) return `${n} B`;
  if (n < 1 << 20) return `${(n / 1024).toFixed(1)} KiB`;
  return `${(n / (1 << 20)).toFixed(2)} MiB`;
}

/** The info line: frame and light-change times, mesh size, bytes received and on the GPU. */
export function infoText(s: Stats, order: number, texels: { resolution: number[] } | null, nSamples: number): string {
  return `frame ${s.frameMs.toFixed(1)} ms · light change ${s.lightChangeMs.toFixed(2)} ms\n` +
    `${s.vertices.toLocaleString()} vertices · ${s.triangles.toLocaleString()} triangles · order ${order}` +
    (texels ? ` · ${nSamples.toLocaleString()} texel samples (${texels.resolution.join('x')})` : '') + '\n' +
    `received ${fmtBytes(s.bytesReceived)} · transfer on GPU ${fmtBytes(s.gpuBytes)}`;
}

/** Mean synced frame time over `frames` renders (ms). */
export function benchFrames(renderOnce: () => number, frames: number): number {
  renderOnce();
  const t0 = performance.now();
  for (let i = 0; i < frames; i++) renderOnce();
  return (performance.now() - t0) / frames;
}
