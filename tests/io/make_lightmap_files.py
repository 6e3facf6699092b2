"""Write tests/data/lightmaps/tiny.prtl and tiny.prtlc: a 3-sample, 2-light light-map file and its CPCA form,
so that tests/io/test_container.py can check that files written by earlier prtkit still read.

The committed files were written by this script at commit 12ce99b (before .prtl and .prtlc moved onto
prtkit.io.container.SampleContainer). Re-running it overwrites them with the current code's output; do that
only on purpose (a change of the on-disk format needs a new format version instead). The data is
`tiny_light_maps()` of tests/io/test_container.py.

    .venv/bin/python tests/io/make_lightmap_files.py
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

from prtkit.compress.lightmaps import compress_light_maps, save_prtlc
from prtkit.io.lightmapfile import save_prtl

HERE = Path(__file__).resolve().parent
OUT = HERE.parent / "data" / "lightmaps"


def _tiny_light_maps():
    spec = importlib.util.spec_from_file_location("test_container", HERE / "test_container.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.tiny_light_maps()


if __name__ == "__main__":
    OUT.mkdir(parents=True, exist_ok=True)
    data = _tiny_light_maps()
    save_prtl(OUT / "tiny.prtl", data)
    c = compress_light_maps(data, clusters=1, vectors=6)
    c.metadata["compression"]["time_s"] = 0.0       # keep the committed bytes free of a timing
    save_prtlc(OUT / "tiny.prtlc", c)
    print("wrote", OUT / "tiny.prtl", OUT / "tiny.prtlc")
