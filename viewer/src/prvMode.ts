// The viewer's volume mode for a parameterised radiance volume (`prtkit view SCENE.prt --volume scene.prv
// --object OBJECT.prt`; docs/prv.md, "In the viewer"): the manifest's `layout: "prv"` volume entry
// (prtkit.viewer.payload_prv) loaded into three-prt's BSplineVolume, a ProbeSource the moving object is lit from.
// The rest of the mode (the object, the drag, the panel) is volumeMode.ts, shared with the probe grid.
import { BSplineVolume } from 'three-prt';
import type { ArrayRef, Loader } from './data';

/** One level of the manifest's PRV entry. */
export interface PrvLevelEntry {
  lo: number[]; cell: number[]; cells: number[]; shape: number[]; luma: boolean; rows: number;
  coeffs: ArrayRef; active: ArrayRef | null; slope: ArrayRef | null;
}

/** The manifest's `volume` entry for a PRV (prtkit.viewer.payload_prv). */
export interface PrvEntry {
  layout: 'prv'; orderIn: number; orderOut: number; channels: number; bounds: number[][];
  sliceY: number | null; slab: number; levels: PrvLevelEntry[]; nControl: number; name: string;
}

/** The PRV entry's levels fetched into a BSplineVolume (relit by the mode's shading on the first frame). */
export async function loadPrv(L: Loader, ve: PrvEntry): Promise<BSplineVolume> {
  const levels = await Promise.all(ve.levels.map(async (lv) => {
    const [coeffs, active, slope] = await Promise.all([
      L.array(lv.coeffs), lv.active ? L.array(lv.active) : Promise.resolve(null),
      lv.slope ? L.array(lv.slope) : Promise.resolve(null),
    ]);
    return { lo: lv.lo, cell: lv.cell, cells: lv.cells, shape: lv.shape, luma: lv.luma,
             coeffs: coeffs as Float32Array, active, slope: slope as Float32Array | null };
  }));
  return new BSplineVolume({ orderIn: ve.orderIn, orderOut: ve.orderOut, channels: ve.channels, bounds: ve.bounds,
                             sliceY: ve.sliceY, slab: ve.slab, levels });
}
