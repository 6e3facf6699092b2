"""Light maps of local lights (issue #18): analytic irradiance of point, spot and quad lights, shadows,
linearity (per-light maps add up to the bake with every light on), emissive materials, the file."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
import trimesh

from prtkit.bake.local_lights import bake_light_maps
from prtkit.errors import PrtkitError
from prtkit.io.lightmapfile import load_prtl, save_prtl
from prtkit.scene import Scene, load_scene, object_from_arrays
from prtkit.scene.local_lights import LocalLight, lights_from_spec, scene_lights
from prtkit.scene.shapes import box_mesh, disk_mesh, plane_mesh

RHO = 0.5


def _floor(size=4.0, div=16):
    v, f, _ = plane_mesh((size, size), div)
    return object_from_arrays("floor", v, f, albedo=RHO)


def _direct(scene, **kw):
    return bake_light_maps(scene, bounces=0, mode="shadowed", progress=False, **kw)


def test_point_light_over_a_plane_matches_the_inverse_square_law():
    """B = rho / pi * I cos(theta) / d^2 = rho / pi * I h / d^3 at every vertex (direct light only)."""
    lamp = LocalLight("lamp", "point", np.array([2.0, 1.0, 0.5]), position=np.array([0.3, 1.2, -0.4]))
    floor = _floor()
    lm = _direct(Scene([floor], lights=[lamp]))
    d = floor.vertices - lamp.position
    dist = np.linalg.norm(d, axis=1)
    want = RHO / np.pi * lamp.color[None, :] * (1.2 / dist ** 3)[:, None]
    np.testing.assert_allclose(lm.maps[:, 0], want, rtol=2e-5)


def test_spot_light_cone_and_falloff():
    """Inside the inner cone as a point light; outside the outer cone dark; between, pbrt-v4's smoothstep."""
    spot = lights_from_spec([{"name": "s", "kind": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
                              "inner_angle": 20, "outer_angle": 40, "intensity": 3.0}], "test")[0]
    floor = _floor(div=32)
    lm = _direct(Scene([floor], lights=[spot]))
    r = np.linalg.norm(floor.vertices[:, [0, 2]], axis=1)
    angle = np.degrees(np.arctan2(r, 1.0))
    dist = np.sqrt(r ** 2 + 1)
    point = RHO / np.pi * 3.0 / dist ** 3
    b = lm.maps[:, 0, 0]
    inner, outer = angle < 19.9, angle > 40.1
    np.testing.assert_allclose(b[inner], point[inner], rtol=2e-5)
    assert np.all(b[outer] == 0) and outer.sum() > 100
    mid = ~inner & ~outer
    t = (np.cos(np.radians(angle[mid])) - np.cos(np.radians(40))) / (np.cos(np.radians(20)) - np.cos(np.radians(40)))
    np.testing.assert_allclose(b[mid], point[mid] * t * t * (3 - 2 * t), rtol=2e-5)


def _polygon_irradiance(p, n, corners, radiance):
    """Lambert's formula: E = L / 2 sum_i acos(r_i . r_i+1) n . (r_i x r_i+1) / |r_i x r_i+1| (unit r_i)."""
    r = corners[None, :, :] - p[:, None, :]
    r /= np.linalg.norm(r, axis=2, keepdims=True)
    r2 = np.roll(r, -1, axis=1)
    cr = np.cross(r, r2)
    gamma = np.arccos(np.clip(np.einsum("pkj,pkj->pk", r, r2), -1, 1))
    e = 0.5 * np.sum(gamma * np.einsum("pkj,pj->pk", cr, n) / np.linalg.norm(cr, axis=2), axis=1)
    return np.abs(e) * radiance


def test_quad_light_against_lamberts_polygon_formula():
    """Stratified area samples converge on the closed-form irradiance of a rectangle (Lambert 1760)."""
    quad = lights_from_spec([{"name": "panel", "kind": "quad", "corner": [-0.4, 0.8, -0.3],
                              "edge1": [0.8, 0, 0], "edge2": [0, 0, 0.6], "radiance": 2.0}], "test")[0]
    assert quad.triangles is not None and np.allclose(np.cross(*(quad.triangles[0, 1:] - quad.triangles[0, 0])),
                                                      [0, -0.48, 0])  # e1 x e2 points down: it lights the floor
    floor = _floor(3.0, 12)
    corners = np.array([[-0.4, 0.8, -0.3], [-0.4, 0.8, 0.3], [0.4, 0.8, 0.3], [0.4, 0.8, -0.3]])
    want = RHO / np.pi * _polygon_irradiance(floor.vertices, floor.normals, corners, 2.0)
    errs = {}
    for s in (64, 1024):
        b = _direct(Scene([floor], lights=[quad]), area_samples=s).maps[:, 0, 0]
        errs[s] = float(np.sqrt(np.mean((b - want) ** 2) / np.mean(want ** 2)))
    assert errs[1024] < 1.5e-3, errs          # measured 0.011 at 64 and 0.00074 at 1024 samples
    assert errs[1024] < 0.25 * errs[64], errs  # stratified: faster than the 1 / sqrt(16) of independent samples


def test_a_blocker_casts_the_shadow_of_a_point_light():
    # (the lamp sits off the fan's centre vertex: a shadow ray through a vertex shared by 48 triangles can slip
    # through Embree's fast, non-watertight traversal)
    lamp = LocalLight("lamp", "point", np.ones(3), position=np.array([0.013, 2.0, 0.007]))
    v, f, _ = disk_mesh(0.5, 48)
    lid = object_from_arrays("lid", v + [0, 1.0, 0], f, role="blocker")
    floor = _floor()
    lm = _direct(Scene([floor, lid], lights=[lamp]))
    r = np.linalg.norm(floor.vertices[:, [0, 2]], axis=1)
    b = lm.maps[:, 0, 0]
    assert np.all(b[r < 0.9] == 0)  # the shadow of a radius-0.5 disk halfway down has radius 1
    lit = r > 1.1
    r = np.linalg.norm(floor.vertices[:, [0, 2]] - lamp.position[[0, 2]], axis=1)[lit]
    want = RHO / np.pi * 2.0 / np.sqrt(r ** 2 + 4) ** 3
    np.testing.assert_allclose(b[lit], want, rtol=2e-5)


def _room_lights():
    return lights_from_spec([
        {"name": "lamp", "kind": "point", "position": [0.5, 1.5, 0.2], "power": 5, "color": [1, 0.8, 0.6]},
        {"name": "spot", "kind": "spot", "position": [-0.8, 1.8, -0.5], "direction": [0.3, -1, 0.4],
         "outer_angle": 35, "inner_angle": 25, "power": 4},
        {"name": "panel", "kind": "quad", "corner": [-0.3, 1.95, -0.3], "edge1": [0.6, 0, 0],
         "edge2": [0, 0, 0.6], "radiance": [0.5, 0.7, 1.0]}], "room")


def _room(lights):
    v, f, _ = box_mesh((4.0, 2.0, 4.0), 6, inward=True)
    room = object_from_arrays("room", v + [0, 1.0, 0], f, albedo=[0.7, 0.6, 0.5])
    v, f, _ = box_mesh((0.6, 0.8, 0.6), 3)
    block = object_from_arrays("block", v + [0.2, 0.4, -0.3], f, albedo=0.8)
    return Scene([room, block], lights=lights)


def test_per_light_maps_add_up_to_the_bake_with_every_light_on():
    """Light transport is linear: the sum of the per-light maps is the map of one group holding all of them
    (same seed, so the same rays: equal to float rounding), bounces included."""
    lights = _room_lights()
    kw = dict(bounces=3, rays=64, area_samples=16, progress=False)
    apart = bake_light_maps(_room(lights), **kw)
    together = bake_light_maps(_room([dataclasses.replace(x, group="all") for x in lights]), **kw)
    assert apart.names == ["lamp", "spot", "panel"] and together.names == ["all"]
    assert apart.metadata["bounces"] == 3 and float(apart.bounces[3].mean()) > 0
    np.testing.assert_allclose(apart.maps.sum(axis=1), together.maps[:, 0], rtol=1e-5, atol=1e-7)
    np.testing.assert_allclose(apart.bounces.sum(axis=0), apart.maps, rtol=1e-5, atol=1e-7)
    # a light baked alone gives its map of the joint bake
    lamp = bake_light_maps(_room(lights), lights=("lamp",), **kw)
    np.testing.assert_allclose(lamp.maps[:, 0], apart.maps[:, 0], rtol=1e-5, atol=1e-7)


def test_cornell_box_light_is_an_emissive_surface(data_dir):
    scene = load_scene(data_dir / "meshes" / "CornellBox-Original.obj")
    (light,) = scene_lights(scene)
    assert light.kind == "emissive" and light.name == "light" and np.allclose(light.color, [17, 12, 4])
    assert np.isclose(light.areas().sum(), 0.47 * 0.38)
    lm = bake_light_maps(scene, bounces=1, rays=64, area_samples=8, progress=False)
    ids = [o.name for o in scene.objects].index("light")
    lo = sum(o.n_vertices for o in scene.objects[:ids])
    own = lm.maps[lo:lo + scene.objects[ids].n_vertices, 0]
    assert np.all(own >= [17, 12, 4])        # the light's own vertices show its emission


def test_gltf_emissive_strength(tmp_path):
    """glTF emissiveFactor times KHR_materials_emissive_strength is the object's radiance."""
    v, f, _ = plane_mesh((1.0, 1.0), 1)
    mesh = trimesh.Trimesh(v, f, process=False)
    mesh.visual = trimesh.visual.TextureVisuals(material=trimesh.visual.material.PBRMaterial(
        emissiveFactor=[1.0, 0.5, 0.25], baseColorFactor=[200, 200, 200, 255]))
    path = tmp_path / "panel.gltf"
    files = trimesh.Scene(mesh).export(file_type="gltf")
    for name, data in files.items():
        (tmp_path / name).write_bytes(data)
    tree = json.loads((tmp_path / "model.gltf").read_text())
    tree["materials"][0]["extensions"] = {"KHR_materials_emissive_strength": {"emissiveStrength": 4.0}}
    path.write_text(json.dumps(tree))
    (light,) = scene_lights(load_scene(path))
    np.testing.assert_allclose(light.color, [4.0, 2.0, 1.0])


def test_light_map_file_round_trip(tmp_path):
    lights = _room_lights()[:1]
    lm = bake_light_maps(_room(lights), bounces=1, rays=16, progress=False)
    back = load_prtl(save_prtl(tmp_path / "room.prtl", lm))
    np.testing.assert_array_equal(back.maps, lm.maps)
    assert back.names == ["lamp"] and back.lights[0]["lights"][0]["kind"] == "point"


@pytest.mark.parametrize("spec, msg", [
    ({"kind": "point", "position": [0, 1, 0], "power": -1}, "negative power"),
    ({"kind": "quad", "corner": [0, 1, 0], "edge1": [1, 0, 0], "edge2": [0, 0, 1], "radiance": [1, -1, 1]},
     "negative radiance"),
    ({"kind": "laser", "position": [0, 1, 0]}, "unknown light kind 'laser'"),
    ({"kind": "point"}, "needs `position`"),
    ({"kind": "spot", "position": [0, 1, 0], "direction": [0, -1, 0], "outer_angle": 200}, "outer_angle"),
    ({"kind": "point", "position": [0, 1, 0], "radiance": 1}, "takes `intensity` or `power`"),
    ({"kind": "quad", "corner": [0, 1, 0], "edge1": [1, 0, 0], "edge2": [2, 0, 0]}, "span no area"),
])
def test_bad_light_specs(spec, msg):
    with pytest.raises(PrtkitError, match=msg):
        lights_from_spec([spec], "scene.toml")


def test_a_light_outside_the_scene_is_a_warning():
    lamp = LocalLight("far", "point", np.ones(3), position=np.array([0.0, 50.0, 0.0]))
    lm = _direct(Scene([_floor()], lights=[lamp]))
    assert any("'far'" in n and "outside the scene's bounds" in n for n in lm.metadata["notes"])


def test_no_lights_and_unknown_names_are_errors():
    with pytest.raises(PrtkitError, match="no local lights"):
        _direct(Scene([_floor()]))
    lamp = LocalLight("lamp", "point", np.ones(3), position=np.array([0.0, 1.0, 0.0]))
    with pytest.raises(PrtkitError, match="no light or group named 'sun'"):
        _direct(Scene([_floor()], lights=[lamp]), lights=("sun",))
