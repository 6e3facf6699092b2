"""LDPRT error against lobe count, for docs/ldprt.md: bunny, dragon and the demo bake, shadowed and
interreflected, orders 4 and 6.

    .venv/bin/python benchmarks/ldprt_error_table.py [--rays 256] [--samples 2000] [--markdown]

Each scene is baked once per mode at order 6 (the order-4 transfer is the first 16 coefficients of the same
bake: projection is per coefficient). The fit is per sample, so a seeded random subset of `--samples` samples
estimates the whole mesh's error. Columns, all relative RMS against the full PRT transfer of that bake:

* `T`: of the transfer vectors (all channels, coefficients);
* `L`: of the exit radiance under the Uffizi probe (order-limited), the error a viewer sees;
* the baseline row "unshadowed": the clamped-cosine lobe about the normal (irradiance-map shading, no
  visibility), scaled by the albedo, i.e. what LDPRT improves on;
* "half" rows: after half-float quantisation (lambda = 1e-4 ridge, --regularise).
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

from prtkit.bake import bake
from prtkit.ldprt.fit import FitSettings, fit_transfer, relative_rms
from prtkit.ldprt.lobes import lobes_to_sh
from prtkit.lighting.bundled import bundled_probe
from prtkit.lighting.probe import load_probe, project_probe
from prtkit.scene import demo_scene, load_scene
from prtkit.sh import clamped_cosine_zh, zh_to_sh

HERE = os.path.dirname(os.path.abspath(__file__))
MESHES = {"bunny": "tests/data/meshes/bunny.ply", "dragon": "tests/data/meshes/dragon_vrip_res3.ply"}


def scenes():
    root = os.path.dirname(HERE)
    yield "demo", demo_scene()
    for name, rel in MESHES.items():
        yield name, load_scene(os.path.join(root, rel))


def half(a, z):
    aq = a.astype(np.float16).astype(np.float64)
    return aq / np.linalg.norm(aq, axis=-1, keepdims=True), z.astype(np.float16).astype(np.float64)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rays", type=int, default=256)
    ap.add_argument("--samples", type=int, default=2000)
    ap.add_argument("--orders", default="4,6")
    ap.add_argument("--scenes", default="demo,bunny,dragon")
    args = ap.parse_args()
    orders = [int(o) for o in args.orders.split(",")]
    L6 = project_probe(load_probe(bundled_probe("uffizi")), 6)
    print(f"load average {os.getloadavg()[0]:.1f}; rays {args.rays}; {args.samples} samples per bake")
    print("| scene | mode | order | model | T rel. RMS | L rel. RMS (Uffizi) |")
    print("|---|---|---|---|---|---|")
    for name, sc in scenes():
        if name not in args.scenes.split(","):
            continue
        for mode in ("shadowed", "interreflected"):
            t0 = time.perf_counter()
            prt = bake(sc, order=6, rays=args.rays, mode=mode, bounces=2, progress=False)
            rng = np.random.default_rng(0)
            idx = rng.choice(prt.n_samples, min(args.samples, prt.n_samples), replace=False)
            for order in orders:
                n2 = order * order
                t = np.asarray(prt.transfer[idx, :, :n2], np.float64)
                L = L6[:n2]
                c = t.shape[1]

                def rad(tt):
                    return np.einsum("pcn,nc->pc", tt, L) if c == 3 else np.einsum("pn,nk->pk", tt[:, 0], L)

                truth = rad(t)
                nrm = np.asarray(prt.normals[idx], np.float64)
                rho = prt.albedo[idx, :c].astype(np.float64) if prt.albedo_applied else np.ones((len(idx), c))
                base = rho[:, :, None] * zh_to_sh(clamped_cosine_zh(order), nrm)[:, None, :] / np.pi
                rows = [("unshadowed (clamped cosine)", base)]
                for lobes in (1, 2, 3, 4):
                    s = FitSettings(lobes=lobes, optimise_axis=lobes == 1)
                    a, z, _, _ = fit_transfer(t, s, fallback=nrm)
                    rows.append((f"{lobes} lobe{'s' if lobes > 1 else ''}", lobes_to_sh(a, z)))
                    if lobes == 3:
                        a, z, _, _ = fit_transfer(t, FitSettings(lobes=3, regularise=True), fallback=nrm)
                        rows.append(("3 lobes, regularised, half floats", lobes_to_sh(*half(a, z))))
                        a, z, lin, _ = fit_transfer(t, FitSettings(lobes=3, explicit_linear=True), fallback=nrm)
                        rec = lobes_to_sh(a, z)
                        rec[..., :4] += lin
                        rows.append(("3 lobes + explicit linears", rec))
                for label, approx in rows:
                    print(f"| {name} | {mode} | {order} | {label} | {relative_rms(t, approx):.4f} | "
                          f"{relative_rms(truth, rad(approx)):.4f} |", flush=True)
            print(f"<!-- {name} {mode}: {time.perf_counter() - t0:.0f} s -->", flush=True)


if __name__ == "__main__":
    main()
