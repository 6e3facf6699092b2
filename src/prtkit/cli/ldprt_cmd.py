"""`prtkit ldprt`: fit local deformable PRT (zonal-harmonic lobes) to a bake (docs/ldprt.md)."""

from __future__ import annotations

from pathlib import Path

import click

from ..errors import PrtkitError
from .params import OUTPUT_FILE, FiniteFloat

__all__ = ["COMMANDS", "ldprt_group", "describe_ldprt", "is_ldprt"]


def is_ldprt(path: Path) -> bool:
    """True when `path` is an npz archive whose header says prtkit.ldprt."""
    import json
    import zipfile

    import numpy as np

    try:
        if not zipfile.is_zipfile(path):
            return False
        with np.load(path, allow_pickle=False) as z:
            if "header" not in z.files:
                return False
            header = json.loads(bytes(z["header"]).decode())
            return isinstance(header, dict) and header.get("format") == "prtkit.ldprt"
    except (OSError, ValueError, zipfile.BadZipFile, KeyError, UnicodeDecodeError):
        return False


def describe_ldprt(path: Path) -> str:
    """The `prtkit info` text of an .ldprt file."""
    import json

    from ..ldprt.model import load_ldprt

    m = load_ldprt(path)
    fit = m.metadata.get("fit", {})
    out = [f"file          {path} ({path.stat().st_size / 2 ** 20:.2f} MiB)",
           "format        .ldprt (local deformable PRT: zonal-harmonic lobes in tangent frames)",
           f"order         {m.order} ({m.order} ZH coefficients per lobe and channel)",
           f"samples       {m.n_samples} {m.sample_kind}",
           f"lobes         {m.n_lobes}" + (" + explicit linears (bands 0, 1)" if m.linear is not None else ""),
           f"channels      {m.n_channels} ({'RGB' if m.n_channels == 3 else 'mono'})",
           f"albedo        {'applied in transfer' if m.albedo_applied else 'kept apart'}",
           f"mesh          {len(m.mesh_vertices)} vertices, {len(m.mesh_faces)} triangles"
           + (", UVs" if m.mesh_uvs is not None else "")]
    if m.skin is not None:
        out.append(f"skin          {m.skin.n_joints} joints, animations: "
                   + (", ".join(f"{a} ({m.skin.duration(a):.2f} s)" for a in m.skin.animation_names) or "none"))
    if fit:
        out.append(f"fit error     relative RMS {fit.get('rel_rms', float('nan')):.4g} "
                   f"(after half floats {fit.get('rel_rms_half', float('nan')):.4g})")
    for key, val in m.metadata.items():
        text = json.dumps(val)
        out.append(f"  {key:<11} {text if len(text) <= 100 else text[:97] + '...'}")
    return "\n".join(out)


@click.group("ldprt")
def ldprt_group() -> None:
    """Local deformable PRT: zonal-harmonic lobes that turn with a deforming mesh."""


@ldprt_group.command("fit")
@click.argument("input", type=click.Path(dir_okay=False, path_type=Path))
@click.option("-o", "--output", required=True, type=OUTPUT_FILE,
              help="The .ldprt file to write.")
@click.option("--lobes", "-N", default=1, show_default=True, type=int, help="ZH lobes per sample, 1..4.")
@click.option("--optimise-axis", is_flag=True, help="One lobe: optimise its axis (never worse than the linear "
              "axis). More lobes always optimise.")
@click.option("--explicit-linear", is_flag=True, help="Store bands 0 and 1 exactly; lobes fit bands >= 2.")
@click.option("--regularise/--no-regularise", default=True, show_default=True,
              help="Ridge-regularised fit (lambda 1e-3): no large cancelling coefficients to blow up in half floats "
              "(the file stores half floats). --no-regularise fits without a ridge: on the demo bake's 3 lobes "
              "0.125 relative RMS after half floats against 0.065.")
@click.option("--ridge", default=None, type=float, metavar="LAMBDA",
              help="The ridge lambda of --regularise (implies it; default 1e-3, which keeps the light-specialised "
              "tables' error under 1e-3; 1e-4 fits 2% closer but lets the lobes cancel, 1.7x the tables' error; "
              "docs/ldprt.md).")
@click.option("--starts", default=3, show_default=True, type=int, help="Starts of the multi-lobe fit.")
@click.option("--skin", "skin_path", default=None, type=click.Path(dir_okay=False, path_type=Path),
              help="glTF (.glb) whose skin and animations drive the mesh (must match the bake's mesh).")
@click.option("--quiet", "-q", is_flag=True, help="No progress bar.")
def fit_cmd(input, output, lobes, optimise_axis, explicit_linear, regularise, ridge, starts, skin_path, quiet):
    """Fit LDPRT lobes to INPUT (a vertex or texel .prt) and write OUTPUT (.ldprt)."""
    from ..io.prtfile import load_prt
    from ..ldprt.fit import MAX_LOBES, FitSettings, fit_ldprt
    from ..ldprt.model import save_ldprt

    if output.suffix.lower() != ".ldprt":
        raise PrtkitError(f"{output}: the output file must end in .ldprt")
    if not 1 <= lobes <= MAX_LOBES:
        raise click.BadParameter(f"must be between 1 and {MAX_LOBES}, got {lobes}", param_hint="--lobes")
    if not 1 <= starts <= 64:
        raise click.BadParameter(f"must be between 1 and 64, got {starts}", param_hint="--starts")
    if ridge is not None:
        if not (ridge >= 0 and ridge < float("inf")):
            raise click.BadParameter(f"must be a lambda >= 0, got {ridge}", param_hint="--ridge")
        regularise = ridge
    skin = None
    prt = load_prt(input)
    if skin_path is not None:
        from ..ldprt.gltfskin import load_skin

        skin = load_skin(skin_path)
        skin.check_mesh(prt.mesh_vertices, str(skin_path))
    settings = FitSettings(lobes=lobes, optimise_axis=optimise_axis, explicit_linear=explicit_linear,
                           regularise=regularise, starts=starts)
    model = fit_ldprt(prt, settings, show_progress=not quiet, source=str(input))
    model.skin = skin
    save_ldprt(output, model)
    f = model.metadata["fit"]
    click.echo(f"{input} -> {output}: {model.n_samples} {model.sample_kind}, order {model.order}, "
               f"{model.n_channels} channel(s), {lobes} lobe(s)"
               + (" + explicit linears" if explicit_linear else "") + (f", regularised (lambda {settings.lam():g})" if regularise else ""))
    click.echo(f"  fit error: relative RMS {f['rel_rms']:.5g} (float), {f['rel_rms_half']:.5g} after half-float "
               f"quantisation; {100 * f['converged']:.1f}% converged; {f['time_s']:.1f} s")


def render_ldprt(path, light_spec, rotate, intensity, camera, look_at, fov, width, height, spp, exposure, curve,
                 background, fps, animation, anim_time, frames, evaluation, output, window="auto"):
    """`prtkit render FILE.ldprt`: one posed frame (.png/.exr) or `--frames N` of an animation (.gif/.webp)."""
    import time

    from ..ldprt.model import load_ldprt
    from ..render.background import rotated, scaled
    from ..render.ldprt import ldprt_frame, ldprt_sequence, posed
    from ..render.lights import parse_light
    from ..render.output import IMAGE_SUFFIXES, save_render
    from ..render.relight import rotation_matrix
    from ..render.turntable import ANIMATION_SUFFIXES, save_animation
    from ..sh import rotate_sh
    from .render_cmd import _exposure, _rotation, make_camera

    t0 = time.perf_counter()
    suffix = output.suffix.lower()
    if frames and suffix not in ANIMATION_SUFFIXES:
        raise click.BadParameter("an animation is written as .gif or .webp", param_hint="--output")
    if not frames and suffix not in IMAGE_SUFFIXES:
        raise click.BadParameter("an image is written as .png or .exr (use --frames N for .gif/.webp)",
                                 param_hint="--output")
    model = load_ldprt(path)
    if (animation is not None or frames) and model.skin is None:
        raise PrtkitError(f"{path}: this .ldprt has no skin (fit it with --skin CHARACTER.glb)")
    if frames and animation is None:
        raise click.BadParameter("name the animation to play", param_hint="--animation")
    light = parse_light(light_spec, model.order, window)
    R = rotation_matrix(_rotation(rotate))
    L = light.coeffs if R is None else rotate_sh(light.coeffs, R)
    env = None if background == "black" else scaled(rotated(light.environment, R), intensity)
    m, _ = posed(model, animation, anim_time if animation else 0.0)
    cam = make_camera(m, camera, look_at, fov, width, height)
    stops = _exposure(exposure)
    if frames:
        imgs, stops = ldprt_sequence(model, L, cam, animation, frames, evaluation, env, spp, stops, curve,
                                     intensity, show_progress=True)
        save_animation(output, imgs, fps)
        what = f"{frames} frames of {animation}"
    else:
        img, alpha = ldprt_frame(model, L, cam, animation, anim_time, evaluation, env, spp, intensity)
        if stops is None:
            stops = auto_exposure_of(img, alpha)
        save_render(output, img, exposure=stops, curve=curve)
        what = f"{width}x{height}" + (f", {animation} at {anim_time:.3g} s" if animation else "")
    click.echo(f"wrote {output} ({what}, {evaluation} evaluation, exposure {stops:+.2f} stops, "
               f"{time.perf_counter() - t0:.1f} s)")


def auto_exposure_of(img, alpha):
    from ..render.tonemap import auto_exposure

    return auto_exposure(img, alpha) if alpha.any() else auto_exposure(img)


@ldprt_group.command("bake")
@click.argument("character", type=click.Path(dir_okay=False, path_type=Path))
@click.option("-o", "--output", required=True, type=OUTPUT_FILE,
              help="The .prt file to write (vertex samples in the glTF's vertex order).")
@click.option("--animation", default=None, help="Bake this animation's pose instead of the rest pose.")
@click.option("--time", "anim_time", default=0.0, show_default=True, type=FiniteFloat(0.0, unit="seconds"),
              help="Seconds into --animation.")
@click.option("--order", "-n", default=6, show_default=True, type=int)
@click.option("--rays", "-r", default=512, show_default=True, type=int)
@click.option("--mode", default="shadowed", show_default=True,
              type=click.Choice(("unshadowed", "shadowed", "interreflected")))
@click.option("--bounces", default=1, show_default=True, type=int)
@click.option("--tmax", type=float, default=None, help="Only occluders within this distance count (local shadows).")
@click.option("--parts", "parts_depth", type=click.IntRange(min=0), default=None,
              help="Bake part by part (the joint `DEPTH` below the top joint names a part): parts do not "
                   "shadow each other.")
@click.option("--quiet", "-q", is_flag=True)
def bake_cmd(character, output, animation, anim_time, order, rays, mode, bounces, tmax, parts_depth, quiet):
    """Bake a skinned glTF CHARACTER (.glb) in its rest pose (or a pose) for `prtkit ldprt fit --skin`."""
    from ..io.prtfile import save_prt
    from ..ldprt.gltfskin import load_skinned_mesh
    from ..ldprt.skinning import bake_skinned

    if output.suffix.lower() != ".prt":
        raise PrtkitError(f"{output}: the output file must end in .prt")
    mesh = load_skinned_mesh(character)
    if animation is not None:
        mesh.skin.duration(animation)                          # names a missing animation
    prt = bake_skinned(mesh, animation, anim_time, parts_depth, progress=not quiet, order=order, rays=rays,
                       mode=mode, bounces=bounces, tmax=tmax)
    save_prt(output, prt)
    if not quiet:
        click.echo(f"baked {prt.n_samples} vertices of {character} ({animation or 'rest pose'}"
                   + (f" at {anim_time:.3g} s" if animation else "") + f"), {mode}, order {order}"
                   + (f", {prt.metadata['parts']['count']} parts" if parts_depth is not None else "")
                   + f" -> {output}")


@ldprt_group.command("export")
@click.argument("model_path", metavar="MODEL", type=click.Path(dir_okay=False, path_type=Path))
@click.option("-o", "--output", required=True, type=OUTPUT_FILE,
              help="The .glb to write (_LDPRT_* vertex attributes, skin and animations).")
def export_cmd(model_path, output):
    """Write an .ldprt vertex model as glTF (.glb) for engines; shaders in prtkit/export/shaders/ldprt.*"""
    from ..export.gltf_ldprt import write_ldprt_glb
    from ..ldprt.model import load_ldprt

    if output.suffix.lower() != ".glb":
        raise PrtkitError(f"{output}: the output file must end in .glb")
    model = load_ldprt(model_path)
    write_ldprt_glb(output, model)
    click.echo(f"wrote {output} ({model.n_samples} vertices, {model.n_lobes} lobe(s), order {model.order}"
               + (f", {model.skin.n_joints} joints, {len(model.skin.animations)} animations" if model.skin else "")
               + f", {output.stat().st_size / 1e6:.2f} MB)")


COMMANDS = [ldprt_group]
