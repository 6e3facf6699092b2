"""`prtkit demo`: the README's first command. Bake the bunny on a ground plane, light it with a real probe,
and write pictures, a lighting turntable, the .prt and a report to ./prtkit-demo/ (docs/rendering.md, "Demo").

Set PRTKIT_DEMO_FAST=1 for a reduced run (few rays, low order, small pictures) used by the test suite.
"""

from __future__ import annotations

import os
import platform
import time
from pathlib import Path

import click
import numpy as np

from .params import OUTPUT_DIR
from .window_option import window_option

__all__ = ["COMMANDS", "demo_cmd", "run_demo", "DemoSettings"]


class DemoSettings:
    """Sizes of the demo run: the full one (within 3 minutes on 2 cores) or the fast one for tests."""

    def __init__(self, fast: bool):
        self.fast = fast
        self.order = 3 if fast else 6
        self.rays = 64 if fast else 1024
        self.bounces = 2
        self.size = 96 if fast else 400
        self.spp = 1 if fast else 4
        self.frames = 4 if fast else 36
        self.frame_size = 64 if fast else 256
        self.ground_divisions = 16 if fast else 64


def _timed(times: dict, key: str):
    class _T:
        def __enter__(self):
            self.t = time.perf_counter()

        def __exit__(self, *exc):
            times[key] = time.perf_counter() - self.t

    return _T()


def run_demo(out_dir: Path, settings: DemoSettings, echo=print, window: str = "auto") -> dict:
    """Run the demo into `out_dir`; returns the report's numbers. Every file is written atomically."""
    from .._util import atomic_path, n_threads
    from ..bake import BakeSettings, bake
    from ..io.prtfile import save_prt
    from ..lighting import bundled_probe, load_probe
    from ..lighting.relighting import relighting_coeffs
    from ..render.background import probe_environment, rotated
    from ..render.camera import orbit
    from ..render.output import labelled_row, write_png
    from ..render.relight import exit_radiance, rotation_matrix
    from ..render.renderer import View
    from ..render.tonemap import auto_exposure, to_uint8, tonemap
    from ..render.turntable import save_animation, turntable_frames
    from ..render.window_transfer import window_transfer
    from ..scene import demo_scene

    s = settings
    times: dict = {}
    out_dir.mkdir(parents=True, exist_ok=True)
    t_start = time.perf_counter()

    with _timed(times, "scene"):
        scene = demo_scene(ground_divisions=s.ground_divisions)
        probe_path = bundled_probe("uffizi")
        probe = load_probe(probe_path)
    echo(f"scene: {', '.join(f'{o.name} ({o.n_vertices} vertices)' for o in scene.objects)}; "
         f"light: {Path(probe_path).name} at order {s.order}")

    settings = BakeSettings(order=s.order, rays=s.rays, mode="interreflected", bounces=s.bounces, seed=0)
    with _timed(times, "bake_unshadowed"):
        unshadowed = bake(scene, settings, mode="unshadowed")
    with _timed(times, "bake_interreflected"):
        prt = bake(scene, settings)
    prt_path = out_dir / "demo.prt"
    save_prt(prt_path, prt)

    # The probe turned so the bright Uffizi skylight falls from the upper left onto the bunny's front.
    R = rotation_matrix((-60.0, 0.0, 0.0))
    # 'auto' keeps what is shown non-negative: both bakes at every turntable frame (frame k turns the light by
    # yaw 360 k / frames after R, prtkit.render.turntable; frame 0 is the still pictures' R)
    turns = [rotation_matrix((360.0 * k / s.frames, 0.0, 0.0)) @ R for k in range(s.frames)]
    rows = np.concatenate([window_transfer(unshadowed), window_transfer(prt)])
    light = relighting_coeffs(probe, s.order, window, transfer=rows, rotations=turns)
    env = rotated(probe_environment(probe), R)
    bunny = scene.objects[0]
    lo, hi = bunny.vertices[bunny.active].min(axis=0), bunny.vertices[bunny.active].max(axis=0)
    pad = 0.25 * (hi - lo) * np.array([1.0, 0.0, 1.0])
    bounds = np.stack([lo - pad, hi + pad])
    with _timed(times, "render"):
        cam = orbit(25.0, 18.0, bounds=bounds, width=s.size, height=s.size)
        view = View(prt, cam, spp=s.spp, show_progress=True)
        rad = {"unshadowed": exit_radiance(unshadowed, light, rotation=R),
               "shadowed": exit_radiance(prt, light, rotation=R, bounce=0),
               "interreflected": exit_radiance(prt, light, rotation=R)}
        hdr = {k: view.shade(v, env) for k, v in rad.items()}
        stops = auto_exposure(hdr["interreflected"], view.alpha)
        ldr = {k: to_uint8(tonemap(v, stops, "filmic")) for k, v in hdr.items()}
        side = labelled_row([ldr["unshadowed"], ldr["shadowed"], ldr["interreflected"]],
                            ["unshadowed", "shadowed", f"interreflected ({s.bounces} bounces)"])
        write_png(out_dir / "side_by_side.png", side)
        for k in ("unshadowed", "shadowed", "interreflected"):
            write_png(out_dir / f"{k}.png", ldr[k])
        # Each bounce alone, against black so its own light is all there is; later bounces are much dimmer,
        # so each is brightened by the stops in its caption.
        bounce_imgs, captions = [], []
        for b in range(prt.bounces.shape[0]):
            img = view.shade(exit_radiance(prt, light, rotation=R, bounce=b))
            boost = max(0.0, auto_exposure(img, view.alpha) - stops) if b else 0.0
            im8 = to_uint8(tonemap(img, stops + boost, "filmic"))
            write_png(out_dir / f"bounce_{b}.png", im8)
            bounce_imgs.append(im8)
            captions.append(f"bounce {b}" + (" (direct)" if b == 0 else f" (+{boost:.1f} stops)"))
        write_png(out_dir / "bounces.png", labelled_row(bounce_imgs, captions))
    with _timed(times, "turntable"):
        tcam = orbit(25.0, 18.0, bounds=bounds, width=s.frame_size, height=s.frame_size)
        tview = View(prt, tcam, spp=s.spp)
        frames = turntable_frames(prt, tview, light, s.frames, environment=probe_environment(probe), rotation=R,
                                  exposure=stops, curve="filmic", show_progress=True)   # turns light and probe
        save_animation(out_dir / "turntable.gif", frames, fps=12)
    times["total"] = time.perf_counter() - t_start

    meta = prt.metadata
    n_rays = meta.get("rays_cast") or meta.get("n_rays")
    bake_s = times["bake_interreflected"]
    files = sorted(p for p in out_dir.iterdir() if p.is_file() and not p.name.startswith("."))
    report = {"times": times, "files": {p.name: p.stat().st_size for p in files}, "samples": prt.n_samples,
              "order": s.order, "rays": s.rays, "bounces": s.bounces, "exposure": stops, "threads": n_threads(),
              "rays_cast": n_rays}
    lines = [
        "# prtkit demo report", "",
        f"Scene: the Stanford bunny ({bunny.n_vertices} vertices) on a ground plane "
        f"({scene.objects[1].n_vertices} vertices); {prt.n_samples} vertex samples.",
        f"Light: {Path(probe_path).name} (Uffizi Gallery, bundled), projected to order {s.order} "
        f"({s.order ** 2} coefficients), turned by yaw -60 degrees.",
        f"Bake: order {s.order}, {s.rays} rays per sample, interreflected with {s.bounces} bounces; "
        f"{n_threads()} threads on {platform.machine()} ({os.cpu_count()} cores)."
        + (" FAST mode (PRTKIT_DEMO_FAST=1): reduced sizes." if s.fast else ""), "",
        "| step | seconds |", "|---|---:|",
    ]
    for k in ("scene", "bake_unshadowed", "bake_interreflected", "render", "turntable", "total"):
        lines.append(f"| {k.replace('_', ' ')} | {times[k]:.2f} |")
    lines.append("")
    if n_rays:
        lines.append(f"Rays cast by the interreflected bake: {n_rays:,} ({n_rays / bake_s / 1e6:.2f} M rays/s "
                     "including SH projection).")
    else:
        total_rays = prt.n_samples * s.rays * (1 + s.bounces)
        lines.append(f"Rays per second in the interreflected bake (n_samples x rays x (1 + bounces) / time, an "
                     f"upper bound on rays cast): {total_rays / bake_s / 1e6:.2f} M rays/s.")
    lines += [f"Exposure of the pictures: {stops:+.2f} stops, filmic (ACES fitted) tone curve.", "",
              "| file | bytes |", "|---|---:|"]
    lines += [f"| {name} | {size:,} |" for name, size in report["files"].items()]
    lines += ["| report.md | (this file) |", ""]
    with atomic_path(out_dir / "report.md") as tmp:
        tmp.write_text("\n".join(lines))
    return report


@click.command("demo")
@click.option("--output", "-o", "out_dir", default="prtkit-demo", show_default=True,
              type=OUTPUT_DIR, help="Folder to write into.")
@window_option
def demo_cmd(out_dir, window):
    """Bake the bunny on a ground plane, light it with the Uffizi probe, write pictures to ./prtkit-demo/."""
    fast = os.environ.get("PRTKIT_DEMO_FAST", "") not in ("", "0")
    report = run_demo(out_dir, DemoSettings(fast), echo=click.echo, window=window)
    t = report["times"]
    click.echo(f"wrote {out_dir}/ in {t['total']:.1f} s (bake {t['bake_interreflected']:.1f} s): "
               f"side_by_side.png, bounces.png, turntable.gif, demo.prt, report.md")


COMMANDS = [demo_cmd]
