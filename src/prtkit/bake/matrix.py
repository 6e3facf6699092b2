"""Transfer matrices: the incident radiance at a point as a linear map of the distant light (glossy PRT).

Sloan, Kautz and Snyder 2002 (talk: "Glossy transfer"). At a point x the incident radiance L_in(x, w),
projected to SH of order n_out, is linear in the distant light l (SH of order n_in):

    L_in(x) = T(x) l,     T_oi(x) = Int_S2 Y_o(w) F_i(x, w) V_x(w) dw  ~=  4 pi / R sum_j Y_o(w_j) F_i(x, w_j)

with F_i(x, w) = Y_i(w) when the ray x + t w escapes (the sky), the exit-radiance transfer T_i(q) of the surface
it hits at a front face q (shadowed and interreflected, albedo applied: prtkit.bake.exitance), 0 at a back face.
At a surface sample with normal n, V_x(w) = [w . n > 0] (light from below the surface never arrives: for an
unshadowed convex object T is the projection operator of the visible hemisphere) and only those rays are cast.

The R directions w_j are one stratified pattern over the whole sphere (`sphere_pattern`) shared by every sample,
so the sky's part of a chunk of m samples is ONE GEMM on the escape mask V (R, m),  V^T @ P  with P_j = the
outer product Y_out(w_j) Y_in(w_j)^T (R, n_out^2 n_in^2), and the hit surfaces' part is one more,
(n_out^2, R) @ (R, m c b n_in^2),  with b the bounce parts kept apart (part k + 1: the light the hit surfaces
reflect after k bounces of their own).

`IncidentGather` is that kernel, shared by the volume samples (prtkit.volume.samples: points in space) and the
surface-sample matrix bake `bake_matrices` (vertices of the receivers).
"""

from __future__ import annotations

import time
import warnings
from dataclasses import replace

import numpy as np

from .._util import check_memory, n_threads, progress as progress_bar
from ..errors import PrtkitError
from ..scene.offset import OFFSET_FRACTION
from ..scene.raycast import parallel_chunks
from ..sh import eval_sh
from .settings import BakeSettings

__all__ = ["sphere_pattern", "IncidentGather", "bake_matrices", "matrix_bake_bytes", "RAYS_PER_CHUNK"]

#: Rays per chunk of samples (one Embree call and one GEMM each).
RAYS_PER_CHUNK = 1 << 17


def sphere_pattern(n: int, seed: int = 0) -> np.ndarray:
    """(n, 3) float64 unit directions over the whole sphere, stratified (scrambled Sobol, equal-area map).

    Examples
    --------
    >>> d = sphere_pattern(4096)
    >>> bool(np.allclose(np.linalg.norm(d, axis=1), 1)), bool(abs(d.mean(axis=0)).max() < 0.01)
    (True, True)
    """
    from scipy.stats import qmc

    with warnings.catch_warnings():  # non-power-of-two counts lose a little balance; that is fine here
        warnings.simplefilter("ignore")
        u = qmc.Sobol(d=2, scramble=True, seed=np.random.default_rng([seed, 0x50FE])).random(n)
    z = 1.0 - 2.0 * u[:, 0]
    r = np.sqrt(np.maximum(0.0, 1.0 - z * z))
    phi = 2.0 * np.pi * u[:, 1]
    # +Y up: put the pattern's pole on y (irrelevant for the estimator, kept for readable depth maps)
    return np.stack([r * np.cos(phi), z, r * np.sin(phi)], axis=-1)


class IncidentGather:
    """The shared kernel: transfer matrices of a chunk of points from one Embree call and one GEMM.

    Parameters
    ----------
    caster : prtkit.scene.raycast.RayCaster
        The scene's rays (its Embree scene); None: nothing blocks (unshadowed).
    diag : float
        The scene's diagonal (ray offsets).
    order_in, order_out : int
    rays : int
        Directions over the whole sphere (a surface sample casts the half above its tangent plane).
    seed : int
    exitance : prtkit.bake.exitance.ExitTransfer or None
        What a front-face hit contributes; None: 0 (shadowed only).
    parts : bool
        Keep the sky and each of the exitance's bounce parts apart (needs `exitance.parts`).
    channels : int
        1 or 3 (the exitance's, when there is one).
    """

    def __init__(self, caster, diag: float, order_in: int, order_out: int, rays: int, seed: int = 0,
                 exitance=None, parts: bool = False, channels: int = 1):
        self.caster, self.exitance, self.parts = caster, exitance, bool(parts)
        self.dirs = sphere_pattern(int(rays), seed)
        self.R = len(self.dirs)
        self.nin2, self.nout2 = order_in ** 2, order_out ** 2
        self.y_in = eval_sh(self.dirs, order_in).astype(np.float32)                                  # (R, nin2)
        self.y_out_w = (eval_sh(self.dirs, order_out) * (4.0 * np.pi / self.R)).T.astype(np.float32).copy()
        self.dirs32 = self.dirs.astype(np.float32)
        # the sky's part of every sample is sum_j V_pj Y_out(w_j) Y_in(w_j)^T: the outer products per direction,
        # (R, nout2 nin2), make it the GEMM  V^T (m, R) @ P (R, nout2 nin2)  on a visibility matrix of bytes
        self.sky_table = (self.y_out_w.T[:, :, None] * self.y_in[:, None, :]).reshape(self.R, -1).copy()
        self.tmin = 1e-6 * diag
        self.c = exitance.channels if exitance is not None else int(channels)
        if exitance is not None and exitance.order < order_in:
            raise PrtkitError(f"order_in {order_in} is above the surface bake's order {exitance.order}")
        n_ex = (exitance.parts.shape[1] if parts else 1) if exitance is not None else 0
        self.b = 1 + n_ex if parts else 1
        self.rays_cast = 0

    def chunk(self, origins: np.ndarray, normals: np.ndarray | None = None):
        """Transfer matrices of m points.

        Parameters
        ----------
        origins : (m, 3) float64
            Ray origins (already moved off their surface, for surface samples).
        normals : (m, 3) float64 or None
            Surface samples: only directions with w . n > 0 count (and are cast).

        Returns
        -------
        t : (m, c, b, n_out**2, n_in**2) float32
        hits : dict of (R * m,) arrays, ray index j * m + point: "hit", "front" (bool), "tfar" (float32, inf
            where nothing was hit or no ray was cast).
        """
        R, mm, c, b, nin2 = self.R, len(origins), self.c, self.b, self.nin2
        up = np.ones((R, mm), bool) if normals is None else (self.dirs @ np.asarray(normals, np.float64).T) > 0
        cast = np.flatnonzero(up.reshape(-1))
        hit = np.zeros(R * mm, bool)
        front = np.zeros(R * mm, bool)
        tfar = np.full(R * mm, np.inf, np.float32)
        miss = up.reshape(-1).copy()                                   # unshadowed: every upper direction
        hits = (np.zeros(0, np.int64),)
        if self.caster is not None and len(cast):
            d = self.dirs32[cast // mm]
            o = np.asarray(origins, np.float32)[cast % mm]
            res = self.caster._scene.run(np.ascontiguousarray(o + self.tmin * d), np.ascontiguousarray(d), output=1)
            self.rays_cast += len(cast)
            h = res["geomID"] >= 0
            hit[cast] = h
            front[cast] = h & (np.einsum("ij,ij->i", res["Ng"], d) < 0)
            tfar[cast] = np.where(h, res["tfar"], np.inf)
            miss[cast] = ~h
            fr = front[cast]
            hits = (cast[fr], res["primID"][fr], res["u"][fr], res["v"][fr])
        t = np.empty((mm, c, b, self.nout2, nin2), np.float32)
        # the sky (part 0): one GEMM on the escape mask
        t[:, :, 0] = (miss.reshape(R, mm).T.astype(np.float32) @ self.sky_table).reshape(mm, 1, self.nout2, nin2)
        if self.exitance is not None:
            # the hit surfaces' exit transfer: one GEMM,  (nout2, R) @ (R, mm c b' nin2)
            bh = b - 1 if self.parts else 1
            F = np.zeros((R * mm, c, bh, nin2), np.float32)
            if len(hits[0]):
                fi, prim, u, v = hits
                if self.parts:
                    F[fi] = self.exitance.at_hits(prim, u, v, parts=True)[..., :nin2].transpose(0, 2, 1, 3)
                else:
                    F[fi, :, 0] = self.exitance.at_hits(prim, u, v)[:, :, :nin2]
            g = (self.y_out_w @ F.reshape(R, mm * c * bh * nin2)).reshape(self.nout2, mm, c, bh, nin2)
            g = g.transpose(1, 2, 3, 0, 4)
            if self.parts:
                t[:, :, 1:] = g
            else:
                t[:, :, :1] += g
        elif b > 1:
            t[:, :, 1:] = 0.0
        return t, {"hit": hit, "front": front, "tfar": tfar}


def matrix_bake_bytes(n: int, order_in: int, order_out: int, channels: int, parts: int) -> int:
    """Bytes a matrix bake of n samples keeps: the total and each bounce part, float32.

    Examples
    --------
    >>> matrix_bake_bytes(1000, 5, 5, 3, 2) / 2 ** 20        # 625 floats per channel, 3 copies
    21.457672119140625
    """
    return int(n) * int(channels) * order_in ** 2 * order_out ** 2 * 4 * (int(parts) + 1)


def bake_matrices(scene, settings: BakeSettings | None = None, *, progress: bool = True, stream_dir=None,
                  **kwargs):
    """Transfer matrices (n_in -> n_out, per channel) at the receivers' vertices (module docstring).

    Parameters
    ----------
    scene : Scene or path
    settings : BakeSettings, optional
        order (n_in), order_out (n_out, default order), rays (directions over the whole sphere; about half are
        cast per sample), mode: "unshadowed" (no rays), "shadowed" (sky only) or "interreflected" (`bounces`
        bounces: the first is the directly lit diffuse surfaces the rays hit, each further one a bounce of the
        exit-transfer bake, prtkit.bake.exitance, run with `bounce_rays`), seed, threads.
    progress : bool
    stream_dir : path, optional
        Big meshes: keep the matrices in memory-mapped .npy files in this (existing) folder instead of RAM; each
        chunk's matrices go to disk as it is done, and `save_prtm` streams them into the .prtm. The memory
        check then counts only the chunks in flight.
    **kwargs : fields of BakeSettings.

    Returns
    -------
    prtkit.io.matrixfile.MatrixData
        transfer (n, c, order_out**2, order**2) and the parts (b, n, c, order_out**2, order**2): part 0 the sky
        (shadowed, or unshadowed), part k the k-th bounce. The sample's own BRDF is not applied (shading does it,
        prtkit.render.glossy); its albedo is stored for the diffuse term.

    Examples
    --------
    >>> from prtkit.scene import Scene, object_from_arrays
    >>> from prtkit.scene.shapes import plane_mesh
    >>> floor = object_from_arrays("floor", *plane_mesh(2.0, 1)[:2], albedo=0.5)
    >>> m = bake_matrices(Scene([floor]), mode="unshadowed", order=2, rays=4096, progress=False)
    >>> m.transfer.shape, round(float(m.transfer[0, 0, 0, 0]), 2)     # half the sphere: DC . DC = 1/2
    ((4, 1, 4, 4), 0.5)
    """
    from ..io.matrixfile import MatrixData
    from .api import as_scene, is_grey, receiver_geometry, World
    from .exitance import exit_transfer

    s = BakeSettings.from_kwargs(settings, **kwargs)
    if s.texels is not None:
        raise PrtkitError("texels: matrix bakes are per vertex only (a texel matrix bake is not implemented)")
    scene = as_scene(scene)
    if not scene.receivers:
        raise PrtkitError(f"scene {scene.name!r} has no receiver (nothing to bake)")
    if s.max_edge is not None:
        from ..scene.subdivide import subdivide_receivers

        scene = subdivide_receivers(scene, float(s.max_edge))
    n_out = s.order_out or s.order
    for o in scene.receivers:  # a lobe sharper than the incident radiance's order cannot be shaded
        if o.brdf is not None:
            o.brdf.check_order(n_out, f"object {o.name!r} (order_out {n_out})")
    t0 = time.perf_counter()
    from threadpoolctl import threadpool_limits

    with threadpool_limits(1):
        exitance = None
        if s.interreflected:
            # bounce 1 is the directly lit surface; bounces 2.. are the exit bake's own bounces
            ex_s = replace(s, mode="shadowed" if s.max_bounces <= 1 else "interreflected",
                           bounces=max(0, s.bounces - 1), rays=s.effective_bounce_rays, bounce_rays=None,
                           tolerance=None if s.max_bounces <= 1 else s.tolerance)
            exitance = exit_transfer(scene, ex_s, progress=progress, keep_parts=True)
            world = exitance.world
        else:
            world = World(scene, s)
        n = world.n_receiver_vertices
        albedo = world.albedo[:n]
        c = exitance.channels if exitance is not None else 1
        gather = IncidentGather(None if s.mode == "unshadowed" else world.caster, world.diag, s.order, n_out, s.rays,
                                s.seed, exitance, parts=True, channels=c)
        b = gather.b
        kept = 0 if stream_dir is not None else matrix_bake_bytes(n, s.order, n_out, c, b)
        check_memory(kept + RAYS_PER_CHUNK * c * b * s.order ** 2 * 4 * 2 * (s.threads or n_threads()),
                     f"matrix bake of {n} vertices at order {s.order} -> {n_out} with {b} part(s)")
        nin2, nout2 = s.order ** 2, n_out ** 2
        if stream_dir is None:
            parts = np.empty((b, n, c, nout2, nin2), np.float32)
        else:
            from pathlib import Path

            parts = np.lib.format.open_memmap(Path(stream_dir) / "bounces.npy", "w+", np.float32,
                                              (b, n, c, nout2, nin2))
        origins = world.positions[:n] + OFFSET_FRACTION * world.diag * world.offset_dirs[:n]
        normals = world.normals[:n]

        def work(a, e):
            t, _ = gather.chunk(origins[a:e], normals[a:e])
            parts[:, a:e] = t.transpose(2, 0, 1, 3, 4)

        m = max(1, RAYS_PER_CHUNK // gather.R * 2)  # about half the rays of a sample are cast
        t1 = time.perf_counter()
        with progress_bar(n, "matrix transfer", "vertex", disable=None if progress else True) as bar:
            parallel_chunks(work, n, m, s.threads or n_threads(), on_done=bar.update)
        gather_s = time.perf_counter() - t1
        if stream_dir is None:
            transfer = parts.sum(axis=0)
        else:  # summed chunk by chunk, so that no whole copy is ever in memory
            transfer = np.lib.format.open_memmap(Path(stream_dir) / "transfer.npy", "w+", np.float32,
                                                 (n, c, nout2, nin2))
            step = max(1, (64 << 20) // max(1, b * c * nout2 * nin2 * 4))
            for a in range(0, n, step):
                transfer[a:a + step] = parts[:, a:a + step].sum(axis=0)
        v, f, uv, ids = receiver_geometry(world)
        names = [o.name for o in world.receivers]
    meta = {"transfer": "matrix", "mode": s.mode, "bounces": b - 1, "rays": gather.R, "order_in": s.order,
            "order_out": n_out, "settings": s.metadata(), "rays_cast": int(gather.rays_cast),
            "gather_s": gather_s, "time_s": time.perf_counter() - t0, "objects": names,
            "brdfs": [None if o.brdf is None else o.brdf.to_dict() for o in world.receivers],
            "estimator": "4pi/R sum Y_out(w) F(w) [w.n > 0], shared Sobol sphere pattern, miss: Y_in, front hit: "
                         "exit transfer (bake/exitance.py), back hit: 0"}
    return MatrixData(order=s.order, order_out=n_out, sample_kind="vertices", positions=world.positions[:n],
                      normals=normals, albedo=albedo, albedo_applied=False, mesh_vertices=v, mesh_faces=f,
                      mesh_uvs=uv, object_ids=ids, transfer=transfer, bounces=parts, metadata=meta).validate()
