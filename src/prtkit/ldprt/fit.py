"""Fit an LDPRT model to a `.prt` bake: frames, lobes, half-float quantisation, errors (docs/ldprt.md).

The fit is rotation invariant (objective (6) of `lobes` depends on the axes only through the SH basis), so it
runs on the world-frame transfer and the axes are then expressed in each sample's tangent frame, a_local = F^T a.
Explicit linears are likewise turned into the frame as a vector (`model.band1_to_vector`).
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass

import numpy as np

from .._util import progress as progress_bar
from ..errors import PrtkitError
from .frames import sample_frames, texel_hosts, vertex_tangents
from .lobes import best_single_axis, fit_axes, fit_lobes, lobe_objective, lobes_to_sh, solve_zh
from .model import LDPRTData, band1_to_vector, vector_to_band1
from .zhfit import single_lobe

__all__ = ["FitSettings", "fit_ldprt", "fit_transfer", "relative_rms", "MAX_LOBES", "REGULARISE_LAMBDA"]

MAX_LOBES = 4
#: Ridge weight of the regularised fit (relative to the unit-diagonal band Gram matrices of `lobes` eq. 5).
#: 1e-3 rather than 1e-4: the lobes cancel less (sum of magnitudes / magnitude of the sum 1.18 against 1.66 on
#: the demo bake), which is what multiplies the light-specialised tables' error (8.5e-4 against 1.5e-3 for a
#: 64x32 lat-long), for 2% more radiance fit error (docs/ldprt.md).
REGULARISE_LAMBDA = 1e-3
#: Samples per block of the non-linear fit (bounds memory; one progress step each).
BLOCK = 4096


@dataclass(frozen=True)
class FitSettings:
    """How to fit: lobes N (1..MAX_LOBES), axis optimisation for N = 1 (N > 1 always optimises), explicit
    linears, regularisation (False, True = REGULARISE_LAMBDA, or a float lambda), BFGS starts and iterations."""

    lobes: int = 1
    optimise_axis: bool = False
    explicit_linear: bool = False
    regularise: bool | float = False
    starts: int = 3
    max_iter: int = 40
    seed: int = 0

    def lam(self) -> float:
        if self.regularise is True:
            return REGULARISE_LAMBDA
        return float(self.regularise or 0.0)

    def check(self) -> "FitSettings":
        if isinstance(self.lobes, bool) or not isinstance(self.lobes, (int, np.integer)) \
                or not 1 <= self.lobes <= MAX_LOBES:
            raise PrtkitError(f"--lobes must be between 1 and {MAX_LOBES}, got {self.lobes!r}")
        if not (np.isfinite(self.lam()) and self.lam() >= 0):
            raise PrtkitError(f"--regularise must be a lambda >= 0, got {self.regularise!r}")
        if not 1 <= int(self.starts) <= 64 or not 0 <= int(self.max_iter) <= 10000:
            raise PrtkitError("starts must be 1..64 and max_iter 0..10000")
        return self


def relative_rms(truth, approx) -> float:
    """sqrt(sum |truth - approx|^2 / sum |truth|^2) over all samples, channels and coefficients."""
    t = np.asarray(truth, dtype=np.float64)
    d = t - np.asarray(approx, dtype=np.float64)
    den = float((t * t).sum())
    return float(np.sqrt((d * d).sum() / den)) if den > 0 else 0.0


def fit_transfer(t, settings: FitSettings, fallback=None, show_progress: bool = False):
    """Fit lobes to world-frame transfer t (k, c, n); returns world axes (k, N, 3), zh (k, N, c, order),
    linear (k, c, 4) or None, and the fraction of samples whose BFGS converged."""
    s = settings.check()
    t = np.asarray(t, dtype=np.float64)
    k, c, n = t.shape
    order = int(round(np.sqrt(n)))
    if order < 2:
        raise PrtkitError("LDPRT needs a bake of order >= 2 (lobe axes come from the linear band)")
    bands = list(range(2, order)) if s.explicit_linear else None
    if s.explicit_linear and order < 3:
        raise PrtkitError("--explicit-linear needs order >= 3 (order 2 is all linears)")
    lam = s.lam()
    linear = t[:, :, :4].copy() if s.explicit_linear else None
    if s.lobes == 1 and not s.optimise_axis:
        axes, _, _ = single_lobe(t, fallback)            # closed form about the linear axis, eqs. (2), (4)
        axes = axes[:, None]
        zh = solve_zh(t, axes, bands, lam) if (bands is not None or lam) else single_lobe(t, fallback)[1][:, None]
        return axes, zh, linear, 1.0
    axes = np.empty((k, s.lobes, 3))
    zh = np.empty((k, s.lobes, c, order))
    ok = np.empty(k, dtype=bool)
    bar = progress_bar(k, f"ldprt fit ({s.lobes} lobe{'s' if s.lobes > 1 else ''})", "sample",
                       disable=None if show_progress else True)
    for a in range(0, k, BLOCK):
        b = min(k, a + BLOCK)
        fb = None if fallback is None else fallback[a:b]
        if s.lobes == 1:
            # axis optimisation from the linear axis and from the best candidate; never worse than linear
            lin = single_lobe(t[a:b], fb)[0][:, None]
            f_lin = _objective(t[a:b], lin, bands, lam)
            a1, f1, ok1 = fit_axes(t[a:b], lin, bands, lam, s.max_iter)
            a2, f2, ok2 = fit_axes(t[a:b], best_single_axis(t[a:b], bands, lam, fb)[:, None], bands, lam,
                                   s.max_iter)
            use2 = f2 < f1
            a1[use2], f1[use2], ok1[use2] = a2[use2], f2[use2], ok2[use2]
            worse = f1 > f_lin
            a1[worse] = lin[worse]
            axes[a:b], ok[a:b] = a1, ok1
        else:
            axes[a:b], _, _, ok[a:b] = fit_lobes(t[a:b], s.lobes, bands, lam, s.starts, s.max_iter, s.seed, fb)
        zh[a:b] = solve_zh(t[a:b], axes[a:b], bands, lam)
        bar.update(b - a)
    bar.close()
    return axes, zh, linear, float(ok.mean()) if k else 1.0


def _objective(t, axes, bands, lam):
    return lobe_objective(t, axes, bands, lam, grad=False)[0]


def fit_ldprt(prt, settings: FitSettings = FitSettings(), show_progress: bool = False,
              source: str = "input") -> LDPRTData:
    """Fit an LDPRT model to a vertex or texel `PRTData`.

    Parameters
    ----------
    prt : PRTData
        Any order 2..16, 1 or 3 channels, albedo applied or kept apart (kept as it is).
    settings : FitSettings
    show_progress : bool
    source : str
        Names the input in messages.

    Returns
    -------
    LDPRTData with metadata["fit"]: settings, relative RMS errors of the transfer before and after half-float
    quantisation, converged fraction, time.

    Examples
    --------
    >>> from prtkit.bake import bake
    >>> model = fit_ldprt(bake("demo", order=4, rays=64, progress=False), FitSettings(lobes=2))  # doctest: +SKIP
    """
    from ..io.prtfile import PRTData

    if not isinstance(prt, PRTData):
        raise PrtkitError(f"{source}: not a transfer bake (.prt); LDPRT fits the uncompressed transfer")
    if prt.sample_kind not in ("vertices", "texels"):
        raise PrtkitError(f"{source}: LDPRT fits vertex or texel bakes, not {prt.sample_kind!r} samples")
    if prt.mesh_vertices is None or prt.mesh_faces is None or len(prt.mesh_faces) == 0:
        raise PrtkitError(f"{source}: the bake carries no mesh; LDPRT frames need one")
    if prt.order < 2:
        raise PrtkitError(f"{source}: order {prt.order} has no linear band; LDPRT needs order >= 2")
    t0 = time.perf_counter()
    verts = np.asarray(prt.mesh_vertices, np.float64)
    faces = np.asarray(prt.mesh_faces, np.int64)
    if prt.sample_kind == "vertices":
        vn = np.asarray(prt.normals, np.float64)
        hosts = None
    else:
        from ..scene.repair import angle_weighted_normals

        vn = angle_weighted_normals(verts, faces)
        hosts = texel_hosts(prt)
    vt = vertex_tangents(verts, faces, vn, prt.mesh_uvs)
    F = sample_frames(prt, vn, vt, hosts)
    t = np.asarray(prt.transfer, np.float64)
    axes, zh, linear, conv = fit_transfer(t, settings, fallback=F[:, :, 2], show_progress=show_progress)
    if not (np.all(np.isfinite(axes)) and np.all(np.isfinite(zh))):
        raise PrtkitError(f"{source}: the LDPRT fit did not converge (non-finite lobes)")
    fitted = lobes_to_sh(axes, zh)
    if linear is not None:
        fitted[..., :4] += linear
    local_axes = np.einsum("pji,pkj->pki", F, axes)        # F^T a
    local_lin = None
    if linear is not None:
        w = np.einsum("pji,pcj->pci", F, band1_to_vector(linear[..., 1:]))
        local_lin = np.concatenate([linear[..., :1], vector_to_band1(w)], axis=-1)
    with np.errstate(over="ignore"):
        q_axes, q_zh = local_axes.astype(np.float16), zh.astype(np.float16)
        q_lin = None if local_lin is None else local_lin.astype(np.float16)
    for name, q in (("ZH coefficients", q_zh), ("axes", q_axes), ("linears", q_lin)):
        if q is not None and not np.all(np.isfinite(q)):
            raise PrtkitError(f"{source}: the LDPRT fit does not fit in half floats ({name} beyond +-65504; "
                              "scale the transfer or use --regularise)")
    model = LDPRTData(
        order=prt.order, sample_kind=prt.sample_kind, axes=q_axes, zh=q_zh, linear=q_lin,
        positions=np.asarray(prt.positions, np.float32), normals=np.asarray(prt.normals, np.float32),
        albedo=np.asarray(prt.albedo, np.float32), albedo_applied=prt.albedo_applied,
        mesh_vertices=verts.astype(np.float32), mesh_faces=faces.astype(np.int32),
        mesh_uvs=None if prt.mesh_uvs is None else np.asarray(prt.mesh_uvs, np.float32),
        vertex_normals=vn.astype(np.float32), vertex_tangents=vt.astype(np.float32),
        texel_resolution=prt.texel_resolution, texel_coords=prt.texel_coords,
        texel_tri=None if hosts is None else hosts[0].astype(np.int32),
        texel_bary=None if hosts is None else hosts[1].astype(np.float32))
    err = relative_rms(t, fitted)
    err_q = relative_rms(t, model.transfer(F))
    model.metadata = {
        "source": {k: prt.metadata.get(k) for k in ("mode", "rays", "bounces", "tmax", "channels")
                   if k in prt.metadata},
        "fit": {**asdict(settings), "lambda": settings.lam(), "rel_rms": err, "rel_rms_half": err_q,
                "converged": conv, "time_s": round(time.perf_counter() - t0, 3)},
    }
    return model.validate("fit")
