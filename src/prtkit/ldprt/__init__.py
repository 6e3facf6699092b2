"""Local deformable PRT (Sloan, Luna & Snyder 2005): transfer as zonal-harmonic lobes in each sample's frame.

Layer: above compress, below render (imports sh, io, scene, bake). docs/ldprt.md has the derivations.

Modules: `frames` (per-sample tangent frames), `zhfit` (one lobe, closed form per band), `lobes` (several lobes:
variable-projection least squares, analytic gradients), `bfgs` (batched BFGS), `fit` (a .prt to an LDPRT model),
`model` (the model and its .ldprt file), `evaluate` (full O(n^2) and light-specialised O(n) shading),
`gltfskin` and `skinning` (glTF skins, animations and linear blend skinning).
"""
