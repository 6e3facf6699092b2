"""Dynamic objects lit by a volume: a rigid object with its own PRT moving through a baked scene (talk, "Light
flowing through space"; docs/volume.md, "Dynamic objects").

Per frame, for an object at centre c with rotation R (object -> world):

    L(c)      = T(c) l                                   the volume's incident radiance at the centre
    L(v)      = L(c) + sum_a ((v - c) . s_a) dL/ds_a(c)  first-order Taylor across the object (SH gradients)
    L_obj(v)  = rotate_sh(L(v), R^T)                     into the object's frame: f_obj(d) = f(R d)
    B(v)      = t_v . L_obj(v)                           the object's own transfer (self-shadowing, bounces)

so the object darkens in the scene's shadows and picks up its colour bleeding; the volume's band limit
(n_out) is the object's light's band limit (higher bands of the object's transfer see zero).
"""

from __future__ import annotations

import numpy as np

from ..errors import PrtkitError
from ..sh import rotate_sh

__all__ = ["object_light", "object_exit_radiance"]


def object_light(volume, light, centre, world_vertices=None, use_gradients: bool = True) -> np.ndarray:
    """World-frame incident radiance SH at the object: (n_out**2, 3) at the centre, or (V, n_out**2, 3) at each
    world vertex (Taylor with the volume's gradients, when it has them and `use_gradients`)."""
    c = np.asarray(centre, np.float64).reshape(1, 3)
    L_c = volume.radiance_at(c, light)[0]
    if world_vertices is None:
        return L_c
    v = np.asarray(world_vertices, np.float64)
    out = np.broadcast_to(L_c, (len(v),) + L_c.shape).copy()
    g = volume.gradient_at(c) if use_gradients else None
    if g is not None:
        from ..volume import radiance_probes

        # a PRV's gradient is analytic along x, y, z; a .vol's along its stored directions
        dirs = volume.gradient_dirs if hasattr(volume, "gradient_dirs") else volume.samples.gradient_dirs
        dL = radiance_probes(g[0], light)                    # (g, n_out2, 3)
        out += np.einsum("va,aoc->voc", (v - c) @ dirs.T, dL)
    return out


def object_exit_radiance(prt, volume, light, centre, rotation=None, world_vertices=None,
                         use_gradients: bool = True) -> np.ndarray:
    """(V, 3) float32 exit radiance of a diffuse object bake `prt` (vertices) placed in the volume.

    Parameters
    ----------
    prt : PRTData of the object alone, in its own frame (vertices).
    volume : prtkit.volume.Volume
    light : (n_in**2, 3) distant light of the scene
    centre : (3,) world position of the object's centre
    rotation : (3, 3) object -> world, or None
    world_vertices : (V, 3) the object's vertices in the world (for the gradient term), or None (centre only)
    """
    if prt.sample_kind != "vertices":
        raise PrtkitError(f"a dynamic object needs a vertex bake, got {prt.sample_kind!r}")
    L = object_light(volume, light, centre, world_vertices, use_gradients)
    R = np.eye(3) if rotation is None else np.asarray(rotation, np.float64)
    n_obj = prt.order ** 2
    k = min(n_obj, L.shape[-2])
    if L.ndim == 2:
        Lo = np.zeros((n_obj, 3))
        Lo[:k] = rotate_sh(L, R.T)[:k]
        T = prt.transfer
        out = np.einsum("pci,ic->pc", T, Lo) if T.shape[1] == 3 else T[:, 0] @ Lo
    else:
        order_v = int(round(np.sqrt(L.shape[1])))
        Lr = rotate_sh(L.transpose(0, 2, 1).reshape(-1, order_v * order_v), R.T, axis=-1)
        Lr = Lr.reshape(len(L), 3, -1)[:, :, :k]                 # (V, 3, k)
        T = prt.transfer[:, :, :k]
        out = np.einsum("pci,pci->pc", np.broadcast_to(T, (len(T), 3, k)), Lr)
    if not prt.albedo_applied:
        out = out * prt.albedo
    return np.ascontiguousarray(out, np.float32)


class _Combined:
    """The scene's mesh and the placed object's, as one vertex bake for the renderer's View."""

    sample_kind = "vertices"

    def __init__(self, scene_prt, obj_world, obj_faces):
        nv = len(scene_prt.mesh_vertices)
        self.mesh_vertices = np.concatenate([scene_prt.mesh_vertices, obj_world]).astype(np.float32)
        self.mesh_faces = np.concatenate([scene_prt.mesh_faces, np.asarray(obj_faces) + nv]).astype(np.int32)
        self.n_samples = len(self.mesh_vertices)


def place_object(prt, centre, scale: float = 1.0, rotation=None):
    """World vertices (V, 3) of the object bake `prt` scaled about its bounding-box centre, turned, moved to
    `centre`; and the rotation used."""
    v = np.asarray(prt.positions, np.float64)
    c0 = 0.5 * (v.min(axis=0) + v.max(axis=0))
    R = np.eye(3) if rotation is None else np.asarray(rotation, np.float64)
    return (v - c0) * float(scale) @ R.T + np.asarray(centre, np.float64), R


def dynamic_frames(scene_prt, volume, obj_prt, light_scene, light_volume, centres, camera, scale: float = 1.0,
                   rotations=None, spp: int = 4, use_gradients: bool = True, background=None,
                   shadow: bool = False):
    """Linear frames (H, W, 3) of the object moving through the scene along `centres` (k, 3).

    The scene's own surfaces are relit from their bake (`light_scene`, the scene bake's order); the object from
    the volume (`light_volume`, order n_in). With `shadow`, the object's precomputed occlusion field
    (prtkit.volume.shadowfield, Zhou et al. 2005) darkens the scene's receivers near it each frame.
    """
    from ..render.relight import exit_radiance
    from ..render.renderer import View

    if obj_prt.mesh_faces is None:
        raise PrtkitError("the object bake carries no mesh")
    scene_rad = exit_radiance(scene_prt, light_scene)
    field = None
    if shadow:
        from ..render.relight import prepare_light
        from ..volume.shadowfield import shadow_field

        if scene_prt.sample_kind != "vertices":
            raise PrtkitError("object shadows need a vertex bake of the scene")
        field = shadow_field(obj_prt.positions, obj_prt.mesh_faces, order=scene_prt.order)
        L_scene = prepare_light(light_scene, scene_prt.order, None, 1.0)
    frames, alphas = [], []
    for i, c in enumerate(np.asarray(centres, np.float64)):
        R = None if rotations is None else rotations[i]
        world, R = place_object(obj_prt, c, scale, R)
        rad = object_exit_radiance(obj_prt, volume, light_volume, c, R, world if use_gradients else None,
                                   use_gradients)
        srad = scene_rad
        if field is not None:
            from ..volume.shadowfield import shadowed_exit_radiance

            # the field lives in the object's own frame: world = (v - c0) s R^T + c, so its origin is c - s R c0
            v0 = np.asarray(obj_prt.positions, np.float64)
            c0 = 0.5 * (v0.min(axis=0) + v0.max(axis=0))
            origin = np.asarray(c, np.float64) - scale * (R @ c0)
            srad = shadowed_exit_radiance(scene_prt.transfer, scene_prt.positions, L_scene, field, origin, R, scale)
            if not scene_prt.albedo_applied:
                srad = srad * scene_prt.albedo
            srad = srad.astype(np.float32)
        combo = _Combined(scene_prt, world, obj_prt.mesh_faces)
        view = View(combo, camera, spp=spp)
        frames.append(view.shade(np.concatenate([srad, rad]), background))
        alphas.append(view.alpha)
    return frames, alphas
