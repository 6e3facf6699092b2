"""Chunked bakes: one process with 2 threads against a LocalCluster of 2 processes with 1 thread each, and the
Dask scheduling overhead per chunk (docs/distributed.md).

    .venv/bin/python benchmarks/distributed_bench.py [--scene tests/data/scenes/godot_living_room.glb]
                                                     [--density 6] [--rays 256] [--chunk 8192]

Prints wall times and their ratio (same run), the per-task round trip of empty Dask tasks, and the time to
scatter the bake plan (the scene, the samples and the bounce chain) to the workers.
"""

from __future__ import annotations

import argparse
import os
import pickle
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _noop(i):
    return i


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default=str(REPO / "tests" / "data" / "scenes" / "godot_living_room.glb"))
    ap.add_argument("--density", type=float, default=6.0)
    ap.add_argument("--rays", type=int, default=256)
    ap.add_argument("--chunk", type=int, default=8192)
    args = ap.parse_args(argv)
    os.environ.setdefault("PRTKIT_PROGRESS", "0")
    from distributed import Client, LocalCluster

    from prtkit.bake import BakeSettings
    from prtkit.bake.chunked import BakePlan
    from prtkit.bake.distributed import _bake_chunk

    s = BakeSettings(order=3, rays=args.rays, bounces=1, texel_density=args.density)
    print(f"{args.scene}: order 3, {args.rays} rays, 1 bounce, {args.density} texels/m; "
          f"load average {os.getloadavg()[0]:.2f}, {os.cpu_count()} cores")
    t = time.perf_counter()
    plan = BakePlan(args.scene, s, chunk=args.chunk)
    print(f"plan (world, samples, bounce chain): {time.perf_counter() - t:.1f} s, {plan.n} texels, "
          f"{plan.n_chunks} chunks of {plan.chunk}; pickled plan {len(pickle.dumps(plan)) / 1e6:.1f} MB")
    t = time.perf_counter()
    for k in range(plan.n_chunks):
        plan.bake_range(*plan.bounds(k), threads=2)
    one = time.perf_counter() - t
    print(f"1 process x 2 threads: {one:.1f} s")
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0",
                           silence_logs=40)
    client = Client(cluster)
    try:
        t = time.perf_counter()
        shipped = client.scatter(plan, broadcast=True, hash=False)
        client.submit(_bake_chunk, shipped, 0, 1, pure=False).result()  # unpickle + Embree build + 1 chunk
        warm = time.perf_counter() - t
        t = time.perf_counter()
        futs = [client.submit(_bake_chunk, shipped, k, 1, pure=False) for k in range(plan.n_chunks)]
        client.gather(futs)
        two = time.perf_counter() - t
        print(f"2 processes x 1 thread: {two:.1f} s (+ {warm:.1f} s to scatter the plan and bake a first "
              f"chunk); ratio 2x1 / 1x2 = {two / one:.2f}")
        n = 500
        t = time.perf_counter()
        client.gather([client.submit(_noop, i, pure=False) for i in range(n)])
        per = (time.perf_counter() - t) / n
        print(f"scheduling overhead: {1e3 * per:.2f} ms per task ({n} empty tasks, 2 workers); a chunk of "
              f"{plan.chunk} texels takes {1e3 * one / plan.n_chunks:.0f} ms here, so overhead is "
              f"{100 * per / (one / plan.n_chunks):.2f}% of a chunk")
    finally:
        client.close()
        cluster.close()
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
