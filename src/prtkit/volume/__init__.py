"""Light in space: volume samples (transfer matrices at points), probe layouts, leak handling, SH gradients and
dynamic objects lit by them (docs/volume.md; the talk's "Light flowing through space").

Layer: above bake and compress, below render. `VolumeSamples` is the sample set later layers build on.
"""

from .build import VolumeSettings, bake_volume, bytes_per_probe
from .grid import ProbeGrid, probe_grid
from .samples import VolumeSamples, radiance_probes, sphere_pattern, volume_samples
from .tetra import TetLayout
from .volume import Volume, irradiance_from_incident

__all__ = ["VolumeSamples", "radiance_probes", "sphere_pattern", "volume_samples", "VolumeSettings",
           "bake_volume", "bytes_per_probe", "ProbeGrid", "probe_grid", "TetLayout", "Volume",
           "irradiance_from_incident"]
