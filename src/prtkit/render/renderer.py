"""The CPU renderer: primary visibility by ray casting, then interpolation of baked exit radiance.

Primary visibility does not depend on the lighting, so a `View` traces its camera rays once and stores, for
every pixel, a sparse linear map from per-sample exit radiance to pixel colour (box filter over `spp` jittered
rays per pixel):

    pixel[q] = sum_p M[q, p] * L_out[p]  +  (1 - alpha[q]) env(d_q)

where alpha[q] is the fraction of q's rays that hit and d_q the direction through q's centre (the distant
lighting barely changes across one pixel, so one lookup per pixel stands in for one per missed ray).

For vertex bakes M holds the hit triangles' barycentric weights (Embree: P = (1-u-v) V0 + u V1 + v V2); for
texel bakes the hit's UV is looked up bilinearly in the texel grid, whose empty (gutter) texels were first filled
with their nearest baked texel, so no background colour bleeds in at UV seams. Relighting a frame is then one
sparse product: a lighting turntable re-traces nothing.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy import ndimage

from .._util import check_memory, n_threads, progress
from ..errors import PrtkitError
from ..scene.raycast import RayCaster, parallel_chunks
from .camera import Camera

__all__ = ["View", "render", "texel_index_map"]

_CHUNK = 1 << 16
#: Peak bytes of `View` per pixel and per (ray, barycentric corner): the sparse weights are built as int64 rows,
#: int64 columns and float64 values, then copied into CSR; per pixel: camera rays, hits, misses, the image.
#: Fitted to tracemalloc peaks on the demo bake (15% of rays hit; 256^2 at 4 spp: 280 B/pixel, 512^2 at 1 spp:
#: 174 B/pixel): about 78 B per hit corner and 139 B per pixel; the estimate assumes every ray hits.
_BYTES_PER_HIT_CORNER = 80
_BYTES_PER_PIXEL = 160


def texel_index_map(texel_coords, resolution) -> tuple[np.ndarray, np.ndarray]:
    """Sample index of every texel of a (W, H) layout, gutters filled with the nearest baked texel.

    Parameters
    ----------
    texel_coords : (n, 2) int (column, row), row 0 at the top (v = 1)
    resolution : (W, H)

    Returns
    -------
    index : (H, W) int64 sample index for every texel (nearest baked one in the gutter)
    baked : (H, W) bool, True where a sample was baked
    """
    W, H = int(resolution[0]), int(resolution[1])
    tc = np.asarray(texel_coords, dtype=np.int64)
    if len(tc) == 0:
        raise PrtkitError("the texel bake has no samples")
    if tc[:, 0].min() < 0 or tc[:, 0].max() >= W or tc[:, 1].min() < 0 or tc[:, 1].max() >= H:
        raise PrtkitError(f"texel_coords fall outside the {W}x{H} texel layout")
    index = np.full((H, W), -1, dtype=np.int64)
    index[tc[:, 1], tc[:, 0]] = np.arange(len(tc))
    baked = index >= 0
    if not baked.all():
        # Exact Euclidean distance transform: every gutter texel takes its nearest baked texel's sample.
        _, (ri, ci) = ndimage.distance_transform_edt(~baked, return_indices=True)
        index = index[ri, ci]
    return index, baked


class View:
    """Primary visibility of one camera over one bake, reusable for any lighting.

    Parameters
    ----------
    prt : PRTData or PRTCData
        Needs mesh_vertices/mesh_faces (and mesh_uvs, texel_coords, texel_resolution for texel bakes).
    camera : Camera
    spp : int
        Jittered rays per pixel (1 = pixel centres). Antialiasing by a box filter.
    seed : int
        Seed of the jitter.
    threads : int, optional
        Ray-casting threads (default every core).
    show_progress : bool

    Attributes
    ----------
    alpha : (H, W) float32
        Fraction of each pixel's rays that hit the geometry.

    Examples
    --------
    >>> view = View(prt, orbit(30, 20, bounds=bounds), spp=4)        # doctest: +SKIP
    >>> image = view.shade(exit_radiance(prt, light), background=env)  # doctest: +SKIP
    """

    def __init__(self, prt, camera: Camera, spp: int = 4, seed: int = 0, threads: int | None = None,
                 show_progress: bool = False):
        if prt.mesh_vertices is None or prt.mesh_faces is None or len(prt.mesh_faces) == 0:
            raise PrtkitError(f"this bake ({prt.sample_kind}) carries no mesh to render; "
                              "bake vertices or texels of a mesh to get images")
        if prt.sample_kind not in ("vertices", "texels"):
            raise PrtkitError(f"cannot render a {prt.sample_kind!r} bake: only vertices and texels map onto the "
                              "mesh (relight points with exit_radiance)")
        spp = int(spp)
        if not 1 <= spp <= 1024:
            raise PrtkitError(f"samples per pixel must be 1..1024, got {spp}")
        self.camera, self.spp, self.n_samples = camera, spp, int(prt.n_samples)
        W, H = camera.width, camera.height
        n_pix = W * H
        corners = 4 if prt.sample_kind == "texels" else 3
        check_memory(n_pix * (spp * corners * _BYTES_PER_HIT_CORNER + _BYTES_PER_PIXEL),
                     f"a {W}x{H} render at {spp} rays per pixel (--width, --height, --spp)")
        rng = np.random.default_rng(seed)
        caster = RayCaster(prt.mesh_vertices, prt.mesh_faces)
        faces = np.asarray(prt.mesh_faces, dtype=np.int64)
        texel_index = None
        if prt.sample_kind == "texels":
            if prt.mesh_uvs is None or prt.texel_resolution is None or prt.texel_coords is None:
                raise PrtkitError("a texel bake needs mesh_uvs, texel_resolution and texel_coords to render")
            texel_index, _ = texel_index_map(prt.texel_coords, prt.texel_resolution)

        rows, cols, vals = [], [], []
        miss_pix = []
        bar = progress(n_pix * spp, "render", "ray", disable=None if show_progress else True)
        for j in range(spp):
            offsets = None if spp == 1 else _stratified(j, spp, n_pix, rng)
            o, d = camera.rays(offsets)

            def cast(a, b, o=o, d=d):
                return caster.intersect(o[a:b], d[a:b])

            parts = parallel_chunks(cast, n_pix, _CHUNK, threads or n_threads(), on_done=bar.update)
            tri = np.concatenate([h.tri for h in parts])
            u = np.concatenate([h.u for h in parts]).astype(np.float64)
            v = np.concatenate([h.v for h in parts]).astype(np.float64)
            hit = tri >= 0
            pix = np.flatnonzero(hit)
            miss = np.flatnonzero(~hit)
            miss_pix.append(miss)
            w_bary = np.stack([1.0 - u[hit] - v[hit], u[hit], v[hit]], axis=1)
            if prt.sample_kind == "texels":
                idx, w = _texel_weights(prt, texel_index, faces[tri[hit]], w_bary)
            else:
                idx, w = faces[tri[hit]], w_bary
            rows.append(np.repeat(pix, idx.shape[1]))
            cols.append(idx.ravel())
            vals.append(w.ravel() / spp)
        bar.close()
        self.weights = sp.csr_matrix(
            (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n_pix, self.n_samples))
        self.weights.sum_duplicates()
        misses = np.bincount(np.concatenate(miss_pix), minlength=n_pix)
        self.alpha = ((spp - misses) / spp).astype(np.float32).reshape(H, W)
        self.miss_pixels = np.flatnonzero(misses)
        self.miss_weights = (misses[self.miss_pixels] / spp).astype(np.float32)
        self.miss_directions = camera.rays()[1][self.miss_pixels]

    def shade(self, radiance, background=None) -> np.ndarray:
        """(H, W, 3) float32 linear image from per-sample exit radiance (n, 3) and an environment callable.

        `background(directions (k, 3)) -> (k, 3)` gives what missed rays see; None is black.
        """
        rad = np.asarray(radiance, dtype=np.float32)
        if rad.shape != (self.n_samples, 3):
            raise PrtkitError(f"exit radiance must have shape ({self.n_samples}, 3), got {rad.shape}")
        img = np.asarray(self.weights @ rad, dtype=np.float32)
        if background is not None and len(self.miss_pixels):
            bg = np.asarray(background(self.miss_directions), dtype=np.float32)
            img[self.miss_pixels] += bg * self.miss_weights[:, None]
        return img.reshape(self.camera.height, self.camera.width, 3)


def _texel_weights(prt, index, tri_vertices, w_bary):
    """Bilinear texel weights (k, 4) and sample indices (k, 4) at the UV of each hit."""
    from ..bake.texels import bilinear_lookup

    uv = np.einsum("kj,kjc->kc", w_bary, np.asarray(prt.mesh_uvs, dtype=np.float64)[tri_vertices])
    return bilinear_lookup(uv, prt.texel_resolution, index)


def _stratified(j: int, spp: int, n_pix: int, rng) -> np.ndarray:
    """(n_pix, 2) sub-pixel offsets for ray j of `spp`: one jittered cell of a k x k grid when spp = k^2,
    else uniform over the pixel (a partial grid would leave part of the pixel unsampled)."""
    k = int(round(np.sqrt(spp)))
    if k * k != spp:
        return rng.random((n_pix, 2))
    cx, cy = j % k, (j // k) % k
    return (np.array([cx, cy], dtype=np.float64) + rng.random((n_pix, 2))) / k


def render(prt, radiance, camera: Camera, background=None, spp: int = 4, seed: int = 0,
           threads: int | None = None, show_progress: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Render one image: (rgb (H, W, 3) float32 linear, alpha (H, W) float32). See `View`."""
    view = View(prt, camera, spp=spp, seed=seed, threads=threads, show_progress=show_progress)
    return view.shade(radiance, background), view.alpha
