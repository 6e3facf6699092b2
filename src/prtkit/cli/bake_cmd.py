"""`prtkit bake`: transfer vectors for a scene file, a mesh, or the built-in demo (docs/baking.md)."""

from __future__ import annotations

import re
from pathlib import Path

import click

from .._util import check_memory
from ..errors import PrtkitError
from .params import FiniteFloat, StoreOrFileOutput

__all__ = ["COMMANDS", "bake_command"]


#: Bytes per sample besides its transfer (positions, normals, albedo, frames, offsets, ids), and per texel of the
#: W x H layout while it is rasterised (distance, face and barycentrics: 20 B; nonzero indices of the covered).
_BYTES_PER_SAMPLE = 256
_BYTES_PER_LAYOUT_TEXEL = 40


def estimate_bake_bytes(scene, order: int, mode: str, bounces: int, tolerance, texels, bounce_order) -> int:
    """Upper estimate of a bake's peak memory, before it starts (texel bakes: every texel covered).

    Per sample p the baker keeps the direct part and each bounce part (c = 3 channels, order**2 float32 each)
    and their sum; per bounce-source vertex the direct and the previous bounce's transfer. The Embree hit store
    has its own budget (a quarter of the memory) and is not counted.

    Examples
    --------
    >>> from prtkit.scene import demo_scene
    >>> estimate_bake_bytes(demo_scene(), 6, "interreflected", 2, None, (8192, 8192), None) > 100 * 2 ** 30
    True
    """
    from ..bake.api import MAX_BOUNCES

    n2 = order * order
    nb2 = (bounce_order or order) ** 2
    n_bounces = 0 if mode != "interreflected" else (MAX_BOUNCES if tolerance is not None else bounces)
    sources = sum(o.n_vertices for o in scene.objects)
    if texels is not None:
        layout = texels[0] * texels[1]
        n = layout
    else:
        layout = 0
        n = sum(o.n_vertices for o in scene.receivers)
    per_sample = 3 * n2 * 4 * (n_bounces + 2) + n2 * 4 + _BYTES_PER_SAMPLE
    per_source = (n2 + 3 * 3 * nb2) * 4 + _BYTES_PER_SAMPLE if n_bounces else 0
    return n * per_sample + sources * per_source + layout * _BYTES_PER_LAYOUT_TEXEL


def _texels(value: str | None):
    if value is None:
        return None
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", value)
    if not m:
        raise click.BadParameter(f"expected WxH (e.g. 512x512), got {value!r}", param_hint="--texels")
    w, h = int(m.group(1)), int(m.group(2))
    if not (1 <= w <= 8192 and 1 <= h <= 8192):
        raise click.BadParameter(f"W and H must be in 1..8192, got {value!r}", param_hint="--texels")
    return w, h


@click.command("bake")
@click.argument("scene", metavar="SCENE")
@click.option("--output", "-o", type=StoreOrFileOutput(), required=True,
              help="The .prt file to write, or a .prt.zarr store (chunked, resumable; texel bakes).")
@click.option("--order", "-n", type=click.IntRange(1, 16), default=6, show_default=True, help="SH order (bands).")
@click.option("--rays", "-r", type=click.IntRange(1, 1 << 20), default=1024, show_default=True,
              help="Directions per sample.")
@click.option("--mode", type=click.Choice(("unshadowed", "shadowed", "interreflected")), default="interreflected",
              show_default=True, help="Transport to simulate.")
@click.option("--bounces", "-b", type=click.IntRange(0, 64), default=2, show_default=True,
              help="Interreflection bounces after the direct light.")
@click.option("--tolerance", type=FiniteFloat(0.0, 1.0, min_open=True, max_open=True), default=None,
              help="Bounce until a bounce adds less than this fraction of the direct light (overrides --bounces).")
@click.option("--texels", default=None, metavar="WxH", help="Bake the receivers' UV layout at WxH texels.")
@click.option("--texel-density", type=FiniteFloat(0.0, min_open=True), default=None, metavar="TEXELS_PER_UNIT",
              help="Texel bake of a light map at this many texels per unit (metre); receivers without TEXCOORD_1 "
                   "get light-map UVs from xatlas.")
@click.option("--atlas", type=click.Choice(("scene", "object")), default="scene", show_default=True,
              help="With --texel-density: one light-map atlas for the scene, or one per object.")
@click.option("--atlas-padding", type=click.IntRange(0, 64), default=2, show_default=True,
              help="With --texel-density: texels between light-map charts.")
@click.option("--stitch-seams", is_flag=True,
              help="Texel bakes: least-squares stitch so bilinear lookups agree across chart seams.")
@click.option("--seed", type=click.IntRange(0, 2 ** 32 - 1), default=0, show_default=True,
              help="Seed of the ray pattern.")
@click.option("--bounce-rays", type=click.IntRange(min=1), default=None, help="Rays per sample for the bounces [default: rays/4].")
@click.option("--bounce-order", type=click.IntRange(1, 16), default=None, help="SH order of the bounces [default: order].")
@click.option("--albedo-apart", is_flag=True, help="Keep the albedo out of the transfer (better for compression).")
@click.option("--direct", type=click.Choice(("shadowed", "unshadowed")), default="shadowed", show_default=True,
              help="Direct light that the bounces start from (interreflected mode).")
@click.option("--tmin", type=FiniteFloat(0.0), default=None, help="Ignore hits closer than this (world units).")
@click.option("--tmax", type=FiniteFloat(0.0, min_open=True), default=None, help="Ignore hits farther than this (nearby occluders only).")
@click.option("--subsurface", default=None, metavar="MATERIAL|file.toml",
              help="Make every receiver translucent: a measured material (marble, skin1, ...) or a TOML table.")
@click.option("--scale", type=float, default=1000.0, show_default=True, metavar="MM_PER_UNIT",
              help="Millimetres per scene unit, for the subsurface coefficients (per mm).")
@click.option("--single-scattering", is_flag=True,
              help="Add the subsurface single-scattering term (diffusely averaged; docs/subsurface.md).")
@click.option("--max-edge", type=FiniteFloat(0.0, min_open=True), default=None,
              help="Subdivide receivers until no edge is longer than this (world units), for vertex bakes.")
@click.option("--shading-normals", type=click.Choice(("smooth", "face")), default="smooth", show_default=True,
              help="Normal that shades bounce hits: interpolated vertex normals, or face normals.")
@click.option("--cache-spacing", type=FiniteFloat(0.0, min_open=True), default=None,
              help="Spacing of the surface cache that carries bounce light [default: scene diagonal / 32].")
@click.option("--chunk", type=click.IntRange(min=1), default=None,
              help="With a .prt.zarr output: samples per chunk (rounded up to whole ray batches).")
@click.option("--workers", type=click.IntRange(min=1), default=None,
              help="With a .prt.zarr output: bake on a local Dask cluster of this many worker processes.")
@click.option("--scheduler", default=None, metavar="tcp://HOST:8786",
              help="With a .prt.zarr output: bake on this Dask scheduler's workers.")
@click.option("--transfer", "transfer_kind", type=click.Choice(("vector", "matrix")), default="vector",
              show_default=True, help="Diffuse transfer vectors (.prt), or glossy transfer matrices per vertex "
              "(.prtm: light of order --order to incident radiance of order --order-out).")
@click.option("--order-out", type=click.IntRange(1, 16), default=None,
              help="Matrix bakes: SH order of the incident radiance [default: --order].")
@click.option("--stream", is_flag=True,
              help="Matrix bakes: keep the matrices on disk (next to the output) while baking, not in memory.")
@click.option("--quiet", "-q", is_flag=True, help="No progress bars, no summary.")
def bake_command(scene, output, order, rays, mode, bounces, tolerance, texels, texel_density, atlas, atlas_padding,
                 stitch_seams, seed, bounce_rays, bounce_order, albedo_apart, direct, tmin, tmax, subsurface, scale,
                 single_scattering, max_edge, shading_normals, cache_spacing, chunk, workers, scheduler,
                 transfer_kind, order_out, stream, quiet):
    """Bake diffuse PRT transfer for SCENE: a scene file (.toml/.json), a mesh (.obj .ply .stl .off .gltf
    .glb), or `demo` (the built-in bunny on a ground plane)."""
    from ..bake import BakeSettings, bake
    from ..bake.subsurface import SubsurfaceSettings, material_from_spec
    from ..io.prtfile import save_prt
    from ..scene import demo_scene, load_scene

    if transfer_kind == "matrix":
        return _bake_matrix(scene, output, order, order_out, rays, mode, bounces, tolerance, texels, seed,
                            bounce_rays, max_edge, shading_normals, cache_spacing, stream, quiet)
    if stream:
        raise PrtkitError("--stream: applies to matrix bakes only (--transfer matrix)")
    if order_out is not None:
        raise PrtkitError("--order-out: applies to matrix bakes only (--transfer matrix)")
    zarr_out = output.name.lower().endswith(".prt.zarr")
    if output.suffix.lower() != ".prt" and not zarr_out:
        raise PrtkitError(f"{output}: the output must end in .prt (one file) or .prt.zarr (a chunked store)")
    if not zarr_out and (chunk is not None or workers is not None or scheduler is not None):
        raise PrtkitError("--chunk, --workers and --scheduler need a chunked output (-o NAME.prt.zarr)")
    if workers is not None and scheduler is not None:
        raise PrtkitError("give --workers (a local cluster) or --scheduler (an existing one), not both")
    tex = _texels(texels)
    sss = SubsurfaceSettings(material_from_spec(subsurface, "--subsurface") if subsurface else None, scale,
                             single_scattering=single_scattering)
    settings = BakeSettings(order=order, rays=rays, mode=mode, bounces=bounces, tolerance=tolerance, texels=tex,
                            seed=seed, albedo_apart=albedo_apart, bounce_rays=bounce_rays, bounce_order=bounce_order,
                            tmin=tmin, tmax=tmax, direct=direct, max_edge=max_edge, shading_normals=shading_normals,
                            cache_spacing=cache_spacing, subsurface=sss, texel_density=texel_density, atlas=atlas,
                            atlas_padding=atlas_padding, stitch_seams=stitch_seams)
    sc = demo_scene() if scene == "demo" and not Path(scene).exists() else load_scene(scene)
    what = f"--texels {tex[0]}x{tex[1]}" if tex is not None else f"{scene}"
    check_memory(estimate_bake_bytes(sc, order, mode, bounces, tolerance, tex, bounce_order),
                 f"bake of {what} at order {order} with {bounces} bounce(s)")
    if not quiet:
        for obj in sc.objects:
            for note in obj.repairs:
                click.echo(f"{obj.name}: {note}", err=True)
    for w in _subsurface_warnings(sc, sss):
        click.echo(f"warning: {w}", err=True)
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
        if m.get("subsurface"):
            diff = m["subsurface"]["diffusion_s"]
            cast = max(m["time_s"] - diff, 1e-9)
            click.echo(f"subsurface diffusion {diff:.2f} s ({sum(m['subsurface']['irradiance_samples']):,} "
                       f"irradiance samples); without it {m['rays_cast'] / cast / 1e6:.2f} M rays/s")
        for note in m.get("notes", []):
            click.echo(f"note: {note}", err=True)
        click.echo(f"wrote {path} ({size / 1e6:.1f} MB)")


def _bake_matrix(scene, output, order, order_out, rays, mode, bounces, tolerance, texels, seed, bounce_rays,
                 max_edge, shading_normals, cache_spacing, stream, quiet):
    """`prtkit bake --transfer matrix`: transfer matrices per receiver vertex into a .prtm file."""
    from ..bake import BakeSettings
    from ..bake.matrix import bake_matrices, matrix_bake_bytes
    from ..io.matrixfile import save_prtm
    from ..scene import demo_scene, load_scene

    if output.suffix.lower() != ".prtm":
        raise PrtkitError(f"{output}: a matrix bake (--transfer matrix) writes a .prtm file")
    if texels is not None:
        raise PrtkitError("--texels: matrix bakes are per vertex only")
    settings = BakeSettings(order=order, order_out=order_out, rays=rays, mode=mode, bounces=bounces,
                            tolerance=tolerance, seed=seed, bounce_rays=bounce_rays, max_edge=max_edge,
                            shading_normals=shading_normals, cache_spacing=cache_spacing)
    sc = demo_scene() if scene == "demo" and not Path(scene).exists() else load_scene(scene)
    n = sum(o.n_vertices for o in sc.receivers)
    parts = 1 + (settings.max_bounces if mode == "interreflected" else 0)
    size = matrix_bake_bytes(n, order, order_out or order, 3, parts)
    if not stream:
        check_memory(size, f"matrix bake of {scene} ({n} vertices) at --order {order} --order-out "
                           f"{order_out or order} (--stream keeps them on disk)")

    def run(stream_dir):
        data = bake_matrices(sc, settings, progress=not quiet, stream_dir=stream_dir)
        path = save_prtm(output, data)
        m = data.metadata
        return path, (f"baked {data.n_samples} vertices, matrices {data.order_out ** 2}x{data.order ** 2}, "
                      f"{m['mode']}, {m['bounces']} bounce(s), {data.n_channels} channel(s)"
                      + (" (streamed through disk)" if stream_dir else ""),
                      f"rays {m['rays_cast']:,} in {m['gather_s']:.2f} s (gather), {m['time_s']:.2f} s in all")

    if stream:
        import shutil
        import tempfile

        free = shutil.disk_usage(output.parent).free
        if 2 * size > free:
            raise PrtkitError(f"{output}: a streamed matrix bake needs about {2 * size / 2 ** 30:.1f} GiB of disk "
                              f"(the matrices and the .prtm), {free / 2 ** 30:.1f} GiB are free")
        with tempfile.TemporaryDirectory(prefix=".prtm-stream-", dir=output.parent) as tmp:
            path, lines = run(tmp)
    else:
        path, lines = run(None)
    if not quiet:
        for line in lines:
            click.echo(line)
        click.echo(f"wrote {path} ({path.stat().st_size / 1e6:.1f} MB)")


def _subsurface_warnings(scene, sss) -> list[str]:
    from ..scene.repair import boundary_edge_fraction

    return [f"object {o.name!r} is an open mesh: subsurface light leaks out of its holes (baked anyway)"
            for o in scene.receivers if (o.subsurface or sss.material) and boundary_edge_fraction(o.faces) > 0]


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
