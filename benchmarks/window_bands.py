"""The relighting window 'auto' on the demo's bunny: the band energy each criterion keeps, and what it costs.

    .venv/bin/python benchmarks/window_bands.py [--rays R] [--ground G]

Scene: the demo's (the bundled bunny on a ground plane of G x G quads), baked once at order 6, interreflected
with 2 bounces and R rays; the order-3 transfer is its first 9 coefficients. For Uffizi and Grace at orders 3
and 6 it prints, per band l, ||windowed_l|| / ||raw_l|| under the reconstruction criterion (the light itself
non-negative, `auto_window`, no transfer) and the exit-radiance criterion (every relit sample non-negative,
`exit_window` with the bake's rows), the lowest relit sample over the brightest, the samples with a negative
channel under `--window none`, and the time of each window (projection included) with their ratio; then the
exit-radiance window of the demo's own call (the light turned by yaw -60 and the 36 frames of its turntable).
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

from prtkit.bake import BakeSettings, bake
from prtkit.lighting import bundled_probe
from prtkit.lighting.relighting import relighting_coeffs
from prtkit.render.relight import exit_radiance
from prtkit.render.window_transfer import window_transfer
from prtkit.scene import demo_scene


def _ratios(w, raw, order):
    return [float(np.linalg.norm(w[l * l:(l + 1) ** 2]) / np.linalg.norm(raw[l * l:(l + 1) ** 2]))
            for l in range(order)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rays", type=int, default=256)
    ap.add_argument("--ground", type=int, default=64)
    a = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.1f}")
    t = time.perf_counter()
    prt = bake(demo_scene(ground_divisions=a.ground),
               BakeSettings(order=6, rays=a.rays, mode="interreflected", bounces=2, seed=0), progress=False)
    print(f"bake: {prt.n_samples} samples, order 6, {a.rays} rays, 2 bounces, {time.perf_counter() - t:.1f} s")
    rows6 = window_transfer(prt)
    for name in ("uffizi", "grace"):
        probe = bundled_probe(name)
        for order in (3, 6):
            rows = rows6[:, :, :order * order]
            sub = prt.transfer[:, :, :order * order]
            raw = relighting_coeffs(probe, order, "none")
            line = [f"{name} order {order}:"]
            times = {}
            for label, kw in (("reconstruction", {}), ("exit", {"transfer": rows})):
                t = time.perf_counter()
                w = relighting_coeffs(probe, order, **kw)
                times[label] = time.perf_counter() - t
                e = np.einsum("pci,ic->pc", sub, w) if sub.shape[1] == 3 else sub[:, 0] @ w
                line.append(f"  {label:14s} bands {', '.join(f'{r:.3f}' for r in _ratios(w, raw, order))}; "
                            f"min/max exit {e.min() / e.max():+.2e}; {times[label]:.2f} s")
            e0 = exit_radiance(prt, np.vstack([raw, np.zeros((36 - order * order, 3))]))   # bands >= order: none
            line.append(f"  none           {int((e0 < 0).any(axis=1).sum())} samples with a negative channel; "
                        f"time exit / reconstruction {times['exit'] / times['reconstruction']:.2f}")
            print("\n".join(line))
    # the demo's own call: the light turned by yaw -60 and by the 36 frames of its turntable after that
    from prtkit.render.relight import rotation_matrix

    R = rotation_matrix((-60.0, 0.0, 0.0))
    turns = [rotation_matrix((10.0 * k, 0.0, 0.0)) @ R for k in range(36)]
    for name in ("uffizi", "grace"):
        raw = relighting_coeffs(bundled_probe(name), 6, "none")
        t = time.perf_counter()
        w = relighting_coeffs(bundled_probe(name), 6, transfer=rows6, rotations=turns)
        print(f"{name} order 6, the demo's 36 turntable rotations: bands "
              f"{', '.join(f'{r:.3f}' for r in _ratios(w, raw, 6))}; {time.perf_counter() - t:.2f} s")


if __name__ == "__main__":
    main()
