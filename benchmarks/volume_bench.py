"""Volume benchmarks (docs/volume.md, "Performance"). Prints figures and same-run ratios.

    .venv/bin/python benchmarks/volume_bench.py                       # rate, query, memory, quantisation, plot
    .venv/bin/python benchmarks/volume_bench.py --zdm2 --spacing 1.0  # bake time for godot_zdm2.glb (shared data)

Cases:
- rate:   probes per second on the two-rooms test scene (tests/volume/conftest.py), 1024 rays per probe, against
          Embree alone casting the same rays (closest hit, same chunks); ratio = volume samples / Embree alone.
- query:  interpolation cost per query (numba): trilinear, trilinear + Chebyshev visibility, + gradients, and the
          tetrahedral lookup (scipy), for 200,000 random points; per-query ns.
- memory: bytes per probe in the bake (transfer order 3 -> 3 RGB, depth moments, gradients).
- quantisation: irradiance error of L1 / L2 probes under each storage scheme (prtkit.volume.quantize).
- plot:   interpolated irradiance against samples at the query points, error against probe spacing (disk scene),
          written to docs/gallery/volume_error_vs_spacing.png.
- hermite (--hermite): the same error table for trilinear and the Hermite-like blend, with the central-difference
          step at spacing / 8 (the default), / 4 and / 2, plain and guarded (falling back towards trilinear where
          the gradients disagree; prtkit.volume.interpolate); every row from the same volumes in one run.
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


def rate():
    from volume.conftest import two_rooms_scene

    from prtkit.bake.exitance import exit_transfer
    from prtkit.volume import probe_grid, sphere_pattern, volume_samples
    from prtkit.scene.raycast import parallel_chunks

    ex = exit_transfer(two_rooms_scene(), mode="interreflected", bounces=1, order=3, rays=128, progress=False)
    pts = probe_grid(((-1.9, 0.1, -0.9), (1.9, 1.9, 0.9)), spacing=0.15).positions()
    R = 1024
    volume_samples(ex, pts[:64], 3, 3, R, progress=False)  # compile
    t = time.perf_counter()
    volume_samples(ex, pts, 3, 3, R, progress=False)
    t_vol = time.perf_counter() - t
    d = sphere_pattern(R).astype(np.float32)
    m = max(1, (1 << 17) // R)
    scene = ex.world.caster._scene

    def cast(a, b):
        o = np.repeat(pts[a:b, None, :], R, axis=1).astype(np.float32).transpose(1, 0, 2).reshape(-1, 3)
        dd = np.repeat(d[:, None, :], b - a, axis=1).reshape(-1, 3)
        scene.run(np.ascontiguousarray(o), np.ascontiguousarray(dd), output=1)

    t = time.perf_counter()
    parallel_chunks(cast, len(pts), m)
    t_ray = time.perf_counter() - t
    print(f"rate: {len(pts)} probes x {R} rays: {len(pts) / t_vol:,.0f} probes/s ({len(pts) * R / t_vol / 1e6:.2f} "
          f"M rays/s); Embree alone {t_ray:.2f} s; ratio {t_vol / t_ray:.2f}")
    return ex


def query(ex):
    from prtkit.volume import bake_volume

    b = ((-1.9, 0.1, -0.9), (1.9, 1.9, 0.9))
    vol = bake_volume(None, exitance=ex, bounds=b, spacing=0.5, rays=256, gradients=3, progress=False)
    ada = bake_volume(None, exitance=ex, bounds=b, spacing=0.5, rays=256, adaptive=True, progress=False)
    rng = np.random.default_rng(0)
    q = rng.uniform(b[0], b[1], (200_000, 3))
    for label, fn in (("trilinear", lambda: vol.transfer_at(q, visibility=False, gradients=False)),
                      ("trilinear+chebyshev", lambda: vol.transfer_at(q, visibility=True, gradients=False)),
                      ("trilinear+chebyshev+gradients", lambda: vol.transfer_at(q, visibility=True)),
                      ("tetrahedra (scipy find_simplex)", lambda: ada.transfer_at(q, visibility=False))):
        fn()
        t = time.perf_counter()
        fn()
        dt = time.perf_counter() - t
        print(f"query: {label:<32} {dt / len(q) * 1e9:8.0f} ns per query (full 3x9x9 transfer, {len(q):,} points)")
    return vol


def memory():
    from prtkit.volume import VolumeSettings, bytes_per_probe

    for g in (0, 1, 3):
        s = VolumeSettings(gradients=g)
        print(f"memory: order 3 -> 3 RGB transfer, {g} gradients: {bytes_per_probe(s)} B per probe in the bake")


def quantisation(vol):
    from prtkit.volume.quantize import SCHEMES, probe_bytes, quantize_probes
    from prtkit.volume.volume import irradiance_from_incident

    light = np.zeros((9, 3))
    light[0] = np.sqrt(4 * np.pi)
    light[1:4] = [[0.8, 0.7, 0.5], [1.5, 1.4, 1.2], [0.3, 0.2, 0.1]]  # a brighter sky overhead
    sh = vol.samples.radiance(light)
    sh = sh[np.abs(sh[:, 0, 0]) > 1e-3]  # probes that see light (the dark room's are 0 and stay 0)
    rng = np.random.default_rng(1)
    nrm = rng.normal(size=(len(sh), 3))
    print("quantisation: scheme, L1 bytes, L1 irradiance rel. RMS, L2 bytes, L2 irradiance rel. RMS")
    for scheme in SCHEMES:
        row = [scheme]
        for k in (4, 9):
            ref = irradiance_from_incident(sh[:, :k], nrm)
            got = irradiance_from_incident(quantize_probes(sh[:, :k], scheme), nrm)
            row += [probe_bytes(scheme, k), np.sqrt(np.mean((got - ref) ** 2) / np.mean(ref ** 2))]
        print(f"quantisation: {row[0]:<12} L1 {row[1]:3d} B {100 * row[2]:7.3f}%   L2 {row[3]:3d} B "
              f"{100 * row[4]:7.3f}%")


def plot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from volume.conftest import DISK_ALBEDO, DISK_RADIUS, sky_coeffs

    from prtkit.bake.exitance import exit_transfer
    from prtkit.scene import Scene, object_from_arrays
    from prtkit.scene.shapes import disk_mesh
    from prtkit.volume import bake_volume, volume_samples
    from prtkit.volume.volume import irradiance_from_incident

    v, f, _ = disk_mesh(DISK_RADIUS, 128, facing=1.0)
    ex = exit_transfer(Scene([object_from_arrays("disk", v, f, albedo=DISK_ALBEDO)]), mode="shadowed", order=3,
                       rays=256, progress=False)
    light = sky_coeffs(3)
    b = ((-0.8, 0.15, -0.8), (0.8, 1.35, 0.8))
    rng = np.random.default_rng(4)
    q = rng.uniform(b[0], b[1], (300, 3))
    nrm = rng.normal(size=(300, 3))
    R = 2048
    truth = irradiance_from_incident(volume_samples(ex, q, 3, 3, R, progress=False).radiance(light), nrm)
    hs = [0.8, 0.6, 0.4, 0.3, 0.2]
    rows = {"trilinear": [], "gradients (3), Hermite-like": [], "gradients (1, vertical)": []}
    for h in hs:
        v3 = bake_volume(None, exitance=ex, bounds=b, spacing=h, rays=R, gradients=3, progress=False)
        v1 = bake_volume(None, exitance=ex, bounds=b, spacing=h, rays=R, gradients=1, progress=False)
        for key, vol, kw in (("trilinear", v3, dict(gradients=False)), ("gradients (3), Hermite-like", v3, {}),
                             ("gradients (1, vertical)", v1, {})):
            e = vol.irradiance_at(q, nrm, light, visibility=False, **kw)
            rows[key].append(np.sqrt(np.mean((e - truth) ** 2) / np.mean(truth ** 2)))
        print(f"plot: spacing {h}: " + ", ".join(f"{k} {100 * r[-1]:.3f}%" for k, r in rows.items()))
    fig, ax = plt.subplots(figsize=(5.5, 3.8), dpi=110)
    for k, r in rows.items():
        ax.loglog(hs, np.array(r) * 100, "o-", label=k)
    ax.loglog(hs, 100 * rows["trilinear"][0] * (np.array(hs) / hs[0]) ** 2, "k:", lw=0.8, label="O(h^2)")
    ax.set_xlabel("probe spacing h (disk radius 1)")
    ax.set_ylabel("irradiance rel. RMS error (%)")
    ax.set_title("interpolated vs sampled at the point (red disk, order 3)", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    out = ROOT / "docs" / "gallery" / "volume_error_vs_spacing.png"
    fig.savefig(out)
    print(f"plot: wrote {out}")


def hermite_table():
    from volume.conftest import DISK_ALBEDO, DISK_RADIUS, sky_coeffs

    from prtkit.bake.exitance import exit_transfer
    from prtkit.scene import Scene, object_from_arrays
    from prtkit.scene.shapes import disk_mesh
    from prtkit.volume import bake_volume, volume_samples
    from prtkit.volume.volume import irradiance_from_incident

    v, f, _ = disk_mesh(DISK_RADIUS, 128, facing=1.0)
    ex = exit_transfer(Scene([object_from_arrays("disk", v, f, albedo=DISK_ALBEDO)]), mode="shadowed", order=3,
                       rays=256, progress=False)
    light = sky_coeffs(3)
    b = ((-0.8, 0.15, -0.8), (0.8, 1.35, 0.8))                 # the plot's set-up: same points, rays, spacings
    rng = np.random.default_rng(4)
    q = rng.uniform(b[0], b[1], (300, 3))
    nrm = rng.normal(size=(300, 3))
    R = 2048
    truth = irradiance_from_incident(volume_samples(ex, q, 3, 3, R, progress=False).radiance(light), nrm)

    def err(vol, inside=False, **kw):
        e = vol.irradiance_at(q, nrm, light, visibility=False, **kw)
        m = np.all((q >= vol.bounds[0]) & (q <= vol.bounds[1]), axis=1) if inside else np.ones(len(q), bool)
        return float(np.sqrt(np.mean((e[m] - truth[m]) ** 2) / np.mean(truth[m] ** 2)))

    hs = [0.8, 0.6, 0.4, 0.3, 0.2]
    steps = (8, 4, 2)
    cols = ["trilinear"] + [f"{kind} h/{k}" for k in steps for kind in ("Hermite", "guarded")]
    rows = []
    for h in hs:
        row = {}
        for k in steps:
            vol = bake_volume(None, exitance=ex, bounds=b, spacing=h, rays=R, gradients=3, gradient_step=h / k,
                              progress=False)
            row.setdefault("trilinear", err(vol, gradients=False))
            row[f"Hermite h/{k}"] = err(vol)
            row[f"guarded h/{k}"] = err(vol, guard=True)
            if k == 8:   # the points inside the probes' box only: the others are clamped onto it, not interpolated
                row["in box: trilinear"] = err(vol, True, gradients=False)
                row["in box: Hermite h/8"] = err(vol, True)
                row["in box: guarded h/8"] = err(vol, True, guard=True)
                row["in box"] = float(np.all((q >= vol.bounds[0]) & (q <= vol.bounds[1]), axis=1).mean())
        rows.append(row)
        print(f"hermite: spacing {h}: " + ", ".join(f"{c} {100 * row[c]:.3f}%" for c in cols), flush=True)
    print("\n| spacing | " + " | ".join(cols) + " |")
    print("|---|" + "---|" * len(cols))
    for h, row in zip(hs, rows):
        tri = row["trilinear"]
        print(f"| {h} | {100 * tri:.2f}% | " + " | ".join(
            f"{100 * row[c]:.2f}% ({tri / row[c]:.1f}x)" for c in cols[1:]) + " |")
    print("\nthe query points inside the probes' box (the rest are clamped onto it):\n")
    print("| spacing | points in the box | trilinear | Hermite h/8 | guarded h/8 |\n|---|---|---|---|---|")
    for h, row in zip(hs, rows):
        tri = row["in box: trilinear"]
        print(f"| {h} | {100 * row['in box']:.0f}% | {100 * tri:.2f}% | " + " | ".join(
            f"{100 * row[c]:.2f}% ({tri / row[c]:.1f}x)" for c in ("in box: Hermite h/8", "in box: guarded h/8")) + " |")


def zdm2(spacing: float, rays: int):
    from prtkit.scene import load_scene
    from prtkit.volume import bake_volume

    path = ROOT.parent / "shared" / "data" / "scenes" / "godot_zdm2.glb"
    if not path.exists():
        path = Path("/work/shared/data/scenes/godot_zdm2.glb")
    t = time.perf_counter()
    vol = bake_volume(load_scene(path), spacing=spacing, rays=rays, progress=True)
    dt = time.perf_counter() - t
    m = vol.metadata
    print(f"zdm2: spacing {spacing} m, {vol.samples.n:,} probes ({m['grid_shape']}), {rays} rays: {dt:.1f} s "
          f"in all (surfaces + probes), {m['invalid_probes']:,} inside geometry, transfer "
          f"{vol.samples.transfer.nbytes / 2**20:.1f} MiB")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--zdm2", action="store_true")
    ap.add_argument("--spacing", type=float, default=1.0)
    ap.add_argument("--rays", type=int, default=256)
    ap.add_argument("--skip-plot", action="store_true")
    ap.add_argument("--hermite", action="store_true", help="only the Hermite table (trilinear, steps, guarded)")
    a = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f}, {os.cpu_count()} cores")
    if a.hermite:
        hermite_table()
        return
    if a.zdm2:
        zdm2(a.spacing, a.rays)
        return
    ex = rate()
    vol = query(ex)
    memory()
    quantisation(vol)
    if not a.skip_plot:
        plot()


if __name__ == "__main__":
    main()
