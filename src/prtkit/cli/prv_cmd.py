"""`prtkit volume fit`: a parameterised radiance volume (.prv) from volume samples (.vol); `prtkit info`,
`prtkit volume export` and the top-level `prtkit export --json` (`export_volume`, called by cli/view_cmd.py) on
.prv (docs/prv.md). The commands join the `volume` group (cli/volume_cmd.py)."""

from __future__ import annotations

from pathlib import Path

import click
import numpy as np

from ..errors import PrtkitError

__all__ = ["COMMANDS", "fit_cmd", "describe_prv", "load_any_volume", "export_volume"]


def _slice(text):
    if text is None:
        return None
    t = str(text).replace(" ", "")
    if not t.lower().startswith("y="):
        raise click.BadParameter(f"expected y=H (a horizontal slice), got {text!r}", param_hint="--slice")
    try:
        return float(t[2:])
    except ValueError:
        raise click.BadParameter(f"expected y=H with a number H, got {text!r}", param_hint="--slice") from None


def _pca(text):
    if text is None:
        return None
    try:
        k, n = (int(x) for x in str(text).split(","))
    except ValueError:
        raise click.BadParameter(f"expected K,N (clusters, vectors), got {text!r}", param_hint="--pca") from None
    return k, n


@click.command("fit")
@click.argument("samples", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--output", "-o", type=click.Path(dir_okay=False, path_type=Path), required=True,
              help="The .prv file to write.")
@click.option("--levels", type=int, default=3, show_default=True, help="B-spline levels (cells halve per level).")
@click.option("--coarse", type=float, default=4.0, show_default=True,
              help="Coarse cell size in probe spacings.")
@click.option("--threshold", type=float, default=0.01, show_default=True,
              help="Relative residual above which finer control points are stored.")
@click.option("--slice", "slice_spec", default=None, metavar="y=H", help="Encode only the slice y = H plus the "
              "derivative out of it.")
@click.option("--luma-fine", is_flag=True, help="Finer levels store luminance only (chroma stays coarse).")
@click.option("--pca", "pca_spec", default=None, metavar="K,N", help="CPCA of the control points: K clusters, "
              "N vectors.")
@click.option("--pca-basis", type=click.Choice(["control_points", "samples"]), default="control_points",
              show_default=True, help="Fit the CPCA bases to the control points, or to the probes' transfer in the "
              "irradiance metric (docs/prv.md).")
@click.option("--order-out", type=int, default=None, help="Keep the incident radiance up to this SH order.")
@click.option("--half", is_flag=True, help="Store coefficients as float16.")
@click.option("--holdout", type=float, default=0.0, show_default=True,
              help="Fraction of the probes held out of the fit to report its error between probes.")
@click.option("--quiet", "-q", is_flag=True, help="No progress bar, no summary.")
def fit_cmd(samples, output, levels, coarse, threshold, slice_spec, luma_fine, pca_spec, pca_basis, order_out, half,
            holdout, quiet):
    """Fit a parameterised radiance volume (multi-level quadratic B-splines) to the volume samples SAMPLES."""
    from ..volume.prv import PRVSettings, fit_prv, transfer_error
    from ..volume.prv.store import save_prv
    from ..volume.store import load_volume

    if output.suffix.lower() != ".prv":
        raise PrtkitError(f"{output}: the output file must end in .prv")
    if not 0.0 <= holdout < 0.9:
        raise click.BadParameter(f"must be in [0, 0.9), got {holdout}", param_hint="--holdout")
    s = PRVSettings(levels=levels, coarse=coarse, threshold=threshold, slice_y=_slice(slice_spec),
                    luma_fine=luma_fine, pca=_pca(pca_spec), pca_basis=pca_basis, order_out=order_out,
                    precision="float16" if half else "float32")
    vol = load_volume(samples)
    vs = vol.samples
    held = None
    if holdout > 0:
        from dataclasses import replace

        rng = np.random.default_rng(0)
        out = rng.random(vs.n) < holdout
        held = np.flatnonzero(out & vs.valid)
        vs = replace(vs, valid=vs.valid & ~out)
    prv = fit_prv(vs, s, progress=not quiet)
    path = save_prv(output, prv)
    if not quiet:
        m = prv.metadata
        click.echo(f"fitted {m['samples']:,} probes: {len(prv.levels)} level(s), control points "
                   f"{', '.join(f'{n:,}' for n in m['control_points'])}, {prv.nbytes / 1e3:,.1f} kB "
                   f"({vol.samples.transfer.nbytes / max(prv.nbytes, 1):.1f}x smaller than the samples) in "
                   f"{m['fit_seconds']:.2f} s")
        click.echo(f"fit error (relative RMS transfer at the fitted probes): {100 * m['fit_error']:.3f}%")
        if held is not None and len(held):
            T = vol.samples.transfer[held][:, :, :prv.order_out ** 2]
            e = transfer_error(prv, vol.samples.positions[held], T)
            click.echo(f"held-out error ({len(held):,} probes): {100 * e:.3f}%")
        click.echo(f"wrote {path} ({path.stat().st_size / 1e6:.2f} MB)")


def load_any_volume(path):
    """A .prv (PRV) or .vol (Volume) file, by suffix: both answer radiance_at / gradient_at for render/dynamic."""
    if Path(path).suffix.lower() == ".prv":
        from ..volume.prv.store import load_prv

        return load_prv(path)
    from ..volume.store import load_volume

    return load_volume(path)


def describe_prv(path: Path) -> list[str]:
    """Lines of `prtkit info` for a .prv file."""
    from ..volume.prv.store import load_prv

    prv = load_prv(path)
    m = prv.metadata
    out = [f"file          {path} ({path.stat().st_size / 2 ** 20:.2f} MiB)",
           "format        .prv (parameterised radiance volume: multi-level quadratic B-splines of transfer)",
           f"orders        light {prv.order_in} -> incident radiance {prv.order_out}",
           f"channels      {prv.channels} ({'RGB' if prv.channels == 3 else 'mono'})",
           f"bounds        {np.round(prv.bounds[0], 4).tolist()} .. {np.round(prv.bounds[1], 4).tolist()} "
           "(queries clamp to it)"]
    if prv.slice_y is not None:
        out.append(f"slice         y = {prv.slice_y:g}, derivative out of the slice, slab +-{prv.slab:g}")
    for i, lv in enumerate(prv.levels):
        g = lv.grid
        kind = ("sparse" if lv.active is not None else "dense") + (", luminance" if lv.luma else "") + \
            (f", PCA {lv.pca.means.shape[0]} x {lv.pca.weights.shape[1]}" if lv.pca is not None else "")
        out.append(f"level {i}       cells {' x '.join(str(c) for c in g.cells)} of "
                   f"{', '.join(f'{x:.4g}' for x in g.cell)}: {lv.rows:,} of {g.n:,} control points ({kind}), "
                   f"{lv.nbytes / 1e3:,.1f} kB")
    out.append(f"bytes         {prv.nbytes:,} ({prv.nbytes / 2 ** 20:.2f} MiB)")
    if "fit_error" in m:
        out.append(f"fit error     {100 * m['fit_error']:.3f}% (relative RMS transfer at {m.get('samples', 0):,} probes)")
    return out


def export_volume(path: Path, json_out, lighting, transfer: bool, refused=()):
    """`prtkit export X.prv --json out.json` (or a .vol): the volume lit by --lighting (a bundled probe, 'sky' or
    an image, projected at the volume's light order) as the JSON of `prtkit volume export` (docs/prv.md).
    `refused`: the export options given that do not apply to a volume (one line naming them)."""
    from .view_cmd import resolve_lighting

    suffix = path.suffix.lower()
    if suffix not in (".prv", ".vol"):
        raise PrtkitError(f"--json{' and --transfer' if transfer else ''}: {path} is not a volume (.prv or .vol)")
    if refused:
        raise PrtkitError(f"{path}: a volume exports as --json only ({', '.join(refused)} are for bakes)")
    if json_out is None:
        raise PrtkitError(f"{path}: nothing to export: give --json OUT.json")
    if transfer and suffix != ".prv":
        raise PrtkitError(f"--transfer: {path} is a probe volume; its JSON is always lit (a .prv can be unlit)")
    vol = load_any_volume(path)
    order_in = vol.order_in if suffix == ".prv" else vol.samples.order_in
    name, light = (None, None) if transfer else resolve_lighting(lighting or "uffizi", order_in, "none")
    if suffix == ".prv":
        from ..volume.prv.export import export_prv_json

        out = export_prv_json(vol, light, json_out, transfer=transfer)
        what = f"{len(vol.levels)} B-spline level(s), {sum(lv.rows for lv in vol.levels):,} control points"
    else:
        from ..volume.export import volume_to_json

        out = volume_to_json(vol, light, json_out)
        what = f"{vol.samples.n:,} probes"
    click.echo(f"prtkit export: {out} ({what}, {'transfer' if transfer else f'lit by {name}'})")


COMMANDS: list = []    # `fit` joins the volume group (cli/volume_cmd.py)
