"""The sky's SH tables: interpolation error against direct projection, and the cost of a lookup vs a projection.

    .venv/bin/python benchmarks/sky_bench.py [--order 6]

SkyTable (cubic in turbidity and elevation, luminance scale divided out) on its default grid and the viewer's
daylight table (linear in elevation, 1 degree), each against `sky_sh` of the same sky at off-grid points
(elevations midway between nodes, turbidities midway, random azimuths). Error = ||c - c_ref|| / ||c_ref||
(the L2 error of the radiance over the sphere, Parseval). Times are same-run ratios.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

from prtkit.lighting.sky import DEFAULT_ELEVATIONS, DEFAULT_TURBIDITIES, PreethamSky, SkyTable, sky_sh


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--order", type=int, default=6)
    a = ap.parse_args()
    rng = np.random.default_rng(0)
    t0 = time.perf_counter()
    table = SkyTable.build(a.order)
    t_build = time.perf_counter() - t0
    mids_e = 0.5 * (DEFAULT_ELEVATIONS[1:] + DEFAULT_ELEVATIONS[:-1])
    mids_t = 0.5 * (DEFAULT_TURBIDITIES[1:] + DEFAULT_TURBIDITIES[:-1])
    errs, t_proj, t_look = [], 0.0, 0.0
    for e in mids_e:
        for T in mids_t[::2]:
            az = float(rng.uniform(0, 360))
            t1 = time.perf_counter()
            ref = sky_sh(PreethamSky(e, az, T), a.order)
            t2 = time.perf_counter()
            got = table(e, az, T)
            t3 = time.perf_counter()
            t_proj += t2 - t1
            t_look += t3 - t2
            errs.append(np.linalg.norm(got - ref) / np.linalg.norm(ref))
    errs = np.array(errs)
    print(f"SkyTable order {a.order}: {len(DEFAULT_TURBIDITIES)} turbidities x {len(DEFAULT_ELEVATIONS)} "
          f"elevations = {table.coeffs.nbytes / 2 ** 10:.0f} KiB float64, built in {t_build:.1f} s")
    print(f"  interpolation error at {len(errs)} off-grid skies: median {100 * np.median(errs):.3f}%, "
          f"max {100 * errs.max():.3f}%")
    print(f"  lookup vs direct projection: {1e3 * t_look / len(errs):.2f} ms vs {1e3 * t_proj / len(errs):.1f} ms "
          f"per sky (x{t_proj / t_look:.0f})")
    # the viewer's daylight table: linear in elevation at 1 degree, fixed turbidity 3
    el = np.arange(-6.0, 90.0 + 1e-9, 1.0)
    rows = np.array([sky_sh(PreethamSky(e, 0.0, 3.0), a.order) for e in el])
    de = []
    for e in np.arange(0.5, 89.5, 3.0):
        j = int(np.floor(e - el[0]))
        u = e - el[j]
        got = (1 - u) * rows[j] + u * rows[j + 1]
        ref = sky_sh(PreethamSky(e, 0.0, 3.0), a.order)
        de.append(np.linalg.norm(got - ref) / np.linalg.norm(ref))
    print(f"viewer daylight table (linear, 1 deg, T = 3): median {100 * np.median(de):.3f}%, max {100 * max(de):.3f}%")
    print(f"load average {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
