"""Write tests/data/lightmaps/tiny.prtl and tiny.prtlc: a 3-sample, 2-light light-map file and its CPCA form,
so that tests/io/test_container.py can check that files written by earlier prtkit still read.

The committed files were written by this script at commit 12ce99b (before .prtl and .prtlc moved onto
prtkit.io.container.SampleContainer). Re-running it overwrites them with the current code's output; do that
only on purpose (a change of the on-disk format needs a new format version instead).

    .venv/bin/python tests/io/make_lightmap_files.py
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from prtkit.compress.lightmaps import compress_light_maps, save_prtlc
from prtkit.io.lightmapfile import LightMapData, save_prtl

OUT = Path(__file__).resolve().parents[1] / "data" / "lightmaps"


def tiny_light_maps() -> LightMapData:
    """The data the committed files hold (deterministic: no random numbers)."""
    n = 3
    positions = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    normals = np.tile([0.0, 1.0, 0.0], (n, 1))
    albedo = np.array([[0.5, 0.5, 0.5], [0.8, 0.2, 0.1], [0.1, 0.6, 0.3]])
    direct = np.arange(n * 2 * 3, dtype=np.float32).reshape(n, 2, 3) / 8
    bounce = np.full((n, 2, 3), 0.125, np.float32)
    lights = [{"name": "lamp", "lights": [{"name": "lamp", "kind": "point"}]},
              {"name": "panel", "lights": [{"name": "panel", "kind": "quad"}]}]
    return LightMapData(order=1, sample_kind="vertices", positions=positions, normals=normals, albedo=albedo,
                        mesh_vertices=positions, mesh_faces=np.array([[0, 1, 2]]),
                        maps=direct + bounce, bounces=np.stack([direct, bounce]), lights=lights,
                        metadata={"made_by": "tests/io/make_lightmap_files.py"})


if __name__ == "__main__":
    OUT.mkdir(parents=True, exist_ok=True)
    data = tiny_light_maps()
    save_prtl(OUT / "tiny.prtl", data)
    c = compress_light_maps(data, clusters=1, vectors=6)
    c.metadata["compression"]["time_s"] = 0.0       # keep the committed bytes free of a timing
    save_prtlc(OUT / "tiny.prtlc", c)
    print("wrote", OUT / "tiny.prtl", OUT / "tiny.prtlc")
