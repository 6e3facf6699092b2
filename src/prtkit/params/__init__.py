"""Parameterised models (the talk's "Parameterized Models"): transfer vectors made at render time from a few
intuitive per-sample parameters, fitted to simulations. docs/params.md has the derivations.

Layer: above ldprt, below render (imports sh, io, scene, bake, ldprt).

Modules: `slab` (Monte Carlo slab transport and the analytic single-scattering slab), `wedge` (the same walk in
a wedge lit from behind, to test the local-thickness model where the faces are not parallel), `thickness` (inward ray
distance per sample), `translucency` (ad-hoc and fitted one-parameter translucency), `nonnegative` (the nearest
non-negative zonal lobe, so relit lobes never shade negatively), `wrinkles` (the canonical furrow, its simulation
with the baker and the (phase, amplitude) lobe texture), `nlcg` (non-linear conjugate gradients with divergence
detection), `paramfile` (the .prtp file).
"""
