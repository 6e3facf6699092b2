"""Parameterised models (prtkit.params): the wrinkle texture fit at the talk's grid (64 amplitudes x 255
phases, a 32x32 texture, 3 lobes at order 4: 18,432 unknowns by NLCG) with its time beside the talk's 5-10
minutes, its error over the simulated grid and at held-out (phase, amplitude) pairs between the simulated ones,
the gradient check; and the translucency models against a fresh slab simulation.

    .venv/bin/python benchmarks/params_bench.py [--rays 512] [--amplitudes 64] [--phases 255] [--texture 32]
        [--cache sims.npz] [--save wrinkles.prtp] [--skip-translucency] [--skip-wrinkles]
        [--wedges [--wedge-photons 2000000]]

--wedges adds the one-parameter model against simulated wedges (params/wedge.py): the slab's T(mu_i = 1, t(x))
at the local thickness against the wedge's binned front exit, for back-face tilts 0 (the noise floor), 5, 15, 30
degrees.

Errors are relative RMS of the transfer vectors (and of the exit radiance under the Uffizi probe turned into the
wrinkle frame); times are wall-clock on this machine, printed with the load average.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np

from prtkit.params.nlcg import gradient_check
from prtkit.params.wrinkles import (WrinkleSettings, bilinear_weights, fit_wrinkle_texture, grid_amplitudes,
                                    grid_phases, lobe_objective, relative_rms, simulate_wrinkles)


def uffizi(order):
    from prtkit.lighting.bundled import bundled_probe
    from prtkit.lighting.probe import load_probe, project_probe

    return np.asarray(project_probe(load_probe(bundled_probe("uffizi")), order), np.float64)


def radiance_error(T, model, L):
    return relative_rms(T @ L, model @ L)


def bench_wrinkles(args):
    s = WrinkleSettings(amplitudes=args.amplitudes, phases=args.phases, texture=(args.texture, args.texture),
                        rays=args.rays, max_iter=args.max_iter)
    ph, am = grid_phases(s.phases), grid_amplitudes(s.amplitudes, s.amplitude_max)
    # held out: amplitudes halfway between every 4th pair of simulated ones, phases halfway between all
    ho_am = 0.5 * (am[:-1] + am[1:])[::4]
    ho_ph = (np.arange(s.phases) + 0.5) / s.phases
    if args.cache is not None and args.cache.exists():
        z = np.load(args.cache)
        T, T_ho = z["T"], z["T_ho"]
        print(f"simulations read from {args.cache}")
    else:
        t0 = time.perf_counter()
        T = simulate_wrinkles(ph, am, s, show_progress=True)
        t_sim = time.perf_counter() - t0
        T_ho = simulate_wrinkles(ho_ph, ho_am, s, show_progress=True)
        print(f"simulation: {s.amplitudes} x {s.phases} samples, {s.rays} rays, {s.mode}: {t_sim:.1f} s")
        if args.cache is not None:
            np.savez(args.cache, T=T, T_ho=T_ho)
    t0 = time.perf_counter()
    tex = fit_wrinkle_texture(T, ph, am, s, show_progress=True)
    t_fit = time.perf_counter() - t0
    m = tex.metadata
    if args.save is not None:
        from prtkit.params.paramfile import save_params

        save_params(args.save, tex)
    print(f"fit: {m['unknowns']} unknowns, {m['nlcg']['iterations']} NLCG iterations "
          f"({m['nlcg']['evaluations']} evaluations), {t_fit:.1f} s wall "
          f"(start {m['start_seconds']:.1f} s); the talk: 5-10 min (300-600 s) -> {300 / t_fit:.1f}x-"
          f"{600 / t_fit:.1f}x faster; load average {os.getloadavg()[0]:.1f}")
    L = uffizi(s.order)[:, 1]
    P, A = np.meshgrid(ph, am)
    model = tex.transfer(P.ravel(), A.ravel())
    flat = T.reshape(-1, s.order ** 2)
    Ph, Ah = np.meshgrid(ho_ph, ho_am)
    model_ho = tex.transfer(Ph.ravel(), Ah.ravel())
    flat_ho = T_ho.reshape(-1, s.order ** 2)
    print(f"transfer rel. RMS, simulated grid: DC+linear only {m['error_linear_only']:.4f}, start "
          f"{m['error_start']:.4f}, fitted {m['error_grid']:.4f}")
    print(f"transfer rel. RMS, held out ({len(ho_am)} amplitudes x {len(ho_ph)} phases between the simulated): "
          f"{relative_rms(flat_ho, model_ho):.4f}")
    print(f"exit radiance under Uffizi (green), rel. RMS: grid {radiance_error(flat, model, L):.4f}, held out "
          f"{radiance_error(flat_ho, model_ho, L):.4f}")
    # noise floor: a second simulation with another seed at the held-out pairs
    T_ho2 = simulate_wrinkles(ho_ph, ho_am[:4], WrinkleSettings(**{**s.__dict__, "seed": 1}))
    print(f"bake noise (two seeds, {s.rays} rays, 4 held-out amplitudes): "
          f"{relative_rms(T_ho[:4].reshape(-1, s.order ** 2), T_ho2.reshape(-1, s.order ** 2)):.4f}")
    W = bilinear_weights(P.ravel(), A.ravel(), tex.resolution, tex.amplitude_max)
    res = flat.copy()
    res[:, :4] -= W @ tex.linear.reshape(-1, 4)
    fg = lambda x: lobe_objective(x, W, res, 3, s.order, s.lam, float(np.sum(flat ** 2)))
    print(f"gradient vs central differences, 8 random directions: max rel. error "
          f"{gradient_check(fg, tex.lobes.ravel(), 8, 1e-5):.2e}")
    full = s.order ** 2 * 4
    print(f"bytes per sample: full PRT (order {s.order}, mono, float32) {full}; wrinkle model: phase + amplitude "
          f"as float16 = 4 (the texture, {tex.linear.size + tex.lobes.size} numbers, is shared)")


def bench_wedges(args):
    from prtkit.params.wedge import local_slab_prediction, simulate_wedge

    tau0, t_far, lo, hi = 2.0, 8.0, 0.5, 4.0
    print(f"wedges: tau0 {tau0}, lit and bounded from the apex to t = {t_far} (open end), bins of 0.25 in t, "
          f"{args.wedge_photons} photons; relative error of T_slab(t(x)) against the wedge's front exit over "
          f"bins with {lo} <= t <= {hi} (optical depth; beam along -z)")
    print(f"  {'alpha':>5s} {'beta':>5s}  {'rel.RMS':>7s} {'mean':>7s} {'min':>7s} {'max':>7s}   "
          f"{'T1 rel.RMS':>10s}  (T1: single scattering against the analytic slab T_1)")
    from prtkit.params.slab import single_scattering

    for alpha in args.wedge_albedos:
        for beta in (0.0, 5.0, 15.0, 30.0):
            t0 = time.perf_counter()
            tb = np.tan(np.radians(beta))
            if beta == 0:
                x_range, bins = (-60.0, 60.0), 60      # a slab: the bins are just repeated samples of t = tau0
            else:
                x_range, bins = (-tau0 / tb, (t_far - tau0) / tb), int(t_far / 0.25)
            r = simulate_wedge(tau0, beta, alpha, x_range, bins, args.wedge_photons, seed=11)
            sel = (r.thickness >= lo) & (r.thickness <= hi)
            if beta == 0:
                sel = np.abs(r.centres) < 30
            model = local_slab_prediction(r, alpha, photons=40_000 if beta else 200_000)
            e = r.T[sel] / model[sel] - 1.0
            T1 = np.array([single_scattering([1.0], t, alpha)[0][0] for t in r.thickness])
            e1 = r.T1[sel] / T1[sel] - 1.0
            print(f"  {alpha:5.2f} {beta:5.0f}  {np.sqrt(np.mean(e ** 2)):7.4f} {e.mean():+7.4f} {e.min():+7.4f} "
                  f"{e.max():+7.4f}   {np.sqrt(np.mean(e1 ** 2)):10.4f}  ({time.perf_counter() - t0:.1f} s, "
                  f"ends {r.ends:.3f}, back {r.back:.3f})")
            if beta == 30.0:                           # where the error lies: thin side against thick
                near = [int(np.argmin(np.abs(r.thickness - t))) for t in (0.375, 1.125, 2.125, 3.875)]
                print("        by t: " + ", ".join(f"t {r.thickness[i]:.2f} {r.T[i] / model[i] - 1:+.3f}"
                                               for i in near))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rays", type=int, default=512)
    ap.add_argument("--amplitudes", type=int, default=64)
    ap.add_argument("--phases", type=int, default=255)
    ap.add_argument("--texture", type=int, default=32)
    ap.add_argument("--max-iter", type=int, default=600)
    ap.add_argument("--cache", type=Path, default=None, help="npz to keep the simulations in between runs")
    ap.add_argument("--skip-translucency", action="store_true")
    ap.add_argument("--skip-wrinkles", action="store_true", help="only the translucency models")
    ap.add_argument("--save", type=Path, default=None, help="write the fitted texture (.prtp)")
    ap.add_argument("--wedges", action="store_true", help="also the one-parameter model against wedges")
    ap.add_argument("--wedge-photons", type=int, default=2_000_000)
    ap.add_argument("--wedge-albedos", type=float, nargs="+", default=[0.99, 0.9])
    args = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.1f}, {os.cpu_count()} cores")
    if not args.skip_wrinkles:
        bench_wrinkles(args)
    if not args.skip_translucency:
        from prtkit.params.translucency import TranslucencySettings, adhoc_model, compare_models, fit_translucency

        ts = TranslucencySettings()
        t0 = time.perf_counter()
        fitted = fit_translucency(ts)
        t_tr = time.perf_counter() - t0
        d = fitted.thickness_mm
        mid = np.sqrt(d[1:] * d[:-1])
        r = compare_models([fitted, adhoc_model(ts.material, ts.order, mid)], ts.material, mid)
        print(f"translucency ({ts.material}, order {ts.order}, {ts.thicknesses} slabs {d[0]}-{d[-1]} mm, "
              f"{ts.photons} photons x {ts.cosines} cosines; fit {t_tr:.1f} s): rel. L2 error against a new "
              f"simulation at the {len(mid)} thicknesses between:")
        for k, (e, per) in r.items():
            print(f"  {k:32s} {e:.4f}  (per thickness {per.min():.3f}..{per.max():.3f})")
        print(f"  ad-hoc / fitted: {r['ad-hoc'][0] / r['fitted'][0]:.1f}x")
    if args.wedges:
        bench_wedges(args)


if __name__ == "__main__":
    main()
