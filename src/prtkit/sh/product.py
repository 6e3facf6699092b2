"""Products of SH expansions through triple-product (Gaunt) coefficients (docs/conventions.md, sec. 7).

For real orthonormal SH, the projection of the pointwise product f(d) g(d) onto Y_k is

    (f * g)_k = sum_ij G_ijk f_i g_j,    G_ijk = int_S2 Y_i Y_j Y_k dw.

G is computed exactly by quadrature: Y_i Y_j Y_k is a spherical polynomial of degree l_i + l_j + l_k, which
`sphere_quadrature` integrates to rounding error. Only band triples with |l1 - l2| <= l3 <= l1 + l2 and
l1 + l2 + l3 even can be non-zero, so only those blocks are integrated; the table is stored sparse (about
n^2 / 8 entries of the n^3 at order 6) and cached per (order_f, order_g, order_out) by an lru_cache.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from math import isqrt

import numpy as np
import scipy.sparse as sp

from ..errors import PrtkitError
from . import _kernels
from .basis import check_order, eval_sh
from .quadrature import sphere_quadrature

__all__ = ["GauntTable", "gaunt_table", "sh_product", "product_matrix", "sh_dot", "sh_add", "sh_scale"]


@dataclass(frozen=True)
class GauntTable:
    """Sparse triple-product coefficients G_ijk for i < order_f**2, j < order_g**2, k < order_out**2.

    Attributes
    ----------
    order_f, order_g, order_out : int
    i, j, k : (nnz,) uint32 coefficient indices, sorted by k; value : (nnz,) float64 G_ijk.
    tensor : scipy.sparse.csr_matrix of shape (order_out**2, order_f**2 * order_g**2), row k, column
        i * order_g**2 + j, so that (f * g) = tensor @ outer(f, g).ravel().
    """

    order_f: int
    order_g: int
    order_out: int
    i: np.ndarray
    j: np.ndarray
    k: np.ndarray
    value: np.ndarray
    tensor: sp.csr_matrix


@lru_cache(maxsize=16)
def gaunt_table(order_f: int, order_g: int, order_out: int) -> GauntTable:
    """Exact Gaunt coefficients for the given orders (cached; the arrays are read-only).

    Examples
    --------
    >>> t = gaunt_table(2, 2, 1)
    >>> bool(np.isclose(t.value[0], 1 / np.sqrt(4 * np.pi)))   # int Y00 Y00 Y00 = 1 / sqrt(4 pi)
    True
    """
    order_f = check_order(order_f, "order_f")
    order_g = check_order(order_g, "order_g")
    order_out = check_order(order_out, "order_out")
    dirs, w = sphere_quadrature((order_f - 1) + (order_g - 1) + (order_out - 1))
    top = max(order_f, order_g, order_out)
    y = eval_sh(dirs, top)
    wy = w[:, None] * y
    ii, jj, kk, vv = [], [], [], []
    for l1 in range(order_f):
        s1 = slice(l1 * l1, (l1 + 1) ** 2)
        for l2 in range(order_g):
            s2 = slice(l2 * l2, (l2 + 1) ** 2)
            l3s = [l3 for l3 in range(abs(l1 - l2), min(l1 + l2, order_out - 1) + 1) if (l1 + l2 + l3) % 2 == 0]
            if not l3s:
                continue
            yy = (y[:, s1, None] * y[:, None, s2]).reshape(len(w), -1)      # (q, a*b)
            for l3 in l3s:
                s3 = slice(l3 * l3, (l3 + 1) ** 2)
                g = (yy.T @ wy[:, s3]).reshape(2 * l1 + 1, 2 * l2 + 1, 2 * l3 + 1)
                a, b, c = np.nonzero(np.abs(g) > 1e-13)                     # exact zeros come out ~1e-17
                ii.append(a + s1.start)
                jj.append(b + s2.start)
                kk.append(c + s3.start)
                vv.append(g[a, b, c])
    i, j, k, v = (np.concatenate(x) for x in (ii, jj, kk, vv))
    order_k = np.lexsort((j, i, k))                  # sorted by output index: one accumulator per k
    # unsigned indices: numba then skips its negative-index wraparound test (2x faster kernel)
    i, j, k, v = i[order_k].astype(np.uint32), j[order_k].astype(np.uint32), k[order_k].astype(np.uint32), v[order_k]
    ng = order_g * order_g
    tensor = sp.csr_matrix((v, (k, i.astype(np.int64) * ng + j)), shape=(order_out * order_out, order_f * order_f * ng))
    for arr in (i, j, k, v):
        arr.flags.writeable = False
    return GauntTable(order_f, order_g, order_out, i, j, k, v, tensor)


def _as_coeffs(c, name: str) -> tuple[np.ndarray, int]:
    """(n,) or (n, ch) float64 coefficients (SH axis first) and their order."""
    a = np.asarray(c, dtype=np.float64)
    if a.ndim not in (1, 2):
        raise PrtkitError(f"{name} must have shape (n,) or (n, c) with the SH axis first, got {a.shape}")
    order = isqrt(a.shape[0])
    if order < 1 or order * order != a.shape[0]:
        raise PrtkitError(f"{name} has {a.shape[0]} coefficients, which is not a square number")
    return a, check_order(order, name=f"order of {name}")


def sh_product(f, g, order_out: int | None = None) -> np.ndarray:
    """SH projection of the pointwise product f(d) g(d) (exact triple products).

    Parameters
    ----------
    f, g : (n_f,) / (n_f, c) and (n_g,) / (n_g, c) array_like
        Coefficients, SH axis first (lighting layout); channel axes broadcast (1 and c mix).
    order_out : int, optional
        Order of the result; default max(order_f, order_g). The product of orders a and b has order a + b - 1;
        asking for less truncates it (the usual "projected back to order n").

    Returns
    -------
    (order_out**2,) float64, or (order_out**2, c) when either input has channels.

    Examples
    --------
    >>> c = np.zeros(4); c[0] = np.sqrt(4 * np.pi)          # the constant 1
    >>> np.allclose(sh_product(c, [0.1, 0.2, 0.3, 0.4]), [0.1, 0.2, 0.3, 0.4])
    True
    """
    f, of = _as_coeffs(f, "f")
    g, og = _as_coeffs(g, "g")
    oo = max(of, og) if order_out is None else check_order(order_out, "order_out")
    t = gaunt_table(of, og, oo)
    scalar = f.ndim == 1 and g.ndim == 1
    f2 = f.reshape(f.shape[0], -1)
    g2 = g.reshape(g.shape[0], -1)
    nc = max(f2.shape[1], g2.shape[1])
    if min(f2.shape[1], g2.shape[1]) not in (1, nc):
        raise PrtkitError(f"f and g have different channel counts: {f.shape} and {g.shape}")
    if f2.shape[1] != nc:
        f2 = np.repeat(f2, nc, axis=1)
    if g2.shape[1] != nc:
        g2 = np.repeat(g2, nc, axis=1)
    out = np.zeros((oo * oo, nc))
    _kernels.triple_product_into(t.i, t.j, t.k, t.value, np.ascontiguousarray(f2), np.ascontiguousarray(g2), out)
    return out[:, 0] if scalar else out


def product_matrix(f, order: int) -> np.ndarray:
    """Matrix M of "multiply by f then project to `order`": M @ g = sh_product(f, g, order) for g of `order`.

    Parameters
    ----------
    f : (n_f,) or (n_f, c) array_like
        Coefficients of the multiplier (e.g. a visibility function in PRT), SH axis first.
    order : int
        Order of g and of the result.

    Returns
    -------
    (order**2, order**2) float64 with M[k, j] = sum_i G_ijk f_i; (c, order**2, order**2) for c channels.
    Symmetric, since G_ijk is symmetric in j and k.

    Examples
    --------
    >>> M = product_matrix([np.sqrt(4 * np.pi), 0, 0, 0], 3)   # multiplying by 1 is the identity
    >>> np.allclose(M, np.eye(9))
    True
    """
    f, of = _as_coeffs(f, "f")
    order = check_order(order)
    t = gaunt_table(of, order, order)
    n = order * order
    f2 = f.reshape(f.shape[0], -1)
    out = np.zeros((f2.shape[1], n, n))
    for c in range(f2.shape[1]):
        np.add.at(out[c], (t.k, t.j), t.value * f2[t.i, c])
    return out[0] if f.ndim == 1 else out


def sh_dot(a, b, axis: int = 0) -> np.ndarray:
    """Integral over the sphere of the product of two expansions: sum_i a_i b_i along the SH axis.

    By orthonormality, int f g dw = sum_i f_i g_i (Parseval). Shapes broadcast; orders must match.

    Examples
    --------
    >>> float(sh_dot([1.0, 2.0, 0, 0], [3.0, 1.0, 0, 0]))
    5.0
    """
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    if a.shape[axis] != b.shape[axis]:
        raise PrtkitError(f"SH axes differ in length: {a.shape[axis]} and {b.shape[axis]} coefficients")
    return np.sum(a * b, axis=axis)


def _pad_to(a: np.ndarray, n: int) -> np.ndarray:
    if a.shape[0] == n:
        return a
    pad = np.zeros((n,) + a.shape[1:])
    pad[: a.shape[0]] = a
    return pad


def sh_add(a, b) -> np.ndarray:
    """Coefficients of f + g; the lower-order input is zero-padded (SH axis first, channels broadcast).

    Examples
    --------
    >>> sh_add([1.0], [1.0, 2.0, 3.0, 4.0]).tolist()
    [2.0, 2.0, 3.0, 4.0]
    """
    a, oa = _as_coeffs(a, "a")
    b, ob = _as_coeffs(b, "b")
    n = max(oa, ob) ** 2
    a2, b2 = _pad_to(a, n), _pad_to(b, n)
    if a2.ndim == 2 and b2.ndim == 1:
        b2 = b2[:, None]
    elif a2.ndim == 1 and b2.ndim == 2:
        a2 = a2[:, None]
    return a2 + b2


def sh_scale(coeffs, s) -> np.ndarray:
    """Coefficients of s * f: a scalar, or one factor per channel ((c,) for (n, c) coefficients).

    Examples
    --------
    >>> sh_scale(np.ones((4, 3)), [1.0, 2.0, 3.0])[0].tolist()
    [1.0, 2.0, 3.0]
    """
    c, _ = _as_coeffs(coeffs, "coeffs")
    s = np.asarray(s, dtype=np.float64)
    if s.ndim > 1 or (s.ndim == 1 and (c.ndim != 2 or s.shape[0] != c.shape[1])):
        raise PrtkitError(f"scale must be a scalar or have one value per channel of {c.shape}, got {s.shape}")
    return c * s
