"""Relighting light maps of local lights: per-light RGB scales from `--light-intensities`, and the exit radiance
of a .prtl (a weighted sum of the maps) or a .prtlc (the CPCA shader, prtkit.compress.lightmaps).

A scale multiplies the light's baked emission: ``lamp=0.5`` halves it, ``lamp=2,1,0.5,0.2`` doubles it and tints
it (R x 1, G x 0.5, B x 0.2); ``lamp=0`` turns it off. Lights not named keep their scene-file emission.
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError

__all__ = ["parse_light_intensities", "load_light_maps", "light_maps_radiance"]


def parse_light_intensities(items, names, option: str = "--light-intensities") -> np.ndarray:
    """(N, 3) float64 RGB scales of the maps `names` from ``NAME=SCALE[,R,G,B]`` items.

    Items may also be joined by spaces or ';' in one string. Unknown names, negative or non-finite numbers
    and malformed items raise PrtkitError naming the option.

    Examples
    --------
    >>> parse_light_intensities(["lamp=2", "sun=1,1,0.5,0.25"], ["lamp", "sun", "fire"]).tolist()
    [[2.0, 2.0, 2.0], [1.0, 0.5, 0.25], [1.0, 1.0, 1.0]]
    """
    names = list(names)
    out = np.ones((len(names), 3))
    if items is None:
        return out
    if isinstance(items, str):
        items = [items]
    parts = [p for item in items for p in item.replace(";", " ").split()]
    seen = set()
    for p in parts:
        name, eq, vals = p.partition("=")
        if not eq or not name:
            raise PrtkitError(f"{option}: expected NAME=SCALE[,R,G,B], got {p!r}")
        if name not in names:
            raise PrtkitError(f"{option}: no light named {name!r} in the light maps (they hold: "
                              f"{', '.join(names)})")
        if name in seen:
            raise PrtkitError(f"{option}: light {name!r} given twice")
        seen.add(name)
        try:
            v = [float(x) for x in vals.split(",")]
        except ValueError:
            v = []
        if len(v) not in (1, 4) or not all(np.isfinite(v)):
            raise PrtkitError(f"{option}: expected NAME=SCALE or NAME=SCALE,R,G,B with finite numbers, got {p!r}")
        if min(v) < 0:
            raise PrtkitError(f"{option}: {name!r}: a light's scale and colour must be >= 0 (negative power), "
                              f"got {vals!r}")
        out[names.index(name)] = v[0] * (np.asarray(v[1:]) if len(v) == 4 else np.ones(3))
    return out


def load_light_maps(path):
    """A .prtl (LightMapData) or .prtlc (CompressedLightMaps), by the file's header."""
    from ..compress.lightmaps import load_prtlc
    from ..io.lightmapfile import load_prtl
    from .source import file_format

    return load_prtlc(path) if file_format(path) == "prtlc" else load_prtl(path)


def light_maps_radiance(data, scales) -> np.ndarray:
    """(n, 3) float32 exit radiance of light maps under RGB scales (N, 3) (prtkit.compress.light_map_radiance)."""
    from ..compress.lightmaps import light_map_radiance

    return light_map_radiance(data, scales).astype(np.float32)
