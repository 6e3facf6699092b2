"""The `.prtp` file: a parameterised model (docs/formats.md, ".prtp").

The npz container of .prt / .ldprt (`prtkit.io.npzfile`) with format "prtkit.params", version 1, and a header
field "model":

* "translucency": arrays thickness_mm (k,), front and back (k, c, order) float32: the ZH lobes of
  `prtkit.params.translucency.TranslucencyModel` (front about n, back about -n) over the thickness grid;
  header "kind" ("fitted" or "ad-hoc").
* "wrinkles": arrays linear (R_a, R_p, 4) and lobes (R_a, R_p, N, 2 + order) float32: the
  `prtkit.params.wrinkles.WrinkleTexture`; header "amplitude_max".

Both keep the fit's settings and errors in "metadata". Loading checks the shapes (a texture whose lobe and
linear parts differ in size, a thickness table of the wrong length), finiteness and the version.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import PrtkitError
from ..io.npzfile import read_npz, write_npz

__all__ = ["PARAMS_VERSION", "save_params", "load_params", "is_params_file", "describe_params"]

PARAMS_VERSION = 1
_ARRAYS = ("thickness_mm", "front", "back", "linear", "lobes")


def save_params(path, model) -> Path:
    """Write a TranslucencyModel or WrinkleTexture to `path` (.prtp) atomically.

    Examples
    --------
    >>> import tempfile, os
    >>> from prtkit.params.translucency import adhoc_model
    >>> p = os.path.join(tempfile.mkdtemp(), "t.prtp")
    >>> m = load_params(save_params(p, adhoc_model("skin1", 3)))
    >>> m.kind, m.front.shape
    ('ad-hoc', (24, 3, 3))
    """
    from .translucency import TranslucencyModel
    from .wrinkles import WrinkleTexture

    if isinstance(model, TranslucencyModel):
        model.validate()
        header = {"model": "translucency", "kind": model.kind}
        arrays = {"thickness_mm": np.asarray(model.thickness_mm, np.float32),
                  "front": np.asarray(model.front, np.float32), "back": np.asarray(model.back, np.float32)}
    elif isinstance(model, WrinkleTexture):
        model.validate()
        header = {"model": "wrinkles", "amplitude_max": float(model.amplitude_max)}
        arrays = {"linear": np.asarray(model.linear, np.float32), "lobes": np.asarray(model.lobes, np.float32)}
    else:
        raise PrtkitError(f"cannot write a {type(model).__name__} as .prtp")
    header.update({"format": "prtkit.params", "version": PARAMS_VERSION, "metadata": model.metadata})
    return write_npz(path, header, arrays)


def load_params(path):
    """Read a .prtp file: a TranslucencyModel or a WrinkleTexture; PrtkitError naming the file if it is
    missing, of another version, or holds arrays of the wrong shape or NaN."""
    from .translucency import TranslucencyModel
    from .wrinkles import WrinkleTexture

    header, arrays = read_npz(path, "prtkit.params", PARAMS_VERSION, _ARRAYS)
    kind = header.get("model")
    f64 = {k: np.asarray(v, np.float64) for k, v in arrays.items()}
    meta = header.get("metadata", {})
    if kind == "translucency":
        for need in ("thickness_mm", "front", "back"):
            if need not in f64:
                raise PrtkitError(f"{path}: translucency .prtp has no {need} array")
        if f64["front"].shape != f64["back"].shape:
            raise PrtkitError(f"{path}: front {f64['front'].shape} and back {f64['back'].shape} lobes differ")
        return TranslucencyModel(f64["thickness_mm"], f64["front"], f64["back"], str(header.get("kind", "fitted")),
                                 meta).validate(str(path))
    if kind == "wrinkles":
        for need in ("linear", "lobes"):
            if need not in f64:
                raise PrtkitError(f"{path}: wrinkle .prtp has no {need} array")
        return WrinkleTexture(f64["linear"], f64["lobes"], float(header.get("amplitude_max", 0.0)),
                              meta).validate(str(path))
    raise PrtkitError(f"{path}: unknown parameterised model {kind!r} (translucency or wrinkles)")


def is_params_file(path) -> bool:
    """Whether `path` names a .prtp file (by its suffix)."""
    return Path(path).suffix.lower() == ".prtp"


def describe_params(path) -> str:
    """The lines `prtkit info` prints for a .prtp file."""
    from .translucency import TranslucencyModel

    m = load_params(path)
    size = Path(path).stat().st_size
    lines = [f"file          {path} ({size / 2 ** 10:.1f} KiB)"]
    meta = m.metadata
    if isinstance(m, TranslucencyModel):
        d = m.thickness_mm
        lines += ["format        .prtp (parameterised model: translucency, 1 parameter: thickness)",
                  f"kind          {m.kind}",
                  f"order         {m.order} (two ZH lobes per channel: front about n, back about -n)",
                  f"channels      {m.front.shape[1]}",
                  f"thickness     {len(d)} steps, {d[0]:.3g}..{d[-1]:.3g} mm (log-spaced)"]
        if "material" in meta:
            lines.append(f"material      {meta['material'].get('name')}")
        lines.append("per sample    1 number (thickness) against full PRT's "
                     f"{m.front.shape[1] * m.order ** 2} (transfer vector)")
    else:
        ra, rp = m.resolution
        lines += ["format        .prtp (parameterised model: wrinkles, 2 parameters: phase, amplitude)",
                  f"texture       {ra} amplitudes x {rp} phases, DC + linear and {m.n_lobes} ZH lobes of order "
                  f"{m.order} ({m.linear.size + m.lobes.size} numbers)",
                  f"amplitude     0..{m.amplitude_max:g} wavelengths",
                  f"per sample    2 numbers (phase, amplitude) against full PRT's {m.order ** 2}"]
        for key, label in (("error_grid", "fit error"), ("error_linear_only", "DC+linear")):
            if meta.get(key) is not None:
                lines.append(f"{label:13s} {meta[key]:.4f} relative RMS over the simulated grid")
        if "fit_seconds" in meta:
            nl = meta.get("nlcg", {})
            lines.append(f"fit           {meta['fit_seconds']} s, {nl.get('iterations')} NLCG iterations, "
                         f"{meta.get('unknowns')} unknowns")
    return "\n".join(lines)
