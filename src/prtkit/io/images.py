"""Reading and writing images as linear float32 radiance (docs/lighting.md, "Image files").

Every reader returns (H, W, 3) float32, row 0 at the top, linear values:

    Radiance .hdr / .pic (RGBE, RLE or flat)    imagecodecs (rgbe_decode)
    OpenEXR .exr                                OpenEXR (v3 API, OpenEXR.File); R, G, B or Y channels
    Portable float map .pfm                     NumPy (a text header and raw floats, rows bottom to top)
    PNG / JPEG / other 8-bit images             Pillow, then the sRGB decoding curve (IEC 61966-2-1)
    raw .float / .raw                           NumPy: headerless little-endian float32 RGB, N x N
                                                (size 3*N*N*4 bytes; Debevec angular maps as in SOURCES.md)
    DDS (2-D float textures)                    prtkit.io.dds (cube maps: prtkit.lighting.load_probe)

The format is found from the file's first bytes, then its extension. Unknown, corrupt or non-finite data
raise PrtkitError naming the file. Before decoding, the pixel count is read from the header (`image_size`) and
an image above `max_pixels()` is refused: MAX_PIXELS by default (an 8192 x 8192 image, 768 MiB as float32 RGB),
PRTKIT_MAX_PIXELS or a reader's `max_pixels` argument (`prtkit sh project --max-pixels`) to change it.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np

from .._util import atomic_path
from ..errors import PrtkitError
from .dds import dds_size, is_dds, read_dds

__all__ = ["load_image", "save_image", "image_format", "image_size", "max_pixels", "check_pixel_count", "MAX_PIXELS", "srgb_to_linear", "linear_to_srgb", "READ_EXTENSIONS",
           "WRITE_EXTENSIONS"]

READ_EXTENSIONS = (".hdr", ".pic", ".exr", ".pfm", ".png", ".jpg", ".jpeg", ".float", ".raw", ".dds")
WRITE_EXTENSIONS = (".png", ".jpg", ".jpeg", ".exr", ".hdr", ".pfm")

_EXR_MAGIC = b"\x76\x2f\x31\x01"
_RGBE_RESOLUTION = re.compile(rb"\n\r?\n([-+][XY]) +(\d+) +([-+][XY]) +(\d+)\r?\n")
_PFM_HEADER = re.compile(rb"(P[Ff])\s+(\d+)\s+(\d+)\s+([-+0-9.eE]+)\s")
#: Default limit on the pixels of an image read (all faces of a cube map together): 8192 x 8192.
MAX_PIXELS = 1 << 26
_LDR_MAGICS = (b"\x89PNG", b"\xff\xd8\xff", b"BM", b"GIF8", b"II*\x00", b"MM\x00*")


def srgb_to_linear(v: np.ndarray) -> np.ndarray:
    """sRGB-encoded values in [0, 1] to linear (IEC 61966-2-1 decoding curve); float32."""
    v = np.asarray(v, dtype=np.float32)
    return np.where(v <= 0.04045, v / 12.92, ((v + 0.055) / 1.055) ** 2.4).astype(np.float32)


def linear_to_srgb(v: np.ndarray) -> np.ndarray:
    """Linear values in [0, 1] (clipped) to sRGB encoding (IEC 61966-2-1); float32."""
    v = np.clip(np.asarray(v, dtype=np.float32), 0.0, 1.0)
    return np.where(v <= 0.0031308, 12.92 * v, 1.055 * np.power(v, 1.0 / 2.4) - 0.055).astype(np.float32)


def image_format(path: str | Path, head: bytes | None = None) -> str:
    """Name the format of an image file: 'rgbe', 'exr', 'pfm', 'ldr', 'dds' or 'raw'.

    Magic bytes win over the extension; a raw float file is recognised by extension only.
    """
    path = Path(path)
    if head is None:
        with open(path, "rb") as fh:
            head = fh.read(16)
    if head.startswith(b"#?"):
        return "rgbe"
    if head.startswith(_EXR_MAGIC):
        return "exr"
    if re.match(rb"P[Ff]\s", head):
        return "pfm"
    if is_dds(head):
        return "dds"
    if any(head.startswith(m) for m in _LDR_MAGICS):
        return "ldr"
    ext = path.suffix.lower()
    if ext in (".float", ".raw"):
        return "raw"
    raise PrtkitError(f"{path}: unknown image format (readable: {', '.join(READ_EXTENSIONS)})")


def max_pixels(override: int | None = None) -> int:
    """The pixel-count limit: `override` if given, else PRTKIT_MAX_PIXELS, else MAX_PIXELS."""
    if override is not None:
        return int(override)
    env = os.environ.get("PRTKIT_MAX_PIXELS")
    if env:
        try:
            return int(float(env))
        except ValueError:
            raise PrtkitError(f"PRTKIT_MAX_PIXELS: expected a pixel count, got {env!r}") from None
    return MAX_PIXELS


def image_size(path: str | Path, fmt: str | None = None) -> tuple[int, int, int]:
    """(width, height, faces) read from the file's header only, without decoding the pixels.

    Examples
    --------
    >>> from prtkit.lighting import bundled_probe
    >>> image_size(bundled_probe("uffizi"))
    (256, 128, 1)
    """
    path = Path(path)
    fmt = fmt or image_format(path)
    with open(path, "rb") as fh:
        head = fh.read(65536)
    if fmt == "rgbe":
        m = _RGBE_RESOLUTION.search(head)
        if m is None:
            raise PrtkitError(f"{path}: corrupt Radiance header (no resolution line after the header)")
        a, b = int(m.group(2)), int(m.group(4))
        return (b, a, 1) if m.group(1)[1:] == b"Y" else (a, b, 1)
    if fmt == "pfm":
        m = _PFM_HEADER.match(head)
        if m is None:
            raise PrtkitError(f"{path}: corrupt PFM header")
        return int(m.group(2)), int(m.group(3)), 1
    if fmt == "dds":
        return dds_size(head, path)
    if fmt == "exr":
        import OpenEXR

        with OpenEXR.File(str(path), header_only=True) as f:
            (x0, y0), (x1, y1) = f.header()["dataWindow"]
        return int(x1) - int(x0) + 1, int(y1) - int(y0) + 1, 1
    if fmt == "ldr":
        from PIL import Image

        with Image.open(path) as im:  # lazy: reads the header only
            return int(im.size[0]), int(im.size[1]), 1
    n = int(round(np.sqrt(path.stat().st_size / 12.0)))
    return n, n, 1


def check_pixel_count(path: str | Path, fmt: str | None = None, limit: int | None = None) -> tuple[int, int, int]:
    """Refuse (PrtkitError naming the file and the limit) an image whose header claims more than the limit.

    Examples
    --------
    >>> from prtkit.lighting import bundled_probe
    >>> check_pixel_count(bundled_probe("grace"), limit=1000)       # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    prtkit.errors.PrtkitError: ...: 256 x 128 pixels (32,768) is above the limit of 1,000 pixels ...
    """
    try:
        w, h, faces = image_size(path, fmt)
    except PrtkitError:
        raise
    except Exception as e:  # a library's own error on a corrupt header
        raise PrtkitError(f"{path}: cannot read the image header ({type(e).__name__}: {e})") from None
    lim = max_pixels(limit)
    n = w * h * faces
    if n > lim:
        size = f"{w} x {h}" + (f" x {faces} faces" if faces > 1 else "")
        raise PrtkitError(f"{path}: {size} pixels ({n:,}) is above the limit of {lim:,} pixels (about "
                          f"{n * 12 / 2 ** 30:.1f} GiB as float32 RGB); raise the limit with --max-pixels or "
                          f"PRTKIT_MAX_PIXELS (sh project --downsample N then cuts the work), or downsample the file")
    return w, h, faces


def load_image(path: str | Path, max_pixels: int | None = None) -> np.ndarray:
    """Read an image file as linear radiance.

    Parameters
    ----------
    path : str or Path
        .hdr, .exr, .pfm, .png, .jpg, .float/.raw (square RGB float32), or a 2-D float .dds.
    max_pixels : int, optional
        Refuse images with more pixels (default: PRTKIT_MAX_PIXELS, else MAX_PIXELS); checked before decoding.

    Returns
    -------
    (H, W, 3) float32, row 0 at the top. LDR files are sRGB-decoded to [0, 1].

    Raises
    ------
    PrtkitError
        Missing, unknown, corrupt file, or a NaN / infinite pixel.

    Examples
    --------
    >>> img = load_image("uffizi_latlong_256x128.hdr")   # doctest: +SKIP
    >>> img.shape, img.dtype                              # doctest: +SKIP
    ((128, 256, 3), dtype('float32'))
    """
    path = Path(path)
    if not path.is_file():
        raise PrtkitError(f"{path}: no such file")
    fmt = image_format(path)
    check_pixel_count(path, fmt, max_pixels)
    try:
        if fmt == "rgbe":
            img = _read_rgbe(path)
        elif fmt == "exr":
            img = _read_exr(path)
        elif fmt == "pfm":
            img = _read_pfm(path)
        elif fmt == "ldr":
            img = _read_ldr(path)
        elif fmt == "raw":
            img = _read_raw_float(path)
        else:
            dds = read_dds(path)
            if dds.is_cube:
                raise PrtkitError(f"{path}: is a DDS cube map; read it with prtkit.lighting.load_probe")
            img = dds.faces[0]
    except PrtkitError:
        raise
    except Exception as e:  # a library's own error on a corrupt file: name the file, keep one line
        first = str(e).splitlines()[0] if str(e) else ""
        raise PrtkitError(f"{path}: cannot read as {fmt} ({type(e).__name__}: {first})") from e
    return _check_pixels(img, path)


def _check_pixels(img: np.ndarray, path: Path) -> np.ndarray:
    img = np.asarray(img)
    if img.ndim == 2:
        img = img[..., None]
    if img.ndim != 3 or img.shape[2] not in (1, 2, 3, 4) or img.shape[0] == 0 or img.shape[1] == 0:
        raise PrtkitError(f"{path}: image has unusable shape {img.shape}")
    if img.shape[2] == 1:
        img = np.repeat(img, 3, axis=2)
    elif img.shape[2] == 2:  # grey + alpha
        img = np.repeat(img[..., :1], 3, axis=2)
    img = np.ascontiguousarray(img[..., :3], dtype=np.float32)
    bad = ~np.isfinite(img)
    if bad.any():
        r, c, _ = np.argwhere(bad)[0]
        raise PrtkitError(f"{path}: {int(bad.any(axis=2).sum())} pixel(s) are NaN or infinite (first at row {r}, "
                          f"column {c})")
    return img


def _read_rgbe(path: Path) -> np.ndarray:
    import imagecodecs

    data = path.read_bytes()
    # Radiance headers name the pixel order; the standard is "-Y H +X W" (rows top to bottom).
    m = _RGBE_RESOLUTION.search(data[:65536])
    if m is None:
        raise PrtkitError(f"{path}: corrupt Radiance header (no resolution line after the header)")
    if (m.group(1), m.group(3)) != (b"-Y", b"+X"):
        raise PrtkitError(f"{path}: Radiance pixel order '{m.group(0).strip().decode()}' is not supported "
                          "(only the standard '-Y H +X W')")
    return imagecodecs.rgbe_decode(data)


def _read_exr(path: Path) -> np.ndarray:
    import OpenEXR

    with OpenEXR.File(str(path), separate_channels=True) as f:
        ch = {k: v.pixels for k, v in f.channels().items()}
    names = set(ch)
    if {"R", "G", "B"} <= names:
        img = np.stack([ch["R"], ch["G"], ch["B"]], axis=-1)
    elif "Y" in names:
        img = ch["Y"][..., None]
    else:
        raise PrtkitError(f"{path}: OpenEXR file has no R, G, B or Y channels (has {sorted(names)})")
    return img.astype(np.float32)


def _read_pfm(path: Path) -> np.ndarray:
    """Portable float map: 'PF' (RGB) or 'Pf' (grey), 'W H', scale (< 0: little endian), rows bottom to top."""
    data = path.read_bytes()
    m = _PFM_HEADER.match(data)
    if m is None:
        raise PrtkitError(f"{path}: corrupt PFM header")
    channels = 3 if m.group(1) == b"PF" else 1
    w, h, scale = int(m.group(2)), int(m.group(3)), float(m.group(4))
    dtype = "<f4" if scale < 0 else ">f4"
    count = w * h * channels
    if len(data) - m.end() < 4 * count:
        raise PrtkitError(f"{path}: truncated PFM ({len(data) - m.end()} data bytes, {4 * count} needed)")
    px = np.frombuffer(data, dtype=dtype, count=count, offset=m.end()).reshape(h, w, channels)
    return px[::-1].astype(np.float32)


def _read_ldr(path: Path) -> np.ndarray:
    from PIL import Image

    with Image.open(path) as im:
        im.load()
        if im.mode in ("I;16", "I;16B", "I"):
            v = np.asarray(im, dtype=np.float32) / 65535.0
        else:
            v = np.asarray(im.convert("RGB"), dtype=np.float32) / 255.0
    return srgb_to_linear(v)


def _read_raw_float(path: Path) -> np.ndarray:
    size = path.stat().st_size
    n = int(round(np.sqrt(size / 12.0)))
    if n == 0 or n * n * 12 != size:
        raise PrtkitError(f"{path}: raw float image must be N x N RGB float32 (3*N*N*4 bytes); "
                          f"{size} bytes is not")
    return np.fromfile(path, dtype="<f4").reshape(n, n, 3)


def save_image(path: str | Path, img: np.ndarray) -> Path:
    """Write an image; the format follows the extension. The file appears only when complete.

    Parameters
    ----------
    path : str or Path
        .png / .jpg: 8-bit sRGB of display-ready linear values (clipped to [0, 1]; tone mapping is the
        caller's); .exr: float32 RGB (ZIP); .hdr: Radiance RGBE with RLE; .pfm: float32 RGB.
    img : (H, W, 3) or (H, W) array of finite values.

    Returns
    -------
    Path written.

    Examples
    --------
    >>> save_image("probe.exr", np.ones((8, 16, 3), np.float32))   # doctest: +SKIP
    """
    path = Path(path)
    ext = path.suffix.lower()
    if ext not in WRITE_EXTENSIONS:
        raise PrtkitError(f"{path}: cannot write '{ext}' images (writable: {', '.join(WRITE_EXTENSIONS)})")
    a = np.asarray(img, dtype=np.float32)
    if a.ndim == 2:
        a = np.repeat(a[..., None], 3, axis=2)
    if a.ndim != 3 or a.shape[2] != 3 or a.shape[0] == 0 or a.shape[1] == 0:
        raise PrtkitError(f"image to write to {path} must have shape (H, W, 3), got {np.shape(img)}")
    if not np.all(np.isfinite(a)):
        raise PrtkitError(f"image to write to {path} contains NaN or infinite values")
    with atomic_path(path) as tmp:
        if ext in (".png", ".jpg", ".jpeg"):
            from PIL import Image

            q = np.round(linear_to_srgb(a) * 255.0).astype(np.uint8)
            kw = {"quality": 95} if ext != ".png" else {}
            Image.fromarray(q, "RGB").save(tmp, format="PNG" if ext == ".png" else "JPEG", **kw)
        elif ext == ".exr":
            import OpenEXR

            header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
            with OpenEXR.File(header, {"RGB": np.ascontiguousarray(a)}) as f:
                f.write(str(tmp))
        elif ext == ".hdr":
            import imagecodecs

            if a.min() < 0:
                raise PrtkitError(f"image to write to {path}: RGBE cannot store negative values")
            tmp.write_bytes(bytes(imagecodecs.rgbe_encode(np.ascontiguousarray(a), header=True, rle=True)))
        else:  # .pfm, little endian, rows bottom to top
            h, w, _ = a.shape
            with open(tmp, "wb") as fh:
                fh.write(f"PF\n{w} {h}\n-1.0\n".encode("ascii"))
                fh.write(np.ascontiguousarray(a[::-1], dtype="<f4").tobytes())
    return path
