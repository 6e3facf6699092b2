"""Rendering parameterised models (`prtkit.params`) on the CPU: translucent meshes lit from behind, glowing
where they are thin, and a wrinkled surface whose wrinkles deepen and relax under a turning light.

Both build each vertex's transfer vector at render time from its parameters (thickness; phase and amplitude),
shade it with the light (one dot product per channel), trace the mesh's primary rays (`View`) and tone map.
The meshes are the flat base: wrinkles are shading only, as normal maps are.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from ..errors import PrtkitError
from .renderer import View

__all__ = ["leaf_mesh", "forehead_mesh", "forehead_uv", "vertex_normals", "WrinkleDrive", "vertex_phase",
           "coordinate_tangents", "forehead_rig", "posed_wrinkles", "shade_transfer", "render_samples",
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


def forehead_uv(n: int = 160) -> np.ndarray:
    """(V, 2) float64 texture coordinates of `forehead_mesh(n)`: u around the cylinder (0 at the -X side, 1 at
    +X), v up it (0 at the bottom, 1 at the top)."""
    u, v = np.meshgrid(np.linspace(0.0, 1.0, n + 1), np.linspace(0.0, 1.0, n + 1), indexing="ij")
    return np.stack([u, v], -1).reshape(-1, 2)


@dataclass(frozen=True)
class WrinkleDrive:
    """Where a wrinkled surface's parameters come from (`wrinkle_scene`; `prtkit params render` and `prtkit view`
    options --phase, --phase-scale, --phase-offset, --amplitude-from).

    Attributes
    ----------
    phase : str
        "height" (the height up the forehead, 0..1), "uv:u" or "uv:v" (a texture coordinate), or the path of a
        painted per-vertex attribute (.npy, V values in [0, 1]).
    phase_scale : float or None
        Wrinkles per unit of that coordinate: phase = (coordinate x scale + offset) mod 1. None: the scene's
        wrinkle count for height and UVs, 1 for a painted attribute (its values are the phase).
    phase_offset : float
    amplitude_from : {"time", "compression"}
        The `breathing` time curve times a falloff across the forehead, or the local compression of the skinned
        forehead (`forehead_rig`, `compression_amplitude`).
    """

    phase: str = "height"
    phase_scale: float | None = None
    phase_offset: float = 0.0
    amplitude_from: str = "time"

    def check(self) -> "WrinkleDrive":
        if self.amplitude_from not in ("time", "compression"):
            raise PrtkitError(f"--amplitude-from must be time or compression, got {self.amplitude_from!r}")
        for name in ("phase_scale", "phase_offset"):
            x = getattr(self, name)
            if x is not None and not np.isfinite(x):
                raise PrtkitError(f"--{name.replace('_', '-')} must be finite, got {x}")
        if self.phase not in ("height", "uv:u", "uv:v") and not self.phase.endswith(".npy"):
            raise PrtkitError(f"--phase must be height, uv:u, uv:v or a painted attribute FILE.npy, got "
                              f"{self.phase!r}")
        return self


def vertex_phase(drive: WrinkleDrive, height01, uv, n_wrinkles: int) -> tuple[np.ndarray, np.ndarray]:
    """(phase (V,) in [0, 1), coordinate (V,)) of a `WrinkleDrive` on a mesh: coordinate = the height (V,) in
    [0, 1], a column of uv (V, 2) or the painted attribute read from the .npy, phase = (coordinate x scale +
    offset) mod 1. A painted attribute of the wrong length, not finite or outside [0, 1] is a PrtkitError
    naming the file."""
    h = np.asarray(height01, np.float64)
    scale = drive.phase_scale
    if drive.phase == "height":
        coord = h
    elif drive.phase in ("uv:u", "uv:v"):
        coord = np.asarray(uv, np.float64)[:, 0 if drive.phase == "uv:u" else 1]
    else:
        path = Path(drive.phase)
        try:
            coord = np.load(path, allow_pickle=False)
        except (OSError, ValueError) as e:
            raise PrtkitError(f"{path}: not a readable .npy array ({e})") from None
        if not np.issubdtype(coord.dtype, np.number) or coord.size != len(h):
            raise PrtkitError(f"{path}: {coord.size} values for {len(h)} vertices (a painted phase is one number "
                              "per vertex)")
        coord = coord.astype(np.float64).ravel()
        if not np.all(np.isfinite(coord)):
            raise PrtkitError(f"{path}: the painted phase contains NaN or infinite values")
        if coord.min() < 0.0 or coord.max() > 1.0:
            raise PrtkitError(f"{path}: the painted phase must lie in [0, 1], got {coord.min():g}..{coord.max():g}")
        scale = 1.0 if scale is None else scale
    scale = float(n_wrinkles) if scale is None else float(scale)
    return np.mod(coord * scale + float(drive.phase_offset), 1.0), coord * scale


def coordinate_tangents(vertices, faces, normals, coord, fallback=(0.0, 1.0, 0.0)) -> np.ndarray:
    """(V, 3) float64 unit direction of increasing `coord` (V,) in each vertex's tangent plane: the gradient of
    the piecewise-linear coordinate per face (area-weighted at the vertices), projected off the normal; `fallback`
    where it vanishes (the wrinkle frame's t: the direction of increasing phase).

    Examples
    --------
    >>> v = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]); f = np.array([[0, 1, 2]]); n = np.tile([0, 0, 1.0], (3, 1))
    >>> coordinate_tangents(v, f, n, v[:, 1] * 3).round(6).tolist()[0]        # coord grows along +y
    [0.0, 1.0, 0.0]
    """
    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces, np.int64)
    c = np.asarray(coord, np.float64)
    e1, e2 = v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]
    fn = np.cross(e1, e2)                                            # N: 2 x area x unit normal
    area2 = np.maximum(np.sum(fn * fn, axis=1), 1e-300)             # |N|^2
    # the linear interpolant's gradient in the face's plane, grad c = (d1 (e2 x N) + d2 (N x e1)) / |N|^2 with
    # d_i = c_i - c_0, times |N| (twice the face's area) to weight the faces by area at their vertices
    d1, d2 = (c[f[:, 1]] - c[f[:, 0]])[:, None], (c[f[:, 2]] - c[f[:, 0]])[:, None]
    g = (d1 * np.cross(e2, fn) + d2 * np.cross(fn, e1)) / np.sqrt(area2)[:, None]
    acc = np.zeros_like(v)
    for k in range(3):
        np.add.at(acc, f[:, k], g)
    n = np.asarray(normals, np.float64)
    acc -= np.sum(acc * n, axis=1, keepdims=True) * n
    length = np.linalg.norm(acc, axis=1, keepdims=True)
    return np.where(length > 1e-12, acc / np.maximum(length, 1e-300), np.asarray(fallback, np.float64))


def forehead_rig(vertices, lift: float = 0.2, duration: float = 1.0):
    """A two-joint skin for the forehead (`prtkit.ldprt.gltfskin.Skin`): joint 0, the scalp, holds the top;
    joint 1, the brow, the bottom, with weights blending by a smoothstep of the height. Its animation "raise"
    lifts the brow by `lift` x the forehead's height and lets it down over `duration` (LINEAR translation keys
    at 0, duration/2, duration): the skin between compresses across the wrinkles, most at mid-height
    (1.5 x lift, since the smoothstep's slope peaks at 1.5), not at all at the top and bottom rows."""
    from ..ldprt.gltfskin import Channel, Skin

    v = np.asarray(vertices, np.float64)
    lo, hi = v[:, 1].min(), v[:, 1].max()
    x = np.clip((v[:, 1] - lo) / (hi - lo), 0.0, 1.0)
    w1 = 1.0 - x * x * (3.0 - 2.0 * x)                               # brow: 1 at the bottom, 0 at the top
    joints = np.zeros((len(v), 4), np.int64)
    joints[:, 1] = 1
    weights = np.zeros((len(v), 4))
    weights[:, 0], weights[:, 1] = 1.0 - w1, w1
    brow = np.array([0.0, lo, 0.0])
    ibm = np.stack([np.eye(4), np.eye(4)])
    ibm[1, :3, 3] = -brow
    up = np.array([0.0, float(lift) * (hi - lo), 0.0])
    keys = np.stack([brow, brow + up, brow])
    return Skin(parent=np.array([-1, -1]), rest_t=np.stack([np.zeros(3), brow]),
                rest_r=np.tile([0.0, 0, 0, 1], (2, 1)), rest_s=np.ones((2, 3)), rest_matrix=np.stack([np.eye(4)] * 2),
                has_matrix=np.zeros(2, bool), joints=np.array([0, 1]), inverse_bind=ibm, vertex_joints=joints,
                vertex_weights=weights, bind_vertices=v,
                animations={"raise": [Channel(1, "translation", "LINEAR",
                                              np.array([0.0, 0.5 * duration, duration]), keys)]})


def posed_wrinkles(scene, time: float, amplitude_max: float) -> tuple[np.ndarray, np.ndarray]:
    """(posed vertices (V, 3), amplitude (V,)) of a compression-driven `wrinkle_scene` at `time` of its rig's
    animation: linear blend skinning (`prtkit.ldprt.gltfskin.skin_points`), then `compression_amplitude` of the
    posed against the rest mesh along the rest tangents. (The rig only translates, so normals and tangents keep
    their rest values.)"""
    from ..ldprt.gltfskin import skin_points

    if scene.rig is None:
        raise PrtkitError("this wrinkle scene has no skin (use --amplitude-from compression)")
    D = scene.rig.vertex_matrices("raise", float(time)) @ np.linalg.inv(scene.rig.vertex_matrices(None))
    posed = skin_points(D, scene.vertices)
    return posed, compression_amplitude(scene.vertices, posed, scene.faces, scene.tangents, amplitude_max)


def wrinkle_scene(n_wrinkles: int = 6, drive: WrinkleDrive = WrinkleDrive()) -> SimpleNamespace:
    """The wrinkle demo: `forehead_mesh` with `n_wrinkles` wrinkles across it and, for the time curve, an
    amplitude falloff, deepest in the middle, 0 at the sides; for the compression drive, its skin
    (`forehead_rig`). Fields vertices, faces, normals, tangents (V, 3), uv (V, 2), phase, falloff (V,) float64,
    rig (a Skin or None), drive.

    The phase comes from `drive` (`vertex_phase`); the tangent, the direction of increasing phase, is +Y for the
    height and otherwise the surface gradient of the coordinate (`coordinate_tangents`)."""
    drive = drive.check()
    v, f, n, t = forehead_mesh()
    uv = forehead_uv()
    height = v[:, 1].max() - v[:, 1].min()
    phase, coord = vertex_phase(drive, (v[:, 1] - v[:, 1].min()) / height, uv, n_wrinkles)
    if drive.phase != "height":
        t = coordinate_tangents(v, f, n, coord)
    falloff = np.clip(1.0 - (v[:, 0] / np.abs(v[:, 0]).max()) ** 2, 0.0, 1.0)
    rig = forehead_rig(v) if drive.amplitude_from == "compression" else None
    return SimpleNamespace(vertices=v, faces=f, normals=n, tangents=t, uv=uv, phase=phase, falloff=falloff,
                           rig=rig, drive=drive)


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
