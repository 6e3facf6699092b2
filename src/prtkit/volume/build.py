"""`bake_volume`: a scene's volume samples on a grid or an adaptive layout, with leak handling and gradients.

Steps: the surfaces' exit transfer (prtkit.bake.exitance), the layout's probes, their samples
(prtkit.volume.samples), invalidation and dilation of probes inside geometry (prtkit.volume.leaks), and the
SH gradients by central differences (prtkit.volume.gradients).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, replace

import numpy as np

from ..bake.exitance import exit_transfer
from ..bake.settings import BakeSettings
from ..errors import PrtkitError
from .gradients import central_difference, central_difference_points, gradient_directions, stencil_steps
from .grid import probe_grid
from .leaks import BACKFACE_LIMIT, dilate, invalid_probes, relocate
from .samples import DEPTH_RESOLUTION, volume_samples
from .tetra import TetLayout, refine_cells
from .volume import Volume

__all__ = ["VolumeSettings", "bake_volume", "bytes_per_probe"]


@dataclass(frozen=True)
class VolumeSettings:
    """The settings of a volume bake.

    Parameters
    ----------
    order_in, order_out : int
        SH orders of the distant light and of the stored incident radiance.
    rays : int
        Directions over the sphere per probe.
    spacing : float, optional / probes : int, optional
        Grid spacing, or a probe budget (exactly one; default: spacing = diagonal / 16).
    bounds : (2, 3) float, optional
        The volume's box (default: the scene's bounding box). It must overlap the scene.
    adaptive : bool
        Refine cells near surfaces or where the irradiance varies by more than `threshold` (tetrahedral layout).
    threshold : float
        Relative irradiance range over a cell's probes that triggers refinement.
    gradients : {0, 1, 2, 3}
        SH gradient directions stored per probe (prtkit.volume.gradients.GRADIENT_AXES).
    gradient_step : float, optional
        Central-difference step h (default: spacing / 8), shortened per probe where a surface is nearer than 2 h
        along a gradient direction (prtkit.volume.gradients.stencil_steps).
    gradient_rays : int, optional
        Rays per point of the central-difference stencil (default: `rays`). The stencil's two points share one
        ray pattern (common random numbers), so the difference is the estimator's own derivative; what remains is
        the rays that flip between hit and miss at silhouettes within the step, noise of about
        1 / (gradient_rays^(3/4) h) (docs/volume.md, "SH gradients"). More rays here cut it without the cost of
        more rays at every probe.
    backface_limit : float
        Probes with more back-face hits count as inside geometry.
    relocate : bool
        Move probes inside geometry through their nearest back face and sample them again (virtual offset);
        those still inside are invalidated and dilated.
    surface : BakeSettings
        The surfaces' bake (mode, bounces, rays; its order is raised to order_in).
    seed : int
    """

    order_in: int = 3
    order_out: int = 3
    rays: int = 1024
    spacing: float | None = None
    probes: int | None = None
    bounds: tuple | None = None
    adaptive: bool = False
    threshold: float = 0.25
    gradients: int = 0
    gradient_step: float | None = None
    gradient_rays: int | None = None
    backface_limit: float = BACKFACE_LIMIT
    relocate: bool = False
    surface: BakeSettings = field(default_factory=lambda: BakeSettings(order=3, rays=256, bounces=1))
    seed: int = 0

    def __post_init__(self):
        for name in ("order_in", "order_out"):
            v = getattr(self, name)
            if not isinstance(v, (int, np.integer)) or not 1 <= v <= 8:
                raise PrtkitError(f"{name} must be an integer from 1 to 8, got {v!r}")
        if not isinstance(self.rays, (int, np.integer)) or not 16 <= self.rays <= 1 << 16:
            raise PrtkitError(f"rays must be an integer from 16 to 65536, got {self.rays!r}")
        if self.gradient_rays is not None and (not isinstance(self.gradient_rays, (int, np.integer))
                                               or not 16 <= self.gradient_rays <= 1 << 18):
            raise PrtkitError(f"gradient_rays must be an integer from 16 to 262144, got {self.gradient_rays!r}")
        if self.gradients not in (0, 1, 2, 3):
            raise PrtkitError(f"gradients must be 0, 1, 2 or 3, got {self.gradients!r}")
        if self.spacing is not None and self.probes is not None:
            raise PrtkitError("give spacing or probes, not both")
        if self.surface.order < self.order_in:
            object.__setattr__(self, "surface", replace(self.surface, order=self.order_in))

    def metadata(self) -> dict:
        d = asdict(self)
        d["surface"] = self.surface.metadata()
        return d


def bytes_per_probe(s: VolumeSettings, channels: int = 3) -> int:
    """Bytes one probe costs in memory during and after the bake (transfer, gradients, depth, work)."""
    k = channels * s.order_out ** 2 * s.order_in ** 2 * 4
    return k * (1 + s.gradients) + DEPTH_RESOLUTION ** 2 * 8 + 64


#: A volume must overlap the scene's box grown by this fraction of its diagonal (a flat scene, a floor, still has
#: a volume above it; a box far away from every surface is a mistake).
BOUNDS_MARGIN = 0.5


def _overlap(bounds: np.ndarray, scene_box: np.ndarray) -> bool:
    pad = BOUNDS_MARGIN * float(np.linalg.norm(scene_box[1] - scene_box[0]))
    return bool(np.all(bounds[0] <= scene_box[1] + pad) and np.all(bounds[1] >= scene_box[0] - pad))


def bake_volume(scene, settings: VolumeSettings | None = None, *, progress: bool = True, exitance=None,
                **kwargs) -> Volume:
    """Bake a volume (module docstring).

    Parameters
    ----------
    scene : Scene or path
    settings : VolumeSettings, optional; **kwargs replace its fields.
    progress : bool
    exitance : ExitTransfer, optional
        The surfaces' bake, when already done (several volumes of one scene).

    Returns
    -------
    Volume
    """
    s = replace(settings or VolumeSettings(), **kwargs)
    ex = exitance if exitance is not None else exit_transfer(scene, s.surface, progress=progress)
    world = ex.world
    sbox = np.stack([world.positions.min(axis=0), world.positions.max(axis=0)])
    b = sbox if s.bounds is None else np.asarray(s.bounds, np.float64)
    if b.shape != (2, 3) or not np.all(np.isfinite(b)) or np.any(b[1] < b[0]):
        raise PrtkitError(f"bounds must be two corners min <= max, got {np.asarray(s.bounds).tolist()}")
    if not _overlap(b, sbox):
        raise PrtkitError(f"bounds {b.round(4).tolist()} do not intersect the scene (its box is "
                          f"{sbox.round(4).tolist()}, grown by {BOUNDS_MARGIN:g} of its diagonal)")
    spacing = s.spacing if (s.spacing is not None or s.probes is not None) else float(np.linalg.norm(b[1] - b[0])) / 16
    grid = probe_grid(b, spacing=spacing if s.probes is None else None, probes=s.probes,
                      bytes_per_probe=bytes_per_probe(s, ex.channels))
    h = float(min(grid.spacing))
    # depth moments capped at twice the spacing (DDGI caps at about 1.5x): beyond every interpolation probe's reach
    # (sqrt(3) h), and short enough that sky rays past a wall's edge do not swamp the mean
    kw = dict(order_in=s.order_in, order_out=s.order_out, rays=s.rays, seed=s.seed, progress=progress,
              max_depth=2.0 * float(max(grid.spacing)))
    samples = volume_samples(ex, grid.positions(), **kw)
    layout = grid
    if s.adaptive:
        from scipy.spatial import cKDTree

        shape = np.asarray(grid.shape)
        cells = np.maximum(shape - 1, 1)
        axes = [grid.origin[a] + (np.arange(cells[a]) + 0.5) * grid.spacing[a] for a in range(3)]
        centres = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
        surf = np.concatenate([world.positions, world.cache.positions])
        near = (cKDTree(surf).query(centres)[0] < 0.87 * h).reshape(tuple(cells))
        dc = samples.transfer[:, :, 0, 0].mean(axis=1).reshape(tuple(shape))  # DC under the constant sky
        corner = np.stack([dc[i:i + cells[0], j:j + cells[1], k:k + cells[2]] if shape.min() > 1 else dc
                           for i in (0, 1) for j in (0, 1) for k in (0, 1)])
        mean = np.maximum(np.abs(corner).mean(axis=0), 1e-12)
        varies = (corner.max(axis=0) - corner.min(axis=0)) / mean > s.threshold
        extra = refine_cells(grid.origin, h, shape, near, varies)
        if len(extra):
            fine = volume_samples(ex, extra, **kw)
            samples = _concat(samples, fine)
        layout = TetLayout.from_points(samples.positions, box=grid.bounds)
    n_moved = 0
    if s.relocate:
        bad = np.flatnonzero(invalid_probes(samples.backface, s.backface_limit))
        if len(bad):
            moved = volume_samples(ex, relocate(world.caster, samples.positions[bad], push=1e-3 * h), **kw)
            good = ~invalid_probes(moved.backface, s.backface_limit)
            keep = bad[good]
            samples.positions[keep] = moved.positions[good]
            samples.transfer[keep] = moved.transfer[good]
            samples.backface[keep] = moved.backface[good]
            samples.depth[keep] = moved.depth[good]
            n_moved = len(keep)
    samples.valid = ~invalid_probes(samples.backface, s.backface_limit)
    n_invalid = int((~samples.valid).sum())
    if n_invalid:
        samples.transfer = dilate(samples.transfer, samples.positions, samples.valid, 1.01 * np.sqrt(3) * h)
    if s.gradients:
        dirs = gradient_directions(s.gradients)
        step = stencil_steps(world.caster, samples.positions, dirs, s.gradient_step or h / 8)   # (2, n, g)
        pts = central_difference_points(samples.positions, dirs, step)
        diff = volume_samples(ex, pts, **{**kw, "rays": s.gradient_rays or s.rays})
        samples.gradients = central_difference(diff.transfer, samples.n, len(dirs), step).astype(np.float32)
        samples.gradient_dirs = dirs
    samples.metadata.update({"volume_settings": s.metadata(), "invalid_probes": n_invalid, "relocated_probes": n_moved,
                             "layout": "tetrahedra" if s.adaptive else "grid", "grid_spacing": list(grid.spacing),
                             "grid_shape": list(grid.shape), "bounds": b.tolist()})
    return Volume(samples, layout, dict(samples.metadata))


def _concat(a, b):
    from .samples import VolumeSamples

    return VolumeSamples(np.concatenate([a.positions, b.positions]), np.concatenate([a.transfer, b.transfer]),
                         a.order_in, a.order_out, np.concatenate([a.backface, b.backface]),
                         np.concatenate([a.depth, b.depth]), a.max_depth, metadata=dict(a.metadata))
