"""PRV benchmarks (docs/prv.md): fit time, query cost, bytes and error per compression option, KNN / RBF
interpolation of the same samples, real scenes. Prints figures and same-run ratios.

    .venv/bin/python benchmarks/prv_bench.py                  # rd (error against bytes, plot), query, knn
    .venv/bin/python benchmarks/prv_bench.py --case real      # godot_occlusion_room.glb and godot_zdm2.glb
    .venv/bin/python benchmarks/prv_bench.py --quick          # the ball scene's 2% search only (about a minute)

Cases:
- rd:    the coloured two-rooms scene (tests/volume/conftest.py, the lit room's floor red). Reference: volume
         samples evaluated directly at 1,500 random points (the same estimator and rays), random normals, a sky
         brighter overhead. Dense probe grids of transfer matrices (order 3 -> 3, float32, trilinear with the
         Chebyshev visibility of docs/volume.md) at several spacings, against PRVs fitted to the finest grid's
         samples with every option. Relative RMS irradiance error and bytes; docs/gallery/prv_error_vs_bytes.png.
         The dense grids' float16 column is measured too (their transfer rounded to float16 and back).
- query: cost per query (numba, 50,000 points): the probe grid's trilinear blend, the PRV's transfer, its
         transfer with the analytic gradient, and the relit PRV (one sky folded in: radiance only).
- knn:   K-nearest-neighbour (inverse distance, k = 8, scipy cKDTree) and radial-basis (scipy RBFInterpolator,
         thin-plate spline on 32 neighbours) interpolation of the same samples: cost, held-out error, and
         continuity along a line (largest step over the median step of the value, and of its slope).
- real:  volumes of godot_occlusion_room.glb and godot_zdm2.glb (/work/shared/data/scenes), fitted: fit time,
         bytes, held-out error (10% of the probes left out of the fit).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
os.environ.setdefault("PRTKIT_PROGRESS", "0")

#: The scenes of the rd case: a builder of the surfaces' exit transfer and the volume's box.
SCENES = {}


def sky():
    from prtkit.sh import eval_sh

    l = np.zeros((9, 3))
    l[0] = [3.0, 3.0, 3.2]
    up = eval_sh(np.array([[0.0, 1.0, 0.0]]), 3)[0]
    l += 1.5 * np.outer(up, [1.0, 0.95, 0.85]) * 4 * np.pi / 9
    return l


def rooms_exitance(rays=128):
    from volume.conftest import two_rooms_scene

    from prtkit.bake.exitance import exit_transfer

    scene = two_rooms_scene()
    for o in scene.objects:
        if o.name == "floor_lit":
            o.albedo[:] = (0.8, 0.25, 0.15)        # colour bleeding: three channels, for the luminance option
    return exit_transfer(scene, mode="interreflected", bounces=1, order=3, rays=rays, progress=False)


def ball_exitance(rays=128):
    """An open scene: a red floor (2 x 2) with a white ball (radius 0.3) on it, under the sky (no walls)."""
    from prtkit.bake.exitance import exit_transfer
    from prtkit.scene import Scene, object_from_arrays
    from prtkit.scene.shapes import plane_mesh, sphere_mesh

    floor = object_from_arrays("floor", *plane_mesh(2.4, 24)[:2], albedo=(0.8, 0.3, 0.2))
    v, f, _ = sphere_mesh(0.3, 3)
    ball = object_from_arrays("ball", v + [0, 0.3, 0], f, albedo=0.8)
    return exit_transfer(Scene([floor, ball]), mode="interreflected", bounces=1, order=3, rays=rays, progress=False)


SCENES["rooms"] = (rooms_exitance, ((-1.9, 0.1, -0.9), (1.9, 1.9, 0.9)))
SCENES["ball"] = (ball_exitance, ((-1.0, 0.05, -1.0), (1.0, 1.25, 1.0)))


def reference(ex, bounds, n=1500, rays=512, seed=0):
    from prtkit.volume import volume_samples

    rng = np.random.default_rng(seed)
    p = rng.uniform(bounds[0], bounds[1], (n, 3))
    ref = volume_samples(ex, p, 3, 3, rays, progress=False)
    keep = ref.backface < 0.25
    nrm = rng.normal(size=(n, 3))
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    return p[keep], ref.transfer[keep], nrm[keep]


def rd(args, scene):
    from prtkit.volume import bake_volume
    from prtkit.volume.prv import fit_prv, irradiance_error

    build, BOUNDS = SCENES[scene]
    t = time.perf_counter()
    ex = build()
    print(f"rd, scene {scene}: surfaces {time.perf_counter() - t:.1f} s")
    rays = args.rays
    p, T, n = reference(ex, BOUNDS, rays=rays)
    light = sky()
    rows = []
    vols = {}
    spacings = (0.4, 0.3, 0.2, 0.15, 0.1) if scene == "rooms" else (0.8, 0.6, 0.4, 0.3, 0.2, 0.15, 0.1, 0.075)
    if args.quick:
        spacings = (0.8, 0.6, 0.4, 0.3, 0.2, 0.075)
    for h in spacings:
        t = time.perf_counter()
        vol = bake_volume(None, exitance=ex, spacing=h, bounds=BOUNDS, rays=rays, progress=False)
        dt = time.perf_counter() - t
        vols[h] = vol
        e = irradiance_error(vol, p, T, light, n)
        e16 = irradiance_error(half_grid(vol), p, T, light, n)     # measured, not assumed
        b = vol.samples.transfer.nbytes
        rows.append(("grid", f"dense grid h={h}", b, e, dt))
        rows.append(("grid16", f"dense grid h={h}, float16", b // 2, e16, dt))
        print(f"  dense h={h}: {vol.samples.n} probes, {b / 1e3:.0f} kB, irradiance error {100 * e:.2f}% "
              f"(float16: {100 * e16:.2f}%; bake {dt:.1f} s)", flush=True)
    finest = min(vols)
    src = vols[finest].samples
    opts = SEARCH if args.quick else SEARCH + [
        ("prv", "L=1 c=8", dict(levels=1, coarse=8)),
        ("half", "L=1 c=8 f16", dict(levels=1, coarse=8, precision="float16")),
        ("half", "L=1 c=4 f16", dict(levels=1, coarse=4, precision="float16")),
        ("pca", "L=1 c=4 pca 16,8", dict(levels=1, coarse=4, pca=(16, 8))),
        ("pca", "L=1 c=8 pca 8,8", dict(levels=1, coarse=8, pca=(8, 8))),
        ("pca", "L=1 c=4 pca 16,8 f16", dict(levels=1, coarse=4, pca=(16, 8), precision="float16")),
        ("pca", "L=1 c=6 pca 8,8 f16", dict(levels=1, coarse=6, pca=(8, 8), precision="float16")),
        ("pca", "L=1 c=6 pca 4,6 f16", dict(levels=1, coarse=6, pca=(4, 6), precision="float16")),
        ("half", "L=1 c=6 f16", dict(levels=1, coarse=6, precision="float16")),
        ("pca", "L=2 c=4 T=0.05 luma pca 16,8 f16", dict(levels=2, coarse=4, threshold=0.05, luma_fine=True,
                                                          pca=(16, 8), precision="float16")),
        ("pca", "L=3 c=4 T=0.02 luma pca 32,12 f16", dict(levels=3, coarse=4, threshold=0.02, luma_fine=True,
                                                           pca=(32, 12), precision="float16")),
        ("prv", "L=1 c=2", dict(levels=1, coarse=2)),
        ("prv", "L=1 c=4", dict(levels=1, coarse=4)),
        ("prv", "L=2 c=4 T=0.02", dict(levels=2, coarse=4, threshold=0.02)),
        ("prv", "L=3 c=4 T=0.02", dict(levels=3, coarse=4, threshold=0.02)),
        ("prv", "L=3 c=4 T=0.05", dict(levels=3, coarse=4, threshold=0.05)),
        ("prv", "L=3 c=8 T=0.02", dict(levels=3, coarse=8, threshold=0.02)),
        ("prv", "L=3 c=8 T=0.05", dict(levels=3, coarse=8, threshold=0.05)),
        ("luma", "L=3 c=8 T=0.02 luma", dict(levels=3, coarse=8, threshold=0.02, luma_fine=True)),
        ("luma", "L=3 c=4 T=0.02 luma", dict(levels=3, coarse=4, threshold=0.02, luma_fine=True)),
        ("half", "L=3 c=8 T=0.02 luma f16", dict(levels=3, coarse=8, threshold=0.02, luma_fine=True,
                                                 precision="float16")),
        ("half", "L=3 c=4 T=0.02 luma f16", dict(levels=3, coarse=4, threshold=0.02, luma_fine=True,
                                                 precision="float16")),
        ("pca", "L=3 c=4 T=0.02 luma pca 16,8", dict(levels=3, coarse=4, threshold=0.02, luma_fine=True,
                                                      pca=(16, 8))),
        ("pca", "L=2 c=2 pca 32,8", dict(levels=2, coarse=2, threshold=0.02, pca=(32, 8))),
        ("pca", "L=3 c=4 T=0.02 pca 32,12", dict(levels=3, coarse=4, threshold=0.02, pca=(32, 12))),
        ("order", "L=3 c=4 T=0.02 luma f16 order 2", dict(levels=3, coarse=4, threshold=0.02, luma_fine=True,
                                                          precision="float16", order_out=2)),
    ]
    for h in [x for x in (0.4, 0.3, 0.2, 0.15) if x in vols]:   # the same PCA code on the grid's probes, for reference
        for N in (16, 20, 32):
            b, e = grid_pca(vols[h], src, N, p, T, light, n)
            rows.append(("gridpca", f"dense grid h={h} + PCA 1,{N} from the samples, float16", b, e, 0.0))
            print(f"  dense h={h} coded with PCA (1, {N}) from the samples, float16: {b / 1e3:.1f} kB, irradiance "
                  f"error {100 * e:.2f}%", flush=True)
    prvs = {}
    for name, keep in CHROMA:                       # emulated: see chroma_lower_order
        prv = fit_prv(src, progress=False, levels=1, coarse=int(name.split("c=")[1].split()[0]), precision="float16")
        b, prv = chroma_lower_order(prv, keep)
        e = irradiance_error(prv, p, T, light, n)
        rows.append(("chroma", name, b, e, 0.0))
        print(f"  PRV {name}: {b / 1e3:.1f} kB, irradiance error {100 * e:.2f}% (emulated)", flush=True)
    for kind, name, kw in opts:
        t = time.perf_counter()
        prv = fit_prv(src, progress=False, **kw)
        dt = time.perf_counter() - t
        e = irradiance_error(prv, p, T, light, n)    # against the full order-3 irradiance, whatever it keeps
        rows.append((kind, name, prv.nbytes, e, dt))
        prvs[name] = prv
        print(f"  PRV {name}: {prv.metadata['control_points']} control points, {prv.nbytes / 1e3:.1f} kB, "
              f"irradiance error {100 * e:.2f}% (fit {dt:.1f} s), gradient jump across faces "
              f"{gradient_jump(prv):.1e} of its RMS", flush=True)
    # the slice: chest height y = 1.0, measured within the slab it was fitted on
    H = 0.6 if scene == "ball" else 1.0
    for name, kw in () if args.quick else ((f"slice y={H:g} L=2 c=4", dict(levels=2, coarse=4, threshold=0.02)),
                     (f"slice y={H:g} L=3 c=4 luma f16", dict(levels=3, coarse=4, threshold=0.02, luma_fine=True,
                                                              precision="float16"))):
        t = time.perf_counter()
        prv = fit_prv(src, progress=False, slice_y=H, slab=2.0, **kw)
        dt = time.perf_counter() - t
        m = np.abs(p[:, 1] - H) <= prv.slab
        e = irradiance_error(prv, p[m], T[m], light, n[m])
        e_grid = irradiance_error(vols[finest], p[m], T[m], light, n[m])
        rows.append(("slice", name, prv.nbytes, e, dt))
        name += f" (gradient jump across faces {gradient_jump(prv):.1e} of its RMS)"
        print(f"  PRV {name}: {prv.nbytes / 1e3:.1f} kB, irradiance error {100 * e:.2f}% within +-{prv.slab:.2f} "
              f"of the slice (the h={finest} grid there: {100 * e_grid:.2f}%; fit {dt:.1f} s)", flush=True)

    print("\n| representation | bytes | irradiance error | fit / bake s |\n|---|---|---|---|")
    for kind, name, b, e, dt in rows:
        print(f"| {name} | {b:,} | {100 * e:.2f}% | {dt:.1f} |")
    print("\n| error | dense grid, float32 | dense grid, float16 (measured) | best PRV | smaller than float32 "
          "| than float16 | dense grid + the same PCA (reference) |\n|---|---|---|---|---|---|---|")
    for goal in (0.02, 0.01, 0.005):
        d32, d16 = (dense_bytes_at([(b, e) for k, _, b, e, _ in rows if k == kind], goal) for kind in ("grid", "grid16"))
        best = min([(b, name, e) for k, name, b, e, _ in rows if k not in ("grid", "grid16", "gridpca", "slice")
                    and e <= goal], default=None)
        gp = min([(b, name, e) for k, name, b, e, _ in rows if k == "gridpca" and e <= goal], default=None)
        kb = lambda x: "not reached" if x is None else f"{x / 1e3:,.1f} kB"
        gps = "not reached" if gp is None else f"{gp[0] / 1e3:.1f} kB ({gp[1]}, {100 * gp[2]:.2f}%)"
        if best is None:
            print(f"| {100 * goal:g}% | {kb(d32)} | {kb(d16)} | no PRV option reached it | | | {gps} |")
            continue
        r = lambda d: "" if d is None else f"{d / best[0]:.1f}x"
        print(f"| {100 * goal:g}% | {kb(d32)} | {kb(d16)} | {best[0] / 1e3:.1f} kB ({best[1]}, {100 * best[2]:.2f}%) "
              f"| {r(d32)} | {r(d16)} | {gps} |")
    if args.plot:
        plot(rows, ROOT / "docs" / "gallery" / f"prv_error_vs_bytes_{scene}.png", scene)
    return ex, vols, prvs, (p, T, n)


def half_grid(vol):
    """The dense grid with its transfer rounded to float16 (and back): what a float16 grid stores."""
    from dataclasses import replace

    s = vol.samples
    return replace(vol, samples=replace(s, transfer=s.transfer.astype(np.float16).astype(np.float32)))


def dense_bytes_at(points, goal):
    """Bytes a dense grid needs for `goal` error: log-log interpolation between the spacings (bytes, error)
    that straddle it; None when no spacing reaches it (or the coarsest already does: then its bytes)."""
    g = sorted(points)
    if g and g[0][1] <= goal:
        return float(g[0][0])
    for (b0, e0), (b1, e1) in zip(g, g[1:]):
        if e0 > goal >= e1:
            f = (np.log(goal) - np.log(e0)) / (np.log(e1) - np.log(e0))
            return float(np.exp(np.log(b0) + f * (np.log(b1) - np.log(b0))))
    return None


def grid_pca(vol, src, N, p, T, light, n):
    """A dense grid whose probes are coded as the PRV's pca_basis="samples" codes its control points (one
    cluster, N vectors fitted to the samples `src` in the irradiance metric, float16): (bytes, error)."""
    from dataclasses import replace

    from prtkit.volume.prv import irradiance_error
    from prtkit.volume.prv.fit import irradiance_band_weights, pca_code_from_samples

    s = vol.samples
    w = irradiance_band_weights(s.order_out, s.order_in, s.transfer.shape[1])
    flat = np.asarray(s.transfer, np.float64).reshape(s.n, -1)
    code = pca_code_from_samples(flat, np.asarray(src.transfer[src.valid], np.float64).reshape(-1, flat.shape[1]),
                                 w, 1, N, 0, np.float16)
    coded = replace(vol, samples=replace(s, transfer=code.decode().reshape(s.transfer.shape)))
    return code.nbytes, irradiance_error(coded, p, T, light, n)


def chroma_lower_order(prv, order):
    """The talk's "lower angular order for chroma", emulated on a one-level RGB PRV: each control point as its
    luminance matrix Y (order_out, as stored) plus per-channel differences T_c - Y kept to output order `order`
    (the rest zeroed). Returns (bytes it would store in float16: 81 + 3 * order^2 * 9 per point, the PRV)."""
    from prtkit.volume.prv.model import LUMA, PRVLevel, PRV

    lv = prv.levels[0]
    no2, ni2 = prv.order_out ** 2, prv.order_in ** 2
    C = np.asarray(lv.coeffs, np.float32).reshape(lv.rows, 3, no2, ni2)
    Y = np.einsum("c,mcoi->moi", LUMA, C)
    D = C - Y[:, None]
    D[:, :, order ** 2:] = 0
    out = PRV(prv.order_in, prv.order_out, 3, prv.bounds,
              [PRVLevel(lv.grid, (Y[:, None] + D).reshape(lv.rows, -1).astype(np.float16), lv.active)])
    return lv.rows * (no2 * ni2 + 3 * order ** 2 * ni2) * 2, out


#: The 2% search (docs/prv.md): one cluster (plain PCA across control points) or two, 4 to 24 vectors, the
#: bases from the samples in the irradiance metric (pca_basis="samples") or from the control points, float16,
#: luminance finer levels, coarser coarse levels. `--quick` runs only these.
S16 = dict(precision="float16", pca_basis="samples")
SEARCH = [
    ("half", "L=1 c=10 f16", dict(levels=1, coarse=10, precision="float16")),
    ("half", "L=1 c=14 f16", dict(levels=1, coarse=14, precision="float16")),
    ("luma", "L=2 c=20 T=0 luma f16", dict(levels=2, coarse=20, threshold=0.0, luma_fine=True, precision="float16")),
    ("luma", "L=2 c=16 T=0.05 luma f16", dict(levels=2, coarse=16, threshold=0.05, luma_fine=True,
                                              precision="float16")),
    ("luma", "L=3 c=40 T=0.02 luma f16", dict(levels=3, coarse=40, threshold=0.02, luma_fine=True,
                                              precision="float16")),
    ("pca", "L=1 c=6 pca 1,8 f16", dict(levels=1, coarse=6, pca=(1, 8), precision="float16")),
    ("pca", "L=1 c=6 pca 1,16 f16", dict(levels=1, coarse=6, pca=(1, 16), precision="float16")),
    ("pca", "L=1 c=6 pca 1,24 f16", dict(levels=1, coarse=6, pca=(1, 24), precision="float16")),
    ("pca", "L=1 c=6 pca 2,16 f16", dict(levels=1, coarse=6, pca=(2, 16), precision="float16")),
] + [("spca", f"L=1 c={c} spca {k},{v} f16", dict(levels=1, coarse=c, pca=(k, v), **S16))
     for c, k, v in ((6, 1, 4), (6, 1, 8), (6, 1, 12), (6, 1, 16), (6, 1, 20), (6, 1, 24), (10, 1, 16), (8, 1, 16),
                     (8, 1, 24), (4, 1, 16), (4, 1, 20), (4, 1, 24), (6, 2, 8), (6, 2, 12), (6, 2, 16), (4, 2, 24))] + [
    ("spca", "L=2 c=8 T=0.02 luma spca 1,16 f16", dict(levels=2, coarse=8, threshold=0.02, luma_fine=True,
                                                       pca=(1, 16), **S16)),
    ("spca", "L=2 c=4 T=0.05 luma spca 1,24 f16", dict(levels=2, coarse=4, threshold=0.05, luma_fine=True,
                                                       pca=(1, 24), **S16)),
]
#: Chroma at a lower angular order than luminance (emulated, chroma_lower_order): (name, chroma order).
CHROMA = [("L=1 c=10 chroma order 1 f16", 1), ("L=1 c=10 chroma order 2 f16", 2), ("L=1 c=6 chroma order 2 f16", 2)]


def gradient_jump(prv, n=200, eps=1e-6, seed=0):
    """C1 check of a fitted PRV: the largest jump of the analytic gradient across interior cell faces of any
    level (points on random faces, +- eps along the face normal), relative to the RMS gradient there."""
    rng = np.random.default_rng(seed)
    jumps, norms = [], []
    for lv in prv.levels:
        g = lv.grid
        for ax in range(3):
            if g.cells[ax] < 2:
                continue
            p = rng.uniform(g.lo, g.hi, (n, 3))
            p = np.clip(p, prv.bounds[0], prv.bounds[1])
            k = rng.integers(1, g.cells[ax], n)
            p[:, ax] = g.lo[ax] + k * g.cell[ax]
            inside = (p[:, ax] > prv.bounds[0][ax] + 2 * eps) & (p[:, ax] < prv.bounds[1][ax] - 2 * eps)
            if prv.slice_y is not None:
                p[:, 1] = prv.slice_y
            d = np.zeros(3)
            d[ax] = eps
            _, ga = prv.transfer_and_gradient_at(p[inside] + d)
            _, gb = prv.transfer_and_gradient_at(p[inside] - d)
            jumps.append(np.abs(ga - gb).max())
            norms.append(np.sqrt(np.mean(ga ** 2)))
    return float(max(jumps) / max(np.mean(norms), 1e-300)) if jumps else 0.0


def plot(rows, out, scene):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.2), dpi=100)
    style = {"grid": ("k", "o-", "dense grid, float32"), "grid16": ("0.5", "o--", "dense grid, float16"),
             "prv": ("C0", "s", "PRV"), "luma": ("C1", "^", "PRV, luminance finer levels"),
             "half": ("C2", "v", "PRV, float16"), "pca": ("C3", "D", "PRV + CPCA, bases from the control points"),
             "order": ("C4", "P", "PRV, output order 2"), "slice": ("C5", "*", "PRV slice (within its slab)"),
             "spca": ("C6", "X", "PRV + PCA, bases from the samples"),
             "chroma": ("C7", "h", "PRV, chroma at lower order (emulated)"),
             "gridpca": ("0.3", "x", "dense grid + PCA from the samples, float16")}
    for kind, (c, m, label) in style.items():
        pts = sorted((b, e) for k, _, b, e, _ in rows if k == kind)
        if pts:
            b, e = zip(*pts)
            ax.plot(np.array(b) / 1e3, 100 * np.array(e), m, color=c, label=label, ms=6)
    ax.axhline(2.0, color="r", lw=0.8, ls=":")
    ax.set_xscale("log")
    ax.set_yscale("log")
    from matplotlib.ticker import FormatStrFormatter

    ax.yaxis.set_major_formatter(FormatStrFormatter("%g"))
    ax.yaxis.set_minor_formatter(FormatStrFormatter("%g"))
    ax.set_xlabel("bytes (kB)")
    ax.set_ylabel("irradiance error (relative RMS, %)")
    ax.set_title(f"PRV and dense probe grids: error against bytes ({scene})")
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out)
    print(f"wrote {out}")


def query(vol, prv, light):
    rng = np.random.default_rng(1)
    b = vol.bounds
    q = rng.uniform(b[0], b[1], (50_000, 3))
    lit = prv.relight(light)
    fns = [("grid trilinear (transfer)", lambda x: vol.transfer_at(x, visibility=False)),
           ("grid trilinear + visibility", lambda x: vol.transfer_at(x)),
           ("PRV transfer", prv.transfer_at),
           ("PRV transfer + analytic gradient", prv.transfer_and_gradient_at),
           ("relit PRV radiance (one sky)", lit.transfer_at),
           ("relit PRV radiance + gradient", lit.transfer_and_gradient_at)]
    for _, f in fns:
        f(q[:100])                                           # compile
    best = {name: np.inf for name, _ in fns}
    for _ in range(3):                                       # interleaved rounds, the fastest of each (noisy host)
        for name, f in fns:
            t = time.perf_counter()
            f(q)
            best[name] = min(best[name], time.perf_counter() - t)
    base = best[fns[0][0]]
    for name, _ in fns:
        print(f"query: {name}: {1e9 * best[name] / len(q):,.0f} ns per query ({best[name] / base:.2f}x the grid's)")
    t = time.perf_counter()
    prv.relight(light)
    print(f"query: relighting the PRV for a new sky: {1e3 * (time.perf_counter() - t):.1f} ms "
          f"({sum(lv.rows for lv in prv.levels):,} control points)")


def knn_rbf(vol, prv, ref, light):
    from scipy.interpolate import RBFInterpolator
    from scipy.spatial import cKDTree

    from prtkit.volume.volume import irradiance_from_incident

    p, T, n = ref
    s = vol.samples
    ok = s.valid
    X = s.positions[ok]
    Lp = s.radiance(light)[ok].reshape(int(ok.sum()), -1)     # lit probes: (n, 27) radiance SH
    tree = cKDTree(X)

    def knn(q, k=8):
        d, i = tree.query(q, k=k)
        w = 1.0 / np.maximum(d, 1e-9) ** 2
        w /= w.sum(axis=1, keepdims=True)
        return np.einsum("qk,qkd->qd", w, Lp[i])

    rbf = RBFInterpolator(X, Lp, neighbors=32, kernel="thin_plate_spline")
    lit = prv.relight(light)
    methods = [("grid trilinear", lambda q: vol.radiance_at(q, light, visibility=False).reshape(len(q), -1)),
               ("PRV (relit)", lambda q: lit.transfer_at(q)[..., 0].transpose(0, 2, 1).reshape(len(q), -1)),
               ("KNN k=8", knn), ("RBF thin-plate, 32 neighbours", rbf)]
    e_ref = irradiance_from_incident(np.einsum("qcoi,ic->qoc", np.broadcast_to(T, (len(T), 3) + T.shape[2:]),
                                               light), n)
    b = vol.bounds                                            # a line across the volume, above the floor
    m = 4001
    line = np.stack([np.linspace(b[0, 0] + 0.05, b[1, 0] - 0.05, m), np.full(m, b[0, 1] + 0.6 * (b[1, 1] - b[0, 1])),
                     np.full(m, 0.11)], axis=1)
    for name, f in methods:
        t = time.perf_counter()
        L = f(p).reshape(len(p), 9, 3)
        dt = time.perf_counter() - t
        e = irradiance_from_incident(L, n)
        err = np.sqrt(np.mean((e - e_ref) ** 2) / np.mean(e_ref ** 2))
        v = np.asarray(f(line)[:, 0], np.float64)            # red DC along a line across the volume
        d1 = np.abs(np.diff(v))
        d2 = np.abs(np.diff(v, 2))
        # a jump in the value (C0 broken) makes one step far larger than the mean step; a kink (C1 broken)
        # does the same to the second differences; a C1 function keeps both ratios small as the step shrinks
        print(f"knn: {name}: {1e6 * dt / len(p):,.1f} us per query, irradiance error {100 * err:.2f}%, "
              f"continuity along {m} points: largest / mean step {d1.max() / d1.mean():,.1f} (value), "
              f"{d2.max() / d2.mean():,.1f} (slope)")


def real(args):
    """Each scene's volume (interreflected surfaces, 1 bounce), reference samples at 600 random points of its box
    (outside geometry), the grid's trilinear (with visibility) against PRVs fitted to the grid's probes."""
    from prtkit.bake.exitance import exit_transfer
    from prtkit.bake.settings import BakeSettings
    from prtkit.scene import load_scene
    from prtkit.volume import bake_volume
    from prtkit.volume.prv import fit_prv, irradiance_error

    base = Path("/work/shared/data/scenes")
    light = sky()
    for name, spacing, rays in (("godot_occlusion_room.glb", 0.5, 256), ("godot_zdm2.glb", args.zdm2_spacing, 128)):
        path = base / name
        if not path.exists():
            print(f"real: {path} not found; skipped")
            continue
        t = time.perf_counter()
        ex = exit_transfer(load_scene(path), BakeSettings(order=3, rays=64, bounces=1), progress=False)
        vol = bake_volume(None, exitance=ex, spacing=spacing, rays=rays, progress=False)
        t_bake = time.perf_counter() - t
        s = vol.samples
        p, T, n = reference(ex, vol.bounds, n=600, rays=rays)
        e_grid = irradiance_error(vol, p, T, light, n)
        print(f"real: {name} at {spacing} m: {s.n:,} probes ({int((~s.valid).sum()):,} inside geometry), bake "
              f"{t_bake:.1f} s, transfer {s.transfer.nbytes / 1e6:.2f} MB; the grid's irradiance error at "
              f"{len(p)} random points {100 * e_grid:.2f}%", flush=True)
        for kw in (dict(levels=1, coarse=1), dict(levels=2, coarse=2, threshold=0.02, luma_fine=True,
                                                   precision="float16"),
                   dict(levels=1, coarse=2, pca=(16, 8), precision="float16")):
            t = time.perf_counter()
            prv = fit_prv(s, progress=False, **kw)
            dt = time.perf_counter() - t
            e = irradiance_error(prv, p, T, light, n)
            print(f"real:   PRV {kw}: fit {dt:.1f} s, {prv.nbytes / 1e6:.2f} MB ({s.transfer.nbytes / prv.nbytes:.1f}x "
                  f"smaller than the grid), irradiance error {100 * e:.2f}%", flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", choices=("default", "real"), default="default")
    ap.add_argument("--rays", type=int, default=512)
    ap.add_argument("--scenes", nargs="+", choices=sorted(SCENES), default=["ball", "rooms"])
    ap.add_argument("--zdm2-spacing", type=float, default=2.0)
    ap.add_argument("--no-plot", dest="plot", action="store_false")
    ap.add_argument("--quick", action="store_true", help="The ball scene's 2%% search only; no plot.")
    a = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    if a.case == "real":
        real(a)
        return
    light = sky()
    if a.quick:
        a.scenes, a.plot = ["ball"], False
    for scene in a.scenes:
        ex, vols, prvs, ref = rd(a, scene)
        if scene == a.scenes[0] and not a.quick:
            query(vols[0.1], prvs["L=3 c=4 T=0.02"], light)
            knn_rbf(vols[0.2], fit_prv_at(vols[0.2]), ref, light)


def fit_prv_at(vol):
    from prtkit.volume.prv import fit_prv

    return fit_prv(vol.samples, levels=1, coarse=1, progress=False)


if __name__ == "__main__":
    main()
