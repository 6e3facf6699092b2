"""`prtkit volume bake | query | export`: volume samples of a scene, queried and exported (docs/volume.md)."""

from __future__ import annotations

from pathlib import Path

import click
import numpy as np

from ..errors import PrtkitError
from .params import FINITE, OUTPUT_FILE, FiniteFloat

__all__ = ["COMMANDS", "volume_group", "describe_volume"]


def _numbers(text, count, option):
    try:
        vals = [float(x) for x in str(text).replace(";", ",").split(",")]
    except ValueError:
        vals = []
    if len(vals) != count or not all(np.isfinite(vals)):
        raise click.BadParameter(f"expected {count} comma-separated numbers, all finite, got {text!r}",
                                 param_hint=option)
    return vals


@click.group("volume")
def volume_group():
    """Light in space: volume samples (probes) of a scene, for dynamic objects."""


@volume_group.command("bake")
@click.argument("scene", metavar="SCENE")
@click.option("--output", "-o", type=OUTPUT_FILE, required=True, help="The .vol file to write.")
@click.option("--spacing", type=float, default=None, help="Probe spacing (world units) [default: diagonal / 16].")
@click.option("--probes", type=click.IntRange(min=1), default=None, help="Probe budget instead of a spacing.")
@click.option("--bounds", default=None, metavar="X0,Y0,Z0,X1,Y1,Z1",
              help="The volume's box [default: the scene's bounding box].")
@click.option("--adaptive", is_flag=True, help="Refine near surfaces and where light varies (tetrahedra).")
@click.option("--order-in", type=int, default=3, show_default=True, help="SH order of the distant light.")
@click.option("--order-out", type=int, default=3, show_default=True, help="SH order of the incident radiance.")
@click.option("--rays", type=int, default=1024, show_default=True, help="Rays per probe over the sphere.")
@click.option("--gradients", type=click.IntRange(0, 3), default=0, show_default=True,
              help="SH gradient directions per probe (1: vertical, 2: horizontal, 3: all).")
@click.option("--gradient-rays", type=int, default=None,
              help="Rays per point of the gradients' central differences [default: --rays].")
@click.option("--relocate", is_flag=True, help="Move probes inside geometry out through their nearest back face.")
@click.option("--surface-mode", type=click.Choice(("unshadowed", "shadowed", "interreflected")),
              default="interreflected", show_default=True, help="How the scene's surfaces are baked.")
@click.option("--bounces", type=int, default=1, show_default=True, help="Surface bounces (interreflected).")
@click.option("--surface-rays", type=int, default=256, show_default=True, help="Rays per surface sample.")
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--quiet", "-q", is_flag=True, help="No progress bars, no summary.")
def bake_cmd(scene, output, spacing, probes, bounds, adaptive, order_in, order_out, rays, gradients, gradient_rays,
             relocate, surface_mode, bounces, surface_rays, seed, quiet):
    """Bake volume samples (transfer matrices from the distant light to the incident radiance) for SCENE."""
    import time

    from ..bake.settings import BakeSettings
    from ..scene import load_scene
    from ..volume import VolumeSettings, bake_volume
    from ..volume.store import save_volume

    if output.suffix.lower() != ".vol":
        raise PrtkitError(f"{output}: the output file must end in .vol")
    b = None if bounds is None else tuple(map(tuple, (lambda v: (v[:3], v[3:]))(_numbers(bounds, 6, "--bounds"))))
    surface = BakeSettings(order=order_in, rays=surface_rays, mode=surface_mode, bounces=bounces, seed=seed)
    s = VolumeSettings(order_in=order_in, order_out=order_out, rays=rays, spacing=spacing, probes=probes, bounds=b,
                       adaptive=adaptive, gradients=gradients, gradient_rays=gradient_rays, relocate=relocate,
                       surface=surface, seed=seed)
    t0 = time.perf_counter()
    vol = bake_volume(load_scene(scene), s, progress=not quiet)
    dt = time.perf_counter() - t0
    path = save_volume(output, vol)
    if not quiet:
        m = vol.metadata
        click.echo(f"baked {vol.samples.n:,} probes ({m['layout']}, grid {m['grid_shape']}), order {order_in} -> "
                   f"{order_out}, {vol.samples.channels} channel(s), {m['invalid_probes']} inside geometry"
                   + (f" after relocating {m['relocated_probes']}" if relocate else ""))
        click.echo(f"{dt:.2f} s ({vol.samples.n / dt:,.0f} probes/s)")
        click.echo(f"wrote {path} ({path.stat().st_size / 1e6:.1f} MB)")


def describe_volume(path: Path) -> list[str]:
    """Lines of `prtkit info` for a .vol file."""
    from ..volume.store import load_volume

    vol = load_volume(path)
    s = vol.samples
    m = vol.metadata
    lay = vol.layout
    out = [f"file          {path} ({path.stat().st_size / 2 ** 20:.2f} MiB)",
           "format        .vol (volume samples: transfer matrices at points)",
           f"orders        light {s.order_in} -> incident radiance {s.order_out}",
           f"probes        {s.n:,}, {int((~s.valid).sum())} inside geometry (dilated)",
           f"channels      {s.channels} ({'RGB' if s.channels == 3 else 'mono'})"]
    if hasattr(lay, "shape"):
        out.append(f"layout        grid {lay.shape[0]} x {lay.shape[1]} x {lay.shape[2]}, spacing "
                   f"{', '.join(f'{x:g}' for x in lay.spacing)}")
    else:
        out.append(f"layout        tetrahedra ({len(lay.tets):,}) over {s.n:,} probes")
    b = vol.bounds
    out.append(f"bounds        {np.round(b[0], 4).tolist()} .. {np.round(b[1], 4).tolist()} (queries clamp to it)")
    out.append(f"gradients     {0 if s.gradients is None else s.gradients.shape[1]}")
    out.append(f"  transfer    {tuple(s.transfer.shape)} {s.transfer.dtype}, {s.transfer.nbytes / 2 ** 20:.2f} MiB")
    if m.get("rays"):
        out.append(f"rays          {m['rays']} per probe")
    return out


@volume_group.command("query")
@click.argument("volume", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--at", "point", required=True, metavar="X,Y,Z", help="Where to sample (clamped onto the volume).")
@click.option("--light", "-l", "light_spec", required=True, help="A probe, coefficient file or sun:... (as render).")
@click.option("--normal", default="0,1,0", show_default=True, metavar="X,Y,Z", help="Irradiance normal.")
def query_cmd(volume, point, light_spec, normal):
    """Print the incident radiance SH and the irradiance at a point."""
    from ..render.lights import parse_light
    from .prv_cmd import load_any_volume

    x = np.array(_numbers(point, 3, "--at"))
    n = np.array(_numbers(normal, 3, "--normal"))
    if np.linalg.norm(n) == 0:
        raise click.BadParameter("the normal must not be zero", param_hint="--normal")
    vol = load_any_volume(volume)  # .vol or .prv
    orders = (vol.order_in, vol.order_out) if hasattr(vol, "order_in") else (vol.samples.order_in,
                                                                              vol.samples.order_out)
    light = parse_light(light_spec, orders[0])   # every input is checked before the note below
    b = vol.bounds
    if np.any(x < b[0]) or np.any(x > b[1]):
        click.echo(f"note: {x.tolist()} is outside the volume {np.round(b, 4).tolist()}; clamped onto it", err=True)
    sh = vol.radiance_at([x], light.coeffs)[0]
    e = vol.irradiance_at([x], [n / np.linalg.norm(n)], light.coeffs)[0]
    click.echo(f"irradiance {e.round(6).tolist()}")
    click.echo(f"radiance SH (order {orders[1]}, RGB): {sh.round(6).tolist()}")


@volume_group.command("export")
@click.argument("volume", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--light", "-l", "light_spec", required=True, help="The sky the probes are lit with.")
@click.option("--json", "json_out", type=OUTPUT_FILE, required=True,
              help="JSON probe grid: per probe EXT_lights_image_based-style irradianceCoefficients (9 x 3).")
def export_cmd(volume, light_spec, json_out):
    """Export the probes (.vol) or B-spline control points (.prv) lit by a sky, for engines (docs/volume.md,
    docs/prv.md)."""
    from ..render.lights import parse_light
    from ..volume.export import volume_to_json
    from ..volume.store import load_volume

    if volume.suffix.lower() == ".prv":  # a parameterised radiance volume (cli/prv_cmd.py, docs/prv.md)
        from ..volume.prv.export import export_prv_json
        from ..volume.prv.store import load_prv

        prv = load_prv(volume)
        light = parse_light(light_spec, prv.order_in)
        path = export_prv_json(prv, light.coeffs, json_out)
        click.echo(f"wrote {path} ({len(prv.levels)} B-spline level(s), lit)")
        return
    vol = load_volume(volume)
    light = parse_light(light_spec, vol.samples.order_in)
    path = volume_to_json(vol, light.coeffs, json_out)
    click.echo(f"wrote {path} ({vol.samples.n:,} probes)")


COMMANDS = [volume_group]


@volume_group.command("render")
@click.argument("scene_bake", type=click.Path(dir_okay=False, path_type=Path))
@click.argument("volume", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--object", "object_bake", required=True, type=click.Path(dir_okay=False, path_type=Path),
              help="The moving object's own vertex bake (.prt, baked alone in its frame).")
@click.option("--path", "path_spec", required=True, metavar="X,Y,Z:X,Y,Z[:...]",
              help="Where the object's centre goes (a polyline through these points).")
@click.option("--frames", type=click.IntRange(1, 3600), default=1, show_default=True,
              help="Frames along the path (1: its start).")
@click.option("--scale", type=FiniteFloat(0.0, min_open=True), default=1.0, show_default=True, help="Object scale.")
@click.option("--light", "-l", "light_spec", required=True, help="A probe, coefficient file or sun:... (as render).")
@click.option("--eye", required=True, metavar="X,Y,Z", help="Camera position.")
@click.option("--target", default=None, metavar="X,Y,Z", help="Camera target [default: the path's middle].")
@click.option("--fov", type=FiniteFloat(0.0, 179.0, min_open=True, unit="degrees"), default=50.0, show_default=True)
@click.option("--size", default="480x320", show_default=True, metavar="WxH")
@click.option("--spp", type=click.IntRange(1, 1024), default=4, show_default=True)
@click.option("--no-gradients", is_flag=True, help="Light the object from its centre only.")
@click.option("--object-shadow", is_flag=True, help="The object shadows the scene (its precomputed occlusion field).")
@click.option("--exposure", type=FINITE, default=None, help="Stops [default: auto from the first frame].")
@click.option("--output", "-o", required=True, type=OUTPUT_FILE,
              help=".png (one frame, or frames side by side) or .gif (an animation).")
def render_cmd(scene_bake, volume, object_bake, path_spec, frames, scale, light_spec, eye, target, fov, size, spp,
               no_gradients, object_shadow, exposure, output):
    """Render a PRT object moving through a baked scene, lit by the scene's volume (CPU renderer)."""
    from ..render.camera import look_at

    try:
        w, h = (int(x) for x in size.lower().split("x"))
    except ValueError:
        raise click.BadParameter(f"expected WxH, got {size!r}", param_hint="--size") from None
    pts = path_points(path_spec)
    tgt = pts.mean(axis=0) if target is None else np.array(_numbers(target, 3, "--target"))
    cam = look_at(_numbers(eye, 3, "--eye"), tgt, fov=fov, width=w, height=h)
    render_moving_object(scene_bake, volume, object_bake, pts, frames, scale, light_spec, cam, spp,
                         not no_gradients, exposure, output, shadow=object_shadow)


def path_points(path_spec: str, option: str = "--path") -> np.ndarray:
    """(k, 3) points of an X,Y,Z:X,Y,Z[:...] polyline."""
    return np.array([_numbers(p, 3, option) for p in str(path_spec).split(":")])


def render_moving_object(scene_bake, volume, object_bake, pts, frames, scale, light_spec, cam, spp, use_gradients,
                         exposure, output, shadow: bool = False):
    """Frames of the object moving along the polyline `pts`, written to .png (side by side) or .gif
    (shared by `prtkit volume render` and `prtkit render --object`)."""
    from .._util import check_memory
    from ..io.prtfile import load_prt
    from ..render.dynamic import dynamic_frames
    from ..render.lights import parse_light
    from ..render.output import save_render
    from ..render.tonemap import auto_exposure, tonemap, to_uint8
    from ..render.turntable import save_animation
    from .prv_cmd import load_any_volume

    output = Path(output)
    suffix = output.suffix.lower()
    if suffix not in (".png", ".gif"):
        raise click.BadParameter("write .png or .gif", param_hint="--output")
    if frames < 1:
        raise click.BadParameter("must be >= 1", param_hint="--frames")
    check_memory(2.0 * frames * cam.width * cam.height * 4 * 4, f"--frames {frames} at {cam.width}x{cam.height}")
    scene = load_prt(scene_bake)
    obj = load_prt(object_bake)
    vol = load_any_volume(volume)  # .vol or .prv
    order_in = vol.order_in if hasattr(vol, "order_in") else vol.samples.order_in
    lv = parse_light(light_spec, order_in)   # every input is checked before the note below
    ls = parse_light(light_spec, scene.order)
    b = vol.bounds
    if np.any(pts < b[0]) or np.any(pts > b[1]):
        click.echo(f"note: the path leaves the volume {np.round(b, 3).tolist()}; the light there is clamped "
                   "to the volume's border", err=True)
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1) if len(pts) > 1 else np.zeros(0)
    s = np.linspace(0.0, seg.sum(), frames) if len(pts) > 1 else np.zeros(frames)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    centres = np.stack([np.interp(s, cum, pts[:, a]) for a in range(3)], axis=1) if len(pts) > 1 \
        else np.repeat(pts[:1], frames, axis=0)
    imgs, alphas = dynamic_frames(scene, vol, obj, ls.coeffs, lv.coeffs, centres, cam, scale=scale, spp=spp,
                                  use_gradients=use_gradients, background=ls.environment, shadow=shadow)
    stops = auto_exposure(imgs[0], alphas[0]) if exposure is None else exposure
    if suffix == ".gif":
        save_animation(output, [to_uint8(tonemap(im, stops)) for im in imgs], 8.0)
    else:
        save_render(output, np.concatenate(imgs, axis=1), exposure=stops)
    click.echo(f"wrote {output} ({frames} frame(s), exposure {stops:+.2f} stops)")


from .prv_cmd import fit_cmd  # noqa: E402  `prtkit volume fit` (parameterised radiance volumes, docs/prv.md)

volume_group.add_command(fit_cmd)
