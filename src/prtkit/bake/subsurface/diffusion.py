"""Exit transfer by dipole diffusion over a surface's irradiance samples, brute force or hierarchical.

For an exit point x_o of a translucent object (Jensen and Buhler 2002, eqs. 5-6, with JMLH 2001's R_d):

    M_o(x_o) = int_A R_d(|x_o - x|) E_t(x) dA(x),      E_t = (1 - rho_dr(eta)) E       (diffuse Fresnel entry)
    L_o(x_o) = M_o / pi                                 (Jensen and Buhler's F_t(w_o) / F_dt is replaced by its
                                                         cosine-weighted mean, 1: a Lambertian exit)

In transfer form, with T(x) . l = E(x) / pi the irradiance transfer the baker computes (no albedo):

    S(x_o) = (1 - rho_dr) [ L T(x_o) + sum_i w(r_i) R_d(r_i) A_i T(x_i) ],     r_i = |x_o - x_i|

The irradiance samples x_i lie on the object's surface at a spacing h tied to the diffusion length (see
`sample_surface`). The near field r < rho_1 is integrated against the exit point's own irradiance transfer:
w(r) is 0 below rho_0, 1 above rho_1 (a smoothstep between) and L = int_0^inf (1 - w) R_d 2 pi r dr, with rho_0
= 1 and rho_1 = 2.5 sample spacings; there the integrand's 1/r^3 peak of width z_r would be badly sampled by
points. The far field sum runs over all samples (`method="brute"`) or over the octree (`"hierarchical"`, Jensen
and Buhler 2002 sec. 3.2): a node stands for its points, at their area-weighted centre, when the exit point is
outside its bounds and its solid angle A_node / r^2 is below `quality`.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from .dipole import DipoleProfile
from .octree import Octree, node_sums

__all__ = ["near_field_integral", "diffuse_exit", "RHO0", "RHO1"]

RHO0, RHO1 = 1.0, 2.5


def _smoothstep(t):
    t = np.clip(t, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def near_field_integral(profile: DipoleProfile, rho0: float, rho1: float, n: int = 256) -> np.ndarray:
    """L = int_0^inf (1 - w(r)) R_d(r) 2 pi r dr, (c,) float64: the closed-form disk integral to rho0 plus
    Gauss-Legendre over the blend [rho0, rho1]."""
    x, wts = np.polynomial.legendre.leggauss(n)
    r = rho0 + (rho1 - rho0) * 0.5 * (x + 1.0)
    blend = (1.0 - _smoothstep((r - rho0) / (rho1 - rho0)))[:, None]
    ring = np.sum((0.5 * (rho1 - rho0) * wts * 2.0 * np.pi * r)[:, None] * blend * profile.rd(r), axis=0)
    return profile.cumulative(rho0) + ring


@njit(cache=True, inline="always")
def _kernel(r, rho0, rho1, alpha, st, zr, zv, g):
    """g[ch] = w(r) R_d(r) per channel."""
    if r <= rho0:
        for ch in range(3):
            g[ch] = 0.0
        return False
    t = (r - rho0) / (rho1 - rho0)
    w = 1.0 if t >= 1.0 else t * t * (3.0 - 2.0 * t)
    r2 = r * r
    for ch in range(3):
        dr = np.sqrt(r2 + zr[ch] * zr[ch])
        dv = np.sqrt(r2 + zv[ch] * zv[ch])
        s = st[ch]
        g[ch] = w * alpha[ch] / (4.0 * np.pi) * (zr[ch] * (1.0 + s * dr) * np.exp(-s * dr) / (dr * dr * dr)
                                                + zv[ch] * (1.0 + s * dv) * np.exp(-s * dv) / (dv * dv * dv))
    return True


@njit(cache=True, inline="always")
def _add(out, o, g, vals, row, ct):
    k = vals.shape[2]
    for ch in range(3):
        src = ch if ct == 3 else 0
        gc = g[ch]
        for q in range(k):
            out[o, ch, q] += gc * vals[row, src, q]


@njit(cache=True, parallel=True)
def _brute(query, pos, av, rho0, rho1, alpha, st, zr, zv, out):
    """out[o] += sum_i w R_d(|x_o - x_i|) (A T)_i over every sample; av (N, ct, k) holds A_i T_i."""
    ct = av.shape[1]
    for o in prange(query.shape[0]):
        g = np.empty(3)
        for i in range(pos.shape[0]):
            dx = query[o, 0] - pos[i, 0]
            dy = query[o, 1] - pos[i, 1]
            dz = query[o, 2] - pos[i, 2]
            if _kernel(np.sqrt(dx * dx + dy * dy + dz * dz), rho0, rho1, alpha, st, zr, zv, g):
                _add(out, o, g, av, i, ct)


@njit(cache=True, parallel=True)
def _hierarchical(query, pos, av, perm, start, end, child0, nchild, node_area, centre, lo, hi, sums, quality,
                  rho0, rho1, alpha, st, zr, zv, out, visits):
    ct = av.shape[1]
    for o in prange(query.shape[0]):
        g = np.empty(3)
        stack = np.empty(8 * 40 + 8, np.int64)  # depth <= 32, at most 8 children pushed per level
        stack[0] = 0
        top = 1
        count = 0
        x0, x1, x2 = query[o, 0], query[o, 1], query[o, 2]
        while top > 0:
            top -= 1
            i = stack[top]
            # distance from x_o to the node's bounds: 0 inside
            ex = max(lo[i, 0] - x0, 0.0, x0 - hi[i, 0])
            ey = max(lo[i, 1] - x1, 0.0, x1 - hi[i, 1])
            ez = max(lo[i, 2] - x2, 0.0, x2 - hi[i, 2])
            dx = x0 - centre[i, 0]
            dy = x1 - centre[i, 1]
            dz = x2 - centre[i, 2]
            r2 = dx * dx + dy * dy + dz * dz
            # Jensen and Buhler's test: the node's solid angle A_node / r^2 against `quality`, for an exit
            # point outside the node's bounds (inside, r can be ~0 while the points are far apart)
            if ex * ex + ey * ey + ez * ez > 0.0 and node_area[i] < quality * r2:
                count += 1
                if _kernel(np.sqrt(r2), rho0, rho1, alpha, st, zr, zv, g):
                    _add(out, o, g, sums, i, ct)
                continue
            if child0[i] < 0:
                for j in range(start[i], end[i]):
                    p = perm[j]
                    dx = x0 - pos[p, 0]
                    dy = x1 - pos[p, 1]
                    dz = x2 - pos[p, 2]
                    count += 1
                    if _kernel(np.sqrt(dx * dx + dy * dy + dz * dz), rho0, rho1, alpha, st, zr, zv, g):
                        _add(out, o, g, av, p, ct)
            else:
                for c in range(child0[i], child0[i] + nchild[i]):
                    stack[top] = c
                    top += 1
        visits[o] = count


def diffuse_exit(query_positions, query_transfer, positions, areas, point_transfer, profile: DipoleProfile,
                 spacing: float, method: str = "hierarchical", tree: Octree | None = None,
                 quality: float = 0.05) -> tuple[np.ndarray, np.ndarray]:
    """Exit transfer S (m, 3, k) float32 at query points, and the interactions each one summed (m,) int64.

    Parameters
    ----------
    query_positions : (m, 3) float64
    query_transfer : (m, ct, k) float
        Irradiance transfer (no albedo) at the query points themselves (the near field).
    positions, areas : (N, 3), (N,) float64
        Irradiance samples and the surface area each stands for.
    point_transfer : (N, ct, k) float
        Irradiance transfer at the samples; ct is 1 or 3.
    profile : DipoleProfile
        Three channels, in scene units.
    spacing : float
        Mean sample spacing (sets the near-field radii RHO0, RHO1 times it).
    method : {"hierarchical", "brute"}
    tree : Octree, needed for "hierarchical"
    quality : float
        Hierarchical: a node of area A at distance r (exit point outside its bounds) is used when A / r^2 <
        quality (its solid angle, Jensen and Buhler's epsilon).

    Examples
    --------
    >>> from prtkit.bake.subsurface.dipole import DipoleProfile
    >>> p = DipoleProfile.from_coefficients([0.1] * 3, [1.0] * 3, [1.3] * 3)
    >>> s, _ = diffuse_exit(np.zeros((1, 3)), np.ones((1, 1, 1)), np.zeros((0, 3)), np.zeros(0),
    ...                     np.zeros((0, 1, 1)), p, 1e3, method="brute")   # near field wider than the profile
    >>> bool(np.allclose(s[0, :, 0], p.total() * p.entry_transmission(), rtol=1e-3))
    True
    """
    q = np.ascontiguousarray(query_positions, np.float64)
    qt = np.asarray(query_transfer, np.float64)
    pos = np.ascontiguousarray(positions, np.float64)
    area = np.ascontiguousarray(areas, np.float64)
    pt = np.asarray(point_transfer, np.float32)  # float32 per sample and node: the armadillo has 5e5 samples
    m, k = len(q), qt.shape[2]
    rho0, rho1 = RHO0 * spacing, RHO1 * spacing
    args = (rho0, rho1, profile.reduced_albedo, profile.sigma_tr, profile.z_r, profile.z_v)
    local = near_field_integral(profile, rho0, rho1)  # (3,)
    out = np.zeros((m, 3, k))
    av = np.ascontiguousarray(area.astype(np.float32)[:, None, None] * pt)
    visits = np.full(m, len(pos), np.int64)
    if method == "brute":
        _brute(q, pos, av, *args, out)
    elif method == "hierarchical":
        sums = node_sums(tree, pt, area)
        _hierarchical(q, pos, av, tree.perm, tree.start, tree.end, tree.child0, tree.nchild, tree.area,
                      tree.centre, tree.lo, tree.hi, sums, float(quality), *args, out, visits)
    else:
        raise ValueError(f"method must be hierarchical or brute, got {method!r}")
    out += local[None, :, None] * np.broadcast_to(qt, (m, 3, k)) if qt.shape[1] == 1 else local[None, :, None] * qt
    out *= profile.entry_transmission()[None, :, None]
    return out.astype(np.float32), visits
