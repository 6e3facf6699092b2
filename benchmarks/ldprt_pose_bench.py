"""LDPRT under deformation: a posed character against a full re-bake of that pose, and the gallery pictures.

    .venv/bin/python benchmarks/ldprt_pose_bench.py [--glb mannequiny.glb | --glb bend] [--animation NAME --time T]
                                                    [--rays 256] [--order 6] [--parts 3] [--tmax D ...]
                                                    [--gallery docs/gallery]

Rest pose baked (shadowed) and fitted (3 lobes, regularised, half floats); the pose is baked again from scratch
(the truth). Exit radiance under the Uffizi probe, relative RMS against the truth, split as

* total:        LDPRT posed                           vs the re-bake
* fit error:    LDPRT posed  vs the rest transfer turned rigidly with each frame (rotate_sh_batch by F_pose F_rest^T)
* unmodellable: the rigidly turned rest transfer     vs the re-bake (occlusion that changed with the pose:
                shadows between parts that moved, plus skinning distortion)

and the same with the rest pose baked part by part (parts do not shadow each other; --parts 0 leaves it out) and
with only occluders nearer than each --tmax D (world units; D is also printed as a fraction of the mesh's
bounding-box diagonal). Per vertex, the figures
count hidden vertices too (the character's ball joints sit inside the limbs, lit in one pose and enclosed in
another), so they are also given over the visible vertices (those the pose does not enclose: some of the
re-bake's rays escape) and weighted by each vertex's share of the posed surface; the picture figures count what
the camera of the gallery picture sees.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

from prtkit.ldprt.evaluate import full_radiance, radiance
from prtkit.ldprt.fit import FitSettings, fit_ldprt
from prtkit.ldprt.gltfskin import load_skinned_mesh
from prtkit.ldprt.skinning import bake_skinned, posed_frames
from prtkit.lighting.bundled import bundled_probe
from prtkit.lighting.probe import load_probe, project_probe
from prtkit.sh import rotate_sh_batch


def rel(a, ref, w=None):
    """Relative RMS of a against ref; w (n,) weights the samples (default 1)."""
    w = np.ones(len(ref)) if w is None else np.asarray(w, np.float64)
    w = w.reshape((-1,) + (1,) * (np.ndim(ref) - 1))
    return float(np.sqrt((w * (a - ref) ** 2).sum() / (w * ref ** 2).sum()))


def vertex_areas(v, f):
    """(V,) one third of the area of the triangles around each vertex (the vertex's share of the surface)."""
    a = 0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1)
    out = np.zeros(len(v))
    for k in range(3):
        np.add.at(out, f[:, k], a / 3)
    return out


def dot(T, L):
    return np.einsum("pcn,nc->pc", T, L) if T.shape[1] == 3 else T[:, 0] @ L


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--glb", default="/work/shared/data/scenes/mannequiny.glb")
    ap.add_argument("--animation", default="fight_kick_root.001")
    ap.add_argument("--time", type=float, default=0.45)
    ap.add_argument("--rays", type=int, default=256)
    ap.add_argument("--order", type=int, default=6)
    ap.add_argument("--parts", type=int, default=3)
    ap.add_argument("--tmax", type=float, nargs="*", default=[])
    ap.add_argument("--gallery", default=None)
    args = ap.parse_args()
    if args.glb == "bend":                                   # procedural: a capsule bent 90 degrees at its middle
        from prtkit.ldprt.skinning import procedural_bend
        from prtkit.scene.shapes import sphere_mesh

        v, f, _ = sphere_mesh(1.0, 5)
        mesh = procedural_bend(v * np.array([0.3, 2.0, 0.3]), f, 90.0)
        args.animation, args.time = "bend", 1.0
    else:
        mesh = load_skinned_mesh(args.glb)
    print(f"load average {os.getloadavg()[0]:.1f}; {args.glb}, {args.animation} at {args.time} s, order "
          f"{args.order}, {args.rays} rays, shadowed")
    L = project_probe(load_probe(bundled_probe("uffizi")), args.order)
    kw = dict(order=args.order, rays=args.rays, mode="shadowed")
    t0 = time.perf_counter()
    truth_prt = bake_skinned(mesh, args.animation, args.time, **kw)
    truth = dot(truth_prt.transfer.astype(np.float64), L)
    print(f"re-bake of the pose: {time.perf_counter() - t0:.1f} s")
    # Visible vertices: not enclosed in the pose, i.e. some of the re-bake's shadow rays escape (its shadowed
    # T_00 = (1 / pi) int V max(n.w, 0) Y_00 dw is 0 only for a vertex no ray leaves: inside a ball joint or a
    # limb). Area weights: each vertex's share of the posed surface (the ball joints' vertices are small).
    t00 = truth_prt.transfer[:, :, 0].astype(np.float64).mean(axis=1)
    visible = t00 > 1e-3 * np.median(t00[t00 > 0])
    area = vertex_areas(np.asarray(truth_prt.mesh_vertices, np.float64), np.asarray(truth_prt.mesh_faces))
    print(f"visible vertices (not enclosed in the pose): {int(visible.sum())} of {len(visible)}; their share of the "
          f"surface {area[visible].sum() / area.sum():.3f}")
    models = {}
    view = None
    diag = float(np.linalg.norm(np.ptp(mesh.vertices, axis=0)))
    variants = [("whole rest bake", None, None)]
    if args.parts:
        variants.append((f"per-part rest bake (depth {args.parts})", args.parts, None))
    variants += [(f"rest bake with tmax {d:g} ({d / diag:.3f} of the diagonal)", None, d) for d in args.tmax]
    for label, parts, tmax in variants:
        t0 = time.perf_counter()
        rest = bake_skinned(mesh, parts_depth=parts, **kw, **({} if tmax is None else {"tmax": tmax}))
        model = fit_ldprt(rest, FitSettings(lobes=3, regularise=True))
        model.skin = mesh.skin
        models[label] = model
        F_rest = model.frames()
        F_pose, _ = posed_frames(model, args.animation, args.time)
        R = np.einsum("pij,pkj->pik", F_pose, F_rest)
        rigid = dot(rotate_sh_batch(rest.transfer.astype(np.float64), R), L)
        ld = full_radiance(model, L, F_pose).astype(np.float64)
        print(f"{label}: per vertex: total {rel(ld, truth):.4f}, fit error {rel(ld, rigid):.4f}, unmodellable "
              f"{rel(rigid, truth):.4f}; rest-pose fit rel. RMS {model.metadata['fit']['rel_rms_half']:.4f} "
              f"(transfer); {time.perf_counter() - t0:.1f} s")
        print(f"{label}: visible vertices: total {rel(ld[visible], truth[visible]):.4f}, fit error "
              f"{rel(ld[visible], rigid[visible]):.4f}, unmodellable {rel(rigid[visible], truth[visible]):.4f}; "
              f"area-weighted, all vertices: total {rel(ld, truth, area):.4f}, fit error {rel(ld, rigid, area):.4f}, "
              f"unmodellable {rel(rigid, truth, area):.4f}")
        if view is None:
            view = pose_view(model, args)
        img = {k: view.shade(x.astype(np.float32)) for k, x in (("ld", ld), ("rigid", rigid), ("truth", truth))}
        print(f"{label}: in the picture (pixels the character covers): total {rel(img['ld'], img['truth']):.4f}, "
              f"fit error {rel(img['ld'], img['rigid']):.4f}, unmodellable {rel(img['rigid'], img['truth']):.4f}")
    if args.gallery:
        gallery(args, mesh, models["whole rest bake"], truth_prt, L)


def pose_view(model, args):
    from prtkit.render.camera import orbit
    from prtkit.render.ldprt import posed
    from prtkit.render.renderer import View

    m, _ = posed(model, args.animation, args.time)
    v = np.asarray(m.mesh_vertices)
    return View(m, orbit(35, 12, bounds=np.stack([v.min(0), v.max(0)]), width=300, height=360, fov=30), spp=4)


def gallery(args, mesh, model, truth_prt, L):
    from prtkit.render.background import probe_environment
    from prtkit.render.camera import orbit
    from prtkit.render.ldprt import posed
    from prtkit.render.output import labelled_row, write_png
    from prtkit.render.renderer import View
    from prtkit.render.tonemap import auto_exposure, to_uint8, tonemap

    env = probe_environment(load_probe(bundled_probe("uffizi")))
    m, F = posed(model, args.animation, args.time)
    v = np.asarray(m.mesh_vertices)
    cam = orbit(35, 12, bounds=np.stack([v.min(0), v.max(0)]), width=300, height=360, fov=30)
    view = View(m, cam, spp=4)
    full = view.shade(radiance(m, L, F, "full"), env)
    table = view.shade(radiance(m, L, F, "latlong"), env)
    tview = View(truth_prt, cam, spp=4)
    truth = tview.shade(dot(truth_prt.transfer.astype(np.float64), L).astype(np.float32), env)
    rest_m, F0 = posed(model, None, 0.0)
    rest = View(rest_m, cam, spp=4).shade(radiance(rest_m, L, F0, "full"), env)
    ev = auto_exposure(truth, tview.alpha)
    ims = [to_uint8(tonemap(x, ev, "filmic")) for x in (rest, full, table, truth)]
    out = os.path.join(args.gallery, "ldprt_mannequiny_pose.png")
    write_png(out, labelled_row(ims, ["LDPRT, rest pose", "LDPRT posed, full", "LDPRT posed, 64x32 table",
                                      "re-bake of the pose (truth)"]))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
