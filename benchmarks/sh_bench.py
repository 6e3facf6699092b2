"""SH layer benchmarks: basis evaluation, rotation and products, each beside a baseline measured in this run.

Run:  .venv/bin/python benchmarks/sh_bench.py [--quick]

Every figure is the best of several repeats (the machine may be shared); ratios compare prtkit with the baseline
timed in the same run: sphericart for evaluation (it omits the Condon-Shortley phase, same cost), dense
matrix products for rotation, and grid quadrature of the pointwise product for the SH product.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np
import sphericart
from scipy.spatial.transform import Rotation

from prtkit.sh import (
    eval_sh, gaunt_table, rotate_sh, rotate_sh_batch, sh_product, sh_rotation_matrix, sphere_quadrature,
)


def best(fn, repeats: int) -> float:
    """Best wall time of `repeats` calls, in seconds (one warm-up call first)."""
    fn()
    t = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        t = min(t, time.perf_counter() - t0)
    return t


def row(name: str, value: float, unit: str, base: float | None = None, base_name: str = "") -> None:
    ratio = f"{base / value:6.2f}x vs {base_name}" if base else ""
    print(f"  {name:<52s} {value:12.1f} {unit:<8s} {ratio}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer directions / rotations (smoke run)")
    args = ap.parse_args()
    n_dirs = 100_000 if args.quick else 1_000_000
    n_rot = 10_000 if args.quick else 100_000
    reps = 3 if args.quick else 5
    rng = np.random.default_rng(0)
    print(f"prtkit SH benchmarks  (numba threads: {os.environ.get('NUMBA_NUM_THREADS', 'all')}, "
          f"cores: {os.cpu_count()}, load average at start: {os.getloadavg()[0]:.1f})")

    print(f"\nBasis evaluation, {n_dirs:.0e} random directions, float64 (ns per direction; ratio > 1: prtkit faster)")
    d = rng.normal(size=(n_dirs, 3))
    for order in (6, 10):
        sc = sphericart.SphericalHarmonics(order - 1)
        t_sc = best(lambda: sc.compute(d), reps)
        t_new = best(lambda: eval_sh(d, order), reps)
        buf = np.empty((n_dirs, order * order))
        t_buf = best(lambda: eval_sh(d, order, out=buf), reps)
        print(f" order {order} ({order * order} coefficients)")
        row("sphericart.SphericalHarmonics.compute (new array)", t_sc / n_dirs * 1e9, "ns/dir")
        row("prtkit eval_sh (new array)", t_new / n_dirs * 1e9, "ns/dir", t_sc / n_dirs * 1e9, "sphericart")
        row("prtkit eval_sh (out= reused buffer)", t_buf / n_dirs * 1e9, "ns/dir", t_sc / n_dirs * 1e9,
            "sphericart")

    print(f"\nRotation (ns per rotated coefficient vector; batched: {n_rot:.0e} rotations, one vector each)")
    Rs = Rotation.random(n_rot, random_state=1).as_matrix()
    for order in (6, 10):
        n = order * order
        x = rng.normal(size=(n_rot, n))
        m_dense = min(n_rot, 20_000)
        t_build = best(lambda: sh_rotation_matrix(Rs[:m_dense], order), max(1, reps - 2)) / m_dense
        D = sh_rotation_matrix(Rs[:m_dense], order)
        t_apply = best(lambda: np.einsum("kij,kj->ki", D, x[:m_dense]), reps) / m_dense
        t_batch = best(lambda: rotate_sh_batch(x, Rs), reps) / n_rot
        f1, f3 = x[0], rng.normal(size=(n, 3))
        t_one = best(lambda: rotate_sh(f1, Rs[0]), 50)
        t_one3 = best(lambda: rotate_sh(f3, Rs[0]), 50)
        t_mat = best(lambda: sh_rotation_matrix(Rs[0], order), 50)
        base = (t_build + t_apply) * 1e9
        print(f" order {order}")
        row("IR dense matrices, built + einsum applied (baseline)", base, "ns/rot")
        row("  of which building the matrix (IR, numba)", t_build * 1e9, "ns/rot")
        row("  of which applying it (numpy einsum)", t_apply * 1e9, "ns/rot")
        row("prtkit rotate_sh_batch (ZYZ, all included)", t_batch * 1e9, "ns/rot", base, "IR dense")
        row("one rotation: rotate_sh, (n,) vector", t_one * 1e9, "ns/call")
        row("one rotation: rotate_sh, (n, 3) lighting", t_one3 * 1e9, "ns/call")
        row("one rotation: sh_rotation_matrix (dense n x n)", t_mat * 1e9, "ns/call")

    print("\nSH product, order 6 x order 6 -> order 6, RGB (microseconds per product)")
    order = 6
    f, g = rng.normal(size=(36, 3)), rng.normal(size=(36, 3))
    t_table = best(lambda: (gaunt_table.cache_clear(), gaunt_table(6, 6, 6)), 1)
    dq, wq = sphere_quadrature(3 * (order - 1))
    yq = eval_sh(dq, order)
    t_quad = best(lambda: yq.T @ (wq[:, None] * (yq @ f) * (yq @ g)), 200)
    t_prod = best(lambda: sh_product(f, g), 200)
    fs, gs = rng.normal(size=(1000, 36, 3)), rng.normal(size=(1000, 36, 3))
    t_many = best(lambda: [sh_product(a, b) for a, b in zip(fs, gs)], 3) / 1000
    row("quadrature of the pointwise product (baseline, exact)", t_quad * 1e6, "us")
    row("prtkit sh_product (sparse Gaunt table, numba)", t_prod * 1e6, "us", t_quad * 1e6, "quadrature")
    row("prtkit sh_product in a Python loop of 1000", t_many * 1e6, "us", t_quad * 1e6, "quadrature")
    row("Gaunt table build (order 6, once per order, cached)", t_table * 1e3, "ms")
    print(f"  Gaunt table: {gaunt_table(6, 6, 6).value.size} non-zeros of {36 ** 3}")
    print(f"\nload average at end: {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
