"""Fitting a PRV to volume samples (the talk's "Generating a PRV").

1. The samples' transfer matrices (prtkit.volume.samples; invalid probes, inside geometry, are left out).
2. The coarse level by sparse linear least squares with a small smoothness term where samples are missing:

       min_c  ||A c - Y||^2 + lambda ||D2 c||^2,      A_pi = B_i(x_p)  (27 non-zeros per row)

   D2 takes second differences of the control points along each axis (its null space holds every linear
   function, so the regulariser leaves linear light untouched); lambda = `smoothness` times the mean diagonal
   of A^T A, so it does not depend on the sample count. The normal equations are solved for all
   c n_out^2 n_in^2 right-hand sides at once (dense Cholesky, or block conjugate gradients when large).
3. The residual at every sample, thresholded: a sample whose residual norm is above `threshold` times the RMS
   norm of the samples asks for the next level.
4. Each finer level (cells halved) fits the residual on the control points whose support holds such a sample
   only (stored sparsely), with the same regulariser plus a ridge that pulls the rest towards zero.

Options: `slice_y` (one horizontal slice and its derivative out of the slice, fitted jointly from the samples
within `slab` spacings of it: rows [A, (y - H) A]), `luma_fine` (finer levels fit the luminance of the residual
and add it to every channel), `pca` (CPCA of each level's control-point vectors with prtkit.compress; with
`pca_basis="samples"` the clusters and bases come from the transfer at the samples the level was fitted to, in
the irradiance metric below, and the control points are projected onto them), `precision` (float16
coefficients).

The irradiance metric of `pca_basis="samples"`: the error of irradiance E(n) = sum_lm A_l L_lm Y_lm(n) over
all normals is sum_lm A_l^2 |dL_lm|^2 (Ramamoorthi and Hanrahan 2001, eq. 7, with Parseval), so each output
band l of a transfer row is scaled by A_l (pi, 2 pi / 3, pi / 4) before the PCA, and back after; bands from 3
on keep A_2's weight (A_3 is 0), as a PRT object lit from the volume reads every band it stores.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass

import numpy as np
import scipy.sparse

from ..._util import progress as progress_bar
from ...errors import PrtkitError
from ..samples import VolumeSamples
from .bspline import BSplineGrid, design_matrix
from .model import LUMA, PCACode, PRV, PRVLevel

__all__ = ["PRVSettings", "fit_prv", "sample_spacing", "transfer_error", "irradiance_error",
           "irradiance_band_weights", "pca_code_from_samples"]


@dataclass(frozen=True)
class PRVSettings:
    """How a PRV is fitted (module docstring).

    Parameters
    ----------
    levels : int
        B-spline levels, coarse to fine (cells halve per level).
    coarse : float
        Coarse cell size in sample spacings. The finest level's cells, coarse / 2^(levels - 1) spacings, must
        not be smaller than one spacing (fewer samples than control points per axis).
    threshold : float
        Relative residual norm above which a sample asks for the next level's control points.
    smoothness : float
        Weight of the second-difference regulariser, relative to the mean diagonal of A^T A.
    slice_y : float, optional
        Encode only the slice y = slice_y, plus the derivative out of it.
    slab : float
        Half-thickness, in sample spacings, of the slab of samples the slice is fitted on.
    luma_fine : bool
        Finer levels store luminance only.
    pca : (K, N), optional
        CPCA of every level's control-point vectors: K clusters, N vectors each (a level with fewer than K
        control points keeps its coefficients).
    pca_basis : {"control_points", "samples"}
        What the CPCA clusters and bases are fitted to: the level's control-point vectors, or the transfer at the
        samples the level fits, in the irradiance metric (module docstring); control points are then assigned to
        the cluster that reconstructs them best and projected. A slice's levels always use control points.
    precision : {"float32", "float16"}
    order_out : int, optional
        Keep the incident radiance's SH up to this order only (a lower angular order: fewer bytes).
    seed : int
        CPCA's k-means seed.
    """

    levels: int = 3
    coarse: float = 4.0
    threshold: float = 0.01
    smoothness: float = 1e-3
    slice_y: float | None = None
    slab: float = 1.5
    luma_fine: bool = False
    pca: tuple | None = None
    pca_basis: str = "control_points"
    precision: str = "float32"
    order_out: int | None = None
    seed: int = 0

    def __post_init__(self):
        if not isinstance(self.levels, (int, np.integer)) or not 1 <= self.levels <= 6:
            raise PrtkitError(f"levels must be an integer from 1 to 6, got {self.levels!r}")
        if not self.coarse > 0:
            raise PrtkitError(f"coarse cell size must be > 0 sample spacings, got {self.coarse!r}")
        if not self.threshold >= 0:
            raise PrtkitError(f"threshold must be >= 0, got {self.threshold!r}")
        if not self.smoothness >= 0:
            raise PrtkitError(f"smoothness must be >= 0, got {self.smoothness!r}")
        if self.precision not in ("float32", "float16"):
            raise PrtkitError(f"precision must be float32 or float16, got {self.precision!r}")
        if self.pca_basis not in ("control_points", "samples"):
            raise PrtkitError(f"pca_basis must be control_points or samples, got {self.pca_basis!r}")
        if self.pca is not None:
            k, n = self.pca
            if int(k) < 1 or int(n) < 0:
                raise PrtkitError(f"pca must be K,N with K >= 1 clusters and N >= 0 vectors, got {self.pca}")
            object.__setattr__(self, "pca", (int(k), int(n)))

    def metadata(self) -> dict:
        return asdict(self)


def sample_spacing(positions) -> float:
    """Median distance from each sample to its nearest neighbour (the samples' spacing).

    Examples
    --------
    >>> g = np.stack(np.meshgrid(*[np.arange(4.0) * 0.5] * 3, indexing="ij"), -1).reshape(-1, 3)
    >>> sample_spacing(g)
    0.5
    """
    from scipy.spatial import cKDTree

    p = np.asarray(positions, np.float64)
    d, _ = cKDTree(p).query(p, k=2)
    return float(np.median(d[:, 1]))


def _second_differences(grid: BSplineGrid) -> scipy.sparse.csr_matrix:
    """R = sum_a D2_a^T D2_a over the grid's non-flat axes (the regulariser of eq. in the module docstring)."""
    shape = grid.shape
    idx = np.arange(grid.n).reshape(shape)
    blocks = []
    for a in range(3):
        if shape[a] < 3:
            continue
        sl = [slice(None)] * 3
        c = [idx[tuple(sl[:a] + [slice(k, shape[a] - 2 + k)] + sl[a + 1:])].ravel() for k in range(3)]
        m = len(c[0])
        rows = np.repeat(np.arange(m), 3)
        cols = np.stack(c, axis=1).ravel()
        vals = np.tile([1.0, -2.0, 1.0], m)
        blocks.append(scipy.sparse.csr_matrix((vals, (rows, cols)), shape=(m, grid.n)))
    if not blocks:
        return scipy.sparse.csr_matrix((grid.n, grid.n))
    D = scipy.sparse.vstack(blocks).tocsr()
    return (D.T @ D).tocsr()


#: Up to this many unknowns the normal equations are solved by dense Cholesky (LAPACK, every core; SuperLU's
#: triangular solves for the c n_out^2 n_in^2 right-hand sides were 10x slower); above it by block
#: conjugate gradients with a Jacobi preconditioner (the B-spline normal matrix is well conditioned).
DENSE_LIMIT = 5000


def _solve(A, Y, R, smoothness: float, ridge: float, tol: float = 1e-6, max_iter: int = 2000):
    """Least squares with the regulariser: (A^T A + lambda R + mu I) c = A^T Y, for all columns of Y."""
    import scipy.linalg

    AtA = (A.T @ A).tocsc()
    scale = float(AtA.diagonal().mean()) if AtA.nnz else 1.0
    N = AtA + (smoothness * scale) * R + (ridge * scale) * scipy.sparse.identity(A.shape[1], format="csc")
    rhs = np.asarray(A.T @ Y)
    if N.shape[0] <= DENSE_LIMIT:
        try:
            return scipy.linalg.cho_solve(scipy.linalg.cho_factor(N.toarray(), check_finite=False), rhs,
                                          check_finite=False)
        except np.linalg.LinAlgError:
            raise PrtkitError("the B-spline least-squares system is singular: too few samples for this level "
                              "(use fewer --levels, or a larger coarse cell)") from None
    N = N.tocsr()
    d = N.diagonal()
    if np.any(d <= 0):
        raise PrtkitError("the B-spline least-squares system is singular: too few samples for this level")
    inv = 1.0 / d[:, None]
    x = rhs * inv
    r = rhs - N @ x
    z = r * inv
    q = z.copy()
    rz = np.einsum("ij,ij->j", r, z)
    stop = tol * np.maximum(np.linalg.norm(rhs, axis=0), 1e-300)
    for _ in range(max_iter):
        if np.all(np.linalg.norm(r, axis=0) <= stop):
            break
        Nq = N @ q
        alpha = rz / np.maximum(np.einsum("ij,ij->j", q, Nq), 1e-300)
        x += q * alpha
        r -= Nq * alpha
        z = r * inv
        rz_new = np.einsum("ij,ij->j", r, z)
        q = z + q * (rz_new / np.maximum(rz, 1e-300))
        rz = rz_new
    return x


def _pca(x: np.ndarray, k: int, n: int, seed: int, dtype=np.float32) -> PCACode:
    from ...compress.cpca import static_cpca

    x32 = np.ascontiguousarray(x, np.float32)
    n = min(n, x.shape[1])
    model = static_cpca(x32, k, n, seed=seed, kmeans_iter=50)
    lab = model.labels.astype(np.int64)
    basis = model.basis[:, :n].astype(np.float32)
    means = model.means.astype(np.float32)
    w = np.einsum("md,mnd->mn", x32 - means[lab], basis[lab]).astype(np.float32)
    return PCACode(lab.astype(np.uint16), w.astype(dtype), means.astype(dtype), basis.astype(dtype))


def irradiance_band_weights(order_out: int, order_in: int, channels: int) -> np.ndarray:
    """(channels * order_out**2 * order_in**2,) float64 weights of a flattened transfer row (c, o, i) in the
    irradiance metric (module docstring): A_l of the output band of o, A_2 for bands 3 and up.

    Examples
    --------
    >>> w = irradiance_band_weights(3, 1, 1)
    >>> np.round(w / np.pi, 4).tolist()
    [1.0, 0.6667, 0.6667, 0.6667, 0.25, 0.25, 0.25, 0.25, 0.25]
    """
    from ...sh.zonal import lambertian_band_factors

    a = np.abs(np.asarray(lambertian_band_factors(max(order_out, 3)), np.float64))
    a[3:] = a[2]
    band = np.repeat(a[:order_out], 2 * np.arange(order_out) + 1)
    return np.tile(np.repeat(band, order_in ** 2), channels)


def pca_code_from_samples(x: np.ndarray, targets: np.ndarray, weight: np.ndarray, k: int, n: int, seed: int,
                      dtype=np.float32) -> PCACode:
    """CPCA code of vectors x (m, D) (control points) with clusters and bases fitted to the sample vectors
    `targets` (n_s, D), both scaled by `weight` (D,) first (irradiance_band_weights); each row of x goes to the
    cluster that reconstructs it best. Stored unscaled (`PCACode.decode`: m_k + w b_k).

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> basis = rng.normal(size=(3, 9))
    >>> targets, x = rng.normal(size=(200, 3)) @ basis, rng.normal(size=(5, 3)) @ basis   # a 3-d subspace
    >>> code = pca_code_from_samples(x, targets, np.linspace(1, 2, 9), 1, 3, seed=0)
    >>> bool(np.allclose(code.decode(), x, atol=1e-4))
    True
    """
    from dataclasses import replace

    from ...compress.cpca import assign_subspaces, static_cpca

    n = min(n, x.shape[1])
    k = max(1, min(k, len(targets)))
    model = static_cpca(np.ascontiguousarray(targets * weight, np.float32), k, n, seed=seed, kmeans_iter=50)
    xw = np.ascontiguousarray(x * weight, np.float32)
    lab, _ = assign_subspaces(xw, model)
    model = replace(model, labels=lab)
    w = model.weights(xw)[:, :n]
    means = model.means / weight
    basis = model.basis[:, :n] / weight
    return PCACode(lab.astype(np.uint16), w.astype(dtype), means.astype(dtype), basis.astype(dtype))


def fit_prv(samples: VolumeSamples, settings: PRVSettings | None = None, *, progress: bool = True,
            **kwargs) -> PRV:
    """Fit a PRV to volume samples (module docstring).

    Parameters
    ----------
    samples : VolumeSamples
        Transfer matrices at points (a .vol's samples, any layout); invalid probes are left out.
    settings : PRVSettings, optional; **kwargs replace its fields.
    progress : bool

    Returns
    -------
    PRV; its metadata holds the fit's relative RMS transfer error at the samples and the time taken.

    Examples
    --------
    >>> g = np.stack(np.meshgrid(*[np.linspace(0, 2, 9)] * 3, indexing="ij"), -1).reshape(-1, 3)
    >>> T = (1 + g[:, :1] * g[:, 1:2] - g[:, 2:] ** 2)[:, None, :, None] * np.ones((1, 1, 1, 1))
    >>> vs = VolumeSamples(g, T.astype(np.float32), 1, 1, np.zeros(len(g)), np.zeros((len(g), 1, 1, 2)), 1.0)
    >>> prv = fit_prv(vs, levels=1, coarse=4, smoothness=0.0, progress=False)   # a quadratic: reproduced
    >>> round(float(prv.transfer_at([[0.7, 1.1, 0.3]])[0, 0, 0, 0]), 6), round(1 + 0.7 * 1.1 - 0.09, 6)
    (1.68, 1.68)
    """
    from dataclasses import replace

    s = replace(settings or PRVSettings(), **kwargs)
    t0 = time.perf_counter()
    ok = np.asarray(samples.valid, bool)
    X = np.asarray(samples.positions, np.float64)[ok]
    c, no2, ni2 = samples.transfer.shape[1:]
    order_out = samples.order_out
    if s.order_out is not None:
        if not isinstance(s.order_out, (int, np.integer)) or not 1 <= s.order_out <= samples.order_out:
            raise PrtkitError(f"unsupported order_out {s.order_out!r}: the samples hold orders 1 to "
                              f"{samples.order_out}")
        order_out, no2 = int(s.order_out), int(s.order_out) ** 2
    S = no2 * ni2
    Y = np.asarray(samples.transfer[ok][:, :, :no2], np.float64).reshape(len(X), c * S)
    if len(X) < 8:
        raise PrtkitError(f"too few samples to fit a B-spline volume: {len(X)} valid (at least 8)")
    h = sample_spacing(X)
    lo, hi = X.min(axis=0), X.max(axis=0)
    finest = s.coarse / 2 ** (s.levels - 1)
    if finest < 1 - 1e-9:
        most = 1 + int(np.floor(np.log2(s.coarse) + 1e-9)) if s.coarse >= 1 else 0
        raise PrtkitError(f"too few samples for {s.levels} levels: the finest cells would be {finest:g} sample "
                          f"spacings ({finest * h:g}), and every cell needs a sample along each axis (at most "
                          f"{max(most, 1)} level(s) with coarse cells of {s.coarse:g} spacings)")
    flat = None
    dy = None
    slab = 0.0
    if s.slice_y is not None:
        H = float(s.slice_y)
        if not lo[1] <= H <= hi[1]:
            raise PrtkitError(f"slice y={H:g} is outside the volume's bounds (y from {lo[1]:g} to {hi[1]:g})")
        slab = s.slab * h
        near = np.abs(X[:, 1] - H) <= slab + 1e-9 * h
        X, Y = X[near], Y[near]
        dy = X[:, 1] - H
        flat = 1
        if len(np.unique(np.round(dy / h, 6))) < 2:
            raise PrtkitError(f"slice y={H:g}: the samples within {s.slab:g} spacings lie on one layer; the "
                              "derivative out of the slice needs two (a larger slab)")
    cells0 = s.coarse * h
    # the grids span the samples' box grown by half a spacing: on the finest level (cells of one spacing) a
    # grid of samples then sits at the cells' centres, where the B-spline stencil (1/8, 3/4, 1/8) is well
    # conditioned; at the cells' corners it would be (1/2, 1/2), blind to alternating control points
    box = np.stack([lo, hi])
    lo, hi = lo - 0.5 * h, hi + 0.5 * h
    g0 = BSplineGrid.covering(lo, hi, cells0, flat)
    norms = np.linalg.norm(Y, axis=1)
    rms = float(np.sqrt(np.mean(norms ** 2))) or 1.0
    resid = Y.copy()
    levels = []
    targets = []
    luma = LUMA if c == 3 else None
    dtype = np.float16 if s.precision == "float16" else np.float32
    with progress_bar(s.levels + (1 if s.pca else 0), "PRV fit", "level", disable=None if progress else True) as bar:
        for lev in range(s.levels):
            grid = g0 if lev == 0 else BSplineGrid.covering(lo, hi, cells0 / 2 ** lev, flat)
            A = design_matrix(grid, X)
            if lev == 0:
                active = None
                cols = np.arange(grid.n)
            else:
                flagged = np.linalg.norm(resid, axis=1) > s.threshold * rms
                if not flagged.any():
                    bar.update(s.levels - lev)
                    break
                cols = np.unique(A[np.flatnonzero(flagged)].indices)
                active = cols
            sub = A[:, cols]
            R = _second_differences(grid)[cols][:, cols]
            use_luma = s.luma_fine and lev > 0 and luma is not None
            target = resid.reshape(len(X), c, S)
            target = np.einsum("c,ncs->ns", luma, target) if use_luma else resid
            if dy is not None:
                sub = scipy.sparse.hstack([sub, scipy.sparse.diags(dy) @ sub]).tocsr()
                R = scipy.sparse.block_diag([R, R * h * h]).tocsr()
            C = _solve(sub, target, R, s.smoothness, 0.0 if lev == 0 else 1e-6)
            if s.pca and s.pca_basis == "samples" and dy is None:    # the samples this level's points see
                seen = np.flatnonzero(np.diff(sub.tocsr().indptr) > 0)
                targets.append(np.asarray(target[seen], np.float32))
            else:
                targets.append(None)
            m = len(cols)
            coeffs, slope = (C[:m], C[m:]) if dy is not None else (C, None)
            level = PRVLevel(grid, coeffs.astype(dtype), active, use_luma,
                             None if slope is None else slope.astype(dtype))
            levels.append(level)
            pred = sub @ np.asarray(C, np.float64)
            if use_luma:
                pred = np.repeat(pred[:, None, :], c, axis=1).reshape(len(X), c * S)
            resid = resid - pred
            bar.update(1)
        if s.pca:
            k, n = s.pca
            for lv, tg in zip(levels, targets):
                x = lv.coeffs if lv.slope is None else np.concatenate([lv.coeffs, lv.slope], axis=1)
                if lv.rows < k:
                    continue
                if tg is not None:
                    w = irradiance_band_weights(order_out, samples.order_in, 1 if lv.luma else c)
                    lv.pca = pca_code_from_samples(np.asarray(x, np.float64), tg, w, k, n, s.seed, dtype)
                else:
                    lv.pca = _pca(np.asarray(x, np.float32), k, n, s.seed, dtype)
                dec = lv.pca.decode()
                D = lv.coeffs.shape[1]
                lv.coeffs = dec[:, :D]                   # what load_prv decodes (the code is float32)
                lv.slope = None if lv.slope is None else dec[:, D:]
            bar.update(1)
    prv = PRV(samples.order_in, order_out, c, box, levels,
              None if s.slice_y is None else float(s.slice_y), slab)
    err = transfer_error(prv, X, Y.reshape(len(X), c, no2, ni2))
    prv.metadata.update({"prv_settings": s.metadata(), "sample_spacing": h, "samples": int(len(X)),
                         "fit_error": err, "fit_seconds": time.perf_counter() - t0,
                         "control_points": [lv.rows for lv in levels]})
    return prv


def transfer_error(model, points, reference) -> float:
    """Relative RMS error of the transfer matrices `model.transfer_at(points)` against `reference` (q, c, o, i)
    (Frobenius norms over all samples)."""
    ref = np.asarray(reference, np.float64)
    got = model.transfer_at(points)
    if got.shape[1] != ref.shape[1]:
        got = np.broadcast_to(got, ref.shape) if got.shape[1] == 1 else got
        ref = np.broadcast_to(ref, got.shape)
    return float(np.linalg.norm(got - ref) / max(np.linalg.norm(ref), 1e-300))


def irradiance_error(model, points, reference, light, normals) -> float:
    """Relative RMS irradiance error at `points` facing `normals` under `light`, against the reference transfer
    (q, c, o, i) evaluated there directly (RGB, all points together)."""
    from ..samples import radiance_probes
    from ..volume import irradiance_from_incident

    e_ref = irradiance_from_incident(radiance_probes(reference, light), normals)
    e = model.irradiance_at(points, normals, light)
    return float(np.sqrt(np.mean((e - e_ref) ** 2)) / max(np.sqrt(np.mean(e_ref ** 2)), 1e-300))
