// Local lights (prtkit docs/lights.md): a slider and a colour per light map. The maps arrive as the page's
// compressed set (prtkit.viewer.payload_lights); a change refills the set's cluster constants from the RGB
// scales (three-prt lightMapVector) instead of the SH light, so the SH lighting, its rotation and the probe
// never reach this mesh.
import { lightMapVector } from 'three-prt';
import type { Viewer } from './viewer';

/** One light map of the manifest's `localLights`. */
export interface LocalLightDef { name: string; kind: string; color: number[]; power: number }

export class LocalLights {
  /** Per light: its scale and its tint (RGB in [0, 1]); the map is lit by scale * tint * its baked emission. */
  readonly scale: number[];
  readonly tint: number[][];

  constructor(private readonly viewer: Viewer, readonly lights: LocalLightDef[]) {
    this.scale = lights.map(() => 1);
    this.tint = lights.map(() => [1, 1, 1]);
  }

  /** Set light `name`'s scale (and tint); throws on a name that is not a light map. */
  set(name: string, scale: number, tint?: number[]) {
    const i = this.lights.findIndex((l) => l.name === name);
    if (i < 0) throw new Error(`no local light named ${name}`);
    this.scale[i] = Math.max(0, scale);
    if (tint) this.tint[i] = tint.slice(0, 3);
    this.apply();
  }

  /** Refresh the shown set's constants: K (V + 1) RGB dot products over the N lights. */
  apply() {
    const v = this.viewer;
    if (!v.active) return;
    const t0 = performance.now();
    v.active.material.prt.update(lightMapVector(this.scale.map((s, i) => this.tint[i].map((c) => s * c)),
                                                v.manifest.order));
    v.stats.lightChangeMs = performance.now() - t0;
    v.requestRender();
  }

  /** A row per light in `panel`: name, scale slider (0..4), colour. */
  bindPanel(panel: HTMLElement) {
    const box = document.createElement('div');
    box.id = 'localLights';
    const title = document.createElement('div');
    title.textContent = 'local lights';
    box.appendChild(title);
    this.lights.forEach((l, i) => {
      const row = document.createElement('label');
      row.title = `${l.kind}, power ${l.power.toPrecision(3)}`;
      const name = document.createElement('span');
      name.textContent = l.name.length > 14 ? `${l.name.slice(0, 13)}…` : l.name;
      const slider = document.createElement('input');
      Object.assign(slider, { type: 'range', min: '0', max: '4', step: '0.01', value: '1' });
      slider.dataset.light = l.name;
      const colour = document.createElement('input');
      colour.type = 'color';
      colour.value = '#ffffff';
      colour.dataset.light = l.name;
      const update = () => {
        const hex = colour.value;
        const rgb = [1, 3, 5].map((k) => parseInt(hex.slice(k, k + 2), 16) / 255);
        this.set(l.name, Number(slider.value), rgb);
      };
      slider.addEventListener('input', update);
      colour.addEventListener('input', update);
      row.append(name, slider, colour);
      box.appendChild(row);
      void i;
    });
    panel.appendChild(box);
  }
}
