"""Light in space: volume samples (transfer matrices at points), probe layouts, leak handling, SH gradients and
dynamic objects lit by them (docs/volume.md; the talk's "Light flowing through space").

Layer: above bake and compress, below render. `VolumeSamples` is the sample set later layers build on.
"""

from .samples import VolumeSamples, radiance_probes, sphere_pattern, volume_samples

__all__ = ["VolumeSamples", "radiance_probes", "sphere_pattern", "volume_samples"]
