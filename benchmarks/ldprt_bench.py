"""LDPRT speed: closed-form single lobe on 1M samples, the 3-lobe fit of the demo bake, and shading by full
evaluation against light-specialised tables (error and speed), each beside a baseline timed in the same run.

    .venv/bin/python benchmarks/ldprt_bench.py [--prt demo.prt] [--samples 1000000] [--skip-fit] [--kernels-only]
    .venv/bin/python benchmarks/ldprt_bench.py --prt prtkit-demo/demo.prt --fit-only

Part 2 (alone with --fit-only) times the CLI itself, in this process: `prtkit ldprt fit DEMO -o X --lobes 3` (the
command of the issue's 2-minute target, CLI defaults: ridge 1e-3) and the same with `--no-regularise`, with the
load average before and after; part 3's table errors use the default model as the CLI wrote it (half floats).

Part 4 times the shading kernels alone on one thread (random unit axes, as many as the demo's samples; the three
kernels timed in turn, best of 15 rounds; order 6 with 1 and 3 lobes, order 8 with 3): the parallel timings of part 3 swing 2x with the machine's load, a
single thread much less.

--prt: the `prtkit demo` bake (prtkit-demo/demo.prt); without it the demo scene is baked here at 256 rays
(same mesh, order 6, interreflected) and cached in $TMPDIR.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import numpy as np

from prtkit.io.prtfile import load_prt, save_prt
from prtkit.ldprt.evaluate import cube_tables, latlong_tables
from prtkit.ldprt.fit import FitSettings, fit_ldprt
from prtkit.ldprt.zhfit import single_lobe
from prtkit.lighting.bundled import bundled_probe
from prtkit.lighting.probe import load_probe, project_probe


def best_of(fn, repeat=3):
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def best_interleaved(fns, repeat):
    """Best time of each function over `repeat` rounds that run them in turn: a change of load during the run
    then slows every candidate alike, which best-of-n of one after the other does not."""
    best = [np.inf] * len(fns)
    for _ in range(repeat):
        for i, fn in enumerate(fns):
            t0 = time.perf_counter()
            fn()
            best[i] = min(best[i], time.perf_counter() - t0)
    return best


def demo_prt(path):
    if path:
        return load_prt(path), path, path
    cache = Path(tempfile.gettempdir()) / "prtkit_bench_demo_o6_r256.prt"
    if not cache.is_file():
        from prtkit.bake import bake

        save_prt(cache, bake("demo", order=6, rays=256, progress=False))
    return load_prt(cache), f"demo scene, order 6, 256 rays ({cache})", cache


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--prt")
    ap.add_argument("--samples", type=int, default=1_000_000)
    ap.add_argument("--skip-fit", action="store_true")
    ap.add_argument("--kernels-only", action="store_true", help="only part 4")
    ap.add_argument("--fit-only", action="store_true", help="only part 2 (the CLI's 3-lobe fit of the demo bake)")
    ap.add_argument("--table-errors", type=int, metavar="N", default=0,
                    help="only part 5: table errors of 3-lobe fits (ridge 1e-4 and the default 1e-3) on N random "
                         "demo samples, with exact and with 8-bit bilinear weights")
    args = ap.parse_args()
    print(f"cores {len(os.sched_getaffinity(0))}, load average {os.getloadavg()[0]:.1f}")
    if args.kernels_only:
        return kernels_one_thread(40172)
    prt, what, what_path = demo_prt(args.prt)
    print(f"data: {what}: {prt.n_samples} samples, {prt.n_channels} channels, order {prt.order}")
    if args.fit_only:
        return cli_fits(what_path, prt.n_samples)
    if args.table_errors:
        return table_errors(prt, args.table_errors)

    # 1. closed-form single lobe on 1M samples, order 6 (mono), beside reading the data once (a dot product)
    reps = -(-args.samples // prt.n_samples)
    t = np.ascontiguousarray(np.tile(prt.transfer[:, :1], (reps, 1, 1))[:args.samples])
    single_lobe(t[:1000])                                             # compile
    L = project_probe(load_probe(bundled_probe("uffizi")), prt.order)
    t_dot, _ = best_of(lambda: t[:, 0] @ L[:, 0].astype(np.float32))
    t_fit, (axes, zh, err) = best_of(lambda: single_lobe(t), 2)
    print(f"1. closed-form single lobe, {len(t):,} samples, order {prt.order}: {t_fit:.2f} s "
          f"({len(t) / t_fit / 1e6:.2f} M samples/s); baseline one dot product per sample {t_dot:.3f} s "
          f"(ratio {t_fit / t_dot:.1f}x)")

    # 2. the 3-lobe fit of the whole demo bake, by the CLI (its defaults), and with --regularise
    if not args.skip_fit:
        model3 = cli_fits(what_path, prt.n_samples)
    else:
        model3 = fit_ldprt(prt, FitSettings(lobes=3, regularise=True, max_iter=5, starts=1))   # timing only

    # 3. shading: full O(n^2) against light-specialised O(n) tables (kernels on prepared world axes; the frame
    #    and axis turning, common to both, is timed apart)
    from prtkit.ldprt.evaluate import pack_zh, prepare, shade_full, shade_tables

    for name, model in (("1 lobe", fit_ldprt(prt, FitSettings(lobes=1))), ("3 lobes", model3)):
        F = model.frames()
        t_prep, (axes, zh, _) = best_of(lambda: prepare(model, F))
        zp = pack_zh(model.zh)                  # the tables' coefficients, once per model (light- and pose-free)
        shade_full(axes[:10], zh[:10], L)
        shade_tables(axes[:10], zh[:10], latlong_tables(L, model.order), L)
        shade_tables(axes[:10], zh[:10], cube_tables(L, model.order), L)
        t_full, ref = best_of(lambda: shade_full(axes, zh, L), 5)
        t_fill_ll, tab_ll = best_of(lambda: latlong_tables(L, model.order))
        t_ll, r_ll = best_of(lambda: shade_tables(axes, zp, tab_ll, L), 5)
        t_fill_c, tab_c = best_of(lambda: cube_tables(L, model.order))
        t_c, r_c = best_of(lambda: shade_tables(axes, zp, tab_c, L), 5)

        def rel(r):
            return float(np.sqrt(((r - ref) ** 2).sum() / (ref ** 2).sum()))

        print(f"3. shading {name}, {model.n_samples} samples, order {model.order} (Uffizi): full {t_full * 1e3:.2f} ms; "
              f"lat-long 64x32 {t_ll * 1e3:.2f} ms ({t_full / t_ll:.1f}x faster; table fill {t_fill_ll * 1e3:.2f} ms; "
              f"rel. error {rel(r_ll):.2e}); cube 16x16 {t_c * 1e3:.2f} ms ({t_full / t_c:.1f}x faster; fill "
              f"{t_fill_c * 1e3:.2f} ms; rel. error {rel(r_c):.2e}); turning frames and axes {t_prep * 1e3:.1f} ms")

    kernels_one_thread(prt.n_samples)


def cli_fits(prt_path, n_samples):
    """2. `prtkit ldprt fit PRT -o X --lobes 3 -q` (CLI defaults), then with --no-regularise, timed around the CLI
    call (load, fit, save); returns the default model as written."""
    from prtkit.cli.main import main as cli
    from prtkit.ldprt.model import load_ldprt

    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, extra in (("default", []), ("--no-regularise", ["--no-regularise"])):
            dst = Path(tmp) / f"demo3{len(extra)}.ldprt"
            load0 = os.getloadavg()[0]
            t0 = time.perf_counter()
            rc = cli(["ldprt", "fit", str(prt_path), "-o", str(dst), "--lobes", "3", "-q"] + extra)
            dt = time.perf_counter() - t0
            if rc != 0:
                raise SystemExit(f"prtkit ldprt fit failed ({rc})")
            m = load_ldprt(dst)
            f = m.metadata["fit"]
            print(f"2. prtkit ldprt fit {prt_path} --lobes 3 {' '.join(extra)} ({n_samples} samples): {dt:.1f} s "
                  f"(target < 120 s; lambda {f['lambda']:g}; relative RMS {f['rel_rms']:.4f}, {f['rel_rms_half']:.4f} "
                  f"in half floats, {100 * f['converged']:.1f}% converged); load average {load0:.1f} before, "
                  f"{os.getloadavg()[0]:.1f} after, {len(os.sched_getaffinity(0))} cores")
            out[name] = m
    return out["default"]


def table_errors(prt, n, seed=0):
    """5. Relative RMS of the 64x32 lat-long and 16x16 cube against full evaluation (the lobe sum (8), Uffizi), on
    n random samples of the bake fitted with 3 lobes (`fit_transfer`, world frame) at ridge 1e-4 and at the
    default REGULARISE_LAMBDA, axes and coefficients rounded to half floats as the file stores them; and the same
    lookups with the bilinear fractions rounded to 8 bits, as a GPU's texture unit weighs its taps (the
    texture-filtered shader path on real hardware; SwiftShader filters in float)."""
    from prtkit.ldprt.evaluate import _taps_kernel, analytic_bands, shade_full, shade_tables
    from prtkit.ldprt.fit import REGULARISE_LAMBDA, fit_transfer

    L = project_probe(load_probe(bundled_probe("uffizi")), prt.order)
    idx = np.sort(np.random.default_rng(seed).choice(prt.n_samples, min(n, prt.n_samples), replace=False))
    t = np.asarray(prt.transfer[idx], np.float64)
    for lam in (1e-4, REGULARISE_LAMBDA):
        t0 = time.perf_counter()
        axes, zh, _, _ = fit_transfer(t, FitSettings(lobes=3, regularise=lam), fallback=np.asarray(prt.normals[idx]))
        fit_s = time.perf_counter() - t0
        axes = axes.astype(np.float16).astype(np.float64)
        axes /= np.linalg.norm(axes, axis=-1, keepdims=True)
        zh = zh.astype(np.float16).astype(np.float64)
        ref = shade_full(axes, zh, L)
        cancel = np.abs(zh).sum(axis=1).sum() / np.abs(zh.sum(axis=1)).sum()
        row = []
        for kind, tab, H, W in (("lat-long", latlong_tables(L, prt.order), 32, 64),
                                ("cube", cube_tables(L, prt.order), 18, 18)):
            r = shade_tables(axes, zh, tab, L)
            r8 = _quantised_lookup(axes, zh, tab, L, kind == "cube", H, W, 8, _taps_kernel, analytic_bands)
            row.append(f"{kind} {_rel(r, ref):.2e} (8-bit weights {_rel(r8, ref):.2e})")
        print(f"5. {len(idx)} random demo samples, 3 lobes, ridge {lam:g} (fit {fit_s:.1f} s; lobes' sum of "
              f"magnitudes / magnitude of the sum {cancel:.2f}): " + "; ".join(row))


def _rel(r, ref):
    return float(np.sqrt(((r - ref) ** 2).sum() / (ref ** 2).sum()))


def _quantised_lookup(axes, zh, tab, L, cube, H, W, bits, taps_kernel, analytic_bands):
    """The lobe sum by the table path with the bilinear fractions tx, ty rounded to `bits` bits (NumPy)."""
    n, N = axes.shape[:2]
    order = zh.shape[3]
    q = np.ascontiguousarray(axes.reshape(-1, 3))
    ii = np.empty((4, len(q)), np.int32)
    ww = np.empty((4, len(q)), np.float32)
    taps_kernel(q, cube, H, W, ii, ww)
    tx, ty = (ww[1] + ww[3]).astype(np.float64), (ww[2] + ww[3]).astype(np.float64)
    s = float(2 ** bits)
    tx, ty = np.round(tx * s) / s, np.round(ty * s) / s
    w = np.stack([(1 - ty) * (1 - tx), (1 - ty) * tx, ty * (1 - tx), ty * tx])
    rows = np.asarray(tab, np.float64).reshape(-1, order, 3)
    f = np.einsum("tq,tqlc->qlc", w, rows[ii])                         # (n N, order, 3)
    c0, V = analytic_bands(L)
    f[:, 0] = c0
    f[:, 1] = q @ V.T
    zc = zh if zh.shape[2] == 3 else np.repeat(zh, 3, axis=2)
    return np.einsum("pkcl,pklc->pc", zc, f.reshape(n, N, order, 3))


def kernels_one_thread(n):
    """4. full against table shading, the kernels alone on one thread, 1 and 3 lobes of random unit axes at order 6,
    and 3 lobes at order 8 (full evaluation grows as order^2 per lobe, the tables as order). Each path gets its
    fastest input, made once outside the timed calls as a renderer makes it once per model: full evaluation the
    float64 coefficients, the tables their lane-packed float32 `pack_zh` (and the light's tables; the texel rows
    are packed inside the timed call)."""
    import numba

    from prtkit.ldprt.evaluate import pack_zh, shade_full, shade_tables

    rng = np.random.default_rng(0)
    threads = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        for order, N in ((6, 1), (6, 3), (8, 3)):
            L = project_probe(load_probe(bundled_probe("uffizi")), order)
            tl, tc = latlong_tables(L, order), cube_tables(L, order)
            ax = rng.normal(size=(n, N, 3))
            ax /= np.linalg.norm(ax, axis=-1, keepdims=True)
            zh = rng.normal(size=(n, N, 3, order)) * 0.1
            zp = pack_zh(zh)
            for tab in (None, tl, tc):
                (shade_full(ax[:5], zh[:5], L) if tab is None else shade_tables(ax[:5], zh[:5], tab, L))
            # full evaluation runs before each table kernel, so that both find the caches as full evaluation left
            # them (its 17 MB evict the tables' inputs); one table kernel right after the other ran up to 1.35x faster
            full = lambda: shade_full(ax, zh, L)                                   # noqa: E731
            t_f1, t_ll, t_f2, t_c = best_interleaved([full, lambda: shade_tables(ax, zp, tl, L), full,
                                                      lambda: shade_tables(ax, zp, tc, L)], 15)
            t_full = min(t_f1, t_f2)
            print(f"4. kernels, one thread, {N} lobe(s), {n} samples, order {order}: full {t_full * 1e3:.2f} ms; "
                  f"lat-long {t_ll * 1e3:.2f} ms ({t_full / t_ll:.1f}x faster); cube {t_c * 1e3:.2f} ms "
                  f"({t_full / t_c:.1f}x); load average {os.getloadavg()[0]:.1f}")
    finally:
        numba.set_num_threads(threads)


if __name__ == "__main__":
    main()
