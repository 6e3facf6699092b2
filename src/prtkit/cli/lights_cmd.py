"""`prtkit lights`: light maps of a scene's local lights (bake, compress, info), and `prtkit render` of them
(docs/baking.md, "Local lights"; docs/rendering.md)."""

from __future__ import annotations

import time
from pathlib import Path

import click

from .params import OUTPUT_FILE

__all__ = ["COMMANDS", "lights_group", "render_light_maps", "describe_light_maps"]


@click.group("lights")
def lights_group() -> None:
    """Local lights (point, spot, quad, emissive surfaces): bake one light map per light, compress them jointly."""


@lights_group.command("bake")
@click.argument("scene", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--output", "-o", required=True, type=OUTPUT_FILE, help="The light maps (.prtl).")
@click.option("--light", "lights", multiple=True, help="Bake only this light or group (repeatable).")
@click.option("--area-samples", default=64, show_default=True, type=click.IntRange(1, 1 << 16),
              help="Stratified points per area light and sample (next-event estimation).")
@click.option("--rays", default=1024, show_default=True, type=click.IntRange(1, 1 << 20),
              help="Ray pattern size; the bounces use --bounce-rays of it.")
@click.option("--bounce-rays", default=None, type=click.IntRange(1, 1 << 20), help="Rays per sample and bounce "
              "(default rays / 4).")
@click.option("--bounces", default=4, show_default=True, type=click.IntRange(0, 64))
@click.option("--tolerance", default=None, type=float, help="Bounce until a bounce adds less than this share of "
              "the direct light (instead of --bounces).")
@click.option("--texels", default=None, metavar="WxH", help="Bake the receivers' UV layout instead of vertices.")
@click.option("--max-edge", default=None, type=float, help="Subdivide receivers to this edge length first.")
@click.option("--seed", default=0, show_default=True, type=click.IntRange(0, 2 ** 32 - 1))
@click.option("--quiet", "-q", is_flag=True, help="No progress bars.")
def bake_cmd(scene, output, lights, area_samples, rays, bounce_rays, bounces, tolerance, texels, max_edge, seed,
             quiet):
    """Bake the light maps of SCENE's local lights: direct light with shadows, and every bounce."""
    from ..bake.local_lights import bake_light_maps
    from ..io.lightmapfile import save_prtl

    kw = {}
    if texels is not None:
        try:
            w, h = (int(x) for x in texels.lower().split("x"))
        except ValueError:
            raise click.BadParameter(f"expected WxH, got {texels!r}", param_hint="--texels") from None
        kw["texels"] = (w, h)
    if bounce_rays is not None and bounce_rays > rays:
        raise click.BadParameter(f"at most --rays ({rays}), got {bounce_rays}", param_hint="--bounce-rays")
    t0 = time.perf_counter()
    lm = bake_light_maps(scene, area_samples=area_samples, rays=rays, bounce_rays=bounce_rays,
                         bounces=bounces if tolerance is None else 0, tolerance=tolerance,
                         mode="interreflected" if (bounces or tolerance) else "shadowed", seed=seed,
                         max_edge=max_edge, lights=tuple(lights) or None, progress=not quiet, **kw)
    for note in lm.metadata["notes"]:
        click.echo(f"warning: {note}" if "outside" in note else f"note: {note}", err=True)
    save_prtl(output, lm)
    click.echo(f"wrote {output}: {lm.n_lights} light map(s) ({', '.join(lm.names)}) of {lm.n_samples} "
               f"{lm.sample_kind}, {lm.metadata['bounces']} bounces, {time.perf_counter() - t0:.1f} s")


@lights_group.command("compress")
@click.argument("maps", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--output", "-o", required=True, type=OUTPUT_FILE, help="The compressed light maps (.prtlc).")
@click.option("--clusters", default=16, show_default=True, type=click.IntRange(1, 65535))
@click.option("--vectors", default=4, show_default=True, type=click.IntRange(0, 3 * 4096))
@click.option("--mode", default="static", show_default=True, type=click.Choice(["static", "iterative"]))
@click.option("--seed", default=0, show_default=True, type=click.IntRange(0, 2 ** 32 - 1))
def compress_cmd(maps, output, clusters, vectors, mode, seed):
    """Compress the N light maps of a .prtl jointly with CPCA (one 3N signal per sample)."""
    from ..compress.lightmaps import compress_light_maps, save_prtlc
    from ..io.lightmapfile import load_prtl

    lm = load_prtl(maps)
    c = compress_light_maps(lm, clusters=clusters, vectors=vectors, mode=mode, seed=seed)
    save_prtlc(output, c)
    m = c.metadata["compression"]
    click.echo(f"wrote {output}: {c.n_lights} maps, {clusters} clusters x {vectors} vectors, relative RMS "
               f"{m['rel_rms']:.4g}, {m['payload_bytes']:,} bytes against {m['separate_bytes']:,} for "
               f"{c.n_lights} separate maps ({m['ratio']:.1f}:1)")


def describe_light_maps(path: Path, data) -> list[str]:
    """`prtkit lights info` text."""
    packed = hasattr(data, "cluster_ids")
    out = [f"file          {path} ({path.stat().st_size / 2 ** 20:.2f} MiB)",
           "format        " + (".prtlc (CPCA-compressed light maps)" if packed else ".prtl (light maps)"),
           f"samples       {data.n_samples} {data.sample_kind}",
           f"maps          {data.n_lights}"]
    for entry in data.lights:
        kinds = ", ".join(f"{x['name']} ({x['kind']}, power {x['power']:.4g})" for x in entry.get("lights", []))
        out.append(f"  {entry['name']:<11} {kinds}")
    if packed:
        m = data.metadata.get("compression", {})
        out.append(f"clusters      {data.means.shape[0]}, {data.basis.shape[1]} vectors; payload "
                   f"{data.payload_bytes():,} bytes, relative RMS {m.get('rel_rms', float('nan')):.4g}")
    else:
        out.append(f"bounces       {data.metadata.get('bounces')}")
    for note in data.metadata.get("notes", []):
        out.append(f"note          {note}")
    return out


@lights_group.command("info")
@click.argument("maps", type=click.Path(dir_okay=False, path_type=Path))
def info_cmd(maps):
    """Describe a .prtl or .prtlc file: the lights, samples, bounces or compression."""
    from ..render.local_lights import load_light_maps

    click.echo("\n".join(describe_light_maps(maps, load_light_maps(maps))))


def render_light_maps(data, intensities, cam, spp, exposure, curve, output):
    """`prtkit render MAPS.prtl --light-intensities ...`: one image of the light maps under the given scales."""
    import numpy as np

    from ..errors import PrtkitError
    from ..render.local_lights import light_maps_radiance, parse_light_intensities
    from ..render.output import IMAGE_SUFFIXES, save_render
    from ..render.renderer import View
    from ..render.tonemap import auto_exposure

    if output.suffix.lower() not in IMAGE_SUFFIXES:
        raise click.BadParameter("light maps render to .png or .exr", param_hint="--output")
    t0 = time.perf_counter()
    scales = parse_light_intensities(intensities, data.names)
    rad = light_maps_radiance(data, scales)
    view = View(data, cam, spp=spp, show_progress=True)
    img = view.shade(rad, None)
    if not np.all(np.isfinite(img)):
        raise PrtkitError("--light-intensities: the image overflows float32; the lights are too bright")
    stops = exposure if exposure is not None else (auto_exposure(img, view.alpha) if view.alpha.any()
                                                   else auto_exposure(img))
    save_render(output, img, exposure=stops, curve=curve)
    click.echo(f"wrote {output} ({cam.width}x{cam.height}, {data.n_lights} light maps, exposure {stops:+.2f} "
               f"stops, {time.perf_counter() - t0:.1f} s)")


COMMANDS = [lights_group]
