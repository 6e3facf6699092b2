"""Compiled kernels of the LDPRT fit: objective (6), gradient (7) and ZH coefficients (5) of `lobes`, per sample."""

from __future__ import annotations

import numba as nb
import numpy as np

from ..sh.jit import sh_grad_row as _eval_sh_grad_row, sh_row as _eval_sh_row


@nb.njit(cache=True, inline="always", boundscheck=False)
def _one_sample(t, p, d, N, order, use_band, lam, pmm, sq, a, ab, scale, want_grad, Y, dY, G, rhs, f, g, z):
    c = t.shape[1]
    for k in range(N):
        if want_grad:
            _eval_sh_grad_row(d[p], k, order, pmm, sq, a, ab, Y, dY)
        else:
            _eval_sh_row(d[p], k, order, pmm, sq, a, ab, Y)
    acc_f = 0.0
    for k in range(N):
        for j in range(3):
            g[p, k, j] = 0.0
        for ch in range(c):
            for l in range(order):
                z[p, k, ch, l] = 0.0
    for l in range(order):
        if not use_band[l]:
            continue
        lo = l * l
        hi = (l + 1) * (l + 1)
        s = scale[l]
        s2 = s * s
        # G = U U^T + (lam + 1e-12) I, Cholesky in place (lower triangle)
        for j in range(N):
            for k in range(j + 1):
                acc = 0.0
                for i in range(lo, hi):
                    acc += Y[j, i] * Y[k, i]
                G[j, k] = acc * s2
            G[j, j] += lam + 1e-12
        for j in range(N):
            for k in range(j):
                G[j, j] -= G[j, k] * G[j, k]
            G[j, j] = np.sqrt(max(G[j, j], 1e-300))
            for i in range(j + 1, N):
                acc = G[i, j]
                for k in range(j):
                    acc -= G[i, k] * G[j, k]
                G[i, j] = acc / G[j, j]
        for ch in range(c):
            for k in range(N):
                acc = 0.0
                for i in range(lo, hi):
                    acc += Y[k, i] * t[p, ch, i]
                rhs[k] = acc * s
            for j in range(N):                      # forward, then back substitution
                acc = rhs[j]
                for k in range(j):
                    acc -= G[j, k] * rhs[k]
                rhs[j] = acc / G[j, j]
            for j in range(N - 1, -1, -1):
                acc = rhs[j]
                for k in range(j + 1, N):
                    acc -= G[k, j] * rhs[k]
                rhs[j] = acc / G[j, j]
            for k in range(N):
                z[p, k, ch, l] = rhs[k]
                acc_f += lam * rhs[k] * rhs[k]
            for i in range(lo, hi):
                model = 0.0
                for k in range(N):
                    model += rhs[k] * Y[k, i]
                r = t[p, ch, i] - model * s
                acc_f += r * r
                if want_grad:
                    for k in range(N):
                        w = -2.0 * rhs[k] * r * s
                        for j in range(3):
                            g[p, k, j] += w * dY[k, i, j]
    f[p] = acc_f


@nb.njit(cache=True, parallel=True, boundscheck=False)
def lobe_objective_par(t, d, use_band, lam, pmm, sq, a, ab, scale, want_grad, f, g, z):
    """f (B,), g (B, N, 3), z (B, N, c, order) of objective (6) for transfer t (B, c, n) and axes d (B, N, 3)."""
    B, N = d.shape[0], d.shape[1]
    order = scale.shape[0]
    n = order * order
    chunk = 64
    nchunks = (B + chunk - 1) // chunk
    for ci in nb.prange(nchunks):
        Y = np.empty((N, n))
        dY = np.empty((N, n, 3))
        G = np.empty((N, N))
        rhs = np.empty(N)
        for p in range(ci * chunk, min(B, (ci + 1) * chunk)):
            _one_sample(t, p, d, N, order, use_band, lam, pmm, sq, a, ab, scale, want_grad, Y, dY, G, rhs, f, g, z)


@nb.njit(cache=True, boundscheck=False)
def lobe_objective_ser(t, d, use_band, lam, pmm, sq, a, ab, scale, want_grad, f, g, z):
    """`lobe_objective_par` on the calling thread (small batches: a parallel launch costs more)."""
    N = d.shape[1]
    order = scale.shape[0]
    n = order * order
    Y = np.empty((N, n))
    dY = np.empty((N, n, 3))
    G = np.empty((N, N))
    rhs = np.empty(N)
    for p in range(d.shape[0]):
        _one_sample(t, p, d, N, order, use_band, lam, pmm, sq, a, ab, scale, want_grad, Y, dY, G, rhs, f, g, z)


def lobe_objective_kernel(t, d, use_band, lam, pmm, sq, a, ab, scale, want_grad, f, g, z):
    """Dispatch to the parallel kernel for batches of 512 samples or more."""
    kernel = lobe_objective_par if d.shape[0] >= 512 else lobe_objective_ser
    kernel(t, d, use_band, lam, pmm, sq, a, ab, scale, want_grad, f, g, z)
