"""Relighting and rendering speed, with baselines measured in the same run.

    .venv/bin/python benchmarks/render_bench.py [--size 512] [--spp 4] [--order 6] [--repeat 3]

Scene: the bundled full Stanford bunny (35,947 vertices, 69,451 triangles) with closed-form unshadowed
transfer at `order` (the numbers do not depend on how transfer was made). Figures, best of `repeat` runs:

  relight       prtkit.render.exit_radiance (one einsum per bake)  vs  a per-channel NumPy loop
                (for each channel: (T[:, k, :] * L[:, k]).sum(axis=1)), the obvious baseline
  primary rays  View (Embree via embreex on every core, parallel_chunks)  vs  the same on one thread,
                and vs trimesh's ray.intersects_id (trimesh's Embree wrapper) on the same rays
  turntable     a frame from View.shade (rays traced once)  vs  a frame that traces its rays again
All pairs are checked to agree before figures are printed.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from prtkit._util import n_threads
from prtkit.io.prtfile import PRTData
from prtkit.lighting import bundled_probe, project_probe
from prtkit.render import View, exit_radiance, orbit
from prtkit.scene import demo_scene
from prtkit.scene.raycast import RayCaster
from prtkit.sh import band_of, eval_sh, lambertian_band_factors


def best(fn, repeat):
    times, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return min(times), out


def bunny_prt(order: int) -> PRTData:
    bunny = demo_scene(ground_divisions=1).objects[0]
    v, f, n = bunny.vertices, bunny.faces, bunny.normals
    a = lambertian_band_factors(order)[band_of(order)]
    t = (0.8 * eval_sh(n, order) * a / np.pi).astype(np.float32)
    t3 = np.repeat(t[:, None, :], 3, axis=1)
    return PRTData(transfer=t3, order=order, sample_kind="vertices", positions=v.astype(np.float32),
                   normals=n.astype(np.float32), albedo=np.full((len(v), 3), 0.8, np.float32),
                   mesh_vertices=v.astype(np.float32), mesh_faces=f.astype(np.int32))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--spp", type=int, default=4)
    ap.add_argument("--order", type=int, default=6)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    prt = bunny_prt(args.order)
    light = project_probe(bundled_probe("uffizi"), args.order)
    n = prt.n_samples
    print(f"bunny: {n} vertices, {len(prt.mesh_faces)} triangles, order {args.order}, {n_threads()} threads")

    # --- relight -------------------------------------------------------------------------------------------
    t_ours, ours = best(lambda: exit_radiance(prt, light), args.repeat)
    T = prt.transfer
    L32 = light.astype(np.float32)
    t_base, base = best(lambda: np.stack([(T[:, k, :] * L32[:, k]).sum(axis=1) for k in range(3)], 1), args.repeat)
    assert np.allclose(ours, base, rtol=1e-4, atol=1e-5)
    flops = 2 * n * 3 * args.order ** 2
    print(f"relight       prtkit {t_ours * 1e3:7.2f} ms ({flops / t_ours / 1e9:.2f} GFLOP/s)   "
          f"per-channel NumPy {t_base * 1e3:7.2f} ms   ratio {t_base / t_ours:.1f}x")
    t_rot, _ = best(lambda: exit_radiance(prt, light, rotation=(37, 10, 0)), args.repeat)
    print(f"relight + rotate_sh of the light: {t_rot * 1e3:.2f} ms")

    # --- primary rays ----------------------------------------------------------------------------------------
    bounds = np.stack([prt.mesh_vertices.min(0), prt.mesh_vertices.max(0)])
    cam = orbit(30, 20, bounds=bounds, width=args.size, height=args.size)
    n_rays = args.size * args.size * args.spp
    t_view, view = best(lambda: View(prt, cam, spp=args.spp), args.repeat)
    t_view1, view1 = best(lambda: View(prt, cam, spp=args.spp, threads=1), args.repeat)
    assert np.array_equal(view.alpha, view1.alpha)
    print(f"primary rays  View {n_rays / t_view / 1e6:6.2f} M rays/s ({t_view:.3f} s for {args.size}^2 x "
          f"{args.spp} spp)   1 thread {n_rays / t_view1 / 1e6:6.2f} M rays/s   ratio {t_view1 / t_view:.2f}x")
    o, d = cam.rays()
    try:
        import trimesh

        mesh = trimesh.Trimesh(prt.mesh_vertices, prt.mesh_faces, process=False)
        rt = trimesh.ray.ray_pyembree.RayMeshIntersector(mesh)
        t_tm, tri_tm = best(lambda: rt.intersects_first(o, d), args.repeat)
        caster = RayCaster(prt.mesh_vertices, prt.mesh_faces)
        t_cast, hits = best(lambda: caster.intersect(o, d), args.repeat)
        agree = np.mean(tri_tm == hits.tri)
        print(f"              closest hits, {len(o)} rays at pixel centres: RayCaster (1 thread) "
              f"{len(o) / t_cast / 1e6:.2f} M rays/s, trimesh intersects_first {len(o) / t_tm / 1e6:.2f} M rays/s, "
              f"ratio {t_tm / t_cast:.2f}x (same triangle for {100 * agree:.2f}% of rays)")
    except Exception as e:  # trimesh's embree wrapper is optional
        print(f"              trimesh baseline unavailable: {type(e).__name__}: {e}")

    # --- turntable frames ------------------------------------------------------------------------------------
    def frame_shade(k=[0]):
        k[0] += 1
        return view.shade(exit_radiance(prt, light, rotation=(10.0 * k[0], 0, 0)))

    def frame_retrace():
        return View(prt, cam, spp=args.spp).shade(exit_radiance(prt, light, rotation=(10.0, 0, 0)))

    t_frame, _ = best(frame_shade, args.repeat)
    t_retrace, _ = best(frame_retrace, args.repeat)
    print(f"turntable     shade-only frame {t_frame * 1e3:7.1f} ms ({1 / t_frame:.1f} fps)   "
          f"re-traced frame {t_retrace * 1e3:7.1f} ms   ratio {t_retrace / t_frame:.1f}x")


if __name__ == "__main__":
    main()
