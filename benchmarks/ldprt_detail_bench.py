"""Detail textures (prtkit.ldprt.detail): texel LDPRT of a bumpy height field shaded on its flat base, against
the bake of the bumpy surface itself (the truth at the bake's order) and against normal mapping, for a soft
directional light at several elevations; writes the gallery picture.

    .venv/bin/python benchmarks/ldprt_detail_bench.py [--texels 128] [--rays 512] [--picture docs/gallery/ldprt_detail.png]
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

from prtkit.ldprt.detail import bake_detail, bumps, normal_map_radiance, on_flat_base
from prtkit.ldprt.evaluate import radiance
from prtkit.ldprt.fit import FitSettings, fit_ldprt
from prtkit.sh import zh_to_sh


def directional(elevation_deg, order):
    e = np.radians(elevation_deg)
    z = np.exp(-0.5 * (np.arange(order) / 3.0) ** 2)               # a Gaussian-windowed delta: a soft sun
    return np.repeat(zh_to_sh(z, np.array([np.cos(e), np.sin(e), 0.0]))[:, None], 3, axis=1)


def image(prt, rad):
    W, H = prt.texel_resolution
    img = np.zeros((H, W, 3))
    xy = np.asarray(prt.texel_coords)
    img[xy[:, 1], xy[:, 0]] = rad
    return img


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--texels", type=int, default=128)
    ap.add_argument("--rays", type=int, default=512)
    ap.add_argument("--order", type=int, default=6)
    ap.add_argument("--picture")
    a = ap.parse_args()
    print(f"cores {len(os.sched_getaffinity(0))}, load average {os.getloadavg()[0]:.1f}")
    h = bumps(129, count=14, radius=0.09, height=0.09, seed=0)
    t0 = time.perf_counter()
    prt = bake_detail(h, a.texels, order=a.order, rays=a.rays, mode="shadowed", progress=False)
    print(f"bake: {prt.n_samples} texels, order {a.order}, {a.rays} rays, shadowed: {time.perf_counter() - t0:.1f} s")
    models = {}
    for lobes in (1, 2, 3):
        t0 = time.perf_counter()
        m = fit_ldprt(prt, FitSettings(lobes=lobes, regularise=True))
        models[lobes] = on_flat_base(m)
        print(f"fit {lobes} lobe(s): {time.perf_counter() - t0:.1f} s, transfer rel. RMS {m.metadata['fit']['rel_rms']:.4f}")
    t = prt.transfer.astype(np.float64)
    print("relative RMS error of the exit radiance against the bumpy surface's bake, light elevation:")
    print("| elevation | LDPRT 1 lobe | 2 lobes | 3 lobes | normal map |\n|---|---|---|---|---|")
    shots = {}
    for elev in (75, 45, 25, 10):
        L = directional(elev, a.order)
        ref = np.einsum("pcn,nc->pc", t, L[:, :t.shape[1]])
        ref = np.repeat(ref, 3, axis=1) if t.shape[1] == 1 else ref

        def rel(r):
            return float(np.sqrt(((r - ref) ** 2).sum() / (ref ** 2).sum()))

        rads = {k: radiance(m, L) for k, m in models.items()}
        nm = normal_map_radiance(prt, L)
        print(f"| {elev} deg | {rel(rads[1]):.4f} | {rel(rads[2]):.4f} | {rel(rads[3]):.4f} | {rel(nm):.4f} |")
        shots[elev] = (ref, rads[3], rads[1], nm)
    if a.picture:
        from PIL import Image, ImageDraw, ImageFont

        rows = []
        for elev in (45, 15 if 15 in shots else 10):
            panels = [image(prt, r) for r in shots[elev]]
            s = 1.0 / max(p.max() for p in panels)
            rows.append(np.concatenate([np.clip(p * s, 0, 1) ** (1 / 2.2) for p in panels], axis=1))
        img = Image.fromarray((np.concatenate(rows, axis=0) * 255).astype(np.uint8)).resize(
            (4 * 2 * a.texels, 2 * 2 * a.texels), Image.NEAREST)
        d = ImageDraw.Draw(img)
        font = ImageFont.load_default(size=16)
        for i, name in enumerate(("bumpy surface (bake)", "LDPRT 3 lobes on flat", "LDPRT 1 lobe on flat",
                                  "normal map")):
            d.text((i * 2 * a.texels + 6, 4), name, fill=(200, 0, 0), font=font)
        for j, elev in enumerate((45, 10)):
            d.text((6, (j + 1) * 2 * a.texels - 22), f"light {elev} deg above +X (right)", fill=(200, 0, 0), font=font)
        img.save(a.picture, optimize=True)
        print(f"picture -> {a.picture} (rows: light at 45 and 10 degrees elevation, from +X)")


if __name__ == "__main__":
    main()
