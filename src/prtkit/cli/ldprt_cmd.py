"""`prtkit ldprt`: fit local deformable PRT (zonal-harmonic lobes) to a bake (docs/ldprt.md)."""

from __future__ import annotations

from pathlib import Path

import click

from ..errors import PrtkitError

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
            return "header" in z.files and json.loads(bytes(z["header"]).decode()).get("format") == "prtkit.ldprt"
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
@click.option("-o", "--output", required=True, type=click.Path(dir_okay=False, path_type=Path),
              help="The .ldprt file to write.")
@click.option("--lobes", "-N", default=1, show_default=True, type=int, help="ZH lobes per sample, 1..4.")
@click.option("--optimise-axis", is_flag=True, help="One lobe: optimise its axis (never worse than the linear "
              "axis). More lobes always optimise.")
@click.option("--explicit-linear", is_flag=True, help="Store bands 0 and 1 exactly; lobes fit bands >= 2.")
@click.option("--regularise", is_flag=True, help="Ridge-regularised fit (lambda 1e-4): no large cancelling "
              "coefficients to blow up in half floats.")
@click.option("--starts", default=3, show_default=True, type=int, help="Starts of the multi-lobe fit.")
@click.option("--skin", "skin_path", default=None, type=click.Path(dir_okay=False, path_type=Path),
              help="glTF (.glb) whose skin and animations drive the mesh (must match the bake's mesh).")
@click.option("--quiet", "-q", is_flag=True, help="No progress bar.")
def fit_cmd(input, output, lobes, optimise_axis, explicit_linear, regularise, starts, skin_path, quiet):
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
               + (" + explicit linears" if explicit_linear else "") + (", regularised" if regularise else ""))
    click.echo(f"  fit error: relative RMS {f['rel_rms']:.5g} (float), {f['rel_rms_half']:.5g} after half-float "
               f"quantisation; {100 * f['converged']:.1f}% converged; {f['time_s']:.1f} s")


COMMANDS = [ldprt_group]
