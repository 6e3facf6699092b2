"""Writing rendered images: 8-bit sRGB PNG (tone mapped), linear EXR, and labelled side-by-side panels.

Every file goes through `atomic_path`, so a failed write leaves nothing behind.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from .._util import atomic_path
from ..errors import PrtkitError
from .tonemap import to_uint8, tonemap

__all__ = ["IMAGE_SUFFIXES", "save_render", "write_exr", "write_png", "labelled_row"]

IMAGE_SUFFIXES = (".png", ".exr")


def write_png(path, rgb8, alpha=None) -> Path:
    """Write an (H, W, 3) uint8 image (and an optional (H, W) float alpha in [0, 1]) as PNG."""
    a = np.asarray(rgb8, dtype=np.uint8)
    if alpha is not None:
        a = np.concatenate([a, np.round(np.clip(alpha, 0, 1) * 255).astype(np.uint8)[..., None]], axis=2)
    path = Path(path)
    with atomic_path(path) as tmp:
        Image.fromarray(a).save(tmp, format="PNG", optimize=True)
    return path


def write_exr(path, rgb, alpha=None) -> Path:
    """Write linear (H, W, 3) radiance as a float32 OpenEXR (channels R, G, B[, A]; ZIP compression)."""
    import OpenEXR  # only needed for .exr output

    rgb = np.asarray(rgb, dtype=np.float32)
    channels = {"RGB": np.ascontiguousarray(rgb[..., :3])}
    if alpha is not None:
        channels["A"] = np.ascontiguousarray(np.asarray(alpha, dtype=np.float32))
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    path = Path(path)
    with atomic_path(path) as tmp:
        with OpenEXR.File(header, channels) as f:
            f.write(str(tmp))
    return path


def save_render(path, rgb, alpha=None, exposure: float = 0.0, curve: str = "srgb") -> Path:
    """Save a linear render by the file's suffix: .png tone mapped to 8-bit sRGB, .exr linear (exposure only).

    Parameters
    ----------
    path : str or Path, ending in .png or .exr
    rgb : (H, W, 3) float linear radiance
    alpha : (H, W) float, optional; written as the alpha channel when given
    exposure : float, stops; curve : "srgb" | "filmic" | "linear" (PNG only)
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".png":
        return write_png(path, to_uint8(tonemap(rgb, exposure, curve)), alpha)
    if suffix == ".exr":
        return write_exr(path, np.asarray(rgb, dtype=np.float32) * np.float32(2.0 ** exposure), alpha)
    raise PrtkitError(f"{path}: image output must end in .png or .exr (got {suffix or 'no suffix'!r})")


def labelled_row(images, labels, font_size: int | None = None, background=(24, 24, 24)) -> np.ndarray:
    """Put (H, W, 3) uint8 images side by side with a caption strip under each; returns uint8 (H', W', 3)."""
    if len(images) != len(labels) or not images:
        raise PrtkitError("labelled_row needs one label per image")
    h = max(im.shape[0] for im in images)
    size = font_size or max(12, h // 18)
    font = ImageFont.load_default(size=size)
    strip = int(size * 1.8)
    total_w = sum(im.shape[1] for im in images)
    canvas = Image.new("RGB", (total_w, h + strip), background)
    draw = ImageDraw.Draw(canvas)
    x = 0
    for im, label in zip(images, labels):
        canvas.paste(Image.fromarray(np.asarray(im, dtype=np.uint8)[..., :3]), (x, 0))
        f = font
        while draw.textlength(label, font=f) > 0.95 * im.shape[1] and f.size > 8:   # shrink to fit
            f = ImageFont.load_default(size=f.size - 1)
        tw = draw.textlength(label, font=f)
        draw.text((x + (im.shape[1] - tw) / 2, h + (strip - size) / 2 - 1), label, fill=(235, 235, 235), font=f)
        x += im.shape[1]
    return np.asarray(canvas)
