"""Fixtures of the viewer tests: a small vertex bake of the real bunny, a served payload, headless Chromium.

The browser tests need node, Debian's chromium and viewer/node_modules (playwright-core, gltf-validator).
Locally they skip with the reason when one is missing; under CI=true (where .ci/run installs them) a missing
piece fails instead, so CI cannot pass by skipping.
"""

from __future__ import annotations

import json
import threading
from functools import partial
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import numpy as np
import pytest

HERE = Path(__file__).resolve().parent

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


@pytest.fixture(scope="session")
def viewer_url(payload):
    """The `prtkit view` server on a free port, serving the fixture payload."""
    from prtkit.viewer import make_server

    srv = make_server(payload)
    yield _serve(srv)
    srv.shutdown()
    srv.server_close()


@pytest.fixture(scope="session")
def static_site(bunny, probes, tmp_path_factory):
    """(url, folder): `prtkit export --web` output of the fixture, served by a plain static server."""
    from prtkit.viewer import build_payload, write_web_bundle

    _, prt, prtc = bunny
    folder = tmp_path_factory.mktemp("site")
    write_web_bundle(build_payload(prt, name="bunny.prt", probes=probes, compressed_form=prtc,
                                   show_progress=False), folder)
    handler = partial(_QuietHandler, directory=str(folder))
    srv = ThreadingHTTPServer(("127.0.0.1", 0), handler)
    yield _serve(srv), folder
    srv.shutdown()
    srv.server_close()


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
