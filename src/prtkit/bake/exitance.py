"""Exit-radiance transfer of every surface point the bounce passes know, for rays cast from outside the bake.

A ray from a point in space (a volume sample, prtkit.volume) that hits a diffuse surface at q sees the exit
radiance B(q) = T(q) . l, with T the shadowed (and interreflected) transfer with the albedo applied:

    T(q) = rho_q D_q + sum_k rho_q G_k(q)        (transport.py: direct pass, then bounce k gathers T_(k-1))

This module runs the baker's passes with the bounce sources (all vertices, receivers and blockers, and the
surface cache's points) as the output samples and keeps their summed exit transfer, so that `at_hits` can
interpolate it at any hit (tri, u, v) through the surface cache, exactly as a bounce pass does. The surface
cache is always built (also for a shadowed-only bake), so the light on a two-triangle wall is not tied to its
four corners.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numba import njit

from .api import as_scene, is_grey, Passes, World
from .settings import BakeSettings
from .transport import cache_corners, direct_pass

__all__ = ["ExitTransfer", "exit_transfer"]


@dataclass
class ExitTransfer:
    """The baked scene as seen from space: its Embree scene, surface cache and the exit transfer of its points.

    Attributes
    ----------
    world : the baker's world (objects, caster, cache; see bake/api.py `World`).
    transfer : (P, c, order**2) float32
        Exit-radiance transfer of the P bounce sources (vertices, then cache points), albedo applied:
        B(q) = transfer[q, ch] . l[:, ch].
    order : int
    settings : BakeSettings
    parts : (P, b, c, order**2) float32 or None
        The same transfer bounce by bounce (part 0: the directly lit surface; part k: its k-th bounce); their
        sum is `transfer`. The surface matrix bake (prtkit.bake.matrix) keeps them apart.
    """

    world: object
    transfer: np.ndarray
    order: int
    settings: BakeSettings
    parts: np.ndarray | None = None

    @property
    def channels(self) -> int:
        return self.transfer.shape[1]

    def at_hits(self, tri, u, v, parts: bool = False) -> np.ndarray:
        """(h, c, order**2) float32: the exit transfer interpolated at hits (tri, u, v) (Embree barycentrics);
        with `parts`, (h, b, c, order**2): each bounce's part."""
        src = self.transfer if not parts else self.parts.reshape(len(self.parts), -1, self.transfer.shape[2])
        out = np.empty((len(tri),) + src.shape[1:], np.float32)
        c = self.world.cache
        _interpolate(np.asarray(tri, np.int32), np.asarray(u, np.float32), np.asarray(v, np.float32), c.tri_level,
                     c.tri_cells, c.cell_level, c.cell_start, c.ids, src, out)
        return out if not parts else out.reshape((len(tri),) + self.parts.shape[1:])


@njit(cache=True, nogil=True)
def _interpolate(tri, u, v, tri_level, tri_cells, cell_level, cell_start, ids, transfer, out):
    # serial: it runs inside the ray-casting worker threads (numba's default workqueue layer aborts on
    # concurrent parallel kernels)
    for h in range(len(tri)):
        x0, x1, x2, w0, w1, w2 = cache_corners(tri[h], np.float64(u[h]), np.float64(v[h]), tri_level, tri_cells,
                                          cell_level, cell_start, ids)
        for ch in range(transfer.shape[1]):
            for i in range(transfer.shape[2]):
                out[h, ch, i] = w0 * transfer[x0, ch, i] + w1 * transfer[x1, ch, i] + w2 * transfer[x2, ch, i]


def exit_transfer(scene, settings: BakeSettings | None = None, *, progress: bool = True, keep_parts: bool = False,
                  **kwargs) -> ExitTransfer:
    """Bake the exit-radiance transfer of every surface point of `scene` (see the module docstring).

    Parameters
    ----------
    scene : Scene or path
    settings : BakeSettings, optional
        mode "unshadowed", "shadowed" or "interreflected" (with its bounces), order, rays, seed, ...
    progress : bool
    keep_parts : bool
        Also keep each bounce's part (`ExitTransfer.parts`).
    **kwargs : fields of BakeSettings.

    Returns
    -------
    ExitTransfer

    Examples
    --------
    >>> from prtkit.scene import Scene, object_from_arrays
    >>> from prtkit.scene.shapes import plane_mesh
    >>> floor = object_from_arrays("floor", *plane_mesh(2.0, 1)[:2], albedo=0.5)
    >>> ex = exit_transfer(Scene([floor]), mode="shadowed", order=2, rays=64, progress=False)
    >>> round(float(ex.transfer[0, 0, 0] * 2 * np.sqrt(np.pi)), 3)    # rho * E / pi for the constant sky: 0.5
    0.5
    """
    s = BakeSettings.from_kwargs(settings, **kwargs)
    scene = as_scene(scene)
    from threadpoolctl import threadpool_limits

    with threadpool_limits(1):
        # the cache is built for every mode (a shadowed-only world would interpolate from vertices only)
        world = World(scene, s if s.interreflected else replace(s, mode="interreflected", bounces=1))
        run = Passes(world, None, s, progress)
        sources = run.sources
        c = 1 if is_grey(sources.albedo, sources.active) else 3
        rho = sources.albedo[:, :c].astype(np.float32)[:, :, None]
        if not s.interreflected:
            d_src = direct_pass(run.tracer, sources, s.order, run.pattern, run.y_pattern, s.shadowed, 0, None)
            t = np.ascontiguousarray(rho * d_src[:, None, :].astype(np.float32))
            return ExitTransfer(world, t, s.order, s, t[:, None].copy() if keep_parts else None)
        _, d_src = run.direct()
        n2, nb2 = s.order ** 2, s.effective_bounce_order ** 2
        total = rho * d_src[:, None, :].astype(np.float32)
        prev = np.ascontiguousarray(total[:, :, :nb2])
        parts = [total.copy()] if keep_parts else None
        for k in range(1, s.max_bounces + 1):
            _, g_src = run.bounce(k, prev)
            prev = rho * g_src
            total[:, :, :nb2] += prev
            if keep_parts:
                parts.append(np.zeros_like(total))
                parts[-1][:, :, :nb2] = prev
            if s.tolerance is not None and np.abs(prev[:, :, 0]).mean() <= s.tolerance * np.abs(total[:, :, 0]).mean():
                break
        assert total.shape[2] == n2
    return ExitTransfer(world, np.ascontiguousarray(total, np.float32), s.order, s,
                        None if parts is None else np.ascontiguousarray(np.stack(parts, axis=1), np.float32))
