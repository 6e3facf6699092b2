"""Lighting for the viewer: SH coefficients of probes at the bake's order and a small equirect background.

The projection itself is prtkit.lighting.project_probe (exact pixel solid angles); this module only picks the
probes, shrinks their pixels into a background image for the page, and adds an analytic sky that needs no file.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from ..errors import PrtkitError
from ..sh import project_function
from .payload_sun import sun_split

__all__ = ["viewer_probes", "probe_from_file", "probe_from_bytes", "analytic_sky", "BACKGROUND_SIZE"]

#: Background images sent to the page are at most this size (W, H): the sky is seen blurred anyway.
BACKGROUND_SIZE = (256, 128)
BUNDLED = ("uffizi", "grace")


def _background(probe) -> np.ndarray:
    """(h, w, 3) float32 equirect image of a prtkit.lighting.Probe, at most BACKGROUND_SIZE."""
    from ..lighting.angular import sample_angular
    from ..lighting.cubemap import sample_cube
    from ..lighting.envmap import equirect_directions

    W, H = BACKGROUND_SIZE
    if probe.layout == "equirect":
        img = np.asarray(probe.pixels, dtype=np.float32)
        h, w = img.shape[:2]
        fy, fx = max(1, h // H), max(1, w // W)
        h2, w2 = (h // fy) * fy, (w // fx) * fx
        return img[:h2, :w2].reshape(h2 // fy, fy, w2 // fx, fx, 3).mean(axis=(1, 3)).astype(np.float32)
    d = equirect_directions(W, H).reshape(-1, 3)
    if probe.layout == "cube":
        px = sample_cube(probe.pixels, d)
    elif probe.layout == "angular":
        px = sample_angular(probe.pixels, d)
    else:
        raise PrtkitError(f"{probe.source}: no background for a {probe.layout!r} probe")
    return np.asarray(px, dtype=np.float32).reshape(H, W, 3)


def probe_from_file(path, order: int, probe_id: str | None = None, label: str | None = None,
                    window: str = "auto", transfer=None) -> dict:
    """Viewer probe from an image file (any layout prtkit.lighting.load_probe reads), windowed against ringing
    (prtkit.lighting.relighting; 'auto' keeps the exit radiance of the `transfer` rows non-negative,
    prtkit.render.window_transfer, or without them the light itself)."""
    from ..lighting.probe import load_probe
    from ..lighting.relighting import relighting_coeffs

    path = Path(path)
    probe = load_probe(path)
    return {"id": probe_id or path.stem, "label": label or path.name,
            "sh": relighting_coeffs(probe, order, window, transfer=transfer), "background": _background(probe),
            "sunSplit": sun_split(probe, order, window, transfer=transfer)}


def probe_from_bytes(data: bytes, name: str, order: int, window: str = "auto") -> dict:
    """Viewer probe from the bytes of a dropped file; PrtkitError naming `name` if it is not an HDR image."""
    if not data.startswith(b"#?"):
        raise PrtkitError(f"{name}: not a Radiance .hdr image (it does not start with '#?RADIANCE')")
    with tempfile.TemporaryDirectory(prefix="prtkit-probe-") as tmp:
        path = Path(tmp) / "dropped.hdr"
        path.write_bytes(data)
        try:
            p = probe_from_file(path, order, probe_id=f"user:{name}", label=name, window=window)
        except PrtkitError as e:
            raise PrtkitError(str(e).replace(str(path), name)) from None
        except (ValueError, OSError) as e:
            raise PrtkitError(f"{name}: not a readable .hdr image ({e})") from None
    return p


def analytic_sky(order: int) -> dict:
    """A blue sky over a dark ground with a sun lobe, f(d) = sky(d_y) + 40 max(0, d.s)^64, projected exactly
    enough (quadrature degree 2 order + 64) to need no file. Sun direction s = normalize(1, 2, 1)."""
    s = np.array([1.0, 2.0, 1.0]) / np.sqrt(6.0)

    def radiance(d: np.ndarray) -> np.ndarray:
        up = np.clip(d[:, 1], 0.0, 1.0)[:, None]
        sky = np.array([0.35, 0.5, 0.9]) * (0.4 + 0.6 * up) * (d[:, 1:2] > 0)
        ground = np.array([0.12, 0.1, 0.08]) * (d[:, 1:2] <= 0)
        sun = 40.0 * np.clip(d @ s, 0.0, 1.0)[:, None] ** 64 * np.array([1.0, 0.95, 0.85])
        return sky + ground + sun

    from ..lighting.envmap import equirect_directions

    W, H = BACKGROUND_SIZE
    bg = radiance(equirect_directions(W, H).reshape(-1, 3)).reshape(H, W, 3).astype(np.float32)
    from ..lighting.probe import Probe

    # the split cuts the sun's lobe out of a 1024 x 512 picture of the sky (the background is too coarse)
    pic = radiance(equirect_directions(1024, 512).reshape(-1, 3)).reshape(512, 1024, 3).astype(np.float32)
    return {"id": "sky", "label": "analytic sky + sun", "sh": project_function(radiance, order, degree=2 * order + 64),
            "background": bg, "sunSplit": sun_split(Probe("equirect", pic, "analytic sky"), order, "none")}


def viewer_probes(order: int, extra=(), bundled=BUNDLED, window: str = "auto", transfer=None) -> list[dict]:
    """The probes offered in the page: `extra` files first, then the bundled probes, then the analytic sky;
    windowed by `window` against the exit radiance of `transfer` rows when given (prtkit.lighting.relighting,
    prtkit.render.window_transfer)."""
    out = [probe_from_file(p, order, window=window, transfer=transfer) for p in extra]
    try:
        from ..lighting import bundled_probe  # the lighting area's bundled probes
    except ImportError:
        bundled_probe = None
    if bundled_probe is not None:
        for name in bundled:
            try:
                src = bundled_probe(name)
            except PrtkitError:
                continue
            p = probe_from_file(src, order, probe_id=name, label=name, window=window, transfer=transfer) \
                if isinstance(src, (str, Path)) else _from_probe(src, order, name, window, transfer)
            out.append(p)
    out.append(analytic_sky(order))
    return out


def _from_probe(probe, order: int, name: str, window: str = "auto", transfer=None) -> dict:
    from ..lighting.relighting import relighting_coeffs

    return {"id": name, "label": name, "sh": relighting_coeffs(probe, order, window, transfer=transfer),
            "background": _background(probe), "sunSplit": sun_split(probe, order, window, transfer=transfer)}
