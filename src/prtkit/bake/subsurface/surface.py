"""Irradiance samples on a translucent object's surface, and `subsurface_pass`, the pass the baker calls.

Sample density follows the diffusion length (Jensen and Buhler 2002, sec. 3.1, who place points at a spacing
tied to the mean free path): the target spacing is h = spacing * min over channels of 1 / sigma_tr (at most
1/64 of the object's size, and no finer than `max_points` allow). A triangle of area A_t gets
ceil(A_t / h^2) points on a stratified (Fibonacci) lattice, each with area A_t / n_t, so the areas sum to the
surface area exactly; a mesh finer than h gives one point per triangle, at its centroid. Irradiance transfer at
a point is interpolated barycentrically from the vertices (vertex bakes and bounce sources), or inverse-distance
from the 4 nearest samples (texel bakes).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...errors import PrtkitError
from .diffusion import diffuse_exit
from .dipole import single_scattering_albedo
from .materials import Material, material_from_spec
from .octree import build_octree

__all__ = ["SubsurfaceSettings", "SubsurfaceSurface", "sample_surface", "subsurface_pass", "check_resolution"]

_GOLDEN = 0.5 * (np.sqrt(5.0) - 1.0)


@dataclass
class SubsurfaceSettings:
    """How a bake treats translucent objects (travels as one object, like the rest of a bake's settings).

    Attributes
    ----------
    material : str, dict, Material or None
        Material of every receiver that does not name its own in the scene file (None: only those that do).
    scale : float
        Millimetres per scene unit (the coefficients are per mm). Default 1000: scene units are metres.
    spacing : float
        Irradiance-sample spacing in units of the shortest diffusion length 1 / sigma_tr.
    max_points : int
        Cap on irradiance samples per object (memory and time): past it the spacing grows (a mesh with more
        triangles than that still gets one point per triangle).
    quality : float
        Solid-angle threshold of the hierarchical evaluation (Jensen and Buhler's epsilon).
    method : {"hierarchical", "brute"}
    single_scattering : bool
        Add the single-scattering term, diffusely averaged (`dipole.single_scattering_albedo`) and local: it
        leaves within about one mean free path of where it entered (docs/subsurface.md).
    """

    material: object = None
    scale: float = 1000.0
    spacing: float = 0.25
    max_points: int = 1 << 19
    quality: float = 0.05
    method: str = "hierarchical"
    single_scattering: bool = False

    def __post_init__(self):
        if not (isinstance(self.scale, (int, float)) and np.isfinite(self.scale) and self.scale > 0):
            raise PrtkitError(f"scale (mm per unit) must be a positive number, got {self.scale!r}")
        if self.method not in ("hierarchical", "brute"):
            raise PrtkitError(f"subsurface method must be hierarchical or brute, got {self.method!r}")
        if not (0 < self.quality < 4) or not (0 < self.spacing <= 10) or int(self.max_points) < 1:
            raise PrtkitError("subsurface quality must be in (0, 4), spacing in (0, 10], max_points >= 1")


def check_resolution(material: Material, scale: float, vertices: np.ndarray, where: str) -> None:
    """PrtkitError if the mean free path, in scene units, is below what float32 positions resolve here."""
    mfp = float(np.min(1.0 / (material.sigma_a + material.sigma_s_prime))) / float(scale)
    size = float(np.max(np.abs(vertices))) if len(vertices) else 1.0
    ulp = float(np.spacing(np.float32(max(size, 1e-30))))
    if not mfp > 4 * ulp:
        raise PrtkitError(f"{where}: at scale {scale:g} mm per unit the mean free path of {material.name!r} is "
                          f"{mfp:.3g} units, below float32 resolution ({ulp:.3g}) at this object's size; use a "
                          f"smaller --scale")


def sample_surface(vertices: np.ndarray, faces: np.ndarray, spacing: float):
    """Stratified points on a triangle mesh: (positions (N, 3), areas (N,), tri (N,) int64, bary (N, 3)).

    Examples
    --------
    >>> v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    >>> p, a, t, b = sample_surface(v, np.array([[0, 1, 2]]), 0.1)
    >>> len(p), round(float(a.sum()), 6)
    (50, 0.5)
    """
    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces, np.int64)
    e1, e2 = v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]
    tri_area = 0.5 * np.linalg.norm(np.cross(e1, e2), axis=1)
    keep = tri_area > 0
    n_t = np.where(keep, np.maximum(1, np.ceil(tri_area / (spacing * spacing))), 0).astype(np.int64)
    tri = np.repeat(np.arange(len(f)), n_t)
    first = np.cumsum(n_t) - n_t
    j = np.arange(len(tri)) - first[tri]  # index of the point within its triangle
    n = n_t[tri]
    # Fibonacci lattice on the unit square, folded into the triangle; one point sits at the centroid
    u = np.where(n == 1, 2.0 / 3.0, (j + 0.5) / n)
    w = np.where(n == 1, 0.5, (j * _GOLDEN) % 1.0)
    su = np.sqrt(u)
    bary = np.stack([1.0 - su, su * (1.0 - w), su * w], axis=1)
    pos = np.einsum("nk,nkj->nj", bary, v[f[tri]])
    return pos, tri_area[tri] / n, tri, bary


class SubsurfaceSurface:
    """One translucent object prepared for diffusion: its irradiance samples and their octree.

    Parameters
    ----------
    vertices : (V, 3) float64, faces : (F, 3) int
        The object's mesh, world space.
    material : Material
    settings : SubsurfaceSettings
    """

    def __init__(self, vertices, faces, material: Material, settings: SubsurfaceSettings, name: str = "object"):
        self.material = material
        self.settings = settings
        self.profile = material.profile(settings.scale)
        v = np.asarray(vertices, np.float64)
        f = np.asarray(faces, np.int64)
        check_resolution(material, settings.scale, v, f"object {name!r}")
        self.faces = f
        size = float(np.linalg.norm(v.max(axis=0) - v.min(axis=0))) if len(v) else 1.0
        e1, e2 = v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]
        total = float(0.5 * np.linalg.norm(np.cross(e1, e2), axis=1).sum())
        with np.errstate(divide="ignore"):
            length = float(np.min(1.0 / self.profile.sigma_tr))  # inf without absorption
        h = min(settings.spacing * length, size / 64.0)
        h = max(h, np.sqrt(total / int(settings.max_points)))
        self.target_spacing = h
        self.positions, self.areas, self.tri, self.bary = sample_surface(v, f, h)
        self.spacing = float(np.sqrt(total / max(len(self.positions), 1)))
        self.tree = build_octree(self.positions, self.areas) if settings.method == "hierarchical" else None
        self.visits = None

    @property
    def n_points(self) -> int:
        return len(self.positions)

    def from_vertices(self, vertex_transfer: np.ndarray) -> np.ndarray:
        """(N, c, k) irradiance transfer at the samples, barycentric from (V, c, k) vertex values."""
        corners = self.faces[self.tri]
        vt = np.asarray(vertex_transfer, np.float32)
        return np.einsum("nj,njck->nck", self.bary.astype(np.float32), vt[corners])

    def from_samples(self, positions: np.ndarray, transfer: np.ndarray) -> np.ndarray:
        """(N, c, k) irradiance transfer at the samples, inverse-distance from the 4 nearest given samples."""
        from scipy.spatial import cKDTree

        k = min(4, len(positions))
        d, idx = cKDTree(positions).query(self.positions, k=k)
        d, idx = np.atleast_2d(d.T).T, np.atleast_2d(idx.T).T
        w = 1.0 / np.maximum(d, 1e-12 * (self.spacing + 1e-30))
        w /= w.sum(axis=1, keepdims=True)
        return np.einsum("nj,njck->nck", w.astype(np.float32), np.asarray(transfer, np.float32)[idx])

    def exit(self, query_positions, query_transfer, point_transfer) -> np.ndarray:
        """(m, 3, k) float32 exit transfer (no albedo) at the query points; see `diffusion.diffuse_exit`."""
        out, self.visits = diffuse_exit(query_positions, query_transfer, self.positions, self.areas,
                                        point_transfer, self.profile, self.spacing, self.settings.method,
                                        self.tree, self.settings.quality)
        if self.settings.single_scattering:
            r1 = single_scattering_albedo(self.profile.reduced_albedo, self.profile.eta)  # Fresnel included
            out += (r1[None, :, None] * np.asarray(query_transfer, np.float64)).astype(np.float32)
        return out


def subsurface_pass(samples, irradiance_transfer, material, scale, *, vertices, faces,
                    settings: SubsurfaceSettings | None = None) -> np.ndarray:
    """Exit transfer of a translucent object at its vertices, from their irradiance transfer.

    Parameters
    ----------
    samples : (V, 3) float64
        Positions of the mesh's vertices (the samples; sample p is vertex p).
    irradiance_transfer : (V, c, k) or (V, k) float
        Shadowed (optionally interreflected) irradiance transfer without albedo: T . l = E / pi.
    material : name, table or Material
    scale : float
        Millimetres per scene unit.
    vertices, faces : the mesh (vertices may equal `samples`).
    settings : SubsurfaceSettings, optional (its material and scale are replaced by the arguments)

    Returns
    -------
    (V, 3, k) float32: exit radiance of channel ch = light . S[:, ch], without albedo (D3DX ComputeSS).

    Examples
    --------
    >>> from prtkit.scene.shapes import sphere_mesh
    >>> v, f, _ = sphere_mesh(0.05, 3)
    >>> s = subsurface_pass(v, np.ones((len(v), 1)), "marble", 1000.0, vertices=v, faces=f)
    >>> s.shape
    (642, 3, 1)
    """
    mat = material_from_spec(material)
    st = SubsurfaceSettings() if settings is None else settings
    st = SubsurfaceSettings(mat, scale, st.spacing, st.max_points, st.quality, st.method, st.single_scattering)
    t = np.asarray(irradiance_transfer, np.float64)
    if t.ndim == 2:
        t = t[:, None, :]
    surf = SubsurfaceSurface(vertices, faces, mat, st)
    return surf.exit(samples, t, surf.from_vertices(t))
