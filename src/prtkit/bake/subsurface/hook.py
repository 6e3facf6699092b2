"""`SubsurfaceTransport`: how the baker applies subsurface scattering after the direct pass and after each bounce.

As D3DX's ComputeSS: the baker computes irradiance transfer (shadowed, optionally interreflected, no albedo) at
the samples and at the bounce-source vertices; for every translucent receiver this object replaces that
object's rows by the diffused exit transfer (`surface.SubsurfaceSurface.exit`), times the samples' albedo
(MultiplyAlbedo; a translucent object's albedo is set to 1, its colour is its material). The exit at the source
vertices is what the next bounce gathers, so light that diffuses through an object lights its surroundings.
"""

from __future__ import annotations

import time

import numpy as np

from ..._util import progress
from ...errors import PrtkitError
from ...scene.repair import boundary_edge_fraction
from .materials import material_from_spec
from .surface import SubsurfaceSettings, SubsurfaceSurface

__all__ = ["SubsurfaceTransport", "subsurface_for"]


class SubsurfaceTransport:
    """The translucent receivers of a bake.

    Parameters
    ----------
    objects : list of SceneObject
        The bake's receivers, in order (their vertices are rows vertex_offsets[i]:vertex_offsets[i+1] of the
        bounce sources and, for vertex bakes, of the samples).
    vertex_offsets : (len(objects) + 1,) int
    samples_positions : (n, 3) float64
    samples_are_vertices : bool
    settings : SubsurfaceSettings
    """

    def __init__(self, objects, vertex_offsets, sample_positions, samples_are_vertices, settings, sample_albedo,
                 source_albedo):
        self.settings = settings
        self.parts = []  # (surface, source rows, sample rows)
        self.time_s = 0.0
        self.passes = 0
        self.disable_progress = None
        self.notes = []
        self.warnings = []
        owner = None
        if not samples_are_vertices:
            from scipy.spatial import cKDTree

            pts = np.concatenate([o.vertices for o in objects])
            ids = np.repeat(np.arange(len(objects)), [o.n_vertices for o in objects])
            owner = ids[cKDTree(pts).query(sample_positions)[1]]
        for i, obj in enumerate(objects):
            spec = getattr(obj, "subsurface", None) or settings.material
            if spec is None:
                continue
            mat = material_from_spec(spec, f"object {obj.name!r}: subsurface")
            t0 = time.perf_counter()
            surf = SubsurfaceSurface(obj.vertices, obj.faces, mat, settings, obj.name)
            self.time_s += time.perf_counter() - t0
            src = np.arange(vertex_offsets[i], vertex_offsets[i + 1])
            smp = src if samples_are_vertices else np.flatnonzero(owner == i)
            self.parts.append((surf, src, smp))
            sample_albedo[smp] = 1.0
            source_albedo[src] = 1.0
            if boundary_edge_fraction(obj.faces) > 0:  # the diffusion assumes a closed volume
                self.warnings.append(f"object {obj.name!r} is an open mesh: subsurface light leaks out of its "
                                     f"holes, baked anyway")
            self.notes.append(f"{obj.name}: subsurface {mat.name} at {settings.scale:g} mm/unit, "
                              f"{surf.n_points} irradiance samples (spacing {surf.spacing:.3g} units)")

    def __bool__(self) -> bool:
        return bool(self.parts)

    def _apply(self, irr, out, weight, rows_of, positions, from_vertices):
        t0 = time.perf_counter()
        irr = irr[:, None, :] if irr.ndim == 2 else irr
        k = out.shape[2]
        self.passes += 1
        total = sum(len(src if rows_of == "sources" else smp) for _, src, smp in self.parts)
        with progress(total, f"subsurface {self.passes} ({rows_of})", "sample", disable=self.disable_progress) as bar:
            t = np.asarray(irr[:, :, :k], np.float32)
            for surf, src, smp in self.parts:
                rows = src if rows_of == "sources" else smp
                if len(rows) == 0:
                    continue
                point_t = surf.from_vertices(t[src]) if from_vertices else surf.from_samples(positions[rows],
                                                                                             t[rows])
                out[rows] = weight[rows] * surf.exit(positions[rows], t[rows], point_t)
                bar.update(len(rows))
        self.time_s += time.perf_counter() - t0
        return out

    def sources(self, irr, out, weight, positions):
        """Replace the translucent rows of `out` (V, 3, k) bounce-source exit transfer: weight * S(irr)."""
        return self._apply(irr, out, weight, "sources", positions, True)

    def samples(self, irr, out, weight, positions, are_vertices):
        """Replace the translucent rows of the samples' part `out` (n, 3, k): weight * S(irr)."""
        return self._apply(irr, out, weight, "samples", positions, are_vertices)

    def metadata(self) -> dict:
        return {"materials": {s.material.name: s.material.describe() for s, _, _ in self.parts},
                "scale_mm_per_unit": self.settings.scale, "method": self.settings.method,
                "quality": self.settings.quality, "single_scattering": self.settings.single_scattering,
                "irradiance_samples": [s.n_points for s, _, _ in self.parts],
                "diffusion_s": round(self.time_s, 3), "notes": self.notes, "warnings": self.warnings}


def subsurface_for(settings, receivers, vertex_offsets, samples, samples_are_vertices, source_albedo,
                   disable_progress=None):
    """A `SubsurfaceTransport` when some receiver is translucent (settings or its scene-file key), else None."""
    if settings is None and not any(getattr(o, "subsurface", None) for o in receivers):
        return None
    if settings is not None and not isinstance(settings, SubsurfaceSettings):
        raise PrtkitError(f"subsurface must be SubsurfaceSettings, got {type(settings).__name__}")
    sss = SubsurfaceTransport(receivers, vertex_offsets, samples.positions, samples_are_vertices,
                              settings or SubsurfaceSettings(), samples.albedo, source_albedo)
    sss.disable_progress = disable_progress
    return sss or None
