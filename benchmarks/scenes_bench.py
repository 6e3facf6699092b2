"""Texel bakes of real scenes end to end: bake, compress, render, view (payload), export; time and peak memory.

Each stage runs in its own process (the `prtkit` CLI, or a small Python script for the bake), so its peak
resident memory is measured by the kernel (`os.wait4` ru_maxrss), not estimated. The scenes are the Godot
demo scenes of /work/shared/data/scenes (see scenes/SOURCES.md). Gallery pictures go to docs/gallery/ with
--gallery.

    .venv/bin/python benchmarks/scenes_bench.py [--scenes living_room,occlusion_room,zdm2,truck_town]
                                                 [--rays 128] [--order 3] [--bounces 1] [--bounce-rays N]
                                                 [--out DIR] [--gallery]

The machine is shared and noisy: read the times as orders of magnitude, and the load average printed with them.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SCENES_DIR = Path(os.environ.get("PRTKIT_SCENES", "/work/shared/data/scenes"))
PY = sys.executable
PRTKIT = str(Path(PY).with_name("prtkit"))

#: Per scene: file, texel density (texels per metre), objects baked as blockers only, gallery cameras.
SCENES = {
    "living_room": dict(file="godot_living_room.glb", density=8.0, blockers=[],
                        views={"inside": "--look-at 4,3,10,-2,1.5,0 --fov 70"}),
    "occlusion_room": dict(file="godot_occlusion_room.glb", density=6.0, blockers=[],
                           views={"inside": "--look-at 4.5,4.5,4.5,-2,0.5,-2 --fov 75"}),
    "zdm2": dict(file="godot_zdm2.glb", density=1.5, blockers=[], views={"above": "--camera 35,55"}),
    # The 2 km outer ground would take 99.5% of the texels at one density: it shadows and bounces, unbaked.
    "truck_town": dict(file="truck_town/town_model.gltf", density=1.0, blockers=["OuterGroundMesh"],
                       views={"above": "--look-at 90,70,90,0,0,0 --fov 60"}),
}

BAKE_SCRIPT = """
import sys, json
from prtkit.bake import bake, BakeSettings
from prtkit.io.prtfile import save_prt
from prtkit.scene import load_scene
scene = load_scene(sys.argv[1])
for o in scene.objects:
    if o.name in json.loads(sys.argv[3]):
        o.role = "blocker"
s = BakeSettings(order=int(sys.argv[4]), rays=int(sys.argv[5]), bounces=int(sys.argv[7]),
                  bounce_rays=json.loads(sys.argv[8]), texel_density=float(sys.argv[6]), stitch_seams=True)
prt = bake(scene, s, progress=False)
save_prt(sys.argv[2], prt)
m = prt.metadata
print(json.dumps({"texels": prt.n_samples, "resolution": list(prt.texel_resolution), "rays": m["rays_cast"],
                  "timings": m["timings_s"], "charts": m["lightmap"]["charts"],
                  "faces": sum(o["faces"] for o in m["scene"]["objects"])}))
"""


def _stage(cmd):
    """Run with os.wait4 so each stage's own peak RSS is read (RUSAGE_CHILDREN is a running maximum)."""
    t = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         env={**os.environ, "PRTKIT_PROGRESS": "0"})
    chunks = []
    while True:
        b = p.stdout.read(65536)
        if not b:
            break
        chunks.append(b)
    _, status, usage = os.wait4(p.pid, 0)
    out = b"".join(chunks).decode(errors="replace")
    if status != 0:
        raise SystemExit(f"failed ({status}): {' '.join(cmd)}\n{out[-3000:]}")
    return time.perf_counter() - t, usage.ru_maxrss / 1024.0, out


def bench(name: str, spec: dict, args, out: Path) -> dict:
    src = SCENES_DIR / spec["file"]
    prt, prtc = out / f"{name}.prt", out / f"{name}.prtc"
    row = {"scene": name}
    t, mem, txt = _stage([PY, "-c", BAKE_SCRIPT, str(src), str(prt), json.dumps(spec["blockers"]),
                          str(args.order), str(args.rays), str(spec["density"]), str(args.bounces),
                          json.dumps(args.bounce_rays)])
    info = json.loads(txt.strip().splitlines()[-1])
    row.update(bake_s=t, bake_mb=mem, **info)
    t, mem, _ = _stage([PRTKIT, "compress", str(prt), "-o", str(prtc), "--clusters", "64", "--vectors", "8"])
    row.update(compress_s=t, compress_mb=mem)
    renders = {}
    for view, cam in spec["views"].items():
        png = out / f"scene_{name}_{view}.png"
        t, mem, _ = _stage([PRTKIT, "render", str(prtc), "--light", "uffizi", *cam.split(), "--width", "640",
                            "--height", "400", "--spp", "4", "-o", str(png)])
        renders[view] = png
    row.update(render_s=t, render_mb=mem)
    t, mem, _ = _stage([PRTKIT, "export", str(prtc), "--web", str(out / f"{name}_web")])
    row.update(view_s=t, view_mb=mem)
    glb = out / f"{name}.glb"
    try:
        t, mem, _ = _stage([PRTKIT, "export", str(prtc), "--gltf", str(glb)])
        row.update(export_s=t, export_mb=mem)
    except SystemExit as e:
        row.update(export_s=None, export_mb=None, export_error=str(e).splitlines()[-1][:120])
    row["renders"] = {k: str(v) for k, v in renders.items()}
    return row


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", default=",".join(SCENES))
    ap.add_argument("--rays", type=int, default=128)
    ap.add_argument("--order", type=int, default=3)
    ap.add_argument("--bounces", type=int, default=1)
    ap.add_argument("--bounce-rays", type=int, default=None, help="rays per texel of the bounce passes (default rays / 4)")
    ap.add_argument("--out", type=Path, default=Path("/tmp/prtkit-scenes-bench"))
    ap.add_argument("--gallery", action="store_true", help="copy the renders into docs/gallery/")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    if not SCENES_DIR.is_dir():
        raise SystemExit(f"{SCENES_DIR}: the scenes folder is missing (set PRTKIT_SCENES)")
    print(f"order {args.order}, {args.rays} rays, {args.bounces} bounce(s) at {args.bounce_rays or args.rays // 4} rays, "
          f"seams stitched; load average {os.getloadavg()[0]:.2f}")
    print(f"{'scene':15s} {'faces':>7s} {'layout':>10s} {'texels':>8s} {'bake s':>7s} {'MB':>6s} {'compr s':>7s} "
          f"{'MB':>6s} {'render s':>8s} {'MB':>6s} {'view s':>6s} {'MB':>6s} {'export s':>8s} {'MB':>6s}")
    rows = []
    for name in args.scenes.split(","):
        r = bench(name, SCENES[name], args, args.out)
        rows.append(r)
        ex = "-" if r["export_s"] is None else f"{r['export_s']:8.1f} {r['export_mb']:6.0f}"
        print(f"{name:15s} {r['faces']:7d} {r['resolution'][0]:>4d}x{r['resolution'][1]:<5d} {r['texels']:8d} "
              f"{r['bake_s']:7.1f} {r['bake_mb']:6.0f} {r['compress_s']:7.1f} {r['compress_mb']:6.0f} "
              f"{r['render_s']:8.1f} {r['render_mb']:6.0f} {r['view_s']:6.1f} {r['view_mb']:6.0f} {ex}"
              + (f"  ({r['export_error']})" if r.get("export_error") else ""), flush=True)
        if args.gallery:
            from PIL import Image

            for view, png in r["renders"].items():
                Image.open(png).save(REPO / "docs" / "gallery" / Path(png).name, optimize=True)
    print(f"load average after: {os.getloadavg()[0]:.2f}")
    (args.out / "results.json").write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
