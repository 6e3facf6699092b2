"""DirectDraw Surface (.dds) float images and cube maps, parsed with NumPy.

Only the uncompressed floating-point formats light probes ship in are read (docs/lighting.md, "DDS"):

    FourCC 113  D3DFMT_A16B16G16R16F   half RGBA   (DXGI 10, R16G16B16A16_FLOAT, in a DX10 header)
    FourCC 116  D3DFMT_A32B32G32R32F   float RGBA  (DXGI 2,  R32G32B32A32_FLOAT)
    FourCC 111/112/114/115             R16F, G16R16F, R32F, G32R32F (DXGI 54, 34, 41, 16)
    DXGI 6                             R32G32B32_FLOAT

The layout follows Microsoft's "DDS file layout": the magic "DDS ", a 124-byte DDS_HEADER (its 32-byte
DDS_PIXELFORMAT at byte 76 of the file), an optional 20-byte DDS_HEADER_DXT10 when the FourCC is "DX10",
then for every face (cube maps: +X, -X, +Y, -Y, +Z, -Z) its whole mip chain, rows top to bottom.
Half floats are widened to float32 exactly on read; nothing is stored through half floats.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import PrtkitError

__all__ = ["DDSImage", "read_dds", "is_dds", "dds_size"]

_MAGIC = b"DDS "
_DDSCAPS2_CUBEMAP = 0x200
_DDSCAPS2_CUBEMAP_ALLFACES = 0xFC00
_DDPF_FOURCC = 0x4
_DX10_MISC_TEXTURECUBE = 0x4

# channel count and NumPy dtype of each supported format
_FOURCC_FORMATS = {113: (4, "<f2"), 116: (4, "<f4"), 111: (1, "<f2"), 112: (2, "<f2"), 114: (1, "<f4"),
                   115: (2, "<f4")}
_DXGI_FORMATS = {10: (4, "<f2"), 2: (4, "<f4"), 6: (3, "<f4"), 54: (1, "<f2"), 34: (2, "<f2"), 41: (1, "<f4"),
                 16: (2, "<f4")}


@dataclass
class DDSImage:
    """Pixels of a DDS file, top mip level only.

    Attributes
    ----------
    faces : (f, H, W, 3) float32
        f = 6 for a cube map (D3D face order +X, -X, +Y, -Y, +Z, -Z), f = 1 for a 2-D texture. One- and
        two-channel formats are spread to RGB (grey, or R, G, 0); alpha is dropped.
    is_cube : bool
    format : str
        e.g. "FourCC 113 (A16B16G16R16F)".
    """

    faces: np.ndarray
    is_cube: bool
    format: str


def is_dds(head: bytes) -> bool:
    """True when the first bytes of a file are the DDS magic."""
    return head[:4] == _MAGIC


def dds_size(head: bytes, path="DDS file") -> tuple[int, int, int]:
    """(width, height, faces) from the first 128 bytes of a DDS file (faces: 6 for a cube map, else 1)."""
    if len(head) < 128 or not is_dds(head):
        raise PrtkitError(f"{path}: not a DDS file (no 'DDS ' magic or header too short)")
    height, width = struct.unpack_from("<2I", head, 12)
    caps2 = struct.unpack_from("<I", head, 112)[0]
    return int(width), int(height), 6 if caps2 & _DDSCAPS2_CUBEMAP else 1


def read_dds(path: str | Path) -> DDSImage:
    """Read a floating-point DDS texture or cube map.

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    DDSImage with faces (6 or 1, H, W, 3) float32.

    Raises
    ------
    PrtkitError
        Not a DDS file, truncated, or a pixel format other than those listed in the module docstring.

    Examples
    --------
    >>> img = read_dds("rnl_cross.dds")            # doctest: +SKIP
    >>> img.faces.shape, img.is_cube                # doctest: +SKIP
    ((6, 256, 256, 3), True)
    """
    path = Path(path)
    buf = path.read_bytes()
    if len(buf) < 128 or not is_dds(buf):
        raise PrtkitError(f"{path}: not a DDS file (no 'DDS ' magic or header too short)")
    size, _flags, height, width, _pitch, depth, mips = struct.unpack_from("<7I", buf, 4)
    pf_size, pf_flags, fourcc = struct.unpack_from("<3I", buf, 76)
    caps2 = struct.unpack_from("<I", buf, 112)[0]
    if size != 124 or pf_size != 32:
        raise PrtkitError(f"{path}: corrupt DDS header (size fields {size}, {pf_size}; expected 124, 32)")
    if height == 0 or width == 0:
        raise PrtkitError(f"{path}: DDS image has zero width or height")
    offset = 128
    is_cube = bool(caps2 & _DDSCAPS2_CUBEMAP)
    n_array = 1
    if not (pf_flags & _DDPF_FOURCC):
        raise PrtkitError(f"{path}: unsupported DDS pixel format (not a floating-point FourCC format)")
    if fourcc == struct.unpack("<I", b"DX10")[0]:
        if len(buf) < 148:
            raise PrtkitError(f"{path}: truncated DDS DX10 header")
        dxgi, _dim, misc, n_array = struct.unpack_from("<4I", buf, 128)
        offset = 148
        if dxgi not in _DXGI_FORMATS:
            raise PrtkitError(f"{path}: unsupported DDS DXGI format {dxgi} (floating-point formats only)")
        channels, dtype = _DXGI_FORMATS[dxgi]
        is_cube = bool(misc & _DX10_MISC_TEXTURECUBE)
        fmt = f"DXGI {dxgi}"
        n_array = max(1, n_array)
    else:
        if fourcc not in _FOURCC_FORMATS:
            name = struct.pack("<I", fourcc)
            raise PrtkitError(f"{path}: unsupported DDS FourCC {fourcc} ({name!r}); "
                              "only floating-point formats 111-116 are read")
        channels, dtype = _FOURCC_FORMATS[fourcc]
        fmt = f"FourCC {fourcc}" + (" (A16B16G16R16F)" if fourcc == 113 else
                                    " (A32B32G32R32F)" if fourcc == 116 else "")
    if is_cube and not (caps2 & _DDSCAPS2_CUBEMAP_ALLFACES == _DDSCAPS2_CUBEMAP_ALLFACES) and offset == 128:
        raise PrtkitError(f"{path}: partial DDS cube maps (not all six faces) are not supported")
    if depth > 1 and not is_cube:
        raise PrtkitError(f"{path}: volume DDS textures are not supported")
    n_mips = max(1, mips)
    texel_bytes = channels * np.dtype(dtype).itemsize
    chain = sum(max(1, width >> i) * max(1, height >> i) for i in range(n_mips)) * texel_bytes
    n_faces = 6 if is_cube else 1
    needed = offset + n_faces * n_array * chain
    if len(buf) < needed:
        raise PrtkitError(f"{path}: truncated DDS file ({len(buf)} bytes, its header needs {needed})")
    top = width * height * channels
    faces = np.empty((n_faces, height, width, 3), dtype=np.float32)
    for f in range(n_faces):
        start = offset + f * chain  # first array slice only
        px = np.frombuffer(buf, dtype=dtype, count=top, offset=start).astype(np.float32)
        px = px.reshape(height, width, channels)
        if channels >= 3:
            faces[f] = px[..., :3]
        elif channels == 2:
            faces[f, ..., :2] = px
            faces[f, ..., 2] = 0.0
        else:
            faces[f] = px
    return DDSImage(faces=faces, is_cube=is_cube, format=fmt)
