"""Rendering parameterised models (`prtkit.params`) on the CPU: translucent meshes lit from behind, glowing
where they are thin, and a wrinkled surface whose wrinkles deepen and relax under a turning light.

Both build each vertex's transfer vector at render time from its parameters (thickness; phase and amplitude),
shade it with the light (one dot product per channel), trace the mesh's primary rays (`View`) and tone map.
The meshes are the flat base: wrinkles are shading only, as normal maps are.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from ..errors import PrtkitError
from .renderer import View

__all__ = ["leaf_mesh", "forehead_mesh", "vertex_normals", "shade_transfer", "render_samples",
           "translucent_radiance", "wrinkle_radiance", "compression_amplitude", "breathing", "back_light",
           "wrinkle_scene", "wrinkle_light", "WRINKLE_ALBEDO"]

#: The forehead's skin colour (linear RGB) in the wrinkle demo (`prtkit params render`, the viewer).
WRINKLE_ALBEDO = (1.0, 0.78, 0.66)


def vertex_normals(vertices, faces) -> np.ndarray:
    """(V, 3) float64 area-weighted unit vertex normals (+Y for a vertex no face uses)."""
    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces, np.int64)
    fn = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    n = np.zeros_like(v)
    for k in range(3):
        np.add.at(n, f[:, k], fn)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    n = np.where(length > 0, n / np.where(length > 0, length, 1.0), [0.0, 1.0, 0.0])
    return n


def leaf_mesh(n: int = 64, length: float = 1.0, width: float = 0.45, thickness: float = 0.03):
    """A closed leaf: a lens-shaped blade thickest along its midrib, thin at its rim, gently curled.

    The blade spans u in [0, 1] along the midrib (+X) and v in [-1, 1] across; half-width w(u) = width/2
    sin(pi u)^0.7, thickness t(u, v) = thickness (1 - v^2) sin(pi u)^0.5 (zero on the rim, where the top and
    bottom sheets meet). Returns vertices (V, 3) float64 and faces (F, 3) int32, outward.

    Examples
    --------
    >>> v, f = leaf_mesh(8)
    >>> import trimesh; bool(trimesh.Trimesh(v, f).is_watertight)
    True
    """
    import trimesh

    u = np.linspace(0.0, 1.0, n + 1)
    s = np.linspace(-1.0, 1.0, n + 1)
    U, S = np.meshgrid(u, s, indexing="ij")
    w = 0.5 * width * np.sin(np.pi * U) ** 0.7
    t = thickness * (1.0 - S ** 2) * np.sin(np.pi * U) ** 0.5
    curl = 0.15 * length * (U - 0.5) ** 2 + 0.25 * (S * w) ** 2 / max(width, 1e-9)
    top = np.stack([U * length, curl + 0.5 * t, S * w], -1).reshape(-1, 3)
    bot = np.stack([U * length, curl - 0.5 * t, S * w], -1).reshape(-1, 3)
    idx = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    a, b, c, d = idx[:-1, :-1], idx[:-1, 1:], idx[1:, :-1], idx[1:, 1:]
    quads = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([b, d, c], -1).reshape(-1, 3)])
    v = np.concatenate([top, bot])
    f = np.concatenate([quads, quads[:, ::-1] + len(top)])
    m = trimesh.Trimesh(v, f, process=True)          # merges the rim, where both sheets meet
    m.update_faces(m.nondegenerate_faces())
    m.remove_unreferenced_vertices()
    m.fix_normals()
    return np.asarray(m.vertices, np.float64), np.asarray(m.faces, np.int32)


def forehead_mesh(n: int = 160, radius: float = 1.0, angle_deg: float = 100.0, height: float = 1.0):
    """A forehead-like patch: part of a vertical cylinder (axis +Y), facing +Z.

    Returns vertices (V, 3) float64, faces (F, 3) int32, normals (V, 3) and tangents (V, 3) (the tangent is +Y:
    wrinkles run around the cylinder, their phase increases upward).
    """
    a = np.radians(np.linspace(-0.5 * angle_deg, 0.5 * angle_deg, n + 1))
    y = np.linspace(-0.5 * height, 0.5 * height, n + 1)
    A, Y = np.meshgrid(a, y, indexing="ij")
    v = np.stack([radius * np.sin(A), Y, radius * np.cos(A)], -1).reshape(-1, 3)
    nrm = np.stack([np.sin(A), 0 * A, np.cos(A)], -1).reshape(-1, 3)
    tan = np.tile([0.0, 1.0, 0.0], (len(v), 1))
    idx = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    a0, b0, c0, d0 = idx[:-1, :-1], idx[:-1, 1:], idx[1:, :-1], idx[1:, 1:]
    f = np.concatenate([np.stack([a0, c0, b0], -1).reshape(-1, 3), np.stack([b0, c0, d0], -1).reshape(-1, 3)])
    return v, f.astype(np.int32), nrm, tan


def shade_transfer(transfer, light) -> np.ndarray:
    """(n, 3) exit radiance t . L per channel: transfer (n, c, order**2) or (n, order**2) (mono), light
    (m, 3) SH (truncated or zero-padded to the transfer's order)."""
    t = np.asarray(transfer, np.float64)
    if t.ndim == 2:
        t = t[:, None]
    nc = t.shape[2]
    L = np.zeros((nc, 3))
    Lin = np.asarray(light, np.float64)
    m = min(nc, len(Lin))
    L[:m] = Lin[:m]
    if t.shape[1] == 3:
        return np.einsum("pci,ic->pc", t, L)
    return t[:, 0] @ L


def translucent_radiance(model, normals, thickness_mm, light) -> np.ndarray:
    """(n, 3) exit radiance of a translucency model (`TranslucencyModel`) per vertex."""
    return shade_transfer(model.transfer(normals, thickness_mm), light)


def wrinkle_radiance(texture, phase, amplitude, normals, tangents, light, albedo=(1.0, 1.0, 1.0)) -> np.ndarray:
    """(n, 3) exit radiance of a wrinkle texture: bilinear lookup at (phase, amplitude), lobes turned by the
    frame [t, n, t x n] (t projected into the tangent plane), times a colour (the texture's albedo is grey)."""
    n = np.asarray(normals, np.float64)
    t = np.asarray(tangents, np.float64)
    t = t - np.sum(t * n, axis=1, keepdims=True) * n
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    F = np.stack([t, n, np.cross(t, n)], axis=2)                   # columns t, n, t x n
    return shade_transfer(texture.transfer(phase, amplitude, F), light) * np.asarray(albedo, np.float64)


def back_light(view_dir, order: int, turn: float = 0.0) -> np.ndarray:
    """(order**2, 3) SH of the translucency demo's light: a small cone (12 degrees, 6 units) behind the mesh,
    opposite the unit `view_dir` (mesh to camera), tilted up and turned round by `turn` radians, plus a dim sky."""
    from ..lighting.analytic import cone_light

    back = -np.asarray(view_dir, np.float64) + 0.35 * np.array([np.cos(turn), 0.6, np.sin(turn)])
    L = cone_light(back / np.linalg.norm(back), np.radians(12.0), 6.0, order)
    return L + cone_light([0.0, 1.0, 0.0], np.pi / 2, 0.05, order)


def wrinkle_scene(n_wrinkles: int = 6) -> SimpleNamespace:
    """The wrinkle demo: `forehead_mesh` with `n_wrinkles` wrinkles across it (phase from the height) and an
    amplitude falloff, deepest in the middle, 0 at the sides. Fields vertices, faces, normals, tangents (V, 3),
    phase, falloff (V,) float64."""
    v, f, n, t = forehead_mesh()
    height = v[:, 1].max() - v[:, 1].min()
    phase = np.mod((v[:, 1] - v[:, 1].min()) / height * n_wrinkles, 1.0)
    falloff = np.clip(1.0 - (v[:, 0] / np.abs(v[:, 0]).max()) ** 2, 0.0, 1.0)
    return SimpleNamespace(vertices=v, faces=f, normals=n, tangents=t, phase=phase, falloff=falloff)


def wrinkle_light(turn: float, order: int) -> np.ndarray:
    """(order**2, 3) SH of the wrinkle demo's light: a cone (15 degrees, 3 units) above the forehead, turned by
    `turn` radians, plus a dim fill from the front."""
    from ..lighting.analytic import cone_light

    light = np.array([np.sin(turn), 0.9 + 0.5 * np.cos(turn), 0.6])
    L = cone_light(light / np.linalg.norm(light), np.radians(15.0), 3.0, order)
    return L + cone_light([0.0, 0.0, 1.0], np.pi / 2, 0.1, order)


def breathing(time, amplitude_max: float) -> float:
    """A time curve of the amplitude: A_max (1 - cos(2 pi time)) / 2, deepening then relaxing over one unit."""
    return float(amplitude_max) * 0.5 * (1.0 - np.cos(2.0 * np.pi * float(time)))


def compression_amplitude(rest_vertices, posed_vertices, faces, tangents, amplitude_max: float,
                          full_at: float = 0.3) -> np.ndarray:
    """(V,) amplitude from how much a deforming mesh compresses locally across its wrinkles.

    Per face the deformation gradient D maps rest edges to posed edges (least squares in the face's plane);
    the stretch along the rest tangent t (the direction of increasing phase) is |D t|. A vertex's amplitude is
    A_max clip((1 - stretch) / full_at, 0, 1), stretch averaged over its faces: no wrinkle where the skin is
    stretched or at rest, the deepest where it is compressed by `full_at` (30%) or more.

    Examples
    --------
    >>> v = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]); f = np.array([[0, 1, 2]])
    >>> squashed = v * [1.0, 0.85, 1.0]                        # 15% shorter along y
    >>> compression_amplitude(v, squashed, f, np.tile([0, 1.0, 0], (3, 1)), 0.3).round(3).tolist()
    [0.15, 0.15, 0.15]
    """
    r = np.asarray(rest_vertices, np.float64)
    p = np.asarray(posed_vertices, np.float64)
    f = np.asarray(faces, np.int64)
    t = np.asarray(tangents, np.float64)
    if r.shape != p.shape:
        raise PrtkitError(f"rest and posed vertices differ in shape: {r.shape} and {p.shape}")
    e_r = np.stack([r[f[:, 1]] - r[f[:, 0]], r[f[:, 2]] - r[f[:, 0]]], axis=2)     # (F, 3, 2)
    e_p = np.stack([p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]]], axis=2)
    tf = t[f].mean(axis=1)
    # coordinates c of t in the rest edges (least squares, t in the face's plane), then D t = E_p c
    c = np.einsum("fij,fj->fi", np.linalg.pinv(e_r), tf)
    stretch_f = np.linalg.norm(np.einsum("fij,fj->fi", e_p, c), axis=1) / np.maximum(
        np.linalg.norm(np.einsum("fij,fj->fi", e_r, c), axis=1), 1e-300)
    acc = np.zeros(len(r))
    cnt = np.zeros(len(r))
    for k in range(3):
        np.add.at(acc, f[:, k], stretch_f)
        np.add.at(cnt, f[:, k], 1.0)
    stretch = np.where(cnt > 0, acc / np.maximum(cnt, 1), 1.0)
    return float(amplitude_max) * np.clip((1.0 - stretch) / float(full_at), 0.0, 1.0)


def render_samples(vertices, faces, radiance, camera, spp: int = 4, background=None):
    """(rgb (H, W, 3) float32 linear, alpha (H, W)) of per-vertex radiance on a mesh."""
    mesh = SimpleNamespace(mesh_vertices=np.asarray(vertices, np.float32), mesh_faces=np.asarray(faces, np.int32),
                           sample_kind="vertices", n_samples=len(vertices))
    view = View(mesh, camera, spp=spp)
    return view.shade(radiance, background), view.alpha
