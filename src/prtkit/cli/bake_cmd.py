"""`prtkit bake`: transfer vectors for a scene file, a mesh, or the built-in demo (docs/baking.md)."""

from __future__ import annotations

import re
from pathlib import Path

import click

from ..errors import PrtkitError

__all__ = ["COMMANDS", "bake_command"]


def _texels(value: str | None):
    if value is None:
        return None
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", value)
    if not m:
        raise click.BadParameter(f"expected WxH (e.g. 512x512), got {value!r}", param_hint="--texels")
    return int(m.group(1)), int(m.group(2))


@click.command("bake")
@click.argument("scene", metavar="SCENE")
@click.option("--output", "-o", type=click.Path(dir_okay=True, path_type=Path), required=True,
              help="The .prt file to write, or a .prt.zarr store (chunked, resumable; texel bakes).")
@click.option("--order", "-n", type=int, default=6, show_default=True, help="SH order (bands), 1..16.")
@click.option("--rays", "-r", type=int, default=1024, show_default=True, help="Directions per sample.")
@click.option("--mode", type=click.Choice(("unshadowed", "shadowed", "interreflected")), default="interreflected",
              show_default=True, help="Transport to simulate.")
@click.option("--bounces", "-b", type=int, default=2, show_default=True,
              help="Interreflection bounces after the direct light.")
@click.option("--tolerance", type=float, default=None,
              help="Bounce until a bounce adds less than this fraction of the direct light (overrides --bounces).")
@click.option("--texels", default=None, metavar="WxH", help="Bake the receivers' UV layout at WxH texels.")
@click.option("--texel-density", type=float, default=None, metavar="TEXELS_PER_UNIT",
              help="Texel bake of a light map at this many texels per unit (metre); receivers without TEXCOORD_1 "
                   "get light-map UVs from xatlas.")
@click.option("--atlas", type=click.Choice(("scene", "object")), default="scene", show_default=True,
              help="With --texel-density: one light-map atlas for the scene, or one per object.")
@click.option("--atlas-padding", type=int, default=2, show_default=True,
              help="With --texel-density: texels between light-map charts.")
@click.option("--stitch-seams", is_flag=True,
              help="Texel bakes: least-squares stitch so bilinear lookups agree across chart seams.")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of the ray pattern.")
@click.option("--bounce-rays", type=int, default=None, help="Rays per sample for the bounces [default: rays/4].")
@click.option("--bounce-order", type=int, default=None, help="SH order of the bounces [default: order].")
@click.option("--albedo-apart", is_flag=True, help="Keep the albedo out of the transfer (better for compression).")
@click.option("--direct", type=click.Choice(("shadowed", "unshadowed")), default="shadowed", show_default=True,
              help="Direct light that the bounces start from (interreflected mode).")
@click.option("--tmin", type=float, default=None, help="Ignore hits closer than this (world units).")
@click.option("--tmax", type=float, default=None, help="Ignore hits farther than this (nearby occluders only).")
@click.option("--chunk", type=int, default=None,
              help="With a .prt.zarr output: samples per chunk (rounded up to whole ray batches).")
@click.option("--workers", type=int, default=None,
              help="With a .prt.zarr output: bake on a local Dask cluster of this many worker processes.")
@click.option("--scheduler", default=None, metavar="tcp://HOST:8786",
              help="With a .prt.zarr output: bake on this Dask scheduler's workers.")
@click.option("--quiet", "-q", is_flag=True, help="No progress bars, no summary.")
def bake_command(scene, output, order, rays, mode, bounces, tolerance, texels, texel_density, atlas, atlas_padding,
                 stitch_seams, seed, bounce_rays, bounce_order, albedo_apart, direct, tmin, tmax, chunk, workers, scheduler, quiet):
    """Bake diffuse PRT transfer for SCENE: a scene file (.toml/.json), a mesh (.obj .ply .stl .off .gltf
    .glb), or `demo` (the built-in bunny on a ground plane)."""
    from ..bake import BakeSettings, bake
    from ..io.prtfile import save_prt
    from ..scene import demo_scene, load_scene

    zarr_out = output.name.lower().endswith(".prt.zarr")
    if output.suffix.lower() != ".prt" and not zarr_out:
        raise PrtkitError(f"{output}: the output must end in .prt (one file) or .prt.zarr (a chunked store)")
    if not zarr_out and (chunk is not None or workers is not None or scheduler is not None):
        raise PrtkitError("--chunk, --workers and --scheduler need a chunked output (-o NAME.prt.zarr)")
    if workers is not None and scheduler is not None:
        raise PrtkitError("give --workers (a local cluster) or --scheduler (an existing one), not both")
    settings = BakeSettings(order=order, rays=rays, mode=mode, bounces=bounces, tolerance=tolerance,
                            texels=_texels(texels), seed=seed, albedo_apart=albedo_apart, bounce_rays=bounce_rays,
                            bounce_order=bounce_order, tmin=tmin, tmax=tmax, direct=direct,
                            texel_density=texel_density, atlas=atlas, atlas_padding=atlas_padding,
                            stitch_seams=stitch_seams)
    sc = demo_scene() if scene == "demo" and not Path(scene).exists() else load_scene(scene)
    if not quiet:
        for obj in sc.objects:
            for note in obj.repairs:
                click.echo(f"{obj.name}: {note}", err=True)
    if zarr_out:
        _bake_store(sc, output, settings, chunk, workers, scheduler, quiet)
        return
    data = bake(sc, settings, progress=not quiet)
    path = save_prt(output, data)
    if not quiet:
        m = data.metadata
        size = path.stat().st_size
        rate = m["rays_per_s"] or 0.0
        extra = ""
        if data.sample_kind == "texels":
            w, h = data.texel_resolution
            extra = f" of {w}x{h} ({m['n_inner_texels']} inner + {m['n_gutter_texels']} gutter texels)"
            seams = m.get("seams") or {}
            if "discontinuity" in seams:
                after = seams.get("discontinuity_after")
                extra += f"; seam discontinuity {seams['discontinuity']:.3f}" + \
                    (f" -> {after:.4f} stitched" if after is not None else "")
        click.echo(f"baked {data.n_samples} {data.sample_kind}{extra}, order {data.order}, {m['mode']}, "
                   f"{m['bounces']} bounce(s), {data.n_channels} channel(s)")
        click.echo(f"rays {m['rays_cast']:,} in {m['time_s']:.2f} s ({rate / 1e6:.2f} M rays/s, "
                   f"{data.n_samples / max(m['time_s'], 1e-9):,.0f} samples/s)")
        click.echo(f"wrote {path} ({size / 1e6:.1f} MB)")


def _bake_store(scene, output, settings, chunk, workers, scheduler, quiet):
    from ..bake.chunked import bake_to_store

    runner = None
    if workers is not None or scheduler is not None:
        from ..bake.distributed import dask_runner

        runner = dask_runner(workers=workers, scheduler=scheduler, echo=None if quiet else
                             (lambda msg: click.echo(msg, err=True)))
    r = bake_to_store(scene, output, settings, chunk=chunk, progress=not quiet, runner=runner)
    if not quiet:
        again = f", {r['resumed']} found done (resumed)" if r["resumed"] else ""
        click.echo(f"baked {r['n']} texels in {r['chunks']} chunk(s): {r['baked']} computed now{again}; "
                   f"{r['time_s']:.1f} s")
        click.echo(f"wrote {output}")


COMMANDS = [bake_command]
