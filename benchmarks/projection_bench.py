"""Probe projection speed: a 2048 x 1024 equirect at order 10 (and other orders), with baselines in the same run.

    .venv/bin/python benchmarks/projection_bench.py [--width 2048] [--orders 3 10] [--repeat 3]

Compared, on the same image and order, best of `repeat` runs:
  prtkit        project_probe (equirect: separable row/column sums, O(pixels * order))
  per-pixel     prtkit's generic path: eval_sh (numba) at every pixel, then a matrix product (cube/angular use it)
  numpy         plain NumPy baseline: prtkit.sh.basis.eval_sh_numpy per pixel block, then a matrix product
  sphericart    sphericart's SH (l_max = order - 1, phase fixed to ours) per pixel block, then a matrix product
All four compute the same sum; the script checks that they agree before printing figures. Then the real cube map
rnl_cross.dds (../shared/data) through prtkit's per-pixel path against the NumPy baseline.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from prtkit.lighting import Probe, load_probe, project_probe
from prtkit.lighting.envmap import equirect_directions, equirect_row_solid_angles
from prtkit.lighting.probe import _project_pixels
from prtkit.sh.basis import eval_sh_numpy

CHUNK = 1 << 16


def per_block(img: np.ndarray, order: int, basis) -> np.ndarray:
    """sum_p L_p Y(d_p) dw_p with basis(d (n, 3)) -> (n, order**2), in row blocks."""
    h, w = img.shape[:2]
    dw_rows = equirect_row_solid_angles(w, h)
    acc = np.zeros((order * order, 3))
    step = max(1, CHUNK // w)
    for r0 in range(0, h, step):
        rows = slice(r0, min(h, r0 + step))
        d = equirect_directions(w, h, rows).reshape(-1, 3)
        vals = img[rows].reshape(-1, 3).astype(np.float64) * np.repeat(dw_rows[rows], w)[:, None]
        acc += basis(d).T @ vals
    return acc


def sphericart_basis(order: int):
    import sphericart

    calc = sphericart.SphericalHarmonics(order - 1)
    m = np.concatenate([np.arange(-l, l + 1) for l in range(order)])
    phase = np.where(m % 2 == 1, -1.0, 1.0)  # sphericart omits the Condon-Shortley phase: Y_ours = (-1)^m Y_sc

    def basis(d):
        return calc.compute(np.ascontiguousarray(d)) * phase

    return basis


def best_time(fn, repeat: int) -> tuple[float, np.ndarray]:
    best, out = np.inf, None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--width", type=int, default=2048)
    ap.add_argument("--orders", type=int, nargs="+", default=[3, 10])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    w, h = args.width, args.width // 2
    rng = np.random.default_rng(0)
    img = (rng.random((h, w, 3)) ** 8 * 100).astype(np.float32)  # HDR-like: mostly dark, a few bright pixels
    probe = Probe("equirect", img, "synthetic")
    mpx = w * h / 1e6
    project_probe(Probe("equirect", img[:8, :16]), 2)  # JIT warm-up outside the timings
    _project_pixels(Probe("equirect", img[:8, :16]), 2)
    print(f"equirect {w} x {h} ({mpx:.2f} Mpixel), best of {args.repeat}")
    print(f"{'order':>5} {'method':>11} {'seconds':>9} {'Mpixel/s':>9} {'vs numpy':>9} {'max |diff|':>11}")
    for order in args.orders:
        runs = {
            "prtkit": lambda: project_probe(probe, order),
            "per-pixel": lambda: _project_pixels(probe, order),
            "numpy": lambda: per_block(img, order, lambda d: eval_sh_numpy(d, order)),
        }
        try:
            runs["sphericart"] = (lambda b: (lambda: per_block(img, order, b)))(sphericart_basis(order))
        except ImportError:
            print("  (sphericart not installed: peer skipped)")
        results = {k: best_time(f, args.repeat) for k, f in runs.items()}
        ref = results["numpy"][1]
        scale = np.abs(ref).max()
        for k, (t, c) in results.items():
            diff = np.abs(c - ref).max() / scale
            assert diff < 1e-9, f"{k} disagrees with the NumPy baseline at order {order}: {diff:g}"
            print(f"{order:>5} {k:>11} {t:>9.3f} {mpx / t:>9.2f} {results['numpy'][0] / t:>8.1f}x {diff:>11.1e}")
    cube_file = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "probes" / "rnl_cross.dds"
    if cube_file.is_file():
        cube = load_probe(cube_file)
        cmpx = cube.n_pixels / 1e6
        print(f"cube map {cube_file.name} (6 x 256^2 = {cmpx:.2f} Mpixel), per-pixel path, best of {args.repeat}")
        for order in args.orders:
            t_ours, c = best_time(lambda: project_probe(cube, order), args.repeat)

            def numpy_cube():
                acc = np.zeros((order * order, 3))
                for d, dw, vals in cube.samples():
                    acc += eval_sh_numpy(d, order).T @ (vals.astype(np.float64) * dw[:, None])
                return acc

            t_np, ref = best_time(numpy_cube, args.repeat)
            assert np.abs(c - ref).max() < 1e-9 * np.abs(ref).max()
            print(f"{order:>5} {'prtkit':>11} {t_ours:>9.3f} {cmpx / t_ours:>9.2f} {t_np / t_ours:>8.1f}x")
            print(f"{order:>5} {'numpy':>11} {t_np:>9.3f} {cmpx / t_np:>9.2f} {1.0:>8.1f}x")


if __name__ == "__main__":
    main()
