// A Radiance .hdr projected onto SH in the page, with three.js's HDRLoader as the decoder.
import * as THREE from 'three';
import { HDRLoader } from 'three/addons/loaders/HDRLoader.js';
import { projectEquirect } from './sh.js';
import { windowSH, type SHWindow, type WindowInfo } from './window.js';

/** An equirect image (row 0 at the top), its radiance SH for relighting (order^2 * 3, SH index major; windowed
 * by `window`), the projection before windowing (`raw`) and what the window did. */
export interface ProjectedHDR {
  width: number; height: number; rgba: Float32Array; sh: Float64Array; raw: Float64Array; window: WindowInfo;
}

/**
 * Decode an equirect Radiance .hdr and project it onto SH of `order` bands (midpoint rule, sh.projectEquirect),
 * then window it against ringing: by default 'auto', the gentlest Hanning window whose reconstruction is
 * non-negative (window.ts, as prtkit's relighting_coeffs); 'none' keeps the raw projection.
 * Throws an Error naming `name` when the bytes are not a readable .hdr.
 */
export function projectHDR(buffer: ArrayBuffer, order: number, name = 'image.hdr',
                           window: SHWindow = 'auto'): ProjectedHDR {
  const head = new TextDecoder().decode(new Uint8Array(buffer, 0, Math.min(16, buffer.byteLength)));
  if (!head.startsWith('#?')) throw new Error(`${name}: not a Radiance .hdr image (it does not start with "#?RADIANCE")`);
  let img: { width: number; height: number; data: Float32Array };
  try {
    img = new HDRLoader().setDataType(THREE.FloatType).parse(buffer) as unknown as typeof img;
    if (!img || !img.width) throw new Error('no image');
  } catch (err) {
    throw new Error(`${name}: not a readable Radiance .hdr image (${(err as Error).message})`);
  }
  // three.js decodes RGBE as m / 255 * 2^(e-128); Radiance (and prtkit.io.images) use m / 256 * 2^(e-128)
  const rgba = img.data;
  for (let i = 0; i < rgba.length; i++) rgba[i] *= 255 / 256;
  const raw = projectEquirect(rgba, img.width, img.height, order, 4);
  const w = windowSH(raw, window);
  return { width: img.width, height: img.height, rgba, sh: w.coefficients, raw, window: w.info };
}
