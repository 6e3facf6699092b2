"""What a camera ray that misses the geometry sees: the distant lighting, looked up by direction.

An environment is a callable `env(directions (k, 3)) -> (k, 3) float32` of linear radiance: a probe's own
lookup (`prtkit.lighting.Probe.lookup`, any layout, prtkit's +Y-up frame) or SH lighting evaluated
(`prtkit.lighting.probe.eval_sh_lighting`). Turning the lighting by R (g(d) = f(R^T d), docs/conventions.md)
turns its background the same way (`rotated`), so a relit object and the probe behind it always agree.
"""

from __future__ import annotations

import numpy as np

from ..lighting.probe import Probe, eval_sh_lighting

__all__ = ["probe_environment", "sh_environment", "black", "rotated", "scaled"]


def probe_environment(probe: Probe):
    """The probe's radiance along each direction (bilinear for equirect probes)."""
    return lambda d: np.asarray(probe.lookup(np.asarray(d, dtype=np.float64).reshape(-1, 3)), dtype=np.float32)


def sh_environment(coeffs):
    """SH lighting (order**2, 3) reconstructed along each direction: L(d) = sum_i c_i Y_i(d)."""
    c = np.asarray(coeffs, dtype=np.float64)
    return lambda d: np.asarray(eval_sh_lighting(c, np.asarray(d, dtype=np.float64).reshape(-1, 3)),
                                dtype=np.float32)


def black(directions) -> np.ndarray:
    """The black background."""
    return np.zeros((len(directions), 3), dtype=np.float32)


def rotated(env, R):
    """The environment turned by rotation R: g(d) = env(R^T d). None or identity R returns `env` itself."""
    if env is None or R is None or np.allclose(R, np.eye(3)):
        return env
    R = np.asarray(R, dtype=np.float64)
    return lambda d: env(np.asarray(d, dtype=np.float64).reshape(-1, 3) @ R)  # row vectors: (R^T d)^T = d^T R


def scaled(env, intensity: float):
    """The environment times a linear intensity (None stays None)."""
    if env is None or intensity == 1.0:
        return env
    s = np.float32(intensity)
    return lambda d: env(d) * s
