"""Subsurface diffusion: hierarchical against brute force, samples/s, time and memory on the full bunny and the
armadillo. Prints figures and same-run ratios (the machine is shared; quote the load average with them).

    .venv/bin/python benchmarks/subsurface_bench.py [--brute-subset 2000]
"""

from __future__ import annotations

import argparse
import os
import resource
import time
from pathlib import Path

import numpy as np

from prtkit.bake.subsurface import MEASURED, SubsurfaceSettings, SubsurfaceSurface
from prtkit.bake.transport import unshadowed_direct
from prtkit.scene import load_scene

REPO = Path(__file__).resolve().parents[1]
MESHES = {"bunny (full)": REPO / "tests/data/meshes/bun_zipper.ply",
          # the team's shared data set beside the checkout (not in the repository; PRTKIT_SHARED overrides)
          "armadillo": Path(os.environ.get("PRTKIT_SHARED", REPO.parent / "shared")) / "data/scenes/armadillo_libigl.obj"}


def run(name, path, material, scale, subset, order=6):
    obj = load_scene(path).objects[0]  # repaired: unreferenced vertices get a normal, zero transfer
    v, f = obj.vertices, obj.faces
    t = unshadowed_direct(obj.normals, order)[:, None, :]
    m = MEASURED[material]
    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    t0 = time.perf_counter()
    surf = SubsurfaceSurface(v, f, m, SubsurfaceSettings(material=m, scale=scale))
    t_setup = time.perf_counter() - t0
    pt = surf.from_vertices(t)
    t0 = time.perf_counter()
    hier = surf.exit(v, t, pt)
    t_hier = time.perf_counter() - t0
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    rng = np.random.default_rng(0)
    sub = rng.choice(len(v), min(subset, len(v)), replace=False)
    brute_surf = SubsurfaceSurface(v, f, m, SubsurfaceSettings(material=m, scale=scale, method="brute"))
    t0 = time.perf_counter()
    brute = brute_surf.exit(v[sub], t[sub], brute_surf.from_vertices(t))
    t_brute = (time.perf_counter() - t0) * len(v) / len(sub)  # extrapolated to every vertex
    light = np.zeros(order * order)
    light[0], light[1], light[3] = 3.5, 1.0, 1.0
    a, b = hier[sub] @ light, brute @ light
    err = np.sqrt(np.sum((a - b) ** 2) / np.sum(b ** 2))
    print(f"{name}: {len(v)} vertices, {surf.n_points} irradiance samples ({material}, {scale:g} mm/unit), "
          f"order {order}")
    print(f"  setup (samples + octree) {t_setup:.2f} s; hierarchical {t_hier:.2f} s = {len(v) / t_hier:,.0f} "
          f"samples/s, {surf.visits.mean():.0f} interactions per sample")
    print(f"  brute force {t_brute:.1f} s (extrapolated from {len(sub)} vertices) -> speed-up "
          f"{t_brute / t_hier:.1f}x; hierarchical vs brute relative RMS {100 * err:.2f}%")
    print(f"  peak RSS {rss / 1024:.0f} MB (+{(rss - rss0) / 1024:.0f} MB)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--brute-subset", type=int, default=2000)
    args = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f}, {os.cpu_count()} cores")
    for name, path in MESHES.items():
        if not path.exists():
            print(f"{name}: {path} not found, skipped")
            continue
        run(name, path, "marble", 1000.0, args.brute_subset)


if __name__ == "__main__":
    main()
