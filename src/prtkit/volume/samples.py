"""Volume samples: the incident radiance at points in space as a transfer matrix from the distant light.

The talk's "Light flowing through space" (and D3DX's ComputeVolumeSamples). At a point x the incident radiance
L_in(x, w), projected to SH of order n_out, is linear in the distant light l (SH of order n_in):

    L_in(x) = T(x) l,     T_oi(x) = Int_S2 Y_o(w) F_i(x, w) dw  ~=  4 pi / R sum_j Y_o(w_j) F_i(x, w_j)

with F_i(x, w) = Y_i(w) when the ray x + t w escapes (the sky), the surface's exit-radiance transfer T_i(q)
(shadowed and interreflected, albedo applied: prtkit.bake.exitance) when it hits a front face at q, and 0 when
it hits a back face (the inside of a closed object is black; the back-face fraction flags probes in geometry,
prtkit.volume.leaks). The R directions w_j are one stratified pattern over the whole sphere (scrambled Sobol,
mapped area-preservingly by z = 1 - 2u, phi = 2 pi v) shared by every probe, so the sum over a chunk of m probes
is ONE GEMM,  (n_out^2, R) @ (R, m c n_in^2),  and a gradient's central difference is that of one estimator
(common random numbers; prtkit.volume.gradients). Its error is not smooth in space where whole rays flip between
hit and miss at silhouettes, so neighbouring probes still see independent noise (docs/volume.md, "SH gradients").

The same rays give each probe's depth moments (mean distance and mean squared distance to the nearest surface,
capped at `max_depth`) in a small octahedral map, for DDGI-style Chebyshev visibility at interpolation time
(prtkit.volume.leaks).

`VolumeSamples` is the sample set every later layer reads (interpolation, gradients, the .vol file, the
parameterised radiance volume of issue #16): flat arrays indexed by probe, documented below.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from .._util import n_threads, progress as progress_bar
from ..bake.matrix import IncidentGather, sphere_pattern
from ..errors import PrtkitError
from ..scene.raycast import parallel_chunks
from .octahedral import octahedral_directions

__all__ = ["VolumeSamples", "sphere_pattern", "volume_samples", "radiance_probes", "DEPTH_RESOLUTION"]

#: Side of each probe's octahedral depth-moment map (DDGI uses 16; 8 is enough for the visibility weights).
DEPTH_RESOLUTION = 8
#: Sharpness of the cosine lobe that filters ray distances into depth texels (DDGI's depth filter).
DEPTH_LOBE_POWER = 24.0
#: Rays per chunk of probes (one Embree call and one GEMM each).
RAYS_PER_CHUNK = 1 << 17


@dataclass
class VolumeSamples:
    """Transfer matrices at points in space (the sample set of a volume; all arrays indexed by probe).

    Attributes
    ----------
    positions : (n, 3) float64
        Where the samples are (after any relocation).
    transfer : (n, c, n_out**2, n_in**2) float32
        L_in(x_p)[:, ch] = transfer[p, ch] @ l[:, ch]; c = 3 when the scene's albedos differ per channel, else 1
        (broadcast over RGB).
    order_in, order_out : int
    backface : (n,) float32
        Fraction of the probe's rays that hit a back face (> ~0.25: the probe is inside geometry).
    depth : (n, r, r, 2) float32
        Octahedral map (prtkit.volume.octahedral) of the mean distance and mean squared distance to the first
        hit, capped at `max_depth`.
    max_depth : float
    valid : (n,) bool
        False for probes judged inside geometry (their transfer was replaced by dilation, if requested).
    gradients : (n, g, c, n_out**2, n_in**2) float32 or None
        Directional derivatives d T / d s along `gradient_dirs` (g, 3) unit vectors.
    gradient_dirs : (g, 3) float64 or None
    metadata : dict
    """

    positions: np.ndarray
    transfer: np.ndarray
    order_in: int
    order_out: int
    backface: np.ndarray
    depth: np.ndarray
    max_depth: float
    valid: np.ndarray | None = None
    gradients: np.ndarray | None = None
    gradient_dirs: np.ndarray | None = None
    metadata: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.valid is None:
            self.valid = np.ones(len(self.positions), bool)

    @property
    def n(self) -> int:
        return len(self.positions)

    @property
    def channels(self) -> int:
        return self.transfer.shape[1]

    def radiance(self, light) -> np.ndarray:
        """(n, n_out**2, 3) float64: the incident radiance SH at every probe under `light` (n_in**2, 3)."""
        return radiance_probes(self.transfer, light)


def radiance_probes(transfer: np.ndarray, light) -> np.ndarray:
    """Plain SH probes for a fixed light: L_in(x) = T(x) l per channel.

    Parameters
    ----------
    transfer : (n, c, n_out**2, n_in**2) float, c in {1, 3}
    light : (n_in**2, 3) float

    Returns
    -------
    (n, n_out**2, 3) float64

    Examples
    --------
    >>> T = np.eye(4)[None, None]                    # one probe that sees the sky unchanged
    >>> radiance_probes(T, np.ones((4, 3)))[0, :, 0]
    array([1., 1., 1., 1.])
    """
    t = np.asarray(transfer, np.float64)
    l = np.asarray(light, np.float64)
    if l.ndim != 2 or l.shape != (t.shape[-1], 3):
        raise PrtkitError(f"light must be ({t.shape[-1]}, 3) SH coefficients (order {int(np.sqrt(t.shape[-1]))}, "
                          f"RGB), got shape {l.shape}")
    if t.shape[1] == 1:
        return np.einsum("noi,ic->noc", t[:, 0], l)
    return np.einsum("ncoi,ic->noc", t, l)


def _depth_filter(dirs: np.ndarray, resolution: int) -> np.ndarray:
    """(R, r*r) float32 weights: ray j's share of texel t, max(0, w_j . w_t)^power normalised per texel."""
    texel = octahedral_directions(resolution).reshape(-1, 3)
    w = np.maximum(dirs @ texel.T, 0.0) ** DEPTH_LOBE_POWER
    w /= np.maximum(w.sum(axis=0, keepdims=True), 1e-30)
    return w.astype(np.float32)


def volume_samples(exitance, points, order_in: int = 3, order_out: int = 3, rays: int = 1024, seed: int = 0,
                   max_depth: float | None = None, progress: bool = True, threads: int | None = None) -> VolumeSamples:
    """Transfer matrices T(x) at `points` (module docstring), from a baked scene.

    Parameters
    ----------
    exitance : prtkit.bake.exitance.ExitTransfer
        The scene's surfaces and their exit transfer (its order must be >= order_in).
    points : (n, 3) float
    order_in, order_out : int
        SH orders of the distant light and of the incident radiance.
    rays : int
        Directions over the sphere per probe.
    seed : int
    max_depth : float, optional
        Cap of the depth moments (default: the scene's diagonal).
    progress : bool
    threads : int, optional

    Returns
    -------
    VolumeSamples

    Examples
    --------
    >>> from prtkit.bake.exitance import exit_transfer
    >>> from prtkit.scene import Scene, object_from_arrays
    >>> from prtkit.scene.shapes import plane_mesh
    >>> floor = object_from_arrays("floor", *plane_mesh(2.0, 1)[:2], albedo=0.5)
    >>> ex = exit_transfer(Scene([floor]), mode="shadowed", order=2, rays=64, progress=False)
    >>> vs = volume_samples(ex, [[0, 1e3, 0]], 2, 2, rays=4096, progress=False)   # far above: sees the sky
    >>> bool(np.allclose(vs.transfer[0, 0], np.eye(4), atol=0.02))
    True
    """
    p = np.asarray(points, np.float64)
    if p.ndim != 2 or p.shape[1] != 3 or len(p) == 0 or not np.all(np.isfinite(p)):
        raise PrtkitError(f"volume points must be a non-empty finite (n, 3) array, got shape {p.shape}")
    if order_in > exitance.order:
        raise PrtkitError(f"order_in {order_in} is above the surface bake's order {exitance.order}")
    world = exitance.world
    # the kernel the surface matrix bake shares (prtkit.bake.matrix: one Embree call and one GEMM per chunk)
    gather = IncidentGather(world.caster, world.diag, order_in, order_out, rays, seed, exitance)
    dirs, R = gather.dirs, gather.R
    nin2, nout2 = order_in ** 2, order_out ** 2
    filt = _depth_filter(dirs, DEPTH_RESOLUTION)                                     # (R, r*r)
    cap = float(world.diag if max_depth is None else max_depth)
    c = exitance.channels
    n = len(p)
    transfer = np.empty((n, c, nout2, nin2), np.float32)
    backface = np.empty(n, np.float32)
    depth = np.empty((n, DEPTH_RESOLUTION, DEPTH_RESOLUTION, 2), np.float32)
    tmin = gather.tmin
    m = max(1, RAYS_PER_CHUNK // R)

    def work(a, b):
        mm = b - a
        t, h = gather.chunk(p[a:b])
        hit, front = h["hit"], h["front"]
        transfer[a:b] = t[:, :, 0]
        backface[a:b] = (hit & ~front).reshape(R, mm).mean(axis=0)
        dist = np.where(hit, np.minimum(h["tfar"] + tmin, cap), cap).reshape(R, mm)
        mom = filt.T @ np.stack([dist, dist * dist], axis=-1).reshape(R, 2 * mm)     # (r*r, mm*2)
        depth[a:b] = mom.reshape(DEPTH_RESOLUTION, DEPTH_RESOLUTION, mm, 2).transpose(2, 0, 1, 3)

    from threadpoolctl import threadpool_limits

    with threadpool_limits(1), progress_bar(n, "volume samples", "probe",
                                            disable=None if progress else True) as bar:
        parallel_chunks(work, n, m, threads or n_threads(), on_done=bar.update)
    meta = {"rays": R, "seed": seed, "order_in": order_in, "order_out": order_out,
            "surface": exitance.settings.metadata(), "estimator": "4pi/R sum Y_out(w) F(w), shared Sobol sphere "
            "pattern, miss: Y_in, front hit: exit transfer, back hit: 0"}
    return VolumeSamples(p, transfer, order_in, order_out, backface, depth, cap, metadata=meta)
