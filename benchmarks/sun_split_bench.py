"""The sun split (docs/sky.md) against Mitsuba 3 and against PRT alone at orders 3 to 10.

The bunny on its ground plane (`prtkit bake demo`) under the quarry probe (tests/data/probes/quarry_01_1k.hdr,
a real sun). One bake at order 10 (direct + 1 bounce); its first N^2 coefficients are the order-N bake (the
projection is orthogonal), so every order comes from the same rays.

Reference (Mitsuba 3 scalar_rgb, independent of prtkit's baker): at bunny vertices, exit radiance =
rho * mean(L_in) over stratified cosine rays with a path tracer (max_depth 2: direct + 1 bounce, as the bake)
under the envmap of the sun-cut probe plus a `directional` emitter of the measured sun (its bounces arrive by
next-event estimation), plus the sun's direct light (rho / pi) E cos V with V from Mitsuba's own ray test. The
cut probe plus the sun carry the capture's light exactly (prtkit.lighting.sundisk, eq. 1).

    .venv/bin/python benchmarks/sun_split_bench.py [--points 120] [--rays 512] [--side 20]

Prints relative mean absolute error over the points per order, for PRT alone (the whole probe in SH) and for the
split, and the load average.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=120)
    ap.add_argument("--rays", type=int, default=512)
    ap.add_argument("--side", type=int, default=20, help="sqrt of Mitsuba's rays per point")
    ap.add_argument("--bake", type=Path, default=None, help="reuse an order-10 demo bake")
    ap.add_argument("--threshold", type=float, default=0.02, help="find_sun's fraction of the peak")
    a = ap.parse_args()

    import mitsuba as mi
    mi.set_variant("scalar_rgb")
    import sys
    sys.path.insert(0, str(REPO / "tests" / "reference"))
    from conftest import sun_split_reference   # the reference of the test suite (tests/reference/conftest.py)

    from prtkit.bake import bake
    from prtkit.io.prtfile import load_prt, save_prt
    from prtkit.lighting import load_probe, project_probe
    from prtkit.lighting.sundisk import remove_sun
    from prtkit.render.source import radiance_of
    from prtkit.render.sunsplit import split_radiance
    from dataclasses import replace

    t0 = time.perf_counter()
    if a.bake and a.bake.exists():
        prt = load_prt(a.bake)
        a.rays = prt.metadata.get("rays", "?")
    else:
        prt = bake("demo", order=10, rays=a.rays, mode="interreflected", bounces=1, progress=True)
        if a.bake:
            save_prt(a.bake, prt)
    t_bake = time.perf_counter() - t0
    probe = load_probe(REPO / "tests" / "data" / "probes" / "quarry_01_1k.hdr")
    cut, sun = remove_sun(probe, threshold=a.threshold)

    # the bunny's vertices (above the plane) that belong to a triangle (the bunny has 1113 loose vertices with
    # zero transfer), a fixed random subset
    y = prt.positions[:, 1]
    used = np.zeros(len(y), bool)
    used[np.asarray(prt.mesh_faces).ravel()] = True
    bunny = np.flatnonzero((y > y.min() + 1e-3) & used)
    pts = np.random.default_rng(1).choice(bunny, size=min(a.points, len(bunny)), replace=False)

    t1 = time.perf_counter()
    ref = sun_split_reference(prt, cut, sun, pts, n_side=a.side, max_depth=2)
    t_ref = time.perf_counter() - t1

    def rel_mae(x):
        return float(np.abs(x[pts] - ref).mean() / np.abs(ref).mean())

    print(f"bunny on a plane, quarry probe: sun at elevation {np.degrees(np.arcsin(sun.direction[1])):.1f} deg, "
          f"E_sun = {np.round(sun.irradiance, 3).tolist()}, {len(pts)} bunny vertices; bake {t_bake:.0f} s "
          f"({a.rays} rays), Mitsuba {t_ref:.0f} s ({a.side ** 2} rays/point)")
    print("| order | PRT alone | sun split |")
    print("|---|---|---|")
    for order in range(3, 11):
        m = order * order
        sub = replace(prt, order=order, transfer=prt.transfer[:, :, :m],
                      bounces=None if prt.bounces is None else prt.bounces[:, :, :, :m])
        alone = radiance_of(sub, project_probe(probe, order))
        split = split_radiance(sub, project_probe(cut, order), sun.direction, sun.irradiance)
        print(f"| {order} | {100 * rel_mae(alone):.1f}% | {100 * rel_mae(split):.1f}% |")
    print(f"load average {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
