// The viewer's volume mode for a parameterised radiance volume (`prtkit view SCENE.prt --volume scene.prv
// --object OBJECT.prt`; docs/prv.md, "In the viewer"): the manifest's `layout: "prv"` volume entry
// (prtkit.viewer.payload_prv) loaded into three-prt's BSplineVolume, a ProbeSource the moving object is lit from.
// The rest of the mode (the object, the drag, the panel) is volumeMode.ts, shared with the probe grid.
// "Show control points": each level's stored control points as small spheres, shaded by three-prt's
// prvControlPointShading (the spline's irradiance at each point), one panel toggle per level.
import * as THREE from 'three';
import { BSplineVolume, PRTMaterial, prvControlPointShading } from 'three-prt';
import type { ArrayRef, Loader } from './data';
import type { Viewer } from './viewer';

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

/**
 * One instanced mesh of spheres per level (hidden until toggled), at the level's stored control points; radius a
 * tenth of the level's cell (its smallest axis that is not flat).
 */
export function controlPointSpheres(viewer: Viewer, volume: BSplineVolume): THREE.InstancedMesh[] {
  const material = new PRTMaterial(prvControlPointShading(volume), true);
  return volume.data.levels.map((lv, li) => {
    const centres = volume.controlPoints(li);
    const n = centres.length / 3;
    const h = Math.min(...lv.cell.filter((_, a) => lv.cells[a] > 0));
    const sphere = new THREE.SphereGeometry(0.1 * h, 16, 12);
    sphere.setAttribute('color', new THREE.BufferAttribute(new Float32Array(sphere.attributes.position.count * 3).fill(1), 3));
    sphere.setAttribute('prvCentre', new THREE.InstancedBufferAttribute(centres, 3));
    const mesh = new THREE.InstancedMesh(sphere, material, n);
    const m = new THREE.Matrix4();
    for (let i = 0; i < n; i++) mesh.setMatrixAt(i, m.makeTranslation(centres[3 * i], centres[3 * i + 1], centres[3 * i + 2]));
    mesh.instanceMatrix.needsUpdate = true;
    mesh.frustumCulled = false;
    mesh.visible = false;
    mesh.name = `prv control points, level ${li}`;
    viewer.stage.scene.add(mesh);
    viewer.lighting.add(mesh);
    return mesh;
  });
}
