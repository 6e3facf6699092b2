"""Write tests/data/reference/box_room_mitsuba.npz: Mitsuba 3's exit radiance at the box room's test points.

The box room of test_mitsuba_rooms.py is lit through a 2 x 2 ceiling hole only, and a path tracer's estimate at
its points is noisy (3-6% per point at 1024 paths): too noisy to see a 1% bias in a test that may take 20 s.
This script computes the reference once, with many paths, and stores it with the scene it was made for; the
test (test_mitsuba_rooms.test_box_room_of_large_triangles) checks that the scene and the points still match.

Same estimator as conftest.exit_radiance (rho * mean L_in over n_side^2 stratified cosine rays per point from
x + 1e-4 * scale * n, a `path` integrator without Russian roulette), vectorised: it runs on Mitsuba's
`llvm_ad_rgb` variant, which needs libLLVM >= 17 (Debian 12: `apt-get install libllvm19` and
DRJIT_LIBLLVM_PATH=/usr/lib/x86_64-linux-gnu/libLLVM-19.so); `--variant scalar_rgb` works anywhere but takes
hours. Run from the repository root:

    DRJIT_LIBLLVM_PATH=... .venv/bin/python -m tests.reference.make_box_room_reference [--seeds 4 --n-side 128]

For each max_depth in (1, 2, 64) (direct; direct + one bounce; all bounces) it stores one (n, 3) estimate per
seed (independent samplers and stratification jitter), so the test can estimate the reference's own noise.
"""

from __future__ import annotations

import argparse
import tempfile
import types
from pathlib import Path

import numpy as np

OUT = Path(__file__).resolve().parents[1] / "data" / "reference" / "box_room_mitsuba.npz"
DEPTHS = (1, 2, 64)


def exit_radiance_batched(mi, scene, points, normals, albedo, n_side, seed, max_depth, eps=1e-4, chunk=100):
    """conftest.exit_radiance, with all rays of `chunk` points in one wavefront."""
    from .conftest import frame, stratified_cosine

    integrator = mi.load_dict({"type": "path", "max_depth": int(max_depth), "rr_depth": int(max_depth) + 1})
    rng = np.random.default_rng(seed)
    scale = float(np.abs(points).max())
    r = n_side * n_side
    out = np.zeros((len(points), 3))
    for a in range(0, len(points), chunk):
        p, n = points[a:a + chunk], normals[a:a + chunk]
        d = np.concatenate([stratified_cosine(n_side, rng) @ frame(x) for x in n]).astype(np.float32)
        o = np.repeat(p + eps * scale * n, r, axis=0).astype(np.float32)
        sampler = mi.load_dict({"type": "independent"})
        sampler.seed(seed * 7919 + a, len(d))
        ray = mi.Ray3f(mi.Point3f(*[mi.Float(o[:, i]) for i in range(3)]),
                       mi.Vector3f(*[mi.Float(d[:, i]) for i in range(3)]))
        L, _, _ = integrator.sample(scene, sampler, ray)
        rad = np.stack([np.asarray(L[i]) for i in range(3)], axis=1).reshape(len(p), r, 3)
        out[a:a + chunk] = albedo[a:a + chunk] * rad.mean(axis=1)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--variant", default="llvm_ad_rgb")
    ap.add_argument("--seeds", type=int, default=4)
    ap.add_argument("--n-side", type=int, default=128, help="n_side^2 rays per point per seed")
    ap.add_argument("-o", "--out", type=Path, default=OUT)
    args = ap.parse_args(argv)
    import mitsuba as mi

    mi.set_variant(args.variant)
    from prtkit.sh import project_function

    from .conftest import envmap_bitmap, positive_sky
    from .test_mitsuba_rooms import BOX_ROOM_POINTS, ORDER, box_room, box_room_points, mitsuba_scene

    objects = box_room()
    pts, nrm, alb = box_room_points(objects)
    light = project_function(positive_sky, ORDER)
    with tempfile.TemporaryDirectory() as tmp:
        scene = mitsuba_scene(types.SimpleNamespace(mi=mi, envmap_bitmap=envmap_bitmap), objects, light, Path(tmp))
        res = {}
        for depth in DEPTHS:
            res[f"depth{depth}"] = np.stack([
                exit_radiance_batched(mi, scene, pts, nrm, alb, args.n_side, 1000 * depth + s + 17, depth)
                for s in range(args.seeds)])
            print(f"max_depth {depth}: done", flush=True)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(args.out, points=pts, normals=nrm, albedo=alb, n_points=BOX_ROOM_POINTS,
                        room_vertices=np.concatenate([o.vertices for o in objects]), n_side=args.n_side,
                        variant=args.variant, mitsuba=mi.__version__, **res)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
