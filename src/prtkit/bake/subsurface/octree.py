"""An octree over irradiance samples (Jensen and Buhler 2002, "A Rapid Hierarchical Rendering Technique for
Translucent Materials", section 3.2): each node keeps the total area and the area-weighted centre of its points,
and, per pass, the area-weighted sum of their irradiance transfer.

Nodes are stored breadth first, so a node's children are contiguous and come after it; points are permuted so
that every node owns the contiguous range perm[start:end].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

__all__ = ["Octree", "build_octree", "node_sums"]

#: Points per leaf; a leaf's points are summed one by one when the leaf is too close to be used as a cluster.
LEAF_SIZE = 8
MAX_DEPTH = 32


@dataclass
class Octree:
    """perm (N,) int64; start, end, child0, nchild (M,) int64; area (M,) float64; centre (M, 3) float64;
    lo, hi (M, 3) float64 bounds of each node's points."""

    perm: np.ndarray
    start: np.ndarray
    end: np.ndarray
    child0: np.ndarray
    nchild: np.ndarray
    area: np.ndarray
    centre: np.ndarray
    lo: np.ndarray
    hi: np.ndarray

    @property
    def n_nodes(self) -> int:
        return len(self.start)


@njit(cache=True)
def _build(pos, lo, hi, leaf_size, max_depth):
    n = pos.shape[0]
    perm = np.arange(n)
    cap = 4 * n + 64
    start = np.zeros(cap, np.int64)
    end = np.zeros(cap, np.int64)
    child0 = np.full(cap, -1, np.int64)
    nchild = np.zeros(cap, np.int64)
    depth = np.zeros(cap, np.int64)
    box_lo = np.zeros((cap, 3))
    box_hi = np.zeros((cap, 3))
    half = 0.5 * max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) * (1 + 1e-9) + 1e-300
    mid = 0.5 * (lo + hi)
    box_lo[0] = mid - half
    box_hi[0] = mid + half
    start[0] = 0
    end[0] = n
    m = 1
    i = 0
    code = np.empty(n, np.int64)
    tmp = np.empty(n, np.int64)
    while i < m:
        a, b = start[i], end[i]
        if b - a > leaf_size and depth[i] < max_depth and m + 8 <= cap:
            c = 0.5 * (box_lo[i] + box_hi[i])
            count = np.zeros(8, np.int64)
            for j in range(a, b):
                p = perm[j]
                k = (1 if pos[p, 0] >= c[0] else 0) | (2 if pos[p, 1] >= c[1] else 0) | \
                    (4 if pos[p, 2] >= c[2] else 0)
                code[j] = k
                count[k] += 1
            offs = np.zeros(9, np.int64)
            for k in range(8):
                offs[k + 1] = offs[k] + count[k]
            fill = offs[:8].copy()
            for j in range(a, b):
                tmp[a + fill[code[j]]] = perm[j]
                fill[code[j]] += 1
            perm[a:b] = tmp[a:b]
            child0[i] = m
            for k in range(8):
                if count[k] == 0:
                    continue
                start[m] = a + offs[k]
                end[m] = a + offs[k + 1]
                depth[m] = depth[i] + 1
                for d in range(3):
                    bit = (k >> d) & 1
                    box_lo[m, d] = c[d] if bit else box_lo[i, d]
                    box_hi[m, d] = box_hi[i, d] if bit else c[d]
                m += 1
            nchild[i] = m - child0[i]
        i += 1
    return perm, start[:m].copy(), end[:m].copy(), child0[:m].copy(), nchild[:m].copy()


@njit(cache=True)
def _geometry(pos, area, perm, start, end, child0, nchild):
    m = start.shape[0]
    a_node = np.zeros(m)
    centre = np.zeros((m, 3))
    lo = np.full((m, 3), np.inf)
    hi = np.full((m, 3), -np.inf)
    for i in range(m - 1, -1, -1):  # children come after parents
        if child0[i] < 0:
            for j in range(start[i], end[i]):
                p = perm[j]
                a_node[i] += area[p]
                for d in range(3):
                    centre[i, d] += area[p] * pos[p, d]
                    lo[i, d] = min(lo[i, d], pos[p, d])
                    hi[i, d] = max(hi[i, d], pos[p, d])
        else:
            for c in range(child0[i], child0[i] + nchild[i]):
                a_node[i] += a_node[c]
                for d in range(3):
                    centre[i, d] += centre[c, d]  # still the unnormalised sum of area * position
                    lo[i, d] = min(lo[i, d], lo[c, d])
                    hi[i, d] = max(hi[i, d], hi[c, d])
    for i in range(m):
        if a_node[i] > 0:
            for d in range(3):
                centre[i, d] /= a_node[i]
    return a_node, centre, lo, hi


def build_octree(positions: np.ndarray, areas: np.ndarray) -> Octree:
    """Octree of (N, 3) float64 points with (N,) float64 areas.

    Examples
    --------
    >>> t = build_octree(np.random.default_rng(0).random((100, 3)), np.ones(100))
    >>> float(t.area[0]), int(t.end[0])
    (100.0, 100)
    """
    pos = np.ascontiguousarray(positions, np.float64)
    area = np.ascontiguousarray(areas, np.float64)
    perm, start, end, child0, nchild = _build(pos, pos.min(axis=0) if len(pos) else np.zeros(3),
                                              pos.max(axis=0) if len(pos) else np.zeros(3), LEAF_SIZE, MAX_DEPTH)
    # a node "centre" weighted by area: the point a cluster stands at (Jensen and Buhler, sec. 3.2)
    # (children are summed before their parent: reverse breadth-first order)
    a_node, centre, lo, hi = _geometry(pos, area, perm, start, end, child0, nchild)
    return Octree(perm, start, end, child0, nchild, a_node, centre, lo, hi)


@njit(cache=True)
def _sums(values, area, perm, start, end, child0, nchild, out):
    m = start.shape[0]
    c = values.shape[1]
    k = values.shape[2]
    for i in range(m - 1, -1, -1):
        if child0[i] < 0:
            for j in range(start[i], end[i]):
                p = perm[j]
                for ch in range(c):
                    for q in range(k):
                        out[i, ch, q] += area[p] * values[p, ch, q]
        else:
            for cc in range(child0[i], child0[i] + nchild[i]):
                for ch in range(c):
                    for q in range(k):
                        out[i, ch, q] += out[cc, ch, q]


def node_sums(tree: Octree, values: np.ndarray, areas: np.ndarray) -> np.ndarray:
    """(M, c, k) float32: sum over each node's points of area_i * values_i; values (N, c, k)."""
    v = np.ascontiguousarray(values, np.float32)
    out = np.zeros((tree.n_nodes,) + v.shape[1:], np.float32)
    _sums(v, np.ascontiguousarray(areas, np.float64), tree.perm, tree.start, tree.end, tree.child0, tree.nchild,
          out)
    return out
