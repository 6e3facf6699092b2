"""Parameterised radiance volumes (issue #16; the talk's "Parameterized Radiance Volumes", docs/prv.md):
multi-level quadratic B-splines of volume transfer matrices, fitted by sparse least squares, compressed
(slices, luminance-only finer levels, CPCA) and queried with analytic gradients for dynamic objects.

Layer: inside prtkit.volume (above bake and compress, below render).
"""

from .bspline import BSplineGrid, design_matrix, evaluate, evaluate_gradient
from .fit import PRVSettings, fit_prv, irradiance_error, sample_spacing, transfer_error
from .model import PRV, PRVLevel

__all__ = ["BSplineGrid", "design_matrix", "evaluate", "evaluate_gradient", "PRVSettings", "fit_prv",
           "irradiance_error", "sample_spacing", "transfer_error", "PRV", "PRVLevel"]
