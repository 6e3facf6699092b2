"""`prtkit params`: parameterised models fitted to simulations, translucency and wrinkles (docs/params.md)."""

from __future__ import annotations

import functools
from pathlib import Path

import click
import numpy as np

from ..errors import PrtkitError
from .params import FiniteFloat, OUTPUT_FILE

__all__ = ["COMMANDS", "params_group", "wrinkle_drive_options"]

#: Keyframes of the skinned forehead's animation in the viewer payload (`prtkit view wrinkles.prtp
#: --amplitude-from compression`); the page blends linearly between them.
DEFORM_FRAMES = 16


def wrinkle_drive_options(command):
    """The options of a `prtkit.render.params.WrinkleDrive` (--phase, --phase-scale, --phase-offset,
    --amplitude-from), handed to `command` as one argument, `drive` (used by `params render` and `view`)."""

    @functools.wraps(command)
    def run(*args, phase, phase_scale, phase_offset, amplitude_from, **kwargs):
        from ..render.params import WrinkleDrive

        if phase not in ("height", "uv:u", "uv:v"):
            if not phase.endswith(".npy"):
                raise click.BadParameter(f"expected height, uv:u, uv:v or FILE.npy, got {phase!r}",
                                         param_hint="--phase")
            if not Path(phase).is_file():
                raise click.BadParameter(f"{phase}: no such file", param_hint="--phase")
        return command(*args, drive=WrinkleDrive(phase, phase_scale, phase_offset, amplitude_from), **kwargs)

    options = [
        click.option("--phase", default="height", show_default=True,
                     help="Wrinkles: the coordinate across the wrinkles: height (up the forehead, 0..1), uv:u or "
                          "uv:v (the forehead's texture coordinates), or a painted per-vertex attribute "
                          "(FILE.npy, values in [0, 1]); phase = (coordinate x scale + offset) mod 1."),
        click.option("--phase-scale", type=FiniteFloat(), default=None,
                     help="Wrinkles: wrinkles per unit of the --phase coordinate [default: --wrinkles, or 1 for "
                          "a painted FILE.npy]."),
        click.option("--phase-offset", type=FiniteFloat(), default=0.0, show_default=True,
                     help="Wrinkles: added to the phase (shifts the wrinkles across)."),
        click.option("--amplitude-from", type=click.Choice(["time", "compression"]), default="time",
                     show_default=True,
                     help="Wrinkles: the amplitude from the time curve (deepening and relaxing) times a falloff, "
                          "or from how much the skinned forehead compresses locally while its brow is raised."),
    ]
    for option in reversed(options):
        run = option(run)
    return run


@click.group("params")
def params_group():
    """Parameterised models: transfer made at render time from per-sample parameters (docs/params.md)."""


def _range(text: str, option: str) -> tuple[float, float]:
    try:
        lo, hi = (float(x) for x in text.split(","))
    except ValueError:
        raise click.BadParameter(f"expected MIN,MAX, got {text!r}", param_hint=option) from None
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo < hi):
        raise click.BadParameter(f"expected 0 < MIN < MAX, got {text!r}", param_hint=option)
    return lo, hi


@params_group.command("translucency")
@click.option("-o", "--output", type=OUTPUT_FILE, required=True, help="The model (.prtp).")
@click.option("--material", default="skin1", show_default=True,
              help="A subsurface material: a name of Jensen's table (skin1, marble, ...; docs/subsurface.md).")
@click.option("--order", type=click.IntRange(2, 8), default=6, show_default=True, help="SH order of the lobes.")
@click.option("--thickness-range", default="0.05,20", show_default=True, help="MIN,MAX slab thickness, mm.")
@click.option("--thicknesses", type=click.IntRange(2, 256), default=24, show_default=True,
              help="Slabs on the log-spaced thickness grid.")
@click.option("--photons", type=click.IntRange(100, 10 ** 8), default=20000, show_default=True,
              help="Photons per slab, incident cosine and channel.")
@click.option("--cosines", type=click.IntRange(2, 64), default=16, show_default=True,
              help="Gauss-Legendre incident cosines per slab.")
@click.option("--adhoc", is_flag=True, help="Write the ad-hoc model (clamped cosines, exp(-sigma_tr d)) instead.")
@click.option("--compare/--no-compare", default=True, show_default=True,
              help="Measure both models against a new simulation between the grid's thicknesses.")
@click.option("--seed", type=int, default=0, show_default=True)
def translucency_cmd(output, material, order, thickness_range, thicknesses, photons, cosines, adhoc, compare, seed):
    """Fit the translucency model (thickness -> front and back ZH lobes) to Monte Carlo slab simulations."""
    from ..params.paramfile import save_params
    from ..params.translucency import TranslucencySettings, adhoc_model, compare_models, fit_translucency

    s = TranslucencySettings(material=material, order=order, thickness_range=_range(thickness_range,
                                                                                    "--thickness-range"),
                             thicknesses=thicknesses, cosines=cosines, photons=photons, seed=seed).check()
    fitted = fit_translucency(s, show_progress=True)
    d = fitted.thickness_mm
    model = adhoc_model(material, order, d) if adhoc else fitted
    if compare:
        mid = np.sqrt(d[1:] * d[:-1])
        r = compare_models([fitted, adhoc_model(material, order, mid)], material, mid, cosines, photons, seed + 1)
        model.metadata["errors"] = {k: v[0] for k, v in r.items()}
        for k, (e, _) in r.items():
            click.echo(f"{k:32s} relative L2 error {e:.4f} against simulated transport between the grid's "
                       "thicknesses")
        click.echo(f"the fitted model is {r['ad-hoc'][0] / r['fitted'][0]:.1f}x closer than the ad-hoc one")
    save_params(output, model)
    click.echo(f"wrote {output} ({model.kind}, {len(d)} thicknesses {d[0]:g}..{d[-1]:g} mm, order {order})")


@params_group.command("wrinkles")
@click.option("-o", "--output", type=OUTPUT_FILE, required=True, help="The texture (.prtp).")
@click.option("--amplitudes", type=click.IntRange(2, 1024), default=64, show_default=True,
              help="Simulated amplitudes.")
@click.option("--phases", type=click.IntRange(2, 4096), default=255, show_default=True, help="Simulated phases.")
@click.option("--texture", type=click.IntRange(2, 256), default=32, show_default=True,
              help="Texels per side of the (phase, amplitude) texture.")
@click.option("--amplitude-max", type=FiniteFloat(0.0, 1.0, min_open=True, unit="wavelengths"), default=0.3,
              show_default=True, help="Deepest furrow, in wavelengths.")
@click.option("--rays", type=click.IntRange(16, 65536), default=256, show_default=True, help="Bake rays.")
@click.option("--mode", type=click.Choice(["shadowed", "interreflected"]), default="interreflected",
              show_default=True)
@click.option("--max-iter", type=click.IntRange(1, 10 ** 6), default=600, show_default=True,
              help="NLCG iterations.")
@click.option("--smooth", type=FiniteFloat(0.0, unit="weight"), default=1e-2, show_default=True,
              help="Weight of the smoothness term between neighbouring texels (docs/params.md, eq. 3).")
@click.option("--held-out", type=click.IntRange(0, 256), default=4, show_default=True,
              help="Also simulate this many amplitudes between the simulated ones (at phases between them) and "
                   "print the fit's error there.")
@click.option("--seed", type=int, default=0, show_default=True)
def wrinkles_cmd(output, amplitudes, phases, texture, amplitude_max, rays, mode, max_iter, smooth, held_out, seed):
    """Simulate the canonical furrow with the baker and fit the (phase, amplitude) lobe texture by NLCG."""
    from ..params.paramfile import save_params
    from ..params.wrinkles import (WrinkleSettings, fit_wrinkle_texture, grid_amplitudes, grid_phases,
                                   relative_rms, simulate_wrinkles)

    s = WrinkleSettings(amplitudes=amplitudes, phases=phases, texture=(texture, texture),
                        amplitude_max=amplitude_max, rays=rays, mode=mode, max_iter=max_iter, smooth=smooth,
                        seed=seed).check()
    ph, am = grid_phases(phases), grid_amplitudes(amplitudes, amplitude_max)
    T = simulate_wrinkles(ph, am, s, show_progress=True)
    tex = fit_wrinkle_texture(T, ph, am, s, show_progress=True)
    m = tex.metadata
    click.echo(f"fit: {m['unknowns']} unknowns, {m['nlcg']['iterations']} NLCG iterations, {m['fit_seconds']} s; "
               f"relative RMS over the simulated grid {m['error_grid']:.4f} (DC + linear alone "
               f"{m['error_linear_only']:.4f})")
    if held_out:
        mids = 0.5 * (am[:-1] + am[1:])
        ho_am = mids[np.linspace(0, len(mids) - 1, min(held_out, len(mids))).round().astype(int)]
        ho_ph = (np.arange(phases) + 0.5) / phases
        T_ho = simulate_wrinkles(ho_ph, ho_am, s, show_progress=True)
        P, A = np.meshgrid(ho_ph, ho_am)
        err = relative_rms(T_ho.reshape(-1, s.order ** 2), tex.transfer(P.ravel(), A.ravel()))
        m["error_held_out"] = err
        click.echo(f"held out ({len(ho_am)} amplitudes x {phases} phases between the simulated): relative RMS "
                   f"{err:.4f}")
    save_params(output, tex)
    click.echo(f"wrote {output}")


def _mesh(spec: str):
    """(vertices, faces) of --mesh: bunny, leaf or a mesh file (outward faces)."""
    from ..render.params import leaf_mesh

    if spec == "bunny":
        from ..scene.demo import load_bundled_bunny

        v, f = load_bundled_bunny()
        return np.asarray(v, np.float64), np.asarray(f, np.int64)[:, ::-1].copy()     # it winds inward
    if spec == "leaf":
        return leaf_mesh()
    p = Path(spec)
    if not p.exists():
        raise click.BadParameter(f"{spec!r} is not bunny, leaf or a mesh file", param_hint="--mesh")
    import trimesh

    m = trimesh.load(p, force="mesh")
    m.fix_normals()
    return np.asarray(m.vertices, np.float64), np.asarray(m.faces, np.int64)


def _frames_images(frames, exposure):
    from ..render.tonemap import auto_exposure, to_uint8, tonemap

    if exposure is None:
        exposure = min(auto_exposure(i, a) for i, a in frames if a.any())
    return [to_uint8(tonemap(i, exposure, "filmic")) for i, _ in frames]


@params_group.command("render")
@click.argument("model_file", type=click.Path(exists=True, dir_okay=False, path_type=Path))
@click.option("-o", "--output", type=OUTPUT_FILE, required=True, help=".png, or .gif/.webp with --frames.")
@click.option("--mesh", default="bunny", show_default=True,
              help="Translucency: bunny, leaf or a mesh file (its inward ray distance is the thickness).")
@click.option("--mm-per-unit", type=FiniteFloat(0.0, min_open=True, unit="mm"), default=None,
              help="Translucency: millimetres per scene unit (default: bunny 1000, leaf 100, files 1).")
@click.option("--thickness-scale", type=FiniteFloat(0.0, min_open=True), default=1.0, show_default=True,
              help="Translucency: multiplies every thickness (the viewer's slider).")
@click.option("--thickness", "thickness_file", type=click.Path(exists=True, dir_okay=False, path_type=Path),
              default=None, help="Translucency: a painted thickness per vertex (.npy, mm) instead of ray casting.")
@click.option("--amplitude", type=FiniteFloat(unit="wavelengths"), default=None,
              help="Wrinkles: one amplitude (default: the time curve over --frames, or its deepest).")
@click.option("--wrinkles", "n_wrinkles", type=click.IntRange(1, 64), default=6, show_default=True,
              help="Wrinkles across the forehead.")
@click.option("--frames", type=click.IntRange(1, 600), default=None,
              help="Frames of an animation: wrinkles deepening and relaxing under a turning light, or the "
                   "back light going round the translucent mesh.")
@click.option("--camera", default="0,10", show_default=True, help="az,el of the orbit camera.")
@click.option("--width", type=click.IntRange(16, 8192), default=480, show_default=True)
@click.option("--height", type=click.IntRange(16, 8192), default=480, show_default=True)
@click.option("--spp", type=click.IntRange(1, 64), default=4, show_default=True)
@click.option("--fps", type=FiniteFloat(0.0, min_open=True), default=12.0, show_default=True)
@wrinkle_drive_options
def render_cmd(model_file, output, mesh, mm_per_unit, thickness_scale, thickness_file, amplitude, n_wrinkles,
               frames, camera, width, height, spp, fps, drive):
    """Render a .prtp model on the CPU: a translucent mesh lit from behind, or wrinkles on a forehead."""
    from ..params.paramfile import load_params
    from ..params.translucency import TranslucencyModel
    from ..render.output import save_render, write_png
    from ..render.turntable import ANIMATION_SUFFIXES, save_animation

    suffix = output.suffix.lower()
    if frames and suffix not in ANIMATION_SUFFIXES:
        raise click.BadParameter("an animation is written as .gif or .webp", param_hint="--output")
    if not frames and suffix != ".png":
        raise click.BadParameter("an image is written as .png (use --frames N for .gif/.webp)",
                                 param_hint="--output")
    try:
        az, el = (float(x) for x in camera.split(","))
    except ValueError:
        raise click.BadParameter(f"expected az,el, got {camera!r}", param_hint="--camera") from None
    model = load_params(model_file)
    if isinstance(model, TranslucencyModel):
        imgs = _render_translucent(model, mesh, mm_per_unit, thickness_scale, thickness_file, frames or 1, az, el,
                                   width, height, spp)
    else:
        if amplitude is not None and not 0 <= amplitude <= model.amplitude_max:
            raise click.BadParameter(f"{amplitude:g} is outside the texture's range [0, {model.amplitude_max:g}]",
                                     param_hint="--amplitude")
        if amplitude is not None and drive.amplitude_from == "compression":
            raise click.BadParameter("--amplitude and --amplitude-from compression exclude each other",
                                     param_hint="--amplitude")
        imgs = _render_wrinkles(model, amplitude, n_wrinkles, frames or 1, az, el, width, height, spp, drive)
    rgb8 = _frames_images(imgs, None)
    if frames:
        save_animation(output, rgb8, fps)
    else:
        write_png(output, rgb8[0], imgs[0][1])
    click.echo(f"wrote {output}")


def translucent_inputs(mesh, mm_per_unit, thickness_file):
    """(vertices, faces, normals, thickness (V,) mm at scale 1) of --mesh / --mm-per-unit / --thickness (shared
    by `prtkit params render` and `prtkit view X.prtp`)."""
    from ..params.thickness import inward_thickness
    from ..render.params import vertex_normals

    v, f = _mesh(mesh)
    scale = mm_per_unit or {"bunny": 1000.0, "leaf": 100.0}.get(mesh, 1.0)
    n = vertex_normals(v, f)
    if thickness_file is not None:
        d = np.load(thickness_file).astype(np.float64).ravel()
        if d.shape != (len(v),):
            raise click.BadParameter(f"{thickness_file}: {d.size} values for {len(v)} vertices",
                                     param_hint="--thickness")
        if not np.all(np.isfinite(d)) or d.min() < 0:
            raise click.BadParameter(f"{thickness_file}: thickness must be finite and >= 0 mm",
                                     param_hint="--thickness")
    else:
        d = inward_thickness(v, f, v, n, rays=9) * scale
    return v, f, n, d


def view_direction(cam, bounds) -> np.ndarray:
    """Unit vector from the mesh's centre to the camera."""
    d = cam.eye - np.asarray(bounds).mean(0)
    return d / np.linalg.norm(d)


def params_view_payload(model_file, mesh, mm_per_unit, thickness_file, n_wrinkles, probes: list, az=0.0, el=10.0,
                        drive=None):
    """The viewer payload of `prtkit view X.prtp` (prtkit.viewer.payload_params): the scene `prtkit params render`
    draws (mesh, thickness or phase, the demo's light first, then `probes`), for the sliders of the page; with
    `drive` (a WrinkleDrive) amplitude_from "compression", the skinned forehead's posed vertices and compression
    amplitudes at DEFORM_FRAMES keyframes of its animation."""
    from ..params.paramfile import load_params
    from ..params.translucency import TranslucencyModel
    from ..render.camera import orbit
    from ..render.params import WRINKLE_ALBEDO, WrinkleDrive, back_light, posed_wrinkles, wrinkle_light, \
        wrinkle_scene
    from ..viewer.payload_params import build_params_payload

    model = load_params(model_file)
    name = Path(model_file).name
    if isinstance(model, TranslucencyModel):
        v, f, n, d = translucent_inputs(mesh, mm_per_unit, thickness_file)
        bounds = np.stack([v.min(0), v.max(0)])
        light = back_light(view_direction(orbit(az, el, bounds=bounds), bounds), model.order)
        demo = {"id": "backlight", "label": "cone light behind the mesh", "sh": light}
        return build_params_payload(model, v, f, n, [demo, *probes], thickness_mm=d, camera=(az, el), name=name)
    sc = wrinkle_scene(n_wrinkles, drive or WrinkleDrive())
    demo = {"id": "above", "label": "cone light above the forehead", "sh": wrinkle_light(0.0, model.order)}
    deform = None
    if sc.rig is not None:
        posed = [posed_wrinkles(sc, k / DEFORM_FRAMES, model.amplitude_max) for k in range(DEFORM_FRAMES)]
        deform = {"positions": np.stack([p for p, _ in posed]), "amplitude": np.stack([a for _, a in posed])}
    return build_params_payload(model, sc.vertices, sc.faces, sc.normals, [demo, *probes], tangents=sc.tangents,
                                phase=sc.phase, falloff=sc.falloff, albedo=WRINKLE_ALBEDO, camera=(az, el),
                                name=name, deform=deform)


def _render_translucent(model, mesh, mm_per_unit, thickness_scale, thickness_file, n_frames, az, el, w, h, spp):
    from ..render.camera import orbit
    from ..render.params import back_light, render_samples, translucent_radiance

    v, f, n, d = translucent_inputs(mesh, mm_per_unit, thickness_file)
    d = d * thickness_scale
    bounds = np.stack([v.min(0), v.max(0)])
    cam = orbit(az, el, bounds=bounds, width=w, height=h)
    view_dir = view_direction(cam, bounds)
    out = []
    for k in range(n_frames):
        # the light sits behind the mesh, opposite the camera, turning round it over the frames
        L = back_light(view_dir, model.order, 2 * np.pi * k / n_frames)
        out.append(render_samples(v, f, translucent_radiance(model, n, d, L), cam, spp))
    return out


def _render_wrinkles(tex, amplitude, n_wrinkles, n_frames, az, el, w, h, spp, drive=None):
    from ..render.camera import orbit
    from ..render.params import WRINKLE_ALBEDO, WrinkleDrive, breathing, posed_wrinkles, render_samples, \
        wrinkle_light, wrinkle_radiance, wrinkle_scene

    sc = wrinkle_scene(n_wrinkles, drive or WrinkleDrive())
    v = sc.vertices
    cam = orbit(az, el, bounds=np.stack([v.min(0), v.max(0)]), width=w, height=h)
    out = []
    for k in range(n_frames):
        if sc.rig is not None:
            # the skinned forehead: its brow raised and let down over the frames (one image: raised the most)
            v, A = posed_wrinkles(sc, k / n_frames if n_frames > 1 else 0.5, tex.amplitude_max)
        else:
            A = amplitude if amplitude is not None else (tex.amplitude_max if n_frames == 1
                                                         else breathing(k / n_frames, tex.amplitude_max))
            A = A * sc.falloff
        L = wrinkle_light(2 * np.pi * k / n_frames, tex.order)         # turning above the forehead
        rad = wrinkle_radiance(tex, sc.phase, A, sc.normals, sc.tangents, L, albedo=WRINKLE_ALBEDO)
        out.append(render_samples(v, sc.faces, rad, cam, spp))
    return out


COMMANDS = [params_group]
