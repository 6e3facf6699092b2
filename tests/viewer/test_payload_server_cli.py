"""Payload layout, the local server and the `view` / `export` commands (no browser needed)."""

from __future__ import annotations

import json
import queue
import socket
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from dataclasses import replace

import numpy as np
import pytest

from prtkit.cli.main import main as prtkit_main
from prtkit.errors import PrtkitError


def test_unshadowed_transfer_is_lambertian_irradiance(bunny):
    """T . L = (albedo / pi) E(n), with E from prtkit.sh.irradiance_from_radiance; constant sky -> albedo."""
    from prtkit.sh import eval_sh, irradiance_from_radiance, project_function
    from prtkit.viewer.payload import unshadowed_transfer

    _, prt, _ = bunny
    T = unshadowed_transfer(prt.normals, prt.albedo, 3, 3, True)
    rng = np.random.default_rng(1)
    L = rng.normal(size=(9, 3))
    got = np.einsum("pci,ic->pc", T, L)
    E = eval_sh(prt.normals.astype(np.float64), 3) @ irradiance_from_radiance(L)
    np.testing.assert_allclose(got, prt.albedo * E / np.pi, rtol=1e-5, atol=1e-6)
    white = project_function(lambda d: np.ones((len(d), 3)), 3)
    np.testing.assert_allclose(np.einsum("pci,ic->pc", T, white), prt.albedo, rtol=1e-5)
    mono = unshadowed_transfer(prt.normals, prt.albedo, 3, 1, False)        # albedo kept apart
    assert mono.shape == (len(prt.normals), 1, 9)
    np.testing.assert_allclose(np.einsum("pi,ic->pc", mono[:, 0], white), 1.0, rtol=1e-5)


def test_full_set_packing_is_channel_major_rgba(bunny):
    from prtkit.viewer.payload import pack_full

    _, prt, _ = bunny
    packed = pack_full(prt.transfer)
    n = len(prt.transfer)
    assert packed.shape == (n, 28) and packed.dtype == np.float32            # 27 floats -> 7 RGBA texels
    np.testing.assert_array_equal(packed[:, 9 + 4], prt.transfer[:, 1, 4])  # channel 1, coefficient 4
    assert np.all(packed[:, 27] == 0)


def test_payload_manifest_and_arrays(payload, bunny):
    _, prt, prtc = bunny
    m = payload.manifest
    assert m["format"] == "prtkit.view" and m["order"] == 3 and m["nVertices"] == len(prt.mesh_vertices)
    ids = [s["id"] for s in m["sets"]]
    assert ids == ["unshadowed", "total", "bounce0", "bounce1", "compressed"]
    assert m["defaultSet"] == "compressed"
    for ref in list(m["geometry"].values()) + [s["transfer"] for s in m["sets"] if s["kind"] == "full"]:
        size = np.dtype(ref["dtype"]).itemsize * int(np.prod(ref["shape"]))
        assert len(payload.blobs[ref["url"]]) == size, ref
    comp = m["sets"][-1]
    table = np.frombuffer(payload.blobs[comp["basis"]["url"]], np.float32).reshape(comp["basis"]["shape"])
    np.testing.assert_array_equal(table[:, 0], prtc.means)
    np.testing.assert_array_equal(table[:, 1:], prtc.basis)
    b = m["bounds"]
    np.testing.assert_allclose(b["center"], (prt.mesh_vertices.min(0) + prt.mesh_vertices.max(0)) / 2, rtol=1e-6)


def test_payload_refuses_what_the_page_cannot_draw(bunny, probes):
    from prtkit.viewer import build_payload

    _, prt, prtc = bunny
    with pytest.raises(PrtkitError, match="points do not map onto the mesh"):
        build_payload(replace(prt, sample_kind="points"), name="p.prt", probes=probes, compress=False)
    with pytest.raises(PrtkitError, match="no mesh"):
        build_payload(replace(prt, mesh_faces=None, mesh_vertices=None), name="m.prt", probes=probes)
    with pytest.raises(PrtkitError, match="at least one lighting probe"):
        build_payload(prt, name="n.prt", probes=[], compress=False)
    p = build_payload(prtc, name="b.prtc", probes=probes)          # a .prtc shows compressed + unshadowed
    assert [s["id"] for s in p.manifest["sets"]] == ["unshadowed", "compressed"]


def _get(url: str):
    try:
        with urllib.request.urlopen(url, timeout=10) as r:
            return r.status, r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.read()


def test_server_routes_and_bad_requests(viewer_url, payload):
    status, body = _get(viewer_url + "data/manifest.json")
    assert status == 200 and json.loads(body)["name"] == "bunny.prt"
    url = payload.manifest["geometry"]["positions"]["url"]
    assert _get(viewer_url + "data/" + url) == (200, payload.blobs[url])
    assert _get(viewer_url)[0] == 200 and b"prtkit viewer" in _get(viewer_url)[1]
    assert _get(viewer_url + "data/nothing.bin")[0] == 404
    assert _get(viewer_url + "../../../../etc/passwd")[0] == 404
    assert _get(viewer_url + "assets/%2e%2e/%2e%2e/server.py")[0] == 404
    import re

    token = re.search(rb'name="prtkit-token" content="([^"]+)"', _get(viewer_url)[1]).group(1).decode()
    req = urllib.request.Request(viewer_url + "api/probe?order=3&name=cat.png", data=b"\x89PNG\r\n\x1a\n....",
                                 method="POST", headers={"Origin": viewer_url.rstrip("/"), "X-Prtkit-Token": token})
    try:
        urllib.request.urlopen(req, timeout=10)
        raise AssertionError("a PNG was accepted as a probe")
    except urllib.error.HTTPError as e:
        assert e.code == 400 and "cat.png: not a Radiance .hdr" in json.loads(e.read())["error"]
    assert _get(viewer_url + "data/manifest.json")[0] == 200       # still serving


def _post_probe(srv, hdr) -> np.ndarray:
    """The SH the server answers for the dropped file `hdr` (order 3), then the server is stopped."""
    import re

    threading.Thread(target=srv.serve_forever, daemon=True).start()
    try:
        url = f"http://127.0.0.1:{srv.server_address[1]}/"
        token = re.search(rb'name="prtkit-token" content="([^"]+)"', _get(url)[1]).group(1).decode()
        req = urllib.request.Request(url + "api/probe?order=3&name=u.hdr", data=hdr.read_bytes(), method="POST",
                                     headers={"Origin": url.rstrip("/"), "X-Prtkit-Token": token})
        with urllib.request.urlopen(req, timeout=30) as r:
            return np.array(json.loads(r.read())["sh"])
    finally:
        srv.shutdown()
        srv.server_close()


def test_server_windows_a_dropped_probe_as_the_manifest_says(payload, data_dir):
    """`prtkit view --window W` reaches the server's projection of a dropped .hdr (manifest["window"])."""
    from prtkit.lighting.relighting import relighting_coeffs
    from prtkit.viewer import make_server

    hdr = data_dir / "probes" / "uffizi_latlong_256x128.hdr"
    got, before = {}, payload.manifest.get("window")
    try:
        for window in ("auto", "none"):
            payload.manifest["window"] = window
            got[window] = _post_probe(make_server(payload), hdr)
    finally:
        payload.manifest["window"] = before
    for window in ("auto", "none"):
        assert np.allclose(got[window], relighting_coeffs(hdr, 3, window), atol=1e-6), window
    assert np.abs(got["auto"] - got["none"]).max() > 0.05 * np.abs(got["none"][0]).max()


def test_port_in_use_is_a_clear_error(payload, bunny, capsys):
    """The API and `prtkit view --port` (before any compression) name the busy port; exit 2."""
    from prtkit.viewer import make_server

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen(1)
        port = s.getsockname()[1]
        with pytest.raises(PrtkitError, match=f"port {port} on 127.0.0.1 is already in use"):
            make_server(payload, port=port)
        assert prtkit_main(["view", str(bunny[0]), "--port", str(port)]) == 2
        err = capsys.readouterr().err
        assert err.startswith(f"prtkit: error: port {port} on 127.0.0.1 is already in use") and err.count("\n") == 1


def test_cli_bad_input_exits_2_with_one_line(tmp_path, capsys, bunny):
    path, _, _ = bunny
    corrupt = tmp_path / "broken.prt"
    corrupt.write_bytes(b"PK\x03\x04 garbage")
    other = tmp_path / "mesh.obj"
    other.write_text("v 0 0 0\n")
    for args, expect in [(["view", str(tmp_path / "nope.prt")], "no such file"),
                         (["view", str(corrupt)], "broken.prt"),
                         (["export", str(other), "--web", str(tmp_path / "w")], "mesh.obj"),
                         (["export", str(path)], "nothing to export"),
                         (["export", str(path), "--threejs-probe", str(tmp_path / "p.json"), "--lighting", "mars"],
                          "--lighting 'mars'")]:
        assert prtkit_main(args) == 2, args
        err = capsys.readouterr().err
        assert err.startswith("prtkit: error: ") and expect in err and err.count("\n") == 1, err
    assert not (tmp_path / "w").exists() and not (tmp_path / "p.json").exists()


def test_cli_export_writes_everything(tmp_path, bunny, data_dir):
    path, prt, _ = bunny
    out = tmp_path / "out"
    args = ["export", str(path), "--web", str(out / "site"), "--gltf", str(out / "b.glb"),
            "--lighting", str(data_dir / "probes" / "uffizi_latlong_256x128.hdr"),
            "--threejs-probe", str(out / "three.json"), "--gltf-ibl", str(out / "ibl.json"),
            "--unity-sh", str(out / "unity.json"), "--filament-sh", str(out / "sh.txt"),
            "--shaders", str(out / "shaders"), "--clusters", "8", "--vectors", "4"]
    assert prtkit_main(args) == 0
    site = out / "site"
    assert (site / "index.html").is_file() and any((site / "assets").glob("*.js"))
    manifest = json.loads((site / "data" / "manifest.json").read_text())
    assert "server" not in manifest and manifest["nVertices"] == len(prt.mesh_vertices)
    for f in ("b.glb", "three.json", "ibl.json", "unity.json", "sh.txt", "shaders/prt_cpca.hlsl",
              "shaders/prt_cpca.vert.glsl"):
        assert (out / f).is_file(), f
    assert (out / "b.glb").read_bytes()[:4] == b"glTF"
    # a second export into the same site folder is allowed; into a foreign non-empty folder it is not
    assert prtkit_main(["export", str(path), "--web", str(site), "--clusters", "8", "--vectors", "4"]) == 0
    assert prtkit_main(["export", str(path), "--web", str(out / "shaders")]) == 2


def _get_when_up(url: str, deadline: float):
    """`_get(url)`, retried while the server does not answer (refused, or a read timed out on a loaded machine)
    until `deadline` (time.time())."""
    while True:
        try:
            return _get(url)
        except (urllib.error.URLError, OSError):
            if time.time() > deadline:
                raise
            time.sleep(0.2)


def test_cli_view_serves_until_stopped(bunny):
    """`prtkit view` prints the URL on one line, serves the page and the data, and stops on SIGINT.

    Every wait is on a condition with a generous deadline (a cold start compresses the bake first, and a
    loaded 2-core machine is slow): the URL line, the first answer, the exit after SIGINT."""
    path, _, _ = bunny
    proc = subprocess.Popen([sys.executable, "-m", "prtkit.cli.main", "view", str(path), "--clusters", "8",
                             "--vectors", "4"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    lines, err = queue.Queue(), []
    threading.Thread(target=lambda: [lines.put(x) for x in iter(proc.stdout.readline, "")] + [lines.put("")],
                     daemon=True).start()
    threading.Thread(target=lambda: err.extend(iter(proc.stderr.readline, "")), daemon=True).start()  # never fills
    try:
        try:
            line = lines.get(timeout=300)
        except queue.Empty:
            line = "(no line within 300 s)"
        assert "http://127.0.0.1:" in line, (line, "".join(err))
        url = line.split("at ", 1)[1].split()[0]
        status, body = _get_when_up(url + "data/manifest.json", time.time() + 120)
        assert status == 200 and json.loads(body)["server"]["probeApi"] == "/api/probe"
    finally:
        proc.send_signal(2)
        try:
            proc.wait(timeout=120)  # generous: interpreter shutdown is slow on a loaded 2-core machine
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    assert proc.returncode in (0, 130), "".join(err)
