// Probe upload: a dropped .hdr is projected by the local server when there is one (`prtkit view`), else in
// the page with three-prt's projectHDR. The server wants the page's token (index.html's meta tag).
import { projectHDR, type SHWindow } from 'three-prt';
import type { Probe } from './data';

/** A user's probe, and (in-page projection only) the decoded image for the background. */
export interface Upload { probe: Probe; image: { data: Float32Array; width: number; height: number } | null }

/** The token the `prtkit view` server put into index.html ('' for a static export). */
export function pageToken(): string {
  return document.querySelector<HTMLMetaElement>('meta[name="prtkit-token"]')?.content ?? '';
}

/** The manifest's `--window` spec (auto | none | hanning[:W] | lanczos[:W]) as three-prt's SHWindow. */
export function parseWindow(spec: string | undefined): SHWindow {
  const m = /^(auto|none|hanning|lanczos)(?::([0-9.]+))?$/.exec(spec ?? 'auto');
  if (!m || m[1] === 'auto') return 'auto';
  if (m[1] === 'none') return 'none';
  return { kind: m[1] as 'hanning' | 'lanczos', width: m[2] ? Number(m[2]) : undefined };
}

/** Project `bytes` (a file named `name`) at `order` bands, windowed by `window` (the manifest's spec; the
 * server applies it itself); throws an Error whose message names the file. */
export async function projectUpload(name: string, bytes: Uint8Array, order: number, probeApi: string | null,
                                    window?: string): Promise<Upload> {
  const head = new TextDecoder().decode(bytes.subarray(0, 16));
  if (!head.startsWith('#?')) {
    throw new Error(`${name}: not a Radiance .hdr image (it does not start with "#?RADIANCE"); drop an .hdr file`);
  }
  if (probeApi) {
    const r = await fetch(`${probeApi}?order=${order}&name=${encodeURIComponent(name)}`, {
      method: 'POST', body: bytes as BodyInit,
      headers: { 'Content-Type': 'application/octet-stream', 'X-Prtkit-Token': pageToken() },
    });
    const j = await r.json();
    if (!r.ok) throw new Error(j.error ?? `${name}: the server could not read it (HTTP ${r.status})`);
    return { probe: j as Probe, image: null };
  }
  const img = projectHDR(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer, order, name,
                         parseWindow(window));
  const rows: number[][] = [];
  for (let i = 0; i < order * order; i++) rows.push([img.sh[3 * i], img.sh[3 * i + 1], img.sh[3 * i + 2]]);
  return { probe: { id: `user:${name}`, label: name, sh: rows, background: null },
           image: { data: img.rgba, width: img.width, height: img.height } };
}
