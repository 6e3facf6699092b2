"""The sun split (docs/sky.md) against Mitsuba 3: the small bunny on a plane under the quarry probe's real sun.

The split (PRT of the sky minus the sun, the sun's bounces by PRT, its direct light ray-traced) must match the
path tracer within 3% over the bunny's vertices, and beat PRT of the whole probe at the same order by a wide
margin: that is what the split buys (benchmarks/sun_split_bench.py prints the table for orders 3 to 10).
"""

from __future__ import annotations

import numpy as np
import trimesh

from prtkit.bake import bake
from prtkit.lighting import load_probe, project_probe
from prtkit.lighting.sundisk import remove_sun
from prtkit.render.source import radiance_of
from prtkit.render.sunsplit import split_radiance
from prtkit.scene.objects import Scene
from prtkit.scene.scenefile import object_from_arrays
from prtkit.scene.shapes import plane_mesh


def test_sun_split_matches_mitsuba(mitsuba_ref, data_dir, tmp_path):
    m = trimesh.load(data_dir / "meshes" / "bunny.ply", process=False)
    v = np.asarray(m.vertices, np.float64)
    v = (v - v.min(axis=0)) / np.ptp(v[:, 1])                       # height 1, standing on y = 0
    bunny = object_from_arrays("bunny", v, np.asarray(m.faces), albedo=(0.8, 0.78, 0.74))
    pv, pf, puv = plane_mesh((4.0, 4.0), 24)
    pv = pv + (0.5 * v[:, 0].max(), 0.0, 0.5 * v[:, 2].max())
    ground = object_from_arrays("ground", pv, pf, uvs=puv, albedo=(0.62, 0.42, 0.3), orient="keep")
    order = 8
    prt = bake(Scene(objects=[bunny, ground], name="bunny on a plane"), order=order, rays=2048,
               mode="interreflected", bounces=1, progress=False)
    probe = load_probe(data_dir / "probes" / "quarry_01_1k.hdr")
    cut, sun = remove_sun(probe)
    used = np.zeros(prt.n_samples, bool)
    used[np.asarray(prt.mesh_faces).ravel()] = True
    on_bunny = np.flatnonzero(used & (prt.positions[:, 1] > 1e-3))
    samples = np.random.default_rng(3).choice(on_bunny, size=60, replace=False)
    ref = mitsuba_ref.sun_split_reference(prt, cut, sun, samples, n_side=64, max_depth=2, tmp_path=tmp_path)

    def rel_mae(x):
        return float(np.abs(x[samples] - ref).mean() / np.abs(ref).mean())

    split = rel_mae(split_radiance(prt, project_probe(cut, order), sun.direction, sun.irradiance))
    alone = rel_mae(radiance_of(prt, project_probe(probe, order)))
    print(f"order {order}: sun split {100 * split:.2f}%, PRT alone {100 * alone:.2f}% (rel. MAE vs Mitsuba)")
    assert split < 0.03
    assert alone > 2 * split
