"""`prtkit render` (relight a bake into an image or a lighting turntable) and `prtkit info` (docs/rendering.md)."""

from __future__ import annotations

import time
from pathlib import Path

import click
import numpy as np

from ..errors import PrtkitError
from .params import FINITE, OUTPUT_FILE, FiniteFloat
from .window_option import window_option


__all__ = ["COMMANDS", "render_cmd", "info_cmd", "parse_numbers", "make_camera", "energy_by_bounce"]


def parse_numbers(text: str | None, counts: tuple[int, ...], option: str):
    """Comma-separated floats of one of the allowed counts, or None; raise click.BadParameter otherwise."""
    if text is None:
        return None
    try:
        vals = [float(x) for x in text.split(",")]
    except ValueError:
        raise click.BadParameter(f"expected comma-separated numbers, got {text!r}", param_hint=option) from None
    if len(vals) not in counts or not all(np.isfinite(vals)):
        raise click.BadParameter(f"expected {' or '.join(map(str, counts))} finite numbers, got {text!r}",
                                 param_hint=option)
    return vals


def make_camera(data, camera: str | None, look_at: str | None, fov: float, width: int, height: int):
    """The orbit camera (`az,el[,dist]`, auto-framed on the mesh bounds) or a look-at camera."""
    from ..render.camera import look_at as make_look_at, orbit

    if camera is not None and look_at is not None:
        raise click.BadParameter("give --camera or --look-at, not both", param_hint="--camera")
    if look_at is not None:
        v = parse_numbers(look_at, (6,), "--look-at")
        return make_look_at(v[:3], v[3:], fov=fov, width=width, height=height)
    v = parse_numbers(camera, (2, 3), "--camera") or [30.0, 20.0]
    verts = np.asarray(data.mesh_vertices if data.mesh_vertices is not None else data.positions)
    bounds = np.stack([verts.min(axis=0), verts.max(axis=0)])
    return orbit(v[0], v[1], distance=v[2] if len(v) == 3 else None, bounds=bounds, fov=fov, width=width,
                 height=height)


def _rotation(text: str | None):
    v = parse_numbers(text, (3, 9), "--rotate")
    if v is None:
        return None
    return np.array(v).reshape(3, 3) if len(v) == 9 else tuple(v)


def _bounce(text: str):
    if text.lower() in ("all", "total"):
        return None
    try:
        k = int(text)
    except ValueError:
        raise click.BadParameter(f"expected an integer >= 0 or 'all', got {text!r}", param_hint="--bounce") from None
    if k < 0:
        raise click.BadParameter(f"expected an integer >= 0 or 'all', got {text!r}", param_hint="--bounce")
    return k


def _exposure(text: str):
    if text.lower() == "auto":
        return None
    try:
        x = float(text)
    except ValueError:
        raise click.BadParameter(f"expected a number of stops or 'auto', got {text!r}",
                                 param_hint="--exposure") from None
    if not np.isfinite(x):
        raise click.BadParameter(f"expected a finite number of stops, got {text!r}", param_hint="--exposure")
    return x


@click.command("render")
@click.argument("transfer", type=click.Path(dir_okay=True, path_type=Path))
@click.option("--light", "-l", "light_spec", default=None,
              help="Probe file, bundled probe (uffizi, grace), SH .json, sun:dx,dy,dz[:r,g,b] or sky:r,g,b; "
                   "join terms with '+'. Required except for light maps (.prtl, .prtlc).")
@click.option("--light-intensities", "light_intensities", multiple=True, metavar="NAME=SCALE[,R,G,B]",
              help="Light maps (.prtl, .prtlc): scale (and tint) a local light; repeatable, or several joined by "
                   "spaces. Lights not named keep their baked emission.")
@click.option("--rotate", default=None, help="Turn the lighting: yaw,pitch,roll degrees or 9 numbers (row-major).")
@click.option("--intensity", default=1.0, show_default=True, type=FINITE, help="Linear light scale.")
@click.option("--camera", default=None, help="Orbit camera az,el[,dist] in degrees (default 30,20, auto-framed).")
@click.option("--look-at", default=None, help="Camera ex,ey,ez,tx,ty,tz.")
@click.option("--fov", default=35.0, show_default=True, type=FINITE, help="Vertical field of view, degrees.")
@click.option("--width", default=512, show_default=True, type=click.IntRange(1, 16384))
@click.option("--height", default=512, show_default=True, type=click.IntRange(1, 16384))
@click.option("--spp", default=4, show_default=True, type=click.IntRange(1, 1024), help="Rays per pixel.")
@click.option("--exposure", default="auto", show_default=True, help="Stops, or 'auto' (97th percentile of the "
              "object to 0.6).")
@click.option("--tonemap", "curve", default="filmic", show_default=True,
              type=click.Choice(["srgb", "filmic", "linear"]))
@click.option("--bounce", default="all", show_default=True, help="Bounce k only (0 = direct), or all.")
@click.option("--background", default="probe", show_default=True, type=click.Choice(["probe", "black"]),
              help="What missed rays show: the lighting (probe, or SH of a coefficient file) or black.")
@click.option("--turntable", default=0, type=click.IntRange(0, 3600),
              help="Frames of a lighting turntable (light yaw 0..360); output .gif or .webp.")
@click.option("--time-lapse", "time_lapse", default=None, metavar="START/END/FRAMES",
              help="Frames of the daylight of --light between two ISO times (UTC unless an offset is given), "
                   "e.g. 2026-06-21T05:00/2026-06-21T21:00/33; output .gif or .webp (docs/sky.md).")
@click.option("--sun-split", is_flag=True,
              help="Light the sun apart (docs/sky.md): PRT of the sky minus the sun (a probe's disk is cut out), "
                   "the sun's bounces by PRT, its direct light with a ray-traced shadow. --light: one probe or "
                   "daylight term; the bake must keep its bounce parts.")
@click.option("--fps", default=15.0, show_default=True, type=click.FloatRange(0.1, 100.0))
@click.option("--animation", default=None, help=".ldprt with a skin: the glTF animation to pose.")
@click.option("--time", "anim_time", default=0.0, show_default=True, type=FiniteFloat(0.0, unit="seconds"),
              help=".ldprt: seconds into --animation.")
@click.option("--frames", default=0, type=click.IntRange(0, 3600),
              help="Frames of an animation: an .ldprt's whole --animation, or --object along its path (output "
                   ".gif or .webp; .png puts --object frames side by side). 0: one image.")
@click.option("--evaluation", default="full", show_default=True, type=click.Choice(["full", "latlong", "cube"]),
              help=".ldprt: full O(n^2) evaluation or light-specialised tables (64x32 lat-long, 16x16 cube).")
@click.option("--object", "object_bake", default=None, type=click.Path(dir_okay=False, path_type=Path),
              help="A moving object's own vertex bake (.prt), lit by --volume along --object-path.")
@click.option("--volume", default=None, type=click.Path(dir_okay=False, path_type=Path),
              help="The scene's volume samples (.vol, `prtkit volume bake`) or PRV (.prv, `prtkit volume "
              "fit`) that light --object.")
@click.option("--object-path", default=None, metavar="X,Y,Z:X,Y,Z[:...]", help="Where --object's centre goes.")
@click.option("--object-scale", default=1.0, show_default=True, type=FiniteFloat(0.0, min_open=True))
@click.option("--object-shadow", is_flag=True, help="--object shadows the scene (its precomputed occlusion field, "
              "docs/prv.md).")
@click.option("--output", "-o", required=True, type=OUTPUT_FILE,
              help=".png (tone mapped) or .exr (linear); .gif/.webp with --turntable.")
@window_option
def render_cmd(transfer, light_spec, light_intensities, rotate, intensity, camera, look_at, fov, width, height, spp,
               exposure, curve, bounce, background, turntable, time_lapse, sun_split, fps, animation, anim_time, frames,
               evaluation, object_bake, volume, object_path, object_scale, object_shadow, output, window):
    """Relight a .prt, .prtc, .prtm (glossy, view dependent) or .ldprt bake and render it from a camera (an .ldprt in any pose of its skin);
    with --object, a PRT object moving through it, lit by the scene's --volume (docs/volume.md); light maps of
    local lights (.prtl, .prtlc) with --light-intensities."""
    from .ldprt_cmd import is_ldprt, render_ldprt
    from .lights_cmd import render_light_maps

    if transfer.suffix.lower() in (".prtl", ".prtlc"):  # light maps of local lights: no distant light
        from ..render.source import load_transfer

        if light_spec is not None:
            raise click.BadParameter("light maps are lit by their own lights (use --light-intensities)",
                                     param_hint="--light")
        data = load_transfer(transfer)
        render_light_maps(data, light_intensities, make_camera(data, camera, look_at, fov, width, height), spp,
                          _exposure(exposure), curve, output)
        return
    if light_intensities:
        raise click.BadParameter("applies to light maps (.prtl, .prtlc) only", param_hint="--light-intensities")
    if light_spec is None:
        raise click.BadParameter("required (a probe, SH coefficients, or sun/sky terms)", param_hint="--light")

    if is_ldprt(transfer):
        render_ldprt(transfer, light_spec, rotate, intensity, camera, look_at, fov, width, height, spp, exposure,
                     curve, background, fps, animation, anim_time, frames, evaluation, output, window)
        return
    if animation is not None:
        raise click.BadParameter("only an .ldprt file has animations", param_hint="--animation")
    if object_bake is not None:
        from ..render.source import load_transfer
        from .volume_cmd import path_points, render_moving_object

        if volume is None or object_path is None:
            raise click.BadParameter("--object needs --volume and --object-path", param_hint="--object")
        cam = make_camera(load_transfer(transfer), camera, look_at, fov, width, height)
        render_moving_object(transfer, volume, object_bake, path_points(object_path, "--object-path"),
                             max(frames, 1), object_scale, light_spec, cam, spp, True, _exposure(exposure), output,
                             shadow=object_shadow)
        return
    if volume is not None or object_path is not None:
        raise click.BadParameter("lights an --object only (give --object FILE)",
                                 param_hint="--volume" if volume is not None else "--object-path")
    if frames:
        raise click.BadParameter("frames need an .ldprt --animation or an --object path", param_hint="--frames")
    from ..render.background import rotated, scaled
    from ..render.lights import parse_light
    from ..render.output import IMAGE_SUFFIXES, save_render
    from ..render.relight import rotation_matrix
    from ..render.renderer import View
    from ..render.source import load_transfer, radiance_of
    from ..render.tonemap import auto_exposure
    from ..render.timelapse import parse_time_lapse, time_lapse_frames
    from ..render.turntable import ANIMATION_SUFFIXES, save_animation, turntable_frames

    suffix = output.suffix.lower()
    if turntable and time_lapse:
        raise click.BadParameter("use either --turntable or --time-lapse", param_hint="--time-lapse")
    times = parse_time_lapse(time_lapse) if time_lapse else None
    if times and suffix not in ANIMATION_SUFFIXES:
        raise click.BadParameter("a time-lapse is written as .gif or .webp", param_hint="--output")
    if turntable and suffix not in ANIMATION_SUFFIXES:
        raise click.BadParameter("a turntable is written as .gif or .webp", param_hint="--output")
    if not turntable and not times and suffix not in IMAGE_SUFFIXES:
        raise click.BadParameter("an image is written as .png or .exr (use --turntable N for .gif/.webp)",
                                 param_hint="--output")
    if sun_split and (turntable or rotate or bounce != "all"):
        raise click.BadParameter("goes without --turntable, --rotate or --bounce", param_hint="--sun-split")
    if not np.isfinite(intensity):
        raise click.BadParameter("must be a finite number", param_hint="--intensity")
    rot = _rotation(rotate)
    k = _bounce(bounce)
    stops = _exposure(exposure)
    t0 = time.perf_counter()
    data = load_transfer(transfer)
    R = rotation_matrix(rot)
    from ..lighting.relighting import parse_window
    from ..render.window_transfer import window_transfer

    # 'auto' keeps the shown exit radiance non-negative: at this rotation, or at the frames of a turntable (at
    # most 72 of them, 5 degrees apart: the bisection holds rows x rotations band sums)
    R0 = np.eye(3) if R is None else R
    shown = np.unique(np.linspace(0, turntable, min(turntable, 72), endpoint=False).astype(int))
    turns = [rotation_matrix((360.0 * f / turntable, 0.0, 0.0)) @ R0 for f in shown] if turntable else [R0]
    rows = window_transfer(data) if parse_window(window)[0] == "auto" else None
    if sun_split:
        from ..render.lights import Light
        from ..render.sunsplit import split_image, split_light, split_radiance

        sky_c, sun_d, sun_E, split_env = split_light(light_spec, data.order, when=times[0] if times else None,
                                                     window=window, transfer=rows)
        light = Light(sky_c, split_env, light_spec + " (sun split)")
    else:
        light = parse_light(light_spec, data.order, window, when=times[0] if times else None,   # bad terms fail
                            transfer=rows, rotations=turns)
    cam = make_camera(data, camera, look_at, fov, width, height)
    env = None if background == "black" else light.environment
    with np.errstate(over="ignore", invalid="ignore"):  # an overflow is reported below, as one line
        if sun_split:
            rad = split_radiance(data, light.coeffs, sun_d, sun_E) * np.float32(intensity)   # checks the bounces
        else:
            rad = radiance_of(data, light.coeffs, rotation=R, intensity=intensity, bounce=k,   # checks the bounce
                              eye=cam.eye)
    if not np.all(np.isfinite(rad)):
        raise PrtkitError(f"--light {light_spec!r} (with --intensity {intensity:g}): the exit radiance overflows "
                          "float32; the lighting is too bright")
    view = View(data, cam, spp=spp, show_progress=True)
    if times:
        if rot is not None:
            raise click.BadParameter("the sky's orientation is set by the time and place", param_hint="--rotate")
        frames, stops = time_lapse_frames(data, view, light_spec, times, intensity=intensity, bounce=k,
                                          exposure=stops, curve=curve, background=background != "black",
                                          sun_split=sun_split, show_progress=True)
        save_animation(output, frames, fps)
        what = f"{len(times)} frames"
    elif turntable:
        if stops is None:  # the brightest of 8 frames sets the exposure, so no frame burns out
            R0 = np.eye(3) if R is None else R
            yaws = [rotation_matrix((a, 0.0, 0.0)) @ R0 for a in np.linspace(0.0, 360.0, 8, endpoint=False)]
            stops = min(auto_exposure(view.shade(radiance_of(data, light.coeffs, rotation=Rk, intensity=intensity,
                                                             bounce=k, eye=cam.eye)), view.alpha) for Rk in yaws)
        frames = turntable_frames(data, view, light.coeffs, turntable, environment=env, rotation=R,
                                  intensity=intensity, bounce=k, exposure=stops, curve=curve, show_progress=True)
        save_animation(output, frames, fps)
        what = f"{turntable} frames"
    else:
        with np.errstate(over="ignore", invalid="ignore"):
            if sun_split:
                img = split_image(data, view, light.coeffs, sun_d, sun_E, env, intensity)
            else:
                img = view.shade(rad, scaled(rotated(env, R), intensity))
        if not np.all(np.isfinite(img)):
            raise PrtkitError(f"--light {light_spec!r} (with --intensity {intensity:g}): the image overflows "
                              "float32; the lighting is too bright")
        if stops is None:
            stops = auto_exposure(img, view.alpha) if view.alpha.any() else auto_exposure(img)
        save_render(output, img, exposure=stops, curve=curve)
        what = f"{width}x{height}"
    click.echo(f"wrote {output} ({what}, exposure {stops:+.2f} stops, {curve}, "
               f"{time.perf_counter() - t0:.1f} s)")


def energy_by_bounce(data) -> list[tuple[str, float]]:
    """Mean exit radiance (RGB averaged) under a uniform white sky of radiance 1, per bounce and in total.

    A unit constant sky has the single coefficient c00 = sqrt(4 pi); for an unshadowed white Lambertian
    surface the answer is 1, so the numbers read as "fraction of a white sky's light sent back".
    """
    from ..io.prtfile import PRTData
    from ..render.source import radiance_of

    sky = np.zeros((data.order ** 2, 3))
    sky[0] = np.sqrt(4.0 * np.pi)
    rows = []
    if isinstance(data, PRTData) and data.bounces is not None:
        for b in range(data.bounces.shape[0]):
            rows.append((f"bounce {b}", float(radiance_of(data, sky, bounce=b).mean())))
    rows.append(("total", float(radiance_of(data, sky).mean())))
    return rows


def _mib(nbytes: int) -> str:
    return f"{nbytes / 2 ** 20:.2f} MiB"


@click.command("info")
@click.argument("transfer", type=click.Path(dir_okay=True, path_type=Path))
def info_cmd(transfer):
    """Describe a .prt, .prtc, .prtm, .prtmc, .ldprt, .prtp, .vol or .prv file: order, samples, sizes, metadata."""
    import json

    from .ldprt_cmd import describe_ldprt, is_ldprt

    if is_ldprt(transfer):
        click.echo(describe_ldprt(transfer))
        return
    if transfer.suffix.lower() == ".prtp":  # parameterised models (prtkit.params)
        from ..params.paramfile import describe_params

        click.echo(describe_params(transfer))
    elif transfer.suffix.lower() == ".prv":  # a parameterised radiance volume (prtkit.volume.prv)
        from .prv_cmd import describe_prv

        click.echo("\n".join(describe_prv(transfer)))
    if transfer.suffix.lower() in (".prtp", ".prv"):
        return
    if transfer.suffix.lower() == ".vol":  # volume samples (prtkit.volume)
        from .volume_cmd import describe_volume

        click.echo("\n".join(describe_volume(transfer)))
        return

    from ..io.prtfile import PRTData
    from ..io.zarrstore import is_zarr_bake
    from ..render.source import load_transfer

    if is_zarr_bake(transfer):
        click.echo(_zarr_info(transfer))
        return
    data = load_transfer(transfer)
    from ..compress.matrices import CompressedMatrices
    from ..io.matrixfile import MatrixData

    if isinstance(data, (MatrixData, CompressedMatrices)):
        click.echo("\n".join(_describe_matrix(transfer, data)))
        return
    is_prt = isinstance(data, PRTData)
    out = [f"file          {transfer} ({_mib(transfer.stat().st_size)})",
           f"format        {'.prt (transfer)' if is_prt else '.prtc (CPCA-compressed transfer)'}",
           f"order         {data.order} ({data.order ** 2} coefficients)",
           f"samples       {data.n_samples} {data.sample_kind}",
           f"channels      {data.n_channels} ({'RGB' if data.n_channels == 3 else 'mono'})",
           f"albedo        {'applied in transfer' if data.albedo_applied else 'kept apart'}"]
    if data.mesh_faces is not None:
        out.append(f"mesh          {len(data.mesh_vertices)} vertices, {len(data.mesh_faces)} triangles"
                   + (", UVs" if data.mesh_uvs is not None else ""))
    if data.texel_resolution is not None:
        out.append(f"texels        {data.texel_resolution[0]}x{data.texel_resolution[1]} layout")
    if is_prt:
        nb = 0 if data.bounces is None else data.bounces.shape[0]
        out.append(f"bounces       {nb} stored" + ("" if nb else " (total only)"))
        arrays = {"transfer": data.transfer, "bounces": data.bounces}
    else:
        out.append(f"clusters      {data.n_clusters}, up to {data.max_vectors} vectors, {data.weight_kind} weights")
        out.append(f"payload       {_mib(data.payload_bytes())}")
        arrays = {"means": data.means, "basis": data.basis, "weights": data.weights}
    for name, a in arrays.items():
        if a is not None:
            out.append(f"  {name:<11} {tuple(a.shape)} {a.dtype}, {_mib(a.nbytes)}")
    out.append("energy        mean exit radiance under a uniform white sky of radiance 1:")
    total = None
    rows = energy_by_bounce(data)
    total = rows[-1][1]
    for name, e in rows:
        share = f" ({100 * e / total:.1f}% of total)" if total and name != "total" else ""
        out.append(f"  {name:<11} {e:.4f}{share}")
    meta = dict(data.metadata)
    if meta:
        out.append("metadata")
        for key, val in meta.items():
            text = val if isinstance(val, str) else json.dumps(val)
            out.append(f"  {key:<11} {text if len(text) <= 100 else text[:97] + '...'}")
    click.echo("\n".join(out))


def _zarr_info(path) -> str:
    """`prtkit info` of a chunked store: the manifest and the chunks, without reading the transfer."""
    import json

    from ..io.zarrstore import read_manifest

    man = read_manifest(path)
    n, chunk = int(man["n"]), int(man["chunk"])
    total = max(1, -(-n // chunk))
    done = len([p for p in (Path(path) / "done").iterdir() if p.name.isdigit()])
    size = sum(p.stat().st_size for p in Path(path).rglob("*") if p.is_file())
    c, n2 = int(man["channels"]), int(man["order"]) ** 2
    out = [f"file          {path} ({_mib(size)} on disk)",
           "format        .prt.zarr (chunked transfer, Zarr v3)",
           f"order         {man['order']} ({n2} coefficients)",
           f"samples       {n} {man['sample_kind']}",
           f"channels      {c} ({'RGB' if c == 3 else 'mono'})",
           f"albedo        {'applied in transfer' if man['albedo_applied'] else 'kept apart'}",
           f"texels        {man['texel_resolution'][0]}x{man['texel_resolution'][1]} layout",
           f"chunks        {done} of {total} done ({chunk} samples each)"
           + ("" if done == total else ": incomplete, run the bake again to resume"),
           f"  transfer    {(n, c, n2)} float32, {_mib(n * c * n2 * 4)}",
           f"scene hash    {man['scene_hash'][:16]}",
           f"settings      {json.dumps(man['settings'])}"]
    return "\n".join(out)


def _describe_matrix(path, data) -> list[str]:
    """`prtkit info` of a .prtm (transfer matrices, docs/glossy.md)."""
    import json

    packed = not hasattr(data, "transfer")
    nb = 0 if packed or data.bounces is None else data.bounces.shape[0]
    out = [f"file          {path} ({_mib(path.stat().st_size)})",
           "format        " + (".prtmc (CPCA-compressed transfer matrices, glossy)" if packed else
                               ".prtm (transfer matrices, glossy)"),
           f"matrices      {data.order_out ** 2}x{data.order ** 2}: light order {data.order} -> incident radiance "
           f"order {data.order_out}",
           f"samples       {data.n_samples} {data.sample_kind}",
           f"channels      {data.n_channels} ({'RGB' if data.n_channels == 3 else 'mono'})",
           f"parts         {nb} stored (0 = sky, k = bounce k)"]
    if packed:
        m = data.metadata.get("compression", {})
        out.append(f"clusters      {data.n_clusters}, {data.basis.shape[1]} basis matrices each; payload "
                   f"{_mib(data.payload_bytes())}, ratio {m.get('ratio', float('nan')):.1f}:1, relative RMS "
                   f"error {m.get('rel_rms', float('nan')):.4g}")
    arrays = {"means": data.means, "basis": data.basis, "weights": data.weights} if packed else \
        {"transfer": data.transfer, "bounces": data.bounces}
    for name, a in arrays.items():
        if a is not None:
            out.append(f"  {name:<11} {tuple(a.shape)} {a.dtype}, {_mib(a.nbytes)}")
    brdfs = data.metadata.get("brdfs") or []
    names = data.metadata.get("objects") or []
    for name, b in zip(names, brdfs):
        out.append(f"brdf          {name}: " + ("lambert" if b is None else json.dumps(b)))
    # the sky's share: mean incident DC under a uniform white sky of radiance 1 (1 = nothing blocked, a half
    # sphere of sky gives 0.5 on a plane)
    for k in range(nb):
        out.append(f"  part {k:<6} mean incident DC {float(data.bounces[k][:, :, 0, 0].mean()):.4f} (sky 1: 1.0)")
    return out


COMMANDS = [render_cmd, info_cmd]
