"""Volume benchmarks (docs/volume.md, "Performance"). Prints figures and same-run ratios.

    .venv/bin/python benchmarks/volume_bench.py                       # rate, query, memory, quantisation, plot
    .venv/bin/python benchmarks/volume_bench.py --zdm2 --spacing 1.0  # bake time for godot_zdm2.glb (shared data)
    .venv/bin/python benchmarks/volume_bench.py --hermite | --gradient-noise | --plot    # one case only

Cases:
- rate:   probes per second on the two-rooms test scene (tests/volume/conftest.py), 1024 rays per probe, against
          Embree alone casting the same rays (closest hit, same chunks); ratio = volume samples / Embree alone.
- query:  interpolation cost per query (numba): trilinear, trilinear + Chebyshev visibility, + gradients, and the
          tetrahedral lookup (scipy), for 200,000 random points; per-query ns.
- memory: bytes per probe in the bake (transfer order 3 -> 3 RGB, depth moments, gradients).
- quantisation: irradiance error of L1 / L2 probes under each storage scheme (prtkit.volume.quantize).
- plot:   interpolated irradiance against the sample evaluated at the query points with many rays (disk scene),
          error against probe spacing, written to docs/gallery/volume_error_vs_spacing.png.
- hermite (--hermite): trilinear against the Hermite-like blend at the same probes, for 2048 and 8192 rays per
          probe: the default gradients (step spacing / 8, the probes' rays), guarded, 4x rays for the gradient
          stencil, and step spacing / 4; then the clamped region. Query points lie in the box every grid covers
          (none is clamped); the reference is the sample at the point with 32768 rays, two seeds other than the
          probes', whose own noise is printed, as is each probe ray count's noise (the sample at the point).
- gradient noise (--gradient-noise): the gradients' error against fourth-order differences of a 131072-ray
          reference (two seeds), for 2048 / 8192 / 32768 rays and steps 0.025 / 0.05 / 0.1, and with an
          independent ray pattern at x - h s instead of the shared one (what common random numbers buy).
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


#: The disk case of the plot and the Hermite table: the grids' bounds, the probes' rays (2048: the old figures;
#: 8192: probe noise well below the interpolation error at every spacing), the reference's rays (two seeds).
DISK_BOUNDS = ((-0.8, 0.15, -0.8), (0.8, 1.35, 0.8))
SPACINGS = [0.8, 0.6, 0.4, 0.3, 0.2]
PROBE_RAYS = (2048, 8192)
REFERENCE_RAYS = 32768


def _disk_case(n=300):
    """The red disk (tests/volume/conftest.py), its sky, the query points and the high-ray reference there.

    The grid is centred on DISK_BOUNDS and its box shrinks to whole cells, so at coarse spacing part of
    DISK_BOUNDS lies outside the probes (queries there are clamped onto the box, not interpolated). The query
    points are uniform in the box every grid covers (the intersection of the probe boxes over SPACINGS), so each
    spacing interpolates the same points. `outside` are uniform in DISK_BOUNDS, for the clamped region.

    The reference is the sample evaluated at the point with REFERENCE_RAYS rays, the mean of two seeds other than
    the probes' (so it does not share their ray pattern); `ref_noise` is its own relative RMS noise, from the two
    seeds' difference (/ 2: the noise of their mean).
    """
    from volume.conftest import DISK_ALBEDO, DISK_RADIUS, sky_coeffs

    from prtkit.bake.exitance import exit_transfer
    from prtkit.scene import Scene, object_from_arrays
    from prtkit.scene.shapes import disk_mesh
    from prtkit.volume import probe_grid, volume_samples
    from prtkit.volume.volume import irradiance_from_incident

    v, f, _ = disk_mesh(DISK_RADIUS, 128, facing=1.0)
    ex = exit_transfer(Scene([object_from_arrays("disk", v, f, albedo=DISK_ALBEDO)]), mode="shadowed", order=3,
                       rays=256, progress=False)
    light = sky_coeffs(3)
    boxes = np.stack([probe_grid(DISK_BOUNDS, spacing=h).bounds for h in SPACINGS])
    common = np.stack([boxes[:, 0].max(axis=0), boxes[:, 1].min(axis=0)])
    rng = np.random.default_rng(4)
    q = rng.uniform(common[0], common[1], (n, 3))
    nrm = rng.normal(size=(n, 3))
    outside = rng.uniform(DISK_BOUNDS[0], DISK_BOUNDS[1], (n, 3))
    nrm_out = rng.normal(size=(n, 3))

    def sample(pts, normals, rays, seed):
        return irradiance_from_incident(volume_samples(ex, pts, 3, 3, rays, seed=seed, progress=False)
                                        .radiance(light), normals)

    r1, r2 = sample(q, nrm, REFERENCE_RAYS, 11), sample(q, nrm, REFERENCE_RAYS, 12)
    ref = 0.5 * (r1 + r2)
    o1, o2 = sample(outside, nrm_out, REFERENCE_RAYS, 11), sample(outside, nrm_out, REFERENCE_RAYS, 12)
    return dict(ex=ex, light=light, q=q, nrm=nrm, ref=ref, ref_noise=0.5 * _rel(r1, r2), box=common,
                outside=outside, nrm_out=nrm_out, ref_out=0.5 * (o1 + o2),
                at_point={R: _rel(sample(q, nrm, R, 0), ref) for R in PROBE_RAYS})


def _rel(e, t):
    """Relative RMS error of e against t."""
    return float(np.sqrt(np.mean((e - t) ** 2) / np.mean(t ** 2)))


def plot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from prtkit.volume import bake_volume

    c = _disk_case()
    ex, light, q, nrm, ref = c["ex"], c["light"], c["q"], c["nrm"], c["ref"]
    R = PROBE_RAYS[-1]
    print(f"plot: reference {REFERENCE_RAYS} rays, two seeds, its noise {100 * c['ref_noise']:.4f}%; the sample at "
          f"the point with {R} rays (the probes' noise floor) {100 * c['at_point'][R]:.3f}%")
    rows = {"trilinear": [], "gradients (3), Hermite-like": [], "gradients (1, vertical)": []}
    for h in SPACINGS:
        v3 = bake_volume(None, exitance=ex, bounds=DISK_BOUNDS, spacing=h, rays=R, gradients=3, progress=False)
        v1 = bake_volume(None, exitance=ex, bounds=DISK_BOUNDS, spacing=h, rays=R, gradients=1, progress=False)
        for key, vol, kw in (("trilinear", v3, dict(gradients=False)), ("gradients (3), Hermite-like", v3, {}),
                             ("gradients (1, vertical)", v1, {})):
            rows[key].append(_rel(vol.irradiance_at(q, nrm, light, visibility=False, **kw), ref))
        print(f"plot: spacing {h}: " + ", ".join(f"{k} {100 * r[-1]:.3f}%" for k, r in rows.items())
              + f", ratio trilinear / Hermite {rows['trilinear'][-1] / rows['gradients (3), Hermite-like'][-1]:.1f}x",
              flush=True)
    fig, ax = plt.subplots(figsize=(5.5, 3.8), dpi=110)
    for k, r in rows.items():
        ax.loglog(SPACINGS, np.array(r) * 100, "o-", label=k)
    ax.loglog(SPACINGS, 100 * rows["trilinear"][0] * (np.array(SPACINGS) / SPACINGS[0]) ** 2, "k:", lw=0.8,
              label="O(h^2)")
    ax.axhline(100 * c["at_point"][R], color="gray", ls="--", lw=0.8, label=f"probe noise ({R} rays)")
    ax.set_xlabel("probe spacing h (disk radius 1)")
    ax.set_ylabel("irradiance rel. RMS error (%)")
    ax.set_title(f"interpolated vs sampled at the point ({REFERENCE_RAYS} rays; red disk, order 3)", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    out = ROOT / "docs" / "gallery" / "volume_error_vs_spacing.png"
    fig.savefig(out)
    print(f"plot: wrote {out}")


def hermite_table():
    from prtkit.volume import bake_volume

    c = _disk_case()
    ex, light, q, nrm, ref = c["ex"], c["light"], c["q"], c["nrm"], c["ref"]
    print(f"hermite: {len(q)} query points uniform in the box every grid covers, {np.round(c['box'], 3).tolist()}")
    print(f"hermite: reference {REFERENCE_RAYS} rays, mean of two seeds: its noise {100 * c['ref_noise']:.4f}%")
    for R in PROBE_RAYS:
        print(f"hermite: the sample at the point with {R} rays (seed 0, the probes' noise floor) "
              f"{100 * c['at_point'][R]:.3f}%")

    def err(vol, pts, normals, truth, **kw):
        return _rel(vol.irradiance_at(pts, normals, light, visibility=False, **kw), truth)

    cols = ["trilinear", "Hermite", "guarded", "Hermite, 4x gradient rays", "Hermite, step h/4"]
    table, clamped = {}, {}
    for R in PROBE_RAYS:
        for h in SPACINGS:
            row = {}
            for label, kw in (("", {}), ("Hermite, 4x gradient rays", dict(gradient_rays=4 * R)),
                              ("Hermite, step h/4", dict(gradient_step=h / 4))):
                vol = bake_volume(None, exitance=ex, bounds=DISK_BOUNDS, spacing=h, rays=R, gradients=3,
                                  progress=False, **kw)
                if label:
                    row[label] = err(vol, q, nrm, ref)
                    continue
                row["trilinear"] = err(vol, q, nrm, ref, gradients=False)
                row["Hermite"] = err(vol, q, nrm, ref)
                row["guarded"] = err(vol, q, nrm, ref, guard=True)
                if R == PROBE_RAYS[-1]:   # the points of DISK_BOUNDS outside this grid's box: clamped onto it
                    b = vol.bounds
                    out = ~np.all((c["outside"] >= b[0]) & (c["outside"] <= b[1]), axis=1)
                    if out.any():
                        o = (c["outside"][out], c["nrm_out"][out], c["ref_out"][out])
                        clamped[h] = (out.mean(), err(vol, *o, gradients=False), err(vol, *o))
            table[R, h] = row
            print(f"hermite: {R} rays, spacing {h}: " + ", ".join(f"{k} {100 * row[k]:.3f}%" for k in cols),
                  flush=True)
    for R in PROBE_RAYS:
        print(f"\n{R} rays per probe (gradients: default step h/8, same rays, unless named):\n")
        print("| spacing | " + " | ".join(cols) + " |\n|---|" + "---|" * len(cols))
        for h in SPACINGS:
            row = table[R, h]
            tri = row["trilinear"]
            print(f"| {h} | {100 * tri:.3f}% | " + " | ".join(
                f"{100 * row[k]:.3f}% ({tri / row[k]:.1f}x)" for k in cols[1:]) + " |")
    print(f"\nclamped region ({PROBE_RAYS[-1]} rays): points of the bounds outside the grid's box\n")
    print("| spacing | share of the bounds | trilinear | Hermite |\n|---|---|---|---|")
    for h, (share, tri, her) in clamped.items():
        print(f"| {h} | {100 * share:.0f}% | {100 * tri:.2f}% | {100 * her:.2f}% |")


def gradient_noise():
    """The gradients' error against central differences of a high-ray reference (the mean of two seeds, step
    0.08, fourth order), at 40 points in the query box of the Hermite table: shared ray pattern (common random numbers) at
    several steps and ray counts, against an independent pattern at x - h s."""
    from prtkit.volume import volume_samples
    from prtkit.volume.gradients import central_difference, central_difference_points, gradient_directions

    c = _disk_case(40)
    ex, light = c["ex"], c["light"]
    x = c["q"]
    dirs = gradient_directions(3)

    def grad(rays, step, seed=0, independent=False):
        pts = central_difference_points(x, dirs, step)
        t = volume_samples(ex, pts, 3, 3, rays, seed=seed, progress=False).transfer
        if independent:   # x - h s from another ray pattern: two independent estimates
            minus = np.concatenate([np.arange((2 * a + 1) * len(x), (2 * a + 2) * len(x)) for a in range(3)])
            t[minus] = volume_samples(ex, pts[minus], 3, 3, rays, seed=seed + 100, progress=False).transfer
        g = central_difference(t, len(x), 3, step)
        return np.einsum("nacoi,ic->naoc", g, light)     # the radiance SH's derivative under the sky

    # the reference: fourth-order differences (8 (f(h) - f(-h)) - (f(2h) - f(-2h))) / 12h, truncation O(h^4), so
    # its step can be long (its noise falls as 1 / step); two seeds of many rays
    R_ref, step_ref = 131072, 0.08

    def grad4(seed):
        return (8 * grad(R_ref, step_ref, seed) - 2 * grad(R_ref, 2 * step_ref, seed)) / 6

    g1, g2 = grad4(21), grad4(22)
    ref = 0.5 * (g1 + g2)
    print(f"gradient noise: reference {R_ref} rays, fourth-order differences of step {step_ref}, two seeds: one "
          f"seed's noise {100 * _rel(g1, g2) / np.sqrt(2):.2f}%, the mean's {100 * _rel(g1, g2) / 2:.2f}%")
    for R in (2048, 8192, 32768):
        row = [f"step {st}: {100 * _rel(grad(R, st), ref):.2f}%" for st in (0.025, 0.05, 0.1)]
        row.append(f"independent pattern at x - h s, step 0.05: {100 * _rel(grad(R, 0.05, independent=True), ref):.2f}%")
        print(f"gradient noise: {R} rays: " + ", ".join(row), flush=True)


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
    ap.add_argument("--gradient-noise", action="store_true", help="only the gradients' noise against a reference")
    ap.add_argument("--plot", action="store_true", help="only the error-against-spacing plot")
    a = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f}, {os.cpu_count()} cores")
    if a.hermite:
        hermite_table()
        return
    if a.gradient_noise:
        gradient_noise()
        return
    if a.plot:
        plot()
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
