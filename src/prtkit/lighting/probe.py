"""Light probes: loading in any layout, projection onto SH with exact pixel solid angles, reconstruction.

Projection is the quadrature L_lm = sum_p L(d_p) Y_lm(d_p) dw_p over the probe's pixels, with dw_p the exact
solid angle of pixel p (envmap.py, cubemap.py, angular.py); it integrates every pixel as a constant over its
area, so a band-limited light is recovered up to the per-pixel midpoint error. Equirect maps use a separable
form of the same sum (rows share elevation, columns azimuth: O(pixels * order)); cube and angular maps go pixel
by pixel. Work is done in blocks of pixels: memory stays at block * order**2 numbers whatever the probe size.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator

import numpy as np

from ..errors import PrtkitError
from ..io.dds import read_dds
from ..io.images import check_pixel_count, image_format, load_image
from ..sh import eval_sh
from ..sh.basis import check_order
from .angular import angular_directions, sample_angular
from .cubemap import cross_to_faces, cube_directions, cube_texel_solid_angles, sample_cube
from .envmap import equirect_directions, equirect_row_solid_angles, sample_equirect

__all__ = ["LAYOUTS", "Probe", "load_probe", "project_probe", "sh_to_equirect", "eval_sh_lighting",
           "sh_minimum"]

LAYOUTS = ("auto", "equirect", "cross", "cube", "angular")
_CHUNK = 1 << 16  # pixels per block: 65536 * 100 coefficients * 8 bytes = 52 MB at order 10


@dataclass
class Probe:
    """A light probe: radiance over the sphere in one of the layouts prtkit reads.

    Attributes
    ----------
    layout : {"equirect", "cube", "angular"}
        Crosses are cut into faces on load and become "cube".
    pixels : float32 array
        equirect: (H, W, 3); cube: (6, S, S, 3) in D3D face order; angular: (N, N, 3).
    source : str
        Where it came from (a path, or a description).
    meta : dict
        Format details (DDS pixel format, which cross layout).

    Examples
    --------
    >>> p = Probe("equirect", np.ones((64, 128, 3), np.float32), "white")
    >>> np.round(project_probe(p, 1)[0], 4).tolist()       # 4 pi * Y00 = 2 sqrt(pi)
    [3.5449, 3.5449, 3.5449]
    """

    layout: str
    pixels: np.ndarray
    source: str = ""
    meta: dict = field(default_factory=dict)

    @property
    def n_pixels(self) -> int:
        """Number of pixels that carry light."""
        if self.layout == "angular":
            return int(angular_directions(self.pixels.shape[0])[2].sum())
        return int(np.prod(self.pixels.shape[:-1]))

    def samples(self, chunk: int = _CHUNK) -> Iterator[tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """Yield (directions (n, 3) float64, solid angles (n,) float64, radiance (n, 3) float32) in blocks."""
        px = self.pixels
        if self.layout == "equirect":
            h, w = px.shape[:2]
            dw_rows = equirect_row_solid_angles(w, h)
            step = max(1, chunk // w)
            for r0 in range(0, h, step):
                rows = slice(r0, min(h, r0 + step))
                d = equirect_directions(w, h, rows).reshape(-1, 3)
                dw = np.repeat(dw_rows[rows], w)
                yield d, dw, px[rows].reshape(-1, 3)
        elif self.layout == "cube":
            size = px.shape[1]
            dw_face = cube_texel_solid_angles(size)
            step = max(1, chunk // size)
            for f in range(6):
                for r0 in range(0, size, step):
                    rows = slice(r0, min(size, r0 + step))
                    d = cube_directions(size, range(f, f + 1), rows).reshape(-1, 3)
                    yield d, dw_face[rows].ravel(), px[f, rows].reshape(-1, 3)
        elif self.layout == "angular":
            d, w, inside = angular_directions(px.shape[0])
            d, w, vals = d[inside], w[inside], px[inside]
            for s0 in range(0, len(d), chunk):
                sl = slice(s0, s0 + chunk)
                yield d[sl], w[sl], vals[sl]
        else:
            raise PrtkitError(f"unknown probe layout {self.layout!r}")

    def downsampled(self, factor: int) -> "Probe":
        """The probe box-filtered by an integer `factor`, each pixel weighted by its solid angle.

        Block (i, j) gets sum(L dw) / sum(dw) over its factor x factor pixels, so the integral of the light over
        each block, and hence every SH coefficient up to the resolution's own error, is kept. `factor` must
        divide the image size.

        Examples
        --------
        >>> p = Probe("equirect", np.ones((64, 128, 3), np.float32), "white")
        >>> q = p.downsampled(4)
        >>> q.pixels.shape, bool(np.allclose(q.pixels, 1.0))
        ((16, 32, 3), True)
        """
        f = int(factor)
        if f < 1:
            raise PrtkitError(f"downsampling factor must be an integer >= 1, got {factor!r}")
        if f == 1:
            return self
        px = self.pixels
        h, w = px.shape[-3], px.shape[-2]
        if h % f or w % f:
            raise PrtkitError(f"{self.source}: downsampling factor {f} does not divide the {w} x {h} image")
        if self.layout == "equirect":
            dw = np.broadcast_to(equirect_row_solid_angles(w, h)[:, None], (h, w))
        elif self.layout == "cube":
            dw = np.broadcast_to(cube_texel_solid_angles(h)[None], px.shape[:-1])
        else:
            dw = angular_directions(h)[1]
        lead = px.shape[:-3]
        blocks = lead + (h // f, f, w // f, f)
        num = (px * dw[..., None]).reshape(blocks + (3,)).sum(axis=(-4, -2))
        den = np.asarray(dw).reshape(blocks).sum(axis=(-3, -1))
        out = np.where(den[..., None] > 0, num / np.maximum(den, 1e-300)[..., None], 0.0).astype(np.float32)
        return Probe(self.layout, out, self.source, {**self.meta, "downsampled": f})

    def lookup(self, directions) -> np.ndarray:
        """Radiance (..., 3) float32 seen along world directions (bilinear for equirect, nearest otherwise)."""
        if self.layout == "equirect":
            return sample_equirect(self.pixels, directions)
        if self.layout == "cube":
            return sample_cube(self.pixels, directions)
        return sample_angular(self.pixels, directions)

    def to_equirect(self, width: int, height: int) -> np.ndarray:
        """Resample into a W x H equirect image (H, W, 3) float32 in prtkit's convention."""
        if self.layout == "equirect" and self.pixels.shape[:2] == (height, width):
            return self.pixels.copy()
        return self.lookup(equirect_directions(width, height))


def load_probe(path: str | Path, layout: str = "auto", max_pixels: int | None = None) -> Probe:
    """Read a light probe file.

    Parameters
    ----------
    path : str or Path
        Any image load_image reads, or a DDS cube map.
    layout : {"auto", "equirect", "cross", "cube", "angular"}
        "auto": a DDS cube map is "cube"; otherwise by aspect ratio: 2:1 equirect, 1:1 angular,
        4:3 or 3:4 cross.
    max_pixels : int, optional
        Refuse larger images before decoding (default: prtkit.io.images.max_pixels()).

    Returns
    -------
    Probe (a cross is returned as layout "cube").

    Raises
    ------
    PrtkitError
        Unreadable file, unknown layout, or an image whose shape does not fit the layout.

    Examples
    --------
    >>> from prtkit.lighting import bundled_probe
    >>> p = load_probe(bundled_probe("uffizi"))
    >>> p.layout, p.pixels.shape
    ('equirect', (128, 256, 3))
    """
    path = Path(path)
    if layout not in LAYOUTS:
        raise PrtkitError(f"layout must be one of {', '.join(LAYOUTS)}, got {layout!r}")
    if not path.is_file():
        raise PrtkitError(f"{path}: no such file")
    if image_format(path) == "dds":
        check_pixel_count(path, "dds", max_pixels)
        dds = read_dds(path)
        if dds.is_cube:
            if layout not in ("auto", "cube"):
                raise PrtkitError(f"{path}: is a DDS cube map, not a {layout} image")
            probe = Probe("cube", _checked(dds.faces, path), str(path), {"format": dds.format})
            return probe
        img = _checked(dds.faces[0], path)
    else:
        img = load_image(path, max_pixels=max_pixels)
    h, w = img.shape[:2]
    if layout == "auto":
        if w == 2 * h:
            layout = "equirect"
        elif w == h:
            layout = "angular"
        elif 3 * w == 4 * h or 4 * w == 3 * h:
            layout = "cross"
        else:
            raise PrtkitError(f"{path}: cannot tell the probe layout of a {w} x {h} image (2:1 equirect, 1:1 angular, "
                              "4:3 / 3:4 cross); pass the layout")
    if layout == "equirect":
        return Probe("equirect", img, str(path))
    if layout == "angular":
        if w != h:
            raise PrtkitError(f"{path}: an angular map must be square, got {w} x {h}")
        return Probe("angular", img, str(path))
    if layout == "cross":
        kind = "vertical" if h > w else "horizontal"
        return Probe("cube", cross_to_faces(img, str(path)), str(path), {"cross": kind})
    raise PrtkitError(f"{path}: layout 'cube' needs a DDS cube map; for a cross image use layout 'cross'")


def _checked(a: np.ndarray, path: Path) -> np.ndarray:
    if not np.all(np.isfinite(a)):
        raise PrtkitError(f"{path}: {int((~np.isfinite(a)).any(axis=-1).sum())} texel(s) are NaN or infinite")
    return a


def _as_probe(probe) -> Probe:
    if isinstance(probe, Probe):
        return probe
    if isinstance(probe, (str, Path)):
        return load_probe(probe)
    raise PrtkitError(f"expected a Probe or a probe file path, got {type(probe).__name__}")


def project_probe(probe, order: int, window: str = "none", window_width: float | None = None,
                  progress_bar=None) -> np.ndarray:
    """Project a light probe onto SH: L_lm = sum_p L(d_p) Y_lm(d_p) dw_p, exact pixel solid angles.

    Parameters
    ----------
    probe : Probe, str or Path
    order : int
        Number of bands (1..64).
    window : {"none", "hanning", "lanczos", "auto"}
        Ringing window applied after projection (prtkit.sh.windowing.window_coefficients).
    window_width : float, optional
        Window width passed to the windowing function (None: its default).
    progress_bar : tqdm-like, optional
        Updated with the number of pixels done.

    Returns
    -------
    (order**2, 3) float64 radiance coefficients in prtkit's +Y-up world frame.

    Examples
    --------
    >>> from prtkit.lighting import bundled_probe
    >>> c = project_probe(bundled_probe("uffizi"), 3)
    >>> c.shape
    (9, 3)
    """
    order = check_order(order)
    p = _as_probe(probe)
    if p.layout == "equirect":
        acc = _project_equirect(p.pixels, order, progress_bar)
    else:
        acc = _project_pixels(p, order, progress_bar)
    if window != "none":
        acc, _ = apply_window(acc, window, window_width)
    return acc


def _project_pixels(p: Probe, order: int, progress_bar=None) -> np.ndarray:
    """The projection sum evaluated pixel by pixel, any layout: O(pixels * order**2)."""
    acc = np.zeros((order * order, 3))
    y = None
    for d, dw, vals in p.samples():
        if y is None or y.shape[0] != len(d):
            y = np.empty((len(d), order * order))
        eval_sh(d, order, out=y)
        acc += y.T @ (vals.astype(np.float64) * dw[:, None])
        if progress_bar is not None:
            progress_bar.update(len(d))
    return acc


# World -> local frame whose SH pole is the world's up axis: (x', y', z') = (z, x, y), a rotation (cyclic).
_POLE_UP = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


def _project_equirect(img: np.ndarray, order: int, progress_bar=None) -> np.ndarray:
    """The same sum for an equirect map, separated: O(pixels * order + rows * order**2).

    In the frame d' = P d with z' = y (P = _POLE_UP), a pixel row shares z' = sin e and a column shares the
    azimuth phi' = atan2(x, z) = pi/2 - phi, and Y_lm(d') = Q_l|m|(z') T_m(phi') with T_m = cos(m phi') (m >= 0),
    sin(|m| phi') (m < 0) and Q_l|m| = Y_l|m| at phi' = 0. So
        c'_lm = sum_r dw_r Q_l|m|(z'_r) sum_c L(r, c) T_m(phi'_c),
    and since Y(P d) = D(P) Y(d), the world coefficients are c = D(P)^T c' = rotate_sh(c', P^T): the same sum,
    reordered, exact to rounding.
    """
    from ..sh.rotation import rotate_sh

    h, w = img.shape[:2]
    n = order * order
    e = np.pi * (0.5 - (np.arange(h) + 0.5) / h)
    q = eval_sh(np.stack([np.cos(e), np.zeros(h), np.sin(e)], axis=-1), order)  # (H, n), local phi' = 0
    l = np.repeat(np.arange(order), 2 * np.arange(order) + 1)
    m = np.concatenate([np.arange(-k, k + 1) for k in range(order)])
    q = q[:, l * l + l + np.abs(m)] * equirect_row_solid_angles(w, h)[:, None]  # Q_l|m|(z'_r) dw_r
    phi_local = np.pi / 2 - 2.0 * np.pi * ((np.arange(w) + 0.5) / w - 0.5)
    ms = np.arange(-(order - 1), order)
    t = np.where(ms >= 0, np.cos(np.abs(ms) * phi_local[:, None]), np.sin(np.abs(ms) * phi_local[:, None]))
    local = np.zeros((n, 3))
    step = max(1, _CHUNK // w)
    for r0 in range(0, h, step):
        rows = slice(r0, min(h, r0 + step))
        f = np.matmul(np.swapaxes(img[rows], 1, 2).astype(np.float64), t)  # (h, 3, 2N-1): sum over columns
        local += np.einsum("ri,rki->ik", q[rows], f[:, :, m + order - 1])
        if progress_bar is not None:
            progress_bar.update((rows.stop - rows.start) * w)
    return rotate_sh(local, _POLE_UP.T)


def apply_window(coeffs: np.ndarray, window: str, width: float | None = None) -> tuple[np.ndarray, dict]:
    """Window coefficients against ringing with prtkit.sh.windowing; returns (windowed, info)."""
    kinds = ("none", "hanning", "lanczos", "auto")
    if window not in kinds:
        raise PrtkitError(f"window must be one of {', '.join(kinds)}, got {window!r}")
    try:
        from ..sh.windowing import window_coefficients
    except ImportError as e:  # the sh area's windowing module
        raise PrtkitError(f"windowing '{window}' is not available in this prtkit (prtkit.sh.windowing)") from e
    return window_coefficients(coeffs, window, width)


def eval_sh_lighting(coeffs, directions) -> np.ndarray:
    """Radiance of SH lighting along directions: L(d) = sum_i c_i Y_i(d).

    Parameters
    ----------
    coeffs : (order**2, 3) or (order**2,) array
    directions : (..., 3) array (normalised here)

    Returns
    -------
    (..., 3) float64 (or (...,) for grey coefficients).

    Examples
    --------
    >>> c = np.zeros((4, 3)); c[0] = 2 * np.sqrt(np.pi)      # constant radiance 1
    >>> np.round(eval_sh_lighting(c, [0.0, 1.0, 0.0]), 12).tolist()
    [1.0, 1.0, 1.0]
    """
    c = np.asarray(coeffs, dtype=np.float64)
    order = int(round(np.sqrt(c.shape[0]))) if c.ndim in (1, 2) else 0
    if order < 1 or order * order != c.shape[0]:
        raise PrtkitError(f"coefficients must have shape (order**2, 3), got {c.shape}")
    d = np.asarray(directions, dtype=np.float64)
    y = eval_sh(d, order)
    return y @ c


def sh_to_equirect(coeffs, width: int, height: int) -> np.ndarray:
    """Reconstruct SH lighting as a W x H equirect image (prtkit's convention).

    Returns
    -------
    (H, W, 3) float32

    Examples
    --------
    >>> c = np.zeros((9, 3)); c[0] = 2 * np.sqrt(np.pi)
    >>> img = sh_to_equirect(c, 8, 4)
    >>> img.shape, float(img.min()), float(img.max())
    ((4, 8, 3), 1.0, 1.0)
    """
    if width < 1 or height < 1:
        raise PrtkitError(f"image size must be positive, got {width} x {height}")
    c = np.asarray(coeffs, dtype=np.float64)
    out = np.empty((height, width, c.shape[1] if c.ndim == 2 else 1), dtype=np.float32)
    step = max(1, _CHUNK // width)
    for r0 in range(0, height, step):
        rows = slice(r0, min(height, r0 + step))
        v = eval_sh_lighting(c, equirect_directions(width, height, rows))
        out[rows] = v.reshape(out[rows].shape)
    return out


def sh_minimum(coeffs, resolution: int = 256) -> np.ndarray:
    """Smallest value of the SH reconstruction over the sphere, per channel (negative means ringing).

    Sampled on a (resolution x resolution/2) equirect grid; (3,) float64 for RGB coefficients.
    """
    img = sh_to_equirect(coeffs, resolution, resolution // 2)
    return img.reshape(-1, img.shape[-1]).min(axis=0).astype(np.float64)
