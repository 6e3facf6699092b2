"""Scenes: mesh loading through trimesh, repairs, scene files, the demo scene, bad input."""

import json

import numpy as np
import pytest

from prtkit.errors import PrtkitError
from prtkit.scene import Scene, demo_scene, load_scene, object_from_arrays, repair_mesh
from prtkit.scene.raycast import RayCaster
from prtkit.scene.shapes import box_mesh, plane_mesh, sphere_mesh


def blocked_along_normal(obj, frac_eps=1e-4):
    """Fraction of active vertices whose ray along the normal hits the object itself (inward normals: ~1)."""
    diag = float(np.linalg.norm(np.ptp(obj.vertices[obj.active], axis=0)))
    rc = RayCaster(obj.vertices, obj.faces)
    o = obj.vertices[obj.active] + frac_eps * diag * obj.normals[obj.active]
    return float(rc.occluded(o, obj.normals[obj.active]).mean())


def test_bun_zipper_is_reoriented_outward(data_dir):
    scene = load_scene(data_dir / "meshes" / "bun_zipper.ply")
    (bunny,) = scene.objects
    assert bunny.n_vertices == 35947  # vertex order and count as in the file
    assert any("wound inward" in r for r in bunny.repairs)
    assert any("1113 vertices are used by no triangle" in r for r in bunny.repairs)
    # independent check by ray casting: outward normals rarely see the mesh straight ahead
    assert blocked_along_normal(bunny) < 0.1
    # and the raw file's winding really was inward (the same test on the unrepaired winding)
    raw = object_from_arrays("raw", bunny.vertices, bunny.faces[:, ::-1], orient="keep")
    assert blocked_along_normal(raw) > 0.9


@pytest.mark.parametrize("name", ["bunny.ply", "dragon_vrip_res3.ply", "spot_triangulated.obj"])
def test_real_meshes_load_with_outward_normals(data_dir, name):
    scene = load_scene(data_dir / "meshes" / name)
    for obj in scene.objects:
        assert np.all(np.isfinite(obj.normals))
        assert np.allclose(np.linalg.norm(obj.normals, axis=1), 1.0)
        # the dragon's scales and teeth block ~17% of normal rays even when outward; inward would block ~100%
        assert blocked_along_normal(obj) < 0.25
        flipped = object_from_arrays("flipped", obj.vertices, obj.faces[:, ::-1], orient="keep")
        assert blocked_along_normal(flipped) > 0.9


def test_cornell_box_relative_indices_and_materials(data_dir):
    # the file uses `f -4 -3 -2 -1` and tab-separated vertices; each wall must get its own four vertices
    scene = load_scene(data_dir / "meshes" / "CornellBox-Original.obj")
    objs = {o.name: o for o in scene.objects}
    assert {"floor", "ceiling", "leftWall", "rightWall", "backWall", "shortBox", "tallBox"} <= set(objs)
    assert np.allclose(objs["floor"].vertices[:, 1], 0.0)
    assert np.allclose(objs["ceiling"].vertices[:, 1], 1.99)
    assert np.allclose(objs["leftWall"].albedo[0], [0.63, 0.065, 0.05])  # Kd from the .mtl, linear
    assert np.allclose(objs["rightWall"].albedo[0], [0.14, 0.45, 0.091])
    # walls face into the box (kept as in the file: an open box has no inside to test)
    assert objs["floor"].normals[0, 1] > 0.99 and objs["ceiling"].normals[0, 1] < -0.99


def test_spot_texture_albedo(data_dir):
    (spot,) = load_scene(data_dir / "meshes" / "spot_triangulated.obj").objects
    assert spot.uvs is not None and spot.texture is not None
    assert spot.texture.shape == (1024, 1024, 3)
    # albedo comes from the PNG, linearised: not the constant default, inside [0, 1], varies over the mesh
    assert spot.albedo.min() >= 0 and spot.albedo.max() <= 1 and spot.albedo.std(axis=0).min() > 0.01


def test_gltf_node_transform_and_base_color(tmp_path):
    import trimesh

    v, f, _ = sphere_mesh(0.5, 2)
    mesh = trimesh.Trimesh(v, f, process=False)
    mesh.visual = trimesh.visual.TextureVisuals(
        material=trimesh.visual.material.PBRMaterial(baseColorFactor=[0.2, 0.4, 0.6, 1.0]))
    sc = trimesh.Scene()
    sc.add_geometry(mesh, node_name="ball", geom_name="ballmesh",
                    transform=trimesh.transformations.translation_matrix([1.0, 2.0, 3.0]))
    path = tmp_path / "ball.glb"
    sc.export(path)
    (obj,) = load_scene(path).objects
    assert np.allclose(obj.vertices.mean(axis=0), [1, 2, 3], atol=1e-6)
    assert np.allclose(obj.albedo[0], [0.2, 0.4, 0.6], atol=1 / 255)


def test_scene_file_toml(tmp_path, data_dir):
    text = f"""
name = "test"
[[objects]]
name = "bunny"
mesh = "{(data_dir / 'meshes' / 'bunny.ply').as_posix()}"
scale = 0.01
translate = [0, 1, 0]
albedo = 0.5
[[objects]]
name = "lid"
shape = "disk"
radius = 2.0
role = "blocker"
translate = [0, 3, 0]
[[objects]]
name = "ground"
shape = "plane"
size = [4, 4]
divisions = 8
rotate = [0, 90, 0]
"""
    p = tmp_path / "s.toml"
    p.write_text(text)
    scene = load_scene(p)
    assert [o.role for o in scene.objects] == ["receiver", "blocker", "receiver"]
    bunny = scene.objects[0]
    assert np.allclose(bunny.albedo, 0.5)
    assert bunny.vertices[:, 1].min() > 0.5  # scaled by 0.01, lifted by 1
    assert np.allclose(scene.objects[1].vertices[:, 1], 3.0)
    # JSON says the same
    pj = tmp_path / "s.json"
    pj.write_text(json.dumps({"objects": [{"shape": "box", "size": 2.0, "albedo": [0.1, 0.2, 0.3]}]}))
    assert load_scene(pj).objects[0].n_vertices == 24


def test_demo_scene():
    scene = demo_scene()
    bunny, ground = scene.objects
    assert bunny.n_vertices == 35947 and ground.n_vertices == 65 * 65
    assert any("wound inward" in r for r in bunny.repairs)
    assert abs(ground.vertices[:, 1].max() - bunny.vertices[bunny.active, 1].min()) < 1e-9  # standing on it
    assert not np.allclose(bunny.albedo[0], ground.albedo[0])
    assert blocked_along_normal(bunny) < 0.1


def test_shapes_face_their_normals():
    for v, f, _ in (plane_mesh(1.0, 3), box_mesh(1.0, 2), sphere_mesh(1.0, 1)):
        _, f2, n, _, notes = repair_mesh(v, f, orient="keep")
        c = v[f2].mean(axis=1)
        fn = np.cross(v[f2[:, 1]] - v[f2[:, 0]], v[f2[:, 2]] - v[f2[:, 0]])
        if len(v) > 16 and np.ptp(v[:, 1]) > 0:  # closed shapes: outward
            assert np.all(np.einsum("ij,ij->i", fn, c) > 0)
        else:
            assert np.all(fn[:, 1] > 0)


def test_degenerate_faces_dropped_with_note():
    v, f, _ = plane_mesh(1.0, 2)
    f = np.concatenate([f, [[0, 0, 1], [0, 1, 2]]])  # repeated index; collinear points along the first row
    _, f2, _, _, notes = repair_mesh(v, f)
    assert len(f2) == len(f) - 2
    assert any("dropped 2 zero-area triangles" in n for n in notes)


def _write(path, text):
    path.write_text(text)
    return path


@pytest.mark.parametrize("content, message", [
    ("v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "NaN or infinite"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\n", "empty"),
    ("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "zero area"),
])
def test_bad_meshes_raise(tmp_path, content, message):
    p = _write(tmp_path / "bad.obj", content)
    with pytest.raises(PrtkitError, match=message):
        load_scene(p)


def test_corrupt_and_missing_files(tmp_path):
    bad = tmp_path / "bad.ply"
    bad.write_bytes(b"ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\nend_header\n\x00")
    with pytest.raises(PrtkitError, match="bad.ply"):
        load_scene(bad)
    with pytest.raises(PrtkitError, match="no such file"):
        load_scene(tmp_path / "missing.obj")
    with pytest.raises(PrtkitError, match="unknown scene format"):
        load_scene(_write(tmp_path / "x.txt", "hello"))
    with pytest.raises(PrtkitError, match="unknown key"):
        load_scene(_write(tmp_path / "k.toml", '[[objects]]\nshape = "plane"\ncolour = 1\n'))
    with pytest.raises(PrtkitError, match="albedo"):
        load_scene(_write(tmp_path / "a.toml", '[[objects]]\nshape = "plane"\nalbedo = 1.5\n'))
    blockers_only = load_scene(_write(tmp_path / "r.toml", '[[objects]]\nshape = "plane"\nrole = "blocker"\n'))
    from prtkit.bake import bake  # a scene of blockers is fine for bake_points, but bake has nothing to bake

    with pytest.raises(PrtkitError, match="no receiver"):
        bake(blockers_only, progress=False)
    with pytest.raises(PrtkitError, match="not a valid TOML"):
        load_scene(_write(tmp_path / "t.toml", "[[objects]\n"))


def test_scene_rejects_duplicate_names():
    v, f, _ = plane_mesh(1.0, 1)
    a = object_from_arrays("a", v, f)
    with pytest.raises(PrtkitError, match="unique"):
        Scene([a, a])


def test_file_normals_are_kept(tmp_path):
    p = _write(tmp_path / "n.obj", "v 0 0 0\nv 1 0 0\nv 0 0 -1\nvn 0.1 1 0\nvn 0 2 0\nvn 0 1 0.1\n"
                                   "f 1//1 2//2 3//3\n")
    (obj,) = load_scene(p).objects
    assert not any("computed" in r for r in obj.repairs)
    expected = np.array([[0.1, 1, 0], [0, 1, 0], [0, 1, 0.1]])
    assert np.allclose(obj.normals, expected / np.linalg.norm(expected, axis=1, keepdims=True))
    # the same normals against the opposite winding: flipped to agree with it, and said so
    q = _write(tmp_path / "m.obj", "v 0 0 0\nv 1 0 0\nv 0 0 -1\nvn 0.1 1 0\nvn 0 2 0\nvn 0 1 0.1\n"
                                   "f 1//1 3//3 2//2\n")
    (obj2,) = load_scene(q).objects
    assert any("against the winding" in r for r in obj2.repairs) and obj2.normals[1, 1] < -0.99
