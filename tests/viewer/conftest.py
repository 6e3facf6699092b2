"""Fixtures of the viewer tests: a small vertex bake of the real bunny, a served payload, headless Chromium.

The browser tests need node, Debian's chromium and viewer/node_modules (playwright-core, gltf-validator).
Locally they skip with the reason when one is missing; under CI=true (where .ci/run installs them) a missing
piece fails instead, so CI cannot pass by skipping.
"""

from __future__ import annotations

import contextlib
import json
import os
import subprocess
import threading
from functools import partial
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import numpy as np
import pytest

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]

# The browser_tools and run_node fixtures live in tests/conftest.py (shared with tests/export), as does the
# CI=true rule: without the tools these tests skip locally and fail in CI.


@pytest.fixture(scope="session")
def drive(run_node, tmp_path_factory):
    """drive(spec) -> {results, console, pageErrors, failedRequests}: run steps in headless Chromium."""
    folder = tmp_path_factory.mktemp("drive")
    counter = iter(range(10_000))

    def _drive(spec: dict) -> dict:
        k = next(counter)
        spec_path, out_path = folder / f"spec{k}.json", folder / f"out{k}.json"
        spec_path.write_text(json.dumps(spec))
        r = run_node(HERE / "drive.mjs", spec_path, out_path)
        if not out_path.exists():
            raise AssertionError(f"drive.mjs failed (exit {r.returncode}): {r.stderr[-3000:]}")
        out = json.loads(out_path.read_text())
        if r.returncode != 0:
            raise AssertionError(f"drive.mjs failed (exit {r.returncode}): {r.stderr[-3000:]}\n{out}")
        return out

    return _drive


def _page_errors(out: dict) -> list[str]:
    """Console errors and uncaught exceptions of a drive() run."""
    return [c["text"] for c in out["console"] if c["type"] == "error"] + out["pageErrors"] + out["failedRequests"]


def make_bunny_prt(mesh_path: Path):
    """A 3-channel order-3 vertex bake of the real bunny with two bounce parts.

    Bounce 0 is the diffuse unshadowed transfer darkened towards the feet (a stand-in for self-shadowing),
    bounce 1 a fainter copy; the viewer only relays whatever transfer it is given, and the CPU renderer of
    the same data is the reference.
    """
    import trimesh

    from prtkit.io.prtfile import PRTData
    from prtkit.viewer.payload import unshadowed_transfer

    m = trimesh.load(mesh_path, process=False)
    v = np.asarray(m.vertices, np.float32)
    f = np.asarray(m.faces, np.int32)
    n = np.asarray(m.vertex_normals, np.float32)
    albedo = np.tile(np.array([0.8, 0.6, 0.4], np.float32), (len(v), 1))
    T = unshadowed_transfer(n, albedo, 3, 3, True)
    y = (v[:, 1] - v[:, 1].min()) / np.ptp(v[:, 1])
    b0 = T * (0.35 + 0.65 * y)[:, None, None]
    b1 = T * (0.15 * (1 - y))[:, None, None]
    return PRTData(transfer=(b0 + b1).astype(np.float32), order=3, sample_kind="vertices", positions=v,
                   normals=n, albedo=albedo, albedo_applied=True, bounces=np.stack([b0, b1]).astype(np.float32),
                   mesh_vertices=v, mesh_faces=f, metadata={"mode": "interreflected", "source": "test fixture"})


def make_glossy_bunny(mesh_path: Path, brdf, rays: int = 256, bounces: int = 0, albedo=(0.6, 0.45, 0.3),
                      floor_divisions: int = 6):
    """A matrix bake (prtkit.bake.matrix, order 3 -> 6) of the bunny mesh scaled to unit height on a 2.5-wide
    Lambertian floor, the bunny shaded with `brdf`: shadowed (bounces 0) or with `bounces` bounces. Shared by
    tests/viewer/test_glossy_browser.py, benchmarks/glossy_viewer_bench.py and docs/gallery/make_glossy_viewer.py."""
    import trimesh

    from prtkit.bake.matrix import bake_matrices
    from prtkit.scene import Scene, object_from_arrays
    from prtkit.scene.shapes import plane_mesh

    m = trimesh.load(mesh_path, process=False)
    v = np.asarray(m.vertices, np.float64)
    v = (v - v.mean(0)) / np.ptp(v[:, 1])
    v[:, 1] -= v[:, 1].min()
    bunny = object_from_arrays("bunny", v, np.asarray(m.faces), albedo=albedo)
    bunny.brdf = brdf
    fv, ff = plane_mesh(2.5, floor_divisions)[:2]
    floor = object_from_arrays("floor", fv, ff, albedo=(0.3, 0.4, 0.6))
    mode = "interreflected" if bounces else "shadowed"
    extra = {"bounces": bounces, "bounce_rays": 128} if bounces else {}
    return bake_matrices(Scene([bunny, floor]), mode=mode, order=3, order_out=6, rays=rays, progress=False, **extra)


@pytest.fixture(scope="session")
def glossy_bunny_maker():
    """make_glossy_bunny (above), for the tests."""
    return make_glossy_bunny


@pytest.fixture(scope="session")
def bunny(data_dir, tmp_path_factory):
    """(prt_path, PRTData, PRTCData): the fixture bake and its CPCA compression (16 clusters, 4 vectors,
    int16 weights: the page binds them as normalised shorts)."""
    from prtkit.compress import compress
    from prtkit.io.prtfile import save_prt

    prt = make_bunny_prt(data_dir / "meshes" / "bunny.ply")
    path = save_prt(tmp_path_factory.mktemp("bake") / "bunny.prt", prt)
    prtc = compress(prt, clusters=16, vectors=4, mode="static", weights="int16", show_progress=False)
    return path, prt, prtc


@pytest.fixture(scope="session")
def probes(data_dir, bunny):
    from prtkit.viewer.probes import analytic_sky, probe_from_file

    return [probe_from_file(data_dir / "probes" / "uffizi_latlong_256x128.hdr", 3, "uffizi", "uffizi"),
            analytic_sky(3)]


@pytest.fixture(scope="session")
def payload(bunny, probes):
    from prtkit.viewer import build_payload
    from prtkit.viewer.server import PROBE_API

    _, prt, prtc = bunny
    return build_payload(prt, name="bunny.prt", probes=probes, compressed_form=prtc, server_api=PROBE_API,
                         show_progress=False)


def _serve(srv):
    t = threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.1}, daemon=True)
    t.start()
    return f"http://127.0.0.1:{srv.server_address[1]}/"


@contextlib.contextmanager
def served(payload):
    """The `prtkit view` server on a free port for `payload`, shut down on exit; yields its URL."""
    from prtkit.viewer import make_server

    srv = make_server(payload)
    try:
        yield _serve(srv)
    finally:
        srv.shutdown()
        srv.server_close()


@pytest.fixture(scope="session")
def viewer_url(payload):
    """The `prtkit view` server on a free port, serving the fixture payload."""
    from prtkit.viewer import make_server

    srv = make_server(payload)
    yield _serve(srv)
    srv.shutdown()
    srv.server_close()


def _static_site(bunny, probes, tmp_path_factory, window: str):
    from prtkit.viewer import build_payload, write_web_bundle

    _, prt, prtc = bunny
    folder = tmp_path_factory.mktemp("site")
    write_web_bundle(build_payload(prt, name="bunny.prt", probes=probes, compressed_form=prtc,
                                   show_progress=False, window=window), folder)
    handler = partial(_QuietHandler, directory=str(folder))
    srv = ThreadingHTTPServer(("127.0.0.1", 0), handler)
    yield _serve(srv), folder
    srv.shutdown()
    srv.server_close()


@pytest.fixture(scope="session")
def static_site(bunny, probes, tmp_path_factory):
    """(url, folder): `prtkit export --web` output of the fixture, served by a plain static server."""
    yield from _static_site(bunny, probes, tmp_path_factory, "auto")


@pytest.fixture(scope="session")
def static_site_unwindowed(bunny, probes, tmp_path_factory):
    """The same site exported with `--window none`: a dropped .hdr is projected without a window."""
    yield from _static_site(bunny, probes, tmp_path_factory, "none")


class _QuietHandler(SimpleHTTPRequestHandler):
    def log_message(self, fmt, *args):
        pass


def _decode_linear(res: dict) -> tuple[np.ndarray, np.ndarray]:
    """(rgb (H, W, 3), alpha (H, W)) float32 from the page's readLinear(), row 0 at the top."""
    import base64

    buf = np.frombuffer(base64.b64decode(res["base64"]), dtype=np.float32)
    img = buf.reshape(res["height"], res["width"], 4)[::-1]
    return img[..., :3], img[..., 3]


@pytest.fixture(scope="session")
def page_errors():
    """page_errors(out) -> console errors, uncaught exceptions and failed requests of a drive() run."""
    return _page_errors


@pytest.fixture(scope="session")
def decode_linear():
    """decode_linear(readLinear result) -> (rgb (H, W, 3), alpha (H, W)), row 0 at the top."""
    return _decode_linear


@pytest.fixture(scope="session")
def node_script(run_node):
    """node_script(name, *args) -> CompletedProcess of `node tests/viewer/<name> args...`."""
    return lambda name, *args: run_node(HERE / name, *args)


@pytest.fixture(scope="session")
def spot_texels(data_dir):
    """(PRTData, PRTCData): a real shadowed texel bake (prtkit.bake) of Spot at 64 x 64 texels, order 3."""
    from prtkit.bake import bake
    from prtkit.compress import compress

    prt = bake(data_dir / "meshes" / "spot_triangulated.obj", order=3, rays=64, mode="shadowed",
               texels=(64, 64), progress=False)
    return prt, compress(prt, clusters=16, vectors=4, mode="static", weights="int16", show_progress=False)


@pytest.fixture(scope="session")
def texel_viewer_url(spot_texels, probes):
    from prtkit.viewer import build_payload, make_server

    prt, prtc = spot_texels
    srv = make_server(build_payload(prt, name="spot.prt", probes=probes, compressed_form=prtc,
                                    show_progress=False))
    yield _serve(srv)
    srv.shutdown()
    srv.server_close()


# ---- references: prtkit's CPU renderer at the page's camera --------------------------------------------------

def _orbit_camera(prt, width: int = 240, height: int = 180):
    """prtkit render's default orbit camera (azimuth 30, elevation 20, fov 35) around the bake's mesh."""
    from prtkit.render.camera import orbit

    v = prt.mesh_vertices
    return orbit(30.0, 20.0, bounds=np.stack([v.min(0), v.max(0)]), fov=35.0, width=width, height=height)


def _cpu_image(prt, radiance, cam):
    """(rgb, alpha) of `prtkit render`'s ray caster for per-vertex exit radiance at camera `cam`."""
    from prtkit.render.renderer import View

    view = View(prt, cam, spp=1)
    return view.shade(radiance), view.alpha


def _rel_mad(page_rgb, page_alpha, ref_rgb, ref_alpha) -> tuple[float, int]:
    """Mean absolute difference over the object's pixels, relative to the reference's mean there.

    Object pixels: covered in both images and not on the silhouette (1-pixel erosion), where the
    rasteriser's and the ray caster's coverage rules may disagree.
    """
    from scipy.ndimage import binary_erosion

    mask = binary_erosion((page_alpha > 0.5) & (ref_alpha > 0.5))
    d = np.abs(page_rgb[mask] - ref_rgb[mask]).mean()
    return float(d / np.abs(ref_rgb[mask]).mean()), int(mask.sum())


@pytest.fixture(scope="session")
def cpu_ref():
    """camera(prt, w, h), image(prt, radiance, cam) -> (rgb, alpha), rel_mad(page rgb, alpha, ref rgb, alpha)."""
    from types import SimpleNamespace

    return SimpleNamespace(camera=_orbit_camera, image=_cpu_image, rel_mad=_rel_mad)


# ---- the volume mode's moving object (test_volume_view.py, test_prv_view.py) -------------------------------------

class _ObjectOnly:
    """The placed object alone, as a vertex bake for the renderer's View."""

    sample_kind = "vertices"

    def __init__(self, world, faces):
        self.mesh_vertices = np.asarray(world, np.float32)
        self.mesh_faces = np.asarray(faces, np.int32)
        self.n_samples = len(world)


class MovingObjectCheck:
    """The volume mode's object on the page and its CPU reference, seen from `offset` beyond its centre.

    `read(centre, R, extra)` is a drive() step that places the object (hiding the scene) under the analytic sky
    and reads the linear frame back; `reference(obj, volume, light, centre, R)` is `prtkit render --object`'s
    shading of the same placement (prtkit.render.dynamic.object_exit_radiance, shaded by the ray caster).
    """

    def __init__(self, offset, scale: float, width: int, height: int):
        self.offset, self.scale, self.width, self.height = np.asarray(offset, float), scale, width, height

    def camera(self, centre):
        from prtkit.render.camera import look_at

        c = np.asarray(centre, float)
        return look_at(c + self.offset, c, fov=35.0, width=self.width, height=self.height)

    def reference(self, obj, volume, light, centre, R=None):
        from prtkit.render.dynamic import object_exit_radiance, place_object
        from prtkit.render.renderer import View

        world, R = place_object(obj, centre, self.scale, R)
        rad = object_exit_radiance(obj, volume, light, centre, R, world)
        view = View(_ObjectOnly(world, obj.mesh_faces), self.camera(centre), spp=1)
        return view.shade(rad), view.alpha

    def read(self, centre, R=None, extra: str = "") -> dict:
        cam = self.camera(centre)
        rot = "" if R is None else f"m.setRotation({json.dumps(np.asarray(R, float).reshape(-1).tolist())});"
        return {"eval": f"""
const v = window.prtViewer.viewer, m = window.prtViewer.volume;
v.bgMesh.visible = false; v.prtMesh.visible = false;
await v.setProbe('sky');
{rot}
m.setPosition({list(centre)});
{extra}
v.setCamera({cam.eye.tolist()}, {cam.target.tolist()}, {cam.up.tolist()}, {cam.fov});
return v.readLinear({self.width}, {self.height});"""}


@pytest.fixture(scope="session")
def moving_object():
    """MovingObjectCheck(offset, scale, width, height) (above)."""
    return MovingObjectCheck


# ---- three-prt (js/three-prt): the npm package, its example page and a harness page ---------------------------

THREE_PRT = REPO / "js" / "three-prt"


def _ci() -> bool:
    return os.environ.get("CI", "").lower() == "true"


@pytest.fixture(scope="session")
def three_prt_dist(browser_tools):
    """js/three-prt built with `npm run build` (dist/); needs js/three-prt/node_modules (make browser-deps)."""
    if not (THREE_PRT / "node_modules" / "three").is_dir() or not (THREE_PRT / "node_modules" / "typescript").is_dir():
        why = "js/three-prt/node_modules is missing (cd js/three-prt && npm ci, or make browser-deps)"
        if _ci():
            pytest.fail(f"three-prt tests must run in CI, but {why}")
        pytest.skip(why)
    r = subprocess.run(["npm", "run", "build"], cwd=THREE_PRT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, f"npm run build failed in js/three-prt:\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}"
    return THREE_PRT / "dist"


class _MappedHandler(SimpleHTTPRequestHandler):
    """Static files from several folders: the longest URL prefix in `mounts` that matches wins."""

    mounts: dict[str, Path] = {}

    def translate_path(self, path):
        from urllib.parse import unquote, urlparse

        p = unquote(urlparse(path).path)
        for prefix in sorted(self.mounts, key=len, reverse=True):
            if p.startswith(prefix):
                root = self.mounts[prefix].resolve()
                f = (root / p[len(prefix):]).resolve()
                return str(f) if f == root or root in f.parents else str(root / "__outside__")
        return str(Path("/nonexistent"))

    def log_message(self, fmt, *args):
        pass


@pytest.fixture(scope="session")
def serve_three_prt(three_prt_dist):
    """serve(data_dir, three_dir=None) -> base URL: js/three-prt at /, tests/viewer/harness at /harness/, the
    folder `data_dir` at /data/, and optionally another three.js install at /node_modules/three/."""
    servers = []

    def _serve_mounts(data_dir: Path, three_dir: Path | None = None) -> str:
        mounts = {"/": THREE_PRT, "/harness/": HERE / "harness", "/data/": Path(data_dir)}
        if three_dir is not None:
            mounts["/node_modules/three/"] = Path(three_dir)
        handler = type("Mapped", (_MappedHandler,), {"mounts": mounts})
        srv = ThreadingHTTPServer(("127.0.0.1", 0), handler)
        servers.append(srv)
        return _serve(srv)

    yield _serve_mounts
    for srv in servers:
        srv.shutdown()
        srv.server_close()


@pytest.fixture(scope="session")
def previous_three(tmp_path_factory, three_prt_dist):
    """three.js 0.186.1 (the release before the viewer's pinned 0.187.0), from the npm registry into a
    temporary folder."""
    folder = tmp_path_factory.mktemp("three-0.186.1")
    r = subprocess.run(["npm", "install", "--no-audit", "--no-fund", "--no-package-lock", "--prefer-offline",
                        "--prefix", str(folder),
                        "three@0.186.1"], capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        pytest.fail(f"npm install three@0.186.1 failed (the npm registry must be reachable):\n{r.stderr[-2000:]}")
    return folder / "node_modules" / "three"
