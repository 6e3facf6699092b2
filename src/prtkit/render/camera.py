"""A pinhole camera: look-at or orbit placement, auto-framing on bounds, and primary-ray generation.

World frame +Y up (glTF). The camera looks down its -w axis (w = unit(eye - target)), u = unit(up x w) points
right, v = w x u up, as in pbrt's LookAt and three.js's camera. Vertical field of view `fov` in degrees.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import PrtkitError

__all__ = ["Camera", "look_at", "orbit", "frame_bounds"]


@dataclass(frozen=True)
class Camera:
    """A pinhole camera.

    Attributes
    ----------
    eye, target : (3,) float64
        Centre of projection and the point looked at.
    up : (3,) float64
        Approximate up direction (default +Y).
    fov : float
        Vertical field of view in degrees, in (0, 180).
    width, height : int
        Image size in pixels.

    Examples
    --------
    >>> cam = look_at((0, 0, 5), (0, 0, 0), width=64, height=48)
    >>> o, d = cam.rays()
    >>> d.shape
    (3072, 3)
    """

    eye: np.ndarray
    target: np.ndarray
    up: np.ndarray
    fov: float
    width: int
    height: int

    def basis(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(right u, up v, backward w) unit vectors, float64 (3,) each."""
        w = self.eye - self.target
        w = w / np.linalg.norm(w)
        u = np.cross(self.up, w)
        u = u / np.linalg.norm(u)
        return u, np.cross(w, u), w

    def rays(self, offsets=None) -> tuple[np.ndarray, np.ndarray]:
        """Primary rays through every pixel.

        Parameters
        ----------
        offsets : (H*W, 2) float array in [0, 1), optional
            Sub-pixel position of each ray (column, row); default the pixel centres (0.5, 0.5).

        Returns
        -------
        origins : (H*W, 3) float32, directions : (H*W, 3) float32 unit vectors; ray k is pixel
        (row k // W, column k % W), row 0 at the top.
        """
        W, H = self.width, self.height
        rows, cols = np.divmod(np.arange(W * H, dtype=np.int32), W)
        if offsets is None:
            sx = sy = np.float32(0.5)
        else:
            sx, sy = offsets[:, 0].astype(np.float32), offsets[:, 1].astype(np.float32)
        t = np.tan(np.radians(self.fov) / 2.0)
        # float32 throughout: rays are cast in float32 anyway, and this runs once per pixel per sample.
        x = (cols + sx) * np.float32(2.0 * t / H) - np.float32(t * W / H)
        y = np.float32(t) - (rows + sy) * np.float32(2.0 * t / H)
        u, v, w = (a.astype(np.float32) for a in self.basis())
        d = np.empty((W * H, 3), dtype=np.float32)
        for k in range(3):
            d[:, k] = x * u[k] + y * v[k] - w[k]
        d /= np.sqrt(np.einsum("ij,ij->i", d, d))[:, None]
        o = np.empty_like(d)
        o[:] = self.eye.astype(np.float32)
        return o, d

    def project(self, points) -> np.ndarray:
        """(n, 2) float64 continuous pixel coordinates (column, row) of world points (row 0 at top)."""
        p = np.asarray(points, dtype=np.float64).reshape(-1, 3) - self.eye
        u, v, w = self.basis()
        z = -(p @ w)
        t = np.tan(np.radians(self.fov) / 2.0)
        x = (p @ u) / (z * t * self.width / self.height)
        y = (p @ v) / (z * t)
        return np.stack([(x + 1.0) * self.width / 2.0, (1.0 - y) * self.height / 2.0], axis=1)


def _check(width, height, fov):
    if int(width) < 1 or int(height) < 1 or int(width) > 16384 or int(height) > 16384:
        raise PrtkitError(f"image size must be 1..16384 pixels each way, got {width}x{height}")
    if not 0.0 < float(fov) < 179.0:
        raise PrtkitError(f"field of view must be in (0, 179) degrees, got {fov}")


def look_at(eye, target, up=(0.0, 1.0, 0.0), fov: float = 35.0, width: int = 512, height: int = 512) -> Camera:
    """A camera at `eye` looking at `target` (pbrt LookAt). Raise PrtkitError on degenerate placement."""
    _check(width, height, fov)
    e, t, u = (np.asarray(a, dtype=np.float64).reshape(3) for a in (eye, target, up))
    if not (np.all(np.isfinite(e)) and np.all(np.isfinite(t))):
        raise PrtkitError("camera eye and target must be finite")
    f = e - t
    if np.linalg.norm(f) < 1e-12:
        raise PrtkitError("camera eye and target coincide")
    if np.linalg.norm(np.cross(u, f)) < 1e-9 * np.linalg.norm(f) * max(np.linalg.norm(u), 1e-300):
        u = np.array([0.0, 0.0, -1.0]) if f[1] > 0 else np.array([0.0, 0.0, 1.0])  # looking straight down/up
    return Camera(e, t, u, float(fov), int(width), int(height))


def frame_bounds(bounds, fov: float, width: int, height: int, margin: float = 1.08) -> tuple[np.ndarray, float]:
    """Target (bounds centre) and the distance at which the bounding sphere fills the narrower field of view.

    The sphere of radius r fits a cone of half-angle a when the distance is r / sin(a).
    """
    b = np.asarray(bounds, dtype=np.float64).reshape(2, 3)
    centre = b.mean(axis=0)
    r = 0.5 * np.linalg.norm(b[1] - b[0])
    half_v = np.radians(fov) / 2.0
    half_h = np.arctan(np.tan(half_v) * width / height)
    return centre, margin * max(r, 1e-9) / np.sin(min(half_v, half_h))


def orbit(azimuth: float = 0.0, elevation: float = 20.0, distance: float | None = None, target=None,
          bounds=None, fov: float = 35.0, width: int = 512, height: int = 512) -> Camera:
    """A camera on a sphere around `target`: azimuth about +Y from +Z towards +X, elevation above the horizon.

    eye = target + distance * (cos(el) sin(az), sin(el), cos(el) cos(az)); azimuth 0 looks at the front (+Z)
    side. Without `target`/`distance` the camera frames `bounds` ((2, 3): min and max corners).

    Examples
    --------
    >>> cam = orbit(30, 20, bounds=[[-1, -1, -1], [1, 1, 1]], width=64, height=64)
    >>> round(float(np.linalg.norm(cam.eye)), 3)
    6.221
    """
    _check(width, height, fov)
    if bounds is not None:
        c, dist = frame_bounds(bounds, fov, width, height)
    elif target is None:
        raise PrtkitError("orbit camera needs a target or the bounds to frame")
    else:
        c, dist = None, None
    tgt = c if target is None else np.asarray(target, dtype=np.float64)
    if distance is not None:
        if not (np.isfinite(distance) and distance > 0):
            raise PrtkitError(f"camera distance must be a positive number, got {distance}")
        dist = float(distance)
    if dist is None:
        raise PrtkitError("orbit camera needs a distance or the bounds to frame")
    if not (np.isfinite(azimuth) and np.isfinite(elevation)) or abs(elevation) > 90:
        raise PrtkitError(f"camera elevation must be within [-90, 90] degrees, got {elevation}")
    az, el = np.radians(azimuth), np.radians(elevation)
    eye = tgt + dist * np.array([np.cos(el) * np.sin(az), np.sin(el), np.cos(el) * np.cos(az)])
    return look_at(eye, tgt, fov=fov, width=width, height=height)
