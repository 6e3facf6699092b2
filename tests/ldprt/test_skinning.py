"""glTF skins (Fox.glb, no normals) and linear blend skinning of LDPRT frames."""

import numpy as np
import pytest

from prtkit.cli.main import main
from prtkit.io.prtfile import save_prt
from prtkit.ldprt.fit import FitSettings, fit_ldprt
from prtkit.ldprt.gltfskin import load_skinned_mesh, skin_points
from prtkit.ldprt.model import load_ldprt, save_ldprt
from prtkit.ldprt.skinning import bake_skinned, part_labels, posed_frames
from prtkit.scene.repair import face_normals


@pytest.fixture(scope="module")
def fox(data_dir):
    return load_skinned_mesh(data_dir / "scenes" / "Fox.glb")


@pytest.fixture(scope="module")
def fox_model(fox):
    prt = bake_skinned(fox, order=3, rays=32, mode="shadowed")
    model = fit_ldprt(prt, FitSettings(lobes=1))
    model.skin = fox.skin
    return prt, model


def test_fox_skin_reads_joints_weights_and_animations(fox):
    s = fox.skin
    assert fox.vertices.shape == (1728, 3) and fox.normals is None and s.n_joints == 24
    assert s.animation_names == ["Survey", "Walk", "Run"]
    assert np.allclose(s.vertex_weights.sum(1), 1.0)
    # rest pose: the joint matrices undo the inverse binds, so the mesh stays where it is stored
    assert np.abs(skin_points(s.vertex_matrices(), fox.vertices) - fox.vertices).max() < 1e-3
    # keyframes are hit exactly: a rotation channel at its own key times returns its key values
    ch = next(c for c in s.animations["Walk"] if c.path == "rotation")
    k = len(ch.times) // 2
    q = ch.sample(ch.times[k])
    assert np.allclose(q, ch.values[k] / np.linalg.norm(ch.values[k]), atol=1e-6)


def test_skinned_frames_follow_the_posed_triangles(fox, fox_model):
    """Fox has a vertex per triangle corner: the rest vertex normal is its face normal, and the skinned normal
    must be the posed triangle's face normal (recomputed from posed positions: an independent route), up to
    the skinning's shear within a triangle."""
    _, model = fox_model
    F, v = posed_frames(model, "Walk", 0.35)
    assert np.allclose(np.einsum("pji,pjk->pik", F, F), np.eye(3), atol=1e-9)
    fn, _ = face_normals(v, fox.faces)
    cos = np.einsum("fj,fj->f", F[fox.faces[:, 0], :, 2], fn)
    assert np.median(cos) > 0.999 and np.mean(cos > 0.98) > 0.8 and np.mean(cos > 0.8) > 0.93
    moved = np.abs(v - model.mesh_vertices).max()
    assert moved > 1.0                                      # the pose does move the fox (units: ~150 long)
    F0, v0 = posed_frames(model, None)
    assert np.allclose(v0, model.mesh_vertices, atol=1e-3) and np.allclose(F0, model.frames(), atol=1e-6)


def test_per_part_bake_removes_shadows_between_parts(fox):
    vl, fl = part_labels(fox, 3)
    assert len(np.unique(fl)) >= 4
    whole = bake_skinned(fox, order=2, rays=64, mode="shadowed")
    parts = bake_skinned(fox, order=2, rays=64, mode="shadowed", parts_depth=3)
    # fewer occluders can only let more light in (same ray pattern); a few vertices differ because the ray
    # origin offset scales with each part's (smaller) size
    assert np.mean(parts.transfer[:, 0, 0] >= whole.transfer[:, 0, 0] - 1e-6) > 0.98
    assert parts.transfer[:, 0, 0].mean() > whole.transfer[:, 0, 0].mean() * 1.01


def test_cli_skin_must_match_and_render_a_pose(fox_model, data_dir, tmp_path, capsys):
    prt, model = fox_model
    save_prt(tmp_path / "fox.prt", prt)
    fox_glb = str(data_dir / "scenes" / "Fox.glb")
    out = tmp_path / "fox.ldprt"
    assert main(["ldprt", "fit", str(tmp_path / "fox.prt"), "-o", str(out), "--skin", fox_glb, "-q"]) == 0
    assert load_ldprt(out).skin.animation_names == ["Survey", "Walk", "Run"]
    capsys.readouterr()
    # a skin whose mesh is not the bake's
    moved = prt.__class__(**{**prt.__dict__, "mesh_vertices": prt.mesh_vertices * 1.1})
    save_prt(tmp_path / "other.prt", moved)
    bad = tmp_path / "bad.ldprt"
    assert main(["ldprt", "fit", str(tmp_path / "other.prt"), "-o", str(bad), "--skin", fox_glb]) == 2
    err = capsys.readouterr().err
    assert "does not match" in err and len(err.strip().splitlines()) == 1 and not bad.exists()
    png = tmp_path / "walk.png"
    assert main(["render", str(out), "--light", "uffizi", "--animation", "Walk", "--time", "0.3", "--width", "48",
                 "--height", "48", "--spp", "1", "-o", str(png)]) == 0
    assert png.stat().st_size > 1000
    assert main(["render", str(out), "--light", "uffizi", "--animation", "Trot", "-o", str(tmp_path / "x.png")]) == 2
    assert "Trot" in capsys.readouterr().err
    save_ldprt(tmp_path / "noskin.ldprt", fit_ldprt(prt, FitSettings(lobes=1)))
    assert main(["render", str(tmp_path / "noskin.ldprt"), "--light", "uffizi", "--animation", "Walk",
                 "-o", str(tmp_path / "y.png")]) == 2


def test_procedural_bend_turns_the_lobes_rigidly_where_one_joint_rules():
    """A tube bent 90 degrees at its middle: lobes of vertices held by one joint turn exactly with it (R about
    +x for the upper end, identity for the lower), the half-way rotation at the middle of the blend."""
    from prtkit.ldprt.skinning import procedural_bend
    from prtkit.scene.shapes import sphere_mesh

    v, f, _ = sphere_mesh(1.0, 3)
    v = v * np.array([0.3, 2.0, 0.3])                        # a capsule along +y
    mesh = procedural_bend(v, f, 90.0)
    prt = bake_skinned(mesh, order=3, rays=16, mode="unshadowed")
    model = fit_ldprt(prt, FitSettings(lobes=1))
    model.skin = mesh.skin
    F0 = model.frames()
    F1, v1 = posed_frames(model, "bend", 1.0)
    R = np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]])         # +90 degrees about +x
    w = mesh.skin.vertex_weights[:, 1]
    top, bottom = w == 1.0, w == 0.0
    assert top.sum() > 50 and bottom.sum() > 50
    a0, a1 = model.world_axes(F0), model.world_axes(F1)
    assert np.abs(a1[top] - np.einsum("ij,pkj->pki", R, a0[top])).max() < 1e-6
    assert np.abs(a1[bottom] - a0[bottom]).max() < 1e-9
    pivot = np.array([0.0, 0.5 * (v[:, 1].min() + v[:, 1].max()), 0.0])
    assert np.allclose(v1[top] - pivot, (v[top] - pivot) @ R.T, atol=1e-9)
