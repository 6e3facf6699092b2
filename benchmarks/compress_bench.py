"""CPCA compression benchmark: time and error beside scikit-learn, relighting speed, and the error/size table.

    .venv/bin/python benchmarks/compress_bench.py [--quick] [--rays R] [--prt FILE]

Data: the demo scene's interreflected transfer (bunny on a coloured ground plane, order 6, RGB) from
prtkit.bake, cached in $TMPDIR/prtkit_bench_demo_o6_r{R}.prt; a synthetic stand-in (cosine lobes plus a
low-rank term, same size) if the baker is not available (the output says which).

Printed figures (all measured in this run, on this machine):
1. relighting time per frame: compressed exit_radiance (float32 / int16 weights) against the sample-order
   kernel it replaced, the uncompressed dot products (numpy einsum and a numba kernel), the memory-bandwidth
   bound of reading the compressed per-sample data once (DRAM bandwidth measured here with a 1 GiB parallel
   sum) and a read of the same number of bytes (which a 480 MB L3 may serve), interleaved, min and median;
2. compression time and relative RMS error: prtkit static / iterative against scikit-learn KMeans + PCA per
   cluster, same K, N and seed (errors computed here from each reconstruction, in float64);
3. the error and size table for K in {1, 16, 64, 256}, N in {4, 8, 12, 16, 24}.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import numba as nb
import numpy as np

from prtkit.compress import compress, compression_error, exit_radiance
from prtkit.compress.encode import flatten_transfer
from prtkit.compress.ratedistortion import sweep
from prtkit.io.prtfile import PRTData, load_prt, save_prt


def load_data(rays: int, path: str | None):
    if path:
        return load_prt(path), f"file {path}"
    cache = Path(tempfile.gettempdir()) / f"prtkit_bench_demo_o6_r{rays}.prt"
    if cache.is_file():
        return load_prt(cache), f"demo scene, interreflected, order 6, {rays} rays (cached {cache})"
    try:
        from prtkit.bake import bake
        from prtkit.scene import demo_scene
    except ImportError as e:
        return standin(), f"SYNTHETIC STAND-IN (baker not importable: {e})"
    t = time.perf_counter()
    prt = bake(demo_scene(), order=6, rays=rays, mode="interreflected", bounces=2)
    save_prt(cache, prt)
    return prt, f"demo scene, interreflected, order 6, {rays} rays (baked in {time.perf_counter() - t:.0f} s)"


def standin(n: int = 40172, order: int = 6, seed: int = 0) -> PRTData:
    """Transfer-like data: clamped-cosine lobes about random normals, a low-rank 'shadow' term, RGB tint."""
    from prtkit.sh import band_of, clamped_cosine_zh, eval_sh

    rng = np.random.default_rng(seed)
    nrm = rng.normal(size=(n, 3))
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    zh = clamped_cosine_zh(order)
    lobe = eval_sh(nrm, order) * (np.sqrt(4 * np.pi / (2 * band_of(order) + 1)) * zh[band_of(order)]) / np.pi
    shadow = 0.2 * np.tanh(rng.normal(size=(n, 6)) @ rng.normal(size=(6, order ** 2)))
    t = ((lobe + shadow)[:, None, :] * rng.uniform(0.6, 1.0, size=(n, 3, 1))).astype(np.float32)
    return PRTData(transfer=t, order=order, sample_kind="points", positions=nrm.astype(np.float32),
                   normals=nrm.astype(np.float32), albedo=np.ones((n, 3), np.float32))


def sklearn_cpca(x: np.ndarray, k: int, nv: int, seed: int):
    """Baseline: scikit-learn KMeans (k-means++, one init) then sklearn PCA per cluster; returns (time, sse)."""
    from sklearn.cluster import KMeans
    from sklearn.decomposition import PCA

    t = time.perf_counter()
    km = KMeans(n_clusters=k, n_init=1, random_state=seed).fit(x)
    rec = np.empty_like(x)
    for j in range(k):
        idx = np.flatnonzero(km.labels_ == j)
        if idx.size == 0:
            continue
        m = min(nv, idx.size, x.shape[1])
        if m == 0 or idx.size < 2:
            rec[idx] = x[idx].mean(axis=0)
            continue
        p = PCA(n_components=m).fit(x[idx])
        rec[idx] = p.inverse_transform(p.transform(x[idx]))
    el = time.perf_counter() - t
    d = x.astype(np.float64) - rec.astype(np.float64)
    return el, float(np.einsum("ij,ij->", d, d))


@nb.njit(parallel=True, fastmath=True, cache=True)
def _uncompressed_kernel(t, light, out):
    n, c, n2 = t.shape
    for p in nb.prange(n):
        for k in range(3):
            ch = k if c == 3 else 0
            acc = np.float32(0.0)
            for i in range(n2):
                acc += t[p, ch, i] * light[i, k]
            out[p, k] = acc


@nb.njit(parallel=True, cache=True)
def _parallel_sum(a):
    s = 0.0
    for i in nb.prange(a.size):
        s += a[i]
    return s


def best_time(fn, repeat: int) -> float:
    fn()
    best = np.inf
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


def bandwidth() -> tuple[float, float]:
    """Read bandwidth in bytes/s: numpy sum (one thread) and a numba parallel sum, of 1 GiB of float64."""
    a = np.ones(1 << 27)
    t_np = best_time(lambda: a.sum(), 3)
    t_nb = best_time(lambda: _parallel_sum(a), 5)
    return a.nbytes / t_np, a.nbytes / t_nb


def replicate(prtc, times: int):
    """A larger compressed set (same clusters, samples repeated) to measure relighting out of cache."""
    from dataclasses import replace
    return replace(prtc, cluster_ids=np.tile(prtc.cluster_ids, times), weights=np.tile(prtc.weights, (times, 1)),
                   positions=np.tile(prtc.positions, (times, 1)), normals=np.tile(prtc.normals, (times, 1)),
                   albedo=np.tile(prtc.albedo, (times, 1)), mesh_vertices=None, mesh_faces=None, mesh_uvs=None,
                   sample_kind="points", object_ids=None)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller table, fewer repeats")
    ap.add_argument("--rays", type=int, default=512)
    ap.add_argument("--prt", default=None, help="use this .prt instead of the demo bake")
    ap.add_argument("--standin", action="store_true", help="use the synthetic stand-in, not the bake")
    ap.add_argument("--repeat", type=int, default=2, help="runs of each compression timing (best kept)")
    ap.add_argument("--relight-rounds", type=int, default=40, help="timed rounds per relighting case")
    ap.add_argument("--sections", default="1,2,3", help="which sections to run (1 relight, 2 vs sklearn, 3 table)")
    args = ap.parse_args()
    os.environ.setdefault("PRTKIT_PROGRESS", "0")

    if args.standin:
        prt, source = standin(), "SYNTHETIC STAND-IN (--standin)"
    else:
        prt, source = load_data(args.rays, args.prt)
    x = flatten_transfer(prt)
    n, d = x.shape
    print(f"# CPCA benchmark: {source}")
    print(f"# {n} samples, {prt.n_channels} channels, order {prt.order} (D = {d}), "
          f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")

    sections = {int(v) for v in args.sections.split(",")}
    if 1 in sections:
        relight_section(prt, args)
    if 2 in sections:
        sklearn_section(prt, x, args)
    if 3 in sections:
        table_section(x, args)


@nb.njit(parallel=True, fastmath=True, cache=True, nogil=True)
def _shade_sample_order(ids, w, proj_t, albedo, apply_albedo, out):
    """The relighting kernel before samples were grouped by cluster (sample order), kept as the baseline."""
    n, nmax = w.shape
    for p in nb.prange(n):
        k = ids[p]
        r = proj_t[k, 0, 0]
        g = proj_t[k, 1, 0]
        b = proj_t[k, 2, 0]
        for i in range(nmax):
            wi = np.float32(w[p, i])
            r += wi * proj_t[k, 0, i + 1]
            g += wi * proj_t[k, 1, i + 1]
            b += wi * proj_t[k, 2, i + 1]
        if apply_albedo:
            r *= albedo[p, 0]
            g *= albedo[p, 1]
            b *= albedo[p, 2]
        out[p, 0] = r
        out[p, 1] = g
        out[p, 2] = b


def interleaved(fns: dict, rounds: int, warmup: int = 3) -> dict:
    """{name: (min s, median s)} of each function, timed in turn within each round (same load for each)."""
    for fn in fns.values():
        for _ in range(warmup):   # first runs page in buffers and start numba's thread pool
            fn()
    times = {name: [] for name in fns}
    for _ in range(rounds):
        for name, fn in fns.items():
            t = time.perf_counter()
            fn()
            times[name].append(time.perf_counter() - t)
    return {name: (min(v), float(np.median(v))) for name, v in times.items()}


def relight_section(prt, args):
    """1. relighting; runs first: scikit-learn's OpenMP threads (section 2) keep spinning a while after use."""
    from prtkit.compress.clusterruns import cluster_runs
    from prtkit.compress.relight import cluster_projections

    n = prt.n_samples
    bw_np, bw_nb = bandwidth()
    bw = max(bw_np, bw_nb)
    print(f"\n## 1. Relighting per frame; DRAM read bandwidth (1 GiB): numpy sum {bw_np / 1e9:.1f} GB/s, "
          f"numba parallel sum {bw_nb / 1e9:.1f} GB/s (bound uses {bw / 1e9:.1f})")
    compress(prt, clusters=4, vectors=2, show_progress=False)   # compile the kernels outside the timings
    rng = np.random.default_rng(0)
    light = rng.normal(size=(prt.order ** 2, 3))
    rep = 3 if args.quick else 20
    tr = np.ascontiguousarray(prt.transfer)
    l32 = light.astype(np.float32)
    out_u = np.empty((n, 3), np.float32)
    sub = "pki,ik->pk" if prt.n_channels == 3 else "pi,ik->pk"
    t_einsum = best_time(lambda: np.einsum(sub, tr if prt.n_channels == 3 else tr[:, 0], l32), rep)
    t_unc = best_time(lambda: _uncompressed_kernel(tr, l32, out_u), rep)
    big = 1 if args.quick else 25
    tr_big = np.tile(tr, (big, 1, 1))
    out_big = np.empty((n * big, 3), np.float32)
    t_unc_big = best_time(lambda: _uncompressed_kernel(tr_big, l32, out_big), max(3, rep // 4))
    print(f"uncompressed ({n} samples, {tr.nbytes / 1e6:.1f} MB): numpy einsum {t_einsum * 1e3:.3f} ms, "
          f"numba {t_unc * 1e3:.3f} ms; x{big} ({tr_big.nbytes / 1e6:.0f} MB): numba {t_unc_big * 1e3:.2f} ms "
          f"({t_unc_big / (tr_big.nbytes / bw):.2f} x its own bandwidth bound)")
    del tr_big, out_big
    rounds = 5 if args.quick else args.relight_rounds
    print(f"compressed: {rounds} interleaved rounds of exit_radiance, the sample-order kernel it replaced, and a "
          f"read of the same bytes; min (median) ms; load average {os.getloadavg()[0]:.2f}")
    print(f"{'case':<22}{'samples':>9}{'MB read':>8}{'build ms':>9}{'ms/frame':>16}{'before':>16}{'speed-up':>9}"
          f"{'DRAM bound':>11}{'x bound':>8}{'x r+w':>7}{'same-bytes read':>17}{'x read':>7}{'vs unc.':>8}")
    for k, nv, wk in ((64, 8, "float32"), (64, 8, "int16"), (256, 4, "int16"), (64, 24, "float32")):
        prtc = compress(prt, clusters=k, vectors=nv, weights=wk, show_progress=False)
        for times in (1,) if big == 1 else (1, big):
            pc = prtc if times == 1 else replicate(prtc, times)
            m = pc.n_samples
            out = np.empty((m, 3), np.float32)
            out_old = np.empty((m, 3), np.float32)
            t = time.perf_counter()
            cluster_runs(pc)   # the layout is built once per data set and kept on it
            t_build = time.perf_counter() - t
            nbytes = pc.cluster_ids.nbytes + pc.weights.nbytes + pc.means.nbytes + pc.basis.nbytes
            if not pc.albedo_applied:
                nbytes += pc.albedo.nbytes
            same = np.ones(nbytes // 8)   # the same number of bytes, read by the fastest reader here
            res = interleaved({
                "new": lambda: exit_radiance(pc, light, out=out),
                "old": lambda: _shade_sample_order(   # with the per-frame work exit_radiance does around its kernel
                    pc.cluster_ids, pc.weights,
                    np.ascontiguousarray(cluster_projections(pc, light).transpose(0, 2, 1)),
                    np.ascontiguousarray(pc.albedo, np.float32), not pc.albedo_applied, out_old),
                "read_nb": lambda: _parallel_sum(same),
                "read_np": lambda: same.sum()}, rounds)
            err = float(np.abs(out - out_old).max() / max(np.abs(out_old).max(), 1e-30))
            assert err < 1e-5, f"new and old kernels disagree: relative {err:.2e}"
            t_new, t_old = res["new"], res["old"]
            t_read = min(res["read_nb"][0], res["read_np"][0])
            bound = nbytes / bw
            bound_rw = (nbytes + out.nbytes) / bw
            unc = t_unc if times == 1 else t_unc_big
            print(f"{f'K={k} N={nv} {wk}':<22}{m:>9}{nbytes / 1e6:>8.2f}{t_build * 1e3:>9.1f}"
                  f"{t_new[0] * 1e3:>8.3f} ({t_new[1] * 1e3:>5.3f}){t_old[0] * 1e3:>8.3f} ({t_old[1] * 1e3:>5.3f})"
                  f"{t_old[0] / t_new[0]:>8.2f}x{bound * 1e3:>11.3f}{t_new[0] / bound:>8.2f}{t_new[0] / bound_rw:>7.2f}"
                  f"{t_read * 1e3:>17.3f}{t_new[0] / t_read:>7.2f}{unc / t_new[0]:>7.1f}x")
            if times > 1:
                del pc, out, out_old, same
    print("(ms/frame and before: min (median) of the rounds; before = the sample-order kernel this layout "
          "replaced, same data and light; build = grouping the samples by cluster, once per data set; "
          "x bound = min time / (bytes of ids + weights [+ albedo] + cluster tables / DRAM bandwidth); "
          "x r+w = the same with the (n, 3) float32 output written once counted too; same-bytes read = min time "
          "of numpy and numba parallel sums over a buffer of that many bytes, x read = min time / it; "
          "vs unc. = uncompressed numba time at the same sample count / compressed time)")
    serial_cpu_section(prt, light, big)


def serial_cpu_section(prt, light, big):
    """One thread, CPU time (time.thread_time: what other jobs on a loaded machine take is not counted): the
    grouped-by-cluster kernel, the sample-order kernel and numpy reading the same bytes, interleaved."""
    from prtkit.compress.clusterruns import cluster_runs
    from prtkit.compress.relight import _shade_runs, cluster_projections

    new_1 = nb.njit(fastmath=True)(_shade_runs.py_func)
    old_1 = nb.njit(fastmath=True)(_shade_sample_order.py_func)
    print(f"\none thread, CPU ms (min of 15 interleaved rounds; load average {os.getloadavg()[0]:.2f}):")
    print(f"{'case':<22}{'samples':>9}{'grouped':>9}{'before':>9}{'speed-up':>9}{'read ids+w':>11}{'x read':>7}"
          f"{'read+write':>11}{'x r+w':>7}")
    for k, nv, wk in ((64, 8, "int16"), (256, 4, "int16"), (64, 8, "float32")):
        pc = replicate(compress(prt, clusters=k, vectors=nv, weights=wk, show_progress=False), big)
        runs = cluster_runs(pc)
        proj_t = np.ascontiguousarray(cluster_projections(pc, light).transpose(0, 2, 1))
        alb = np.ascontiguousarray(pc.albedo, np.float32)
        out = np.empty((pc.n_samples, 3), np.float32)
        nvec = np.ascontiguousarray(pc.n_vectors, dtype=np.int64)
        nbytes = pc.cluster_ids.nbytes + pc.weights.nbytes + (0 if pc.albedo_applied else pc.albedo.nbytes)
        same = np.ones(nbytes // 8)
        wbuf = np.empty(out.nbytes // 8)
        fns = {"new": lambda: new_1(runs.block, runs.position, runs.run_cluster, runs.run_start, runs.block_runs,
                                    runs.weights_t, nvec, proj_t, alb, not pc.albedo_applied, out),
               "old": lambda: old_1(pc.cluster_ids, pc.weights, proj_t, alb, not pc.albedo_applied, out),
               "read": lambda: same.sum(), "write": lambda: wbuf.fill(1.0)}
        for fn in fns.values():
            fn()
        t = {name: np.inf for name in fns}
        for _ in range(15):
            for name, fn in fns.items():
                c = time.thread_time()
                fn()
                t[name] = min(t[name], time.thread_time() - c)
        rw = t["read"] + t["write"]
        print(f"{f'K={k} N={nv} {wk}':<22}{pc.n_samples:>9}{t['new'] * 1e3:>9.3f}{t['old'] * 1e3:>9.3f}"
              f"{t['old'] / t['new']:>8.2f}x{t['read'] * 1e3:>11.3f}{t['new'] / t['read']:>7.2f}{rw * 1e3:>11.3f}"
              f"{t['new'] / rw:>7.2f}")
        del pc, runs, out, same, wbuf


def sklearn_section(prt, x, args):
    """2. compression time and error against scikit-learn."""
    energy = float(np.einsum("ij,ij->", x, x, dtype=np.float64))
    print("\n## 2. Compression time and error, same K, N, seed (relative RMS = sqrt(SSE / sum |T|^2))")
    print(f"{'K':>4}{'N':>4}  {'sklearn s':>10}{'rel.RMS':>10}  {'static s':>9}{'rel.RMS':>10}{'t ratio':>8}"
          f"  {'iter s':>8}{'rel.RMS':>10}{'rounds':>7}")
    compress(prt, clusters=4, vectors=2, show_progress=False)   # compile the kernels outside the timings
    for k, nv in ((64, 8), (256, 4)) if args.quick else ((16, 8), (64, 8), (256, 4), (256, 12)):
        t_sk = t_st = np.inf
        for _ in range(args.repeat):   # interleaved, best of each: the machine's load changes over minutes
            t1, sse_sk = sklearn_cpca(x, k, nv, seed=0)
            t = time.perf_counter()
            st = compress(prt, clusters=k, vectors=nv, mode="static", seed=0, show_progress=False)
            t_st = min(t_st, time.perf_counter() - t)
            t_sk = min(t_sk, t1)
        e_st = compression_error(prt, st)
        t = time.perf_counter()
        it = compress(prt, clusters=k, vectors=nv, mode="iterative", seed=0, show_progress=False)
        t_it = time.perf_counter() - t
        e_it = compression_error(prt, it)
        print(f"{k:>4}{nv:>4}  {t_sk:>10.2f}{np.sqrt(sse_sk / energy):>10.5f}  {t_st:>9.2f}"
              f"{e_st['rel_rms']:>10.5f}{t_sk / t_st:>7.2f}x  {t_it:>8.2f}{e_it['rel_rms']:>10.5f}"
              f"{it.metadata['compression']['iterations']:>7}")
    print(f"(best of {args.repeat} interleaved runs; t ratio = sklearn time / prtkit static time, > 1 means "
          f"prtkit is faster; prtkit's time includes measuring its error)")



def table_section(x, args):
    """3. the error and size table."""
    n, d = x.shape
    ks = (1, 16, 64, 256)
    ns = (4, 8, 12, 16, 24)
    print(f"\n## 3. Error and size (float32 weights; bytes = means + basis + ids + weights; "
          f"uncompressed {n * d * 4} bytes)")
    modes = ("static",) if args.quick else ("static", "iterative")
    t = time.perf_counter()
    rows = sweep(x, ks, ns, modes=modes, seed=0)
    print(f"{'K':>4}{'N':>4}{'bytes':>11}{'ratio':>8}" + "".join(f"{m + ' rel.RMS':>18}" for m in modes))
    by = {(r["mode"], r["clusters"], r["vectors"]): r for r in rows}
    for k in ks:
        for nv in ns:
            r = by[("static", k, nv)]
            line = f"{k:>4}{nv:>4}{r['bytes']:>11}{r['ratio']:>8.2f}"
            line += "".join(f"{by[(m, k, nv)]['rel_rms']:>18.5f}" for m in modes)
            print(line)
    print(f"(table computed in {time.perf_counter() - t:.0f} s)")


if __name__ == "__main__":
    main()
