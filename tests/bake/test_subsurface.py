"""Subsurface transfer (prtkit.bake.subsurface): analytic spheres, hierarchical against brute force, the bake
hook (vertices, texels, per-object materials, bounces), and the CLI from bake to render, compress and export."""

import json

import numpy as np
import pytest
import trimesh

from prtkit.bake.subsurface import MEASURED, SubsurfaceSettings, material_from_spec, subsurface_pass
from prtkit.bake.transport import unshadowed_direct
from prtkit.cli.main import main
from prtkit.io.prtfile import load_prt
from prtkit.scene.shapes import sphere_mesh

Y00 = 0.5 / np.sqrt(np.pi)


def _sphere_exit(radius_mm, material, method="hierarchical", subdivisions=4):
    """Exit transfer of a sphere (scene units = mm) under uniform light: T = 1 (E / pi = 1) everywhere."""
    v, f, _ = sphere_mesh(radius_mm, subdivisions)
    s = subsurface_pass(v, np.ones((len(v), 1, 1)), material, 1.0, vertices=v, faces=f,
                        settings=SubsurfaceSettings(method=method))
    return s[:, :, 0]


@pytest.mark.parametrize("name, radius", [("marble", 20.0), ("skin1", 5.0)])
def test_uniform_sphere_matches_archimedes(name, radius):
    """On a sphere the area at chord distance in [r, r + dr] is 2 pi r dr (Archimedes' hat-box theorem), so under
    uniform light the exit is exactly (1 - rho_dr) int_0^2R R_d 2 pi r dr: the closed-form disk integral."""
    m = MEASURED[name]
    p = m.profile(1.0)
    expected = p.entry_transmission() * p.cumulative(2 * radius)
    got = _sphere_exit(radius, m)
    # 2%: the mesh is a faceted sphere (area 0.3% short) and the near field is discretised at ~1/6 of the
    # shortest diffusion length (skin, blue: 0.68 mm)
    assert np.all(np.abs(got.mean(axis=0) / expected - 1) < 0.02), (got.mean(axis=0), expected)
    assert np.all(got.std(axis=0) / expected < 0.02)  # the same everywhere, up to the mesh's facets


def test_energy_and_white_furnace():
    """Energy: on a closed convex object under uniform light the total exit is at most what enters,
    (1 - rho_dr) per unit area. White furnace (no absorption, R_d(alpha' = 1) = 1): the dipole gives back only
    the part of the profile within the sphere's diameter, 1 - (z_r / D_r + z_v / D_v) / 2 with D ~ 2R (a 1/r^2
    tail; 0.75 at R = 5 mfp, 0.97 at 50), so it approaches full return as the sphere grows."""
    white = material_from_spec({"sigma_a": 0.0, "sigma_s_prime": 1.0, "eta": 1.3})
    p = white.profile(1.0)
    ratios = []
    for radius in (5.0, 50.0):
        ratio = _sphere_exit(radius, white).mean(axis=0) / p.entry_transmission()
        assert np.all(ratio <= 1.0)
        np.testing.assert_allclose(ratio, p.cumulative(2 * radius), rtol=0.01)
        ratios.append(ratio[0])
    assert ratios[0] < 0.8 < 0.96 < ratios[1]
    for name in ("marble", "ketchup"):  # with absorption, strictly less
        got = _sphere_exit(30.0, MEASURED[name], subdivisions=3)
        assert np.all(got.mean(axis=0) < MEASURED[name].profile(1.0).entry_transmission())


def test_hierarchical_matches_brute_force(data_dir):
    """Within 1% (relative RMS over vertices and channels) on the small bunny, under a directional light."""
    mesh = trimesh.load(data_dir / "meshes" / "bunny.ply", process=False)
    v, f = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    t = unshadowed_direct(np.asarray(mesh.vertex_normals), 2)[:, None, :]  # (V, 1, 4) order-2 cosine lobes
    light = np.array([0.8, 0.3, 0.9, -0.2])  # positive enough: a light from one side
    out = {}
    for method in ("hierarchical", "brute"):
        s = subsurface_pass(v, t, "skimmilk", 10.0, vertices=v, faces=f,
                            settings=SubsurfaceSettings(method=method, max_points=20000))
        out[method] = s @ light
    err = np.sqrt(np.sum((out["hierarchical"] - out["brute"]) ** 2) / np.sum(out["brute"] ** 2))
    assert err < 0.01, err
    assert np.ptp(out["brute"]) > 0.1 * np.abs(out["brute"]).mean()  # the light does vary over the bunny


def _scene(tmp_path, data_dir, sub='"marble"'):
    s = tmp_path / "s.toml"
    s.write_text(f'[[objects]]\nname = "bunny"\nmesh = "{data_dir / "meshes" / "bunny.ply"}"\nsubsurface = {sub}\n'
                 f'[[objects]]\nname = "ground"\nshape = "plane"\nsize = [30, 30]\ndivisions = 8\n')
    return s


def test_scene_file_material_bounces_and_parts(tmp_path, data_dir, capsys):
    """Per-object material from the scene file; the ground stays opaque; per-bounce parts sum to the total;
    light bleeds to the bunny's side that faces away from it (relatively brighter than when opaque)."""
    out = tmp_path / "b.prt"
    assert main(["bake", str(_scene(tmp_path, data_dir)), "-o", str(out), "--order", "3", "--rays", "64",
                 "--bounces", "1", "--scale", "5"]) == 0
    text = capsys.readouterr().out
    assert "subsurface diffusion" in text and "rays/s" in text
    prt = load_prt(out)
    m = prt.metadata["subsurface"]
    assert prt.n_channels == 3 and list(m["materials"]) == ["marble"] and m["scale_mm_per_unit"] == 5
    np.testing.assert_allclose(prt.bounces.sum(axis=0), prt.transfer, rtol=1e-5, atol=1e-6)
    ground = prt.object_ids == 1
    np.testing.assert_allclose(prt.albedo[~ground], 1.0)  # the colour of a translucent object is its material
    assert prt.bounces[1][~ground].any() and prt.bounces[1][ground].any()
    opaque = tmp_path / "o.prt"
    assert main(["bake", str(_scene(tmp_path, data_dir, '""')), "-o", str(opaque), "--order", "3", "--rays", "64",
                 "--bounces", "0", "-q"]) == 0
    direct = load_prt(opaque)
    light = np.array([Y00, -0.4, -0.2, -0.4])  # DC plus an order-2 lobe towards -y, -z, -x
    dark = prt.normals[~ground] @ np.array([0.4, 0.2, 0.4]) / np.linalg.norm([0.4, 0.2, 0.4]) < -0.5

    def dark_share(transfer):  # mean exit on the side facing away from the light, over the mean
        e = np.einsum("pci,i->pc", transfer[~ground][:, :, :4], light).mean(axis=1)
        return e[dark].mean() / e.mean()

    assert dark_share(prt.bounces[0]) > 1.1 * dark_share(direct.transfer)


def test_texels_render_compress_export(tmp_path, data_dir):
    """A texel bake with --subsurface agrees with the vertex bake at the nearest vertices; render, compress and
    the glTF export read it as any bake."""
    from scipy.spatial import cKDTree

    mesh = data_dir / "meshes" / "spot_triangulated.obj"
    common = ["--order", "2", "--rays", "64", "--mode", "shadowed", "--subsurface", "skin2", "--scale", "100", "-q"]
    prt_path, vtx_path = tmp_path / "t.prt", tmp_path / "v.prt"
    assert main(["bake", str(mesh), "-o", str(prt_path), "--texels", "48x48", *common]) == 0
    assert main(["bake", str(mesh), "-o", str(vtx_path), *common]) == 0
    prt, vtx = load_prt(prt_path), load_prt(vtx_path)
    assert prt.sample_kind == "texels" and prt.n_channels == 3
    sky = np.array([1 / Y00, 0.3, 0.6, 0.0])
    inner = np.arange(prt.metadata["n_inner_texels"])
    near = cKDTree(vtx.positions).query(prt.positions[inner])[1]
    a, b = prt.transfer[inner] @ sky, vtx.transfer[near] @ sky
    assert np.sqrt(np.mean((a - b) ** 2) / np.mean(b ** 2)) < 0.1
    png, prtc, glb = tmp_path / "t.png", tmp_path / "t.prtc", tmp_path / "t.glb"
    assert main(["render", str(prt_path), "--light", "sky:1,1,1", "--width", "48", "--height", "48", "--spp",
                 "1", "-o", str(png)]) == 0
    assert main(["compress", str(vtx_path), "-o", str(prtc), "--clusters", "2", "--vectors", "2"]) == 0
    assert main(["export", str(prtc), "--gltf", str(glb)]) == 0  # the glTF export takes vertex bakes
    site = tmp_path / "site"
    assert main(["export", str(prtc), "--web", str(site)]) == 0   # the viewer's static bundle
    manifest = json.loads((site / "data" / "manifest.json").read_text())
    assert manifest["nVertices"] == len(vtx.mesh_vertices)
    assert png.stat().st_size > 0 and glb.stat().st_size > 0


@pytest.mark.parametrize("args, message", [
    (["--subsurface", "marbel"], "--subsurface: unknown material 'marbel'"),
    (["--subsurface", "{neg}"], "must not be negative"),
    (["--subsurface", "marble", "--scale", "1e12"], "below float32 resolution"),
    (["--subsurface", "marble", "--scale", "-1"], "scale (mm per unit) must be a positive number"),
    (["--subsurface", "{missing}"], "cannot read material file"),
])
def test_bad_input_exits_2_with_one_line(tmp_path, data_dir, capsys, args, message):
    neg = tmp_path / "neg.toml"
    neg.write_text("sigma_a = [0.1, -0.2, 0.1]\nsigma_s_prime = 1\n")
    args = [a.format(neg=neg, missing=tmp_path / "nope.toml") for a in args]
    out = tmp_path / "out.prt"
    rc = main(["bake", str(data_dir / "meshes" / "bunny.ply"), *args, "-o", str(out), "--order", "2", "--rays",
               "8", "--mode", "shadowed", "-q"])
    err = capsys.readouterr().err.strip()
    assert rc == 2, err
    assert message in err and err.startswith("prtkit: error:") and len(err.splitlines()) == 1, err
    assert not out.exists() and not list(tmp_path.glob(".out.*"))


def test_open_mesh_warns_and_bakes(tmp_path, data_dir, capsys):
    out = tmp_path / "open.prt"
    v, f, _ = sphere_mesh(1.0, 2)
    keep = f[v[f].mean(axis=1)[:, 1] < 0.8]  # cut a cap off: an open mesh
    path = tmp_path / "cut.ply"
    trimesh.Trimesh(v, keep, process=False).export(path)
    assert main(["bake", str(path), "-o", str(out), "--order", "2", "--rays", "8", "--mode", "shadowed",
                 "--subsurface", "potato", "--scale", "20", "-q"]) == 0
    err = capsys.readouterr().err
    assert "warning: object 'cut' is an open mesh" in err and out.exists()
    meta = json.loads(json.dumps(load_prt(out).metadata))
    assert meta["subsurface"]["warnings"]


def test_view_serves_a_subsurface_bake(tmp_path, data_dir):
    """`prtkit view` on a translucent bake serves the page's data (as for any bake)."""
    import subprocess
    import sys
    import urllib.request

    path = tmp_path / "v.prt"
    assert main(["bake", str(data_dir / "meshes" / "bunny.ply"), "-o", str(path), "--order", "2", "--rays", "16",
                 "--mode", "shadowed", "--subsurface", "cream", "--scale", "5", "-q"]) == 0
    proc = subprocess.Popen([sys.executable, "-m", "prtkit.cli.main", "view", str(path), "--clusters", "4",
                             "--vectors", "2"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = proc.stdout.readline()
        assert "http://127.0.0.1:" in line, (line, proc.stderr.read() if proc.poll() is not None else "")
        url = line.split("at ", 1)[1].split()[0]
        with urllib.request.urlopen(url + "data/manifest.json", timeout=30) as r:
            manifest = json.loads(r.read())
        assert manifest["nVertices"] == 1839
    finally:
        proc.send_signal(2)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()


@pytest.mark.parametrize("sub, message", [
    ('"marbel"', "object 'bunny': subsurface: unknown material 'marbel'"),
    ("{ sigma_a = -0.1, sigma_s_prime = 1 }", "object 'bunny': subsurface: sigma_a and sigma_s_prime must not be"),
])
def test_scene_file_bad_material(tmp_path, data_dir, capsys, sub, message):
    out = tmp_path / "out.prt"
    rc = main(["bake", str(_scene(tmp_path, data_dir, sub)), "-o", str(out), "--order", "2", "--rays", "8", "-q"])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and message in err and len(err.splitlines()) == 1, err
    assert not out.exists()
