// The time-of-day slider's tables: the sun per stepMinutes of the day, the sky's SH per degree of sun elevation
// for a sun due north (prtkit.viewer.daylight). A time becomes coefficients by linear interpolation in
// elevation and a turn about +Y by the azimuth: nothing is projected in the page.
import type { Daylight, Loader } from './data';

export interface DaylightState {
  /** order^2 * 3 SH of the sky for a sun due north. */
  sh: Float64Array;
  /** Row-major Ry(-azimuth): turns the due-north sky to the sun's azimuth. */
  R: number[];
  elevation: number; azimuth: number;
  /** The sun's RGB illuminance after the atmosphere (klx; 0 below the horizon). */
  sunRGB: [number, number, number];
}

export class DaylightTables {
  private constructor(readonly def: Daylight, private readonly sun: Float32Array, private readonly sky: Float32Array,
                      private readonly order: number) {}

  static async load(def: Daylight, loader: Loader, order: number): Promise<DaylightTables> {
    const [sun, sky] = await Promise.all([loader.array(def.sun), loader.array(def.sky)]);
    return new DaylightTables(def, sun as Float32Array, sky as Float32Array, order);
  }

  get minutes(): number { return (this.def.sun.shape[0] - 1) * this.def.stepMinutes; }

  /** The sky and sun `minutes` after the table's start. */
  at(minutes: number): DaylightState {
    const n = this.def.sun.shape[0];
    const f = Math.max(0, Math.min(n - 1, minutes / this.def.stepMinutes));
    const i = Math.min(n - 2, Math.floor(f)), t = f - i;
    const row = (k: number, c: number) => this.sun[6 * k + c];
    let a0 = row(i, 1), a1 = row(i + 1, 1);
    if (a1 - a0 > 180) a0 += 360; else if (a0 - a1 > 180) a1 += 360;   // azimuth across north
    const elevation = (1 - t) * row(i, 0) + t * row(i + 1, 0);
    const azimuth = ((1 - t) * a0 + t * a1) % 360;
    const sunRGB: [number, number, number] = [0, 1, 2].map((c) => (1 - t) * row(i, 2 + c) + t * row(i + 1, 2 + c)) as [number, number, number];
    const [e0, de, ne] = this.def.elevations;
    const m = this.def.sky.shape[1], len = m * 3;
    const sh = new Float64Array(this.order * this.order * 3);
    const g = (elevation - e0) / de;
    if (g >= 0) {          // below the first row the twilight fade has reached black
      const j = Math.min(ne - 2, Math.floor(g)), u = Math.min(1, g - j);
      for (let q = 0; q < Math.min(len, sh.length); q++) sh[q] = (1 - u) * this.sky[j * len + q] + u * this.sky[(j + 1) * len + q];
    }
    const r = (-azimuth * Math.PI) / 180, c = Math.cos(r), s = Math.sin(r);
    return { sh, R: [c, 0, s, 0, 1, 0, -s, 0, c], elevation, azimuth, sunRGB };
  }
}
