"""`prtkit sh`: project light probes onto SH and preview the result (docs/lighting.md, "Command line")."""

from __future__ import annotations

from pathlib import Path

import click
import numpy as np

from .._util import progress
from ..errors import PrtkitError
from ..sh import MAX_ORDER, irradiance_from_radiance
from .params import FINITE, FiniteFloat, OUTPUT_FILE

__all__ = ["COMMANDS", "sh"]

_WINDOWS = ("none", "auto", "hanning", "lanczos")


def _resolve_probe(probe: str) -> Path:
    """A probe file path, or the name of a bundled probe ('uffizi', 'grace') when no such file exists."""
    from ..lighting import BUNDLED_PROBES, bundled_probe

    p = Path(probe)
    if not p.exists() and probe in BUNDLED_PROBES:
        return bundled_probe(probe)
    if not p.is_file():
        raise PrtkitError(f"{probe}: no such probe file (bundled probes: {', '.join(BUNDLED_PROBES)})")
    return p


@click.group()
def sh() -> None:
    """Spherical-harmonic lighting: project probes, make analytic lights, preview coefficients."""


@sh.command("project", short_help="Project a light probe onto SH coefficients (JSON).")
@click.argument("probe")
@click.option("--order", "-n", type=click.IntRange(1, MAX_ORDER), default=3, show_default=True,
              help="Number of SH bands (order 3 = 9 coefficients).")
@click.option("--window", type=click.Choice(_WINDOWS), default="none", show_default=True,
              help="Ringing window applied after projection.")
@click.option("--window-width", type=FINITE, default=None, help="Window width (default: the window's own).")
@click.option("--layout", type=click.Choice(("auto", "equirect", "cross", "cube", "angular")), default="auto",
              show_default=True, help="Probe layout; auto: DDS cube, else 2:1 equirect, 1:1 angular, 4:3/3:4 cross.")
@click.option("--output", "-o", type=OUTPUT_FILE, required=True,
              help="Coefficients JSON file to write (prtkit.sh format).")
@click.option("--max-pixels", type=click.IntRange(min=1), default=None,
              help="Refuse larger images before decoding [default: PRTKIT_MAX_PIXELS, else 8192 x 8192].")
@click.option("--downsample", type=click.IntRange(min=1), default=1, show_default=True,
              help="Box-filter the probe by this factor (solid-angle weighted) before projecting: a quarter of "
                   "the work per halving; SH of low order barely change.")
@click.option("--quiet", "-q", is_flag=True, help="Do not print the coefficient table.")
def project_cmd(probe: str, order: int, window: str, window_width: float | None, layout: str, output: Path,
                max_pixels: int | None, downsample: int, quiet: bool) -> None:
    """Project a light probe (.hdr, .exr, .pfm, .png, .dds, .float) or a bundled probe name onto SH."""
    from ..io.coeffs import save_coeffs
    from ..lighting import load_probe, project_probe, sh_minimum
    from ..lighting.probe import apply_window

    path = _resolve_probe(probe)
    p = load_probe(path, layout=layout, max_pixels=max_pixels).downsampled(downsample)
    with progress(p.n_pixels, "projecting", "px") as bar:
        coeffs = project_probe(p, order, progress_bar=bar)
    min_before = sh_minimum(coeffs)
    info = {"kind": "none"}
    if window != "none":
        coeffs, info = apply_window(coeffs, window, window_width)
    min_after = sh_minimum(coeffs)
    meta = {"source": str(path), "layout": p.layout, "window": info.get("kind", window)}
    if downsample > 1:
        meta["downsample"] = downsample
    if info.get("width") is not None:
        meta["window_width"] = float(info["width"])
    save_coeffs(output, coeffs, **meta)
    if not quiet:
        click.echo(f"{path.name}: {p.layout} {' x '.join(map(str, p.pixels.shape[:-1]))}, order {order}, "
                   f"window {meta['window']}")
        click.echo(f"{'l':>3} {'m':>3} {'R':>12} {'G':>12} {'B':>12}")
        i = 0
        for l in range(order):
            for m in range(-l, l + 1):
                r, g, b = coeffs[i]
                click.echo(f"{l:>3} {m:>3} {r:>12.6f} {g:>12.6f} {b:>12.6f}")
                i += 1
    rgb = lambda v: " ".join(f"{x:.6g}" for x in v)  # noqa: E731
    if window != "none":
        click.echo(f"reconstruction minimum (R G B): {rgb(min_before)} before window, {rgb(min_after)} after")
    else:
        click.echo(f"reconstruction minimum (R G B): {rgb(min_after)}")
    click.echo(f"wrote {output}")


def _exposure(images: list[np.ndarray]) -> float:
    """Exposure putting the 99th percentile of luminance at 0.9 (before sRGB): keeps highlights, shows the rest."""
    lum = np.concatenate([(im @ np.array([0.2126, 0.7152, 0.0722])).ravel() for im in images])
    lum = lum[np.isfinite(lum) & (lum > 0)]
    if lum.size == 0:
        return 1.0
    return float(0.9 / max(np.percentile(lum, 99.0), 1e-12))


def _label(text: str, width: int, height: int = 18) -> np.ndarray:
    """A dark strip with white text, as linear float (height, width, 3)."""
    from PIL import Image, ImageDraw

    strip = Image.new("RGB", (width, height), (24, 24, 24))
    ImageDraw.Draw(strip).text((4, 3), text, fill=(255, 255, 255))
    from ..io.images import srgb_to_linear

    return srgb_to_linear(np.asarray(strip, dtype=np.float32) / 255.0)


@sh.command("preview", short_help="Picture: probe, its SH reconstruction and irradiance.")
@click.argument("coeffs_file", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--probe", default=None, help="Source probe to show beside the reconstruction "
              "(default: the file's 'source', when it exists).")
@click.option("--layout", type=click.Choice(("auto", "equirect", "cross", "cube", "angular")), default="auto",
              show_default=True)
@click.option("--width", type=click.IntRange(16, 8192), default=256, show_default=True,
              help="Width of each equirect panel (height = width / 2).")
@click.option("--exposure", type=FINITE, default=None, help="Linear exposure (default: chosen from the data).")
@click.option("--output", "-o", type=OUTPUT_FILE, required=True,
              help="Picture to write (.png, .jpg; or .exr/.hdr for the raw panels).")
def preview_cmd(coeffs_file: Path, probe: str | None, layout: str, width: int, exposure: float | None,
                output: Path) -> None:
    """Picture of the probe, its order-N reconstruction and the irradiance it gives, side by side."""
    from ..io.coeffs import load_coeffs
    from ..io.images import save_image
    from ..lighting import load_probe, sh_to_equirect

    coeffs, meta = load_coeffs(coeffs_file)
    if meta.get("quantity", "radiance") != "radiance":
        raise PrtkitError(f"{coeffs_file}: preview needs radiance coefficients, file holds {meta['quantity']}")
    order = meta["order"]
    height = width // 2
    panels, labels = [], []
    src = probe if probe is not None else meta.get("source")
    if src is not None:
        if probe is not None or Path(src).is_file():
            p = load_probe(_resolve_probe(src), layout=layout)
            panels.append(p.to_equirect(width, height))
            labels.append(f"probe: {Path(src).name}")
    panels.append(sh_to_equirect(coeffs, width, height))
    labels.append(f"SH order {order} reconstruction")
    panels.append(sh_to_equirect(irradiance_from_radiance(coeffs), width, height) / np.pi)
    labels.append("irradiance / pi")
    if exposure is None:
        exposure = _exposure(panels)
    if not np.isfinite(exposure) or exposure <= 0:
        raise PrtkitError(f"--exposure must be a positive number, got {exposure}")
    hdr_out = output.suffix.lower() in (".exr", ".hdr", ".pfm")
    gap = np.zeros((height + (0 if hdr_out else 18), 4, 3), np.float32)
    cols = []
    for img, text in zip(panels, labels):
        img = np.maximum(img, 0.0)
        col = img if hdr_out else np.concatenate([_label(text, width), np.clip(img * exposure, 0.0, 1.0)], axis=0)
        cols += [col, gap]
    save_image(output, np.concatenate(cols[:-1], axis=1))
    click.echo(f"wrote {output} ({', '.join(labels)}; exposure {exposure:.4g})")


@sh.command("light", short_help="SH coefficients of an analytic light (JSON).")
@click.argument("kind", type=click.Choice(("directional", "cone", "hemisphere", "spherical")))
@click.option("--order", "-n", type=click.IntRange(1, MAX_ORDER), default=3, show_default=True)
@click.option("--direction", type=FINITE, nargs=3, default=(0.0, 1.0, 0.0), show_default=True,
              help="Towards the light (directional, cone) or the sky's zenith (hemisphere).")
@click.option("--color", type=FINITE, nargs=3, default=(1.0, 1.0, 1.0), show_default=True)
@click.option("--angle", type=FiniteFloat(0.0, 180.0, unit="degrees"), default=10.0, show_default=True,
              help="Cone half-angle in degrees.")
@click.option("--sky", type=FINITE, nargs=3, default=(1.0, 1.0, 1.0), show_default=True)
@click.option("--ground", type=FINITE, nargs=3, default=(0.0, 0.0, 0.0), show_default=True)
@click.option("--position", type=FINITE, nargs=3, default=(0.0, 10.0, 0.0), show_default=True,
              help="Centre of the spherical light, relative to the lit point.")
@click.option("--radius", type=FiniteFloat(0.0, min_open=True), default=1.0, show_default=True,
              help="Radius of the spherical light.")
@click.option("--normalization", type=click.Choice(("exit", "d3dx", "none")), default="exit", show_default=True,
              help="cone/hemisphere: exit = unit light gives exit radiance 1 on a white diffuse surface facing it.")
@click.option("--output", "-o", type=OUTPUT_FILE, required=True)
def light_cmd(kind, order, direction, color, angle, sky, ground, position, radius, normalization, output) -> None:
    """Write the SH coefficients of an analytic light (as DirectXMath's XMSHEval*Light)."""
    from ..io.coeffs import save_coeffs
    from ..lighting import cone_light, directional_light, hemisphere_light, spherical_light

    if kind == "directional":
        c, meta = directional_light(direction, color, order), {"direction": list(direction), "color": list(color)}
    elif kind == "cone":
        c = cone_light(direction, np.radians(angle), color, order, normalization)
        meta = {"direction": list(direction), "angle_deg": angle, "color": list(color)}
    elif kind == "hemisphere":
        c = hemisphere_light(direction, sky, ground, order, normalization)
        meta = {"direction": list(direction), "sky": list(sky), "ground": list(ground)}
    else:
        c = spherical_light(position, radius, color, order)
        meta = {"position": list(position), "radius": radius, "color": list(color)}
    save_coeffs(output, c, source=f"analytic:{kind}", light=meta,
                normalization=normalization if kind in ("cone", "hemisphere") else
                ("exit" if kind == "directional" else "none"))
    click.echo(f"wrote {output} ({kind} light, order {order})")


COMMANDS = [sh]
