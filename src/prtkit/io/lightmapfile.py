"""The .prtl light-map file: exit radiance per sample for each local light or light group (docs/formats.md).

A .prtl is the shared sample container (prtkit.io.container, `PRTL_FILE`) of format "prtkit.prtl": `maps`
(n, N, 3) float32 holds, for each of the N lights (or light groups), the exit radiance of every sample lit by that
light at its scene-file emission (shadows and all bounces, albedo applied); `bounces` (b, n, N, 3) the parts
(0 = direct light, k = bounce k), which sum to `maps`. Relighting is linear (talk: "anything that is 'linear'
can be optimized this way"): with RGB scales s (N, 3),

    B_p,c = sum_l s_l,c maps[p, l, c].

The header's `lights` lists each map's name and the lights in it (prtkit.scene.local_lights.LocalLight.describe).
`order` is 1: the maps hold no SH, only the DC-free per-sample values.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import PrtkitError
from .container import SampleContainer
from .samples import SampleGeometry, check_real_array

__all__ = ["FORMAT_VERSION", "LightMapData", "PRTL_FILE", "save_prtl", "load_prtl", "check_light_list"]

FORMAT_VERSION = 1


@dataclass(kw_only=True)
class LightMapData(SampleGeometry):
    """Light maps of a scene's local lights (module docstring); the shared fields as `SampleGeometry`.

    Attributes
    ----------
    maps : (n, N, 3) float32
        Exit radiance of sample p lit by light (group) l alone, RGB.
    bounces : (b, n, N, 3) float32 or None
        The direct light (0) and each bounce; they sum to `maps`.
    lights : list of dict
        One entry per map: {"name", "lights": [LocalLight.describe(), ...]}.

    Examples
    --------
    >>> d = LightMapData(order=1, sample_kind="points", positions=np.zeros((2, 3)), normals=np.ones((2, 3)),
    ...                  albedo=np.ones((2, 3)), maps=np.ones((2, 1, 3), np.float32),
    ...                  lights=[{"name": "lamp", "lights": []}])
    >>> d.validate().names
    ['lamp']
    """

    maps: np.ndarray
    bounces: np.ndarray | None = None
    lights: list = field(default_factory=list)

    @property
    def n_samples(self) -> int:
        return int(self.maps.shape[0])

    @property
    def n_lights(self) -> int:
        return int(self.maps.shape[1])

    @property
    def names(self) -> list:
        return [m["name"] for m in self.lights]

    def validate(self, source: str = "LightMapData") -> "LightMapData":
        """Check shapes, dtypes, finiteness and the light list; PrtkitError naming `source`."""
        def bad(msg):
            raise PrtkitError(f"{source}: {msg}")

        self.validate_order(bad)
        m = self.maps
        if not isinstance(m, np.ndarray) or m.ndim != 3 or m.shape[2] != 3 or m.shape[1] < 1:
            bad(f"maps must have shape (n, N >= 1, 3), got {getattr(m, 'shape', None)}")
        check_real_array(m, "maps", bad)
        if self.bounces is not None:
            if not isinstance(self.bounces, np.ndarray) or self.bounces.ndim != 4 or self.bounces.shape[1:] != m.shape:
                bad(f"bounces must have shape (b,) + {m.shape}, got {getattr(self.bounces, 'shape', None)}")
            check_real_array(self.bounces, "bounces", bad)
        check_light_list(self.lights, m.shape[1], bad)
        self.validate_geometry(m.shape[0], bad)
        return self


def check_light_list(lights, n_maps: int, bad) -> None:
    """`lights` must list `n_maps` tables with unique string names; else `bad(message)` (which raises)."""
    if not isinstance(lights, list) or len(lights) != n_maps or not all(
            isinstance(x, dict) and isinstance(x.get("name"), str) for x in lights):
        bad(f"lights must list {n_maps} maps, each a table with a `name`")
    names = [x["name"] for x in lights]
    if len(set(names)) != len(names):
        bad(f"light names must be unique, got {names}")


PRTL_FILE = SampleContainer(format="prtkit.prtl", version=FORMAT_VERSION,
                            arrays={"maps": np.float32, "bounces": np.float32}, required=("maps",),
                            header_values=("lights",))


def save_prtl(path, data: LightMapData):
    """Write `data` to `path` (.prtl) atomically."""
    return PRTL_FILE.save(path, data)


def load_prtl(path) -> LightMapData:
    """Read a .prtl; PrtkitError naming the file if it is missing, corrupt or of another version."""
    return PRTL_FILE.load(path, LightMapData)
