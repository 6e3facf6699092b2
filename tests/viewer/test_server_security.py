"""The `prtkit view` server locked down (issue #8): Host check against DNS rebinding, same-origin + token on
uploads, an LRU of uploads, socket timeouts and a connection cap, 400 for malformed paths.

All on 127.0.0.1 with raw sockets or http.client, so each header is exactly what the test says; every loop is
bounded and every socket has a timeout.
"""

from __future__ import annotations

import http.client
import json
import re
import socket
import threading
import time

import pytest

from prtkit.viewer.payload import Payload


@pytest.fixture()
def server(payload):
    """factory(window=None, **make_server options) -> (port, srv) on a private copy of the fixture payload (its
    manifest's upload `window` replaced when given); shut down after."""
    from prtkit.viewer import make_server

    started = []

    def _make(window=None, **kw):
        # the shared fixture payload may hold the uploads of other tests' servers: leave those out
        own = Payload(manifest=dict(payload.manifest),
                      blobs={k: v for k, v in payload.blobs.items() if not k.startswith("probes/user")})
        if window is not None:          # how uploads are windowed ("auto" searches, about 1 s an upload)
            own.manifest["window"] = window
        srv = make_server(own, **kw)
        t = threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True)
        t.start()
        started.append(srv)
        return srv.server_address[1], srv

    yield _make
    for srv in started:
        srv.shutdown()
        srv.server_close()


def _request(port, method, path, headers=None, body=None, host=None, address="127.0.0.1"):
    """(status, body bytes) of one request to `address` with exactly these headers (Host defaults to
    127.0.0.1:port)."""
    c = http.client.HTTPConnection(address, port, timeout=10)
    try:
        c.putrequest(method, path, skip_host=True, skip_accept_encoding=True)
        c.putheader("Host", host if host is not None else f"127.0.0.1:{port}")
        for k, v in (headers or {}).items():
            c.putheader(k, v)
        if body is not None:
            c.putheader("Content-Length", str(len(body)))
        c.endheaders(body)
        r = c.getresponse()
        return r.status, r.read()
    finally:
        c.close()


def _token(port) -> str:
    status, html = _request(port, "GET", "/")
    assert status == 200
    m = re.search(rb'<meta name="prtkit-token" content="([^"]+)">', html)
    assert m, "index.html carries no token"
    return m.group(1).decode()


def test_only_loopback_host_names_are_answered(server):
    """DNS rebinding: a page at evil.example.com resolving to 127.0.0.1 sends Host: evil.example.com."""
    port, _ = server()
    for host in (f"127.0.0.1:{port}", f"localhost:{port}", f"[::1]:{port}"):
        assert _request(port, "GET", "/data/manifest.json", host=host)[0] == 200, host
    for host in ("evil.example.com", f"evil.example.com:{port}", f"127.0.0.1:{port + 1}", "127.0.0.1",
                 f"localhost.evil.example.com:{port}", ""):
        status, body = _request(port, "GET", "/data/manifest.json", host=host)
        assert status == 421 and b'"format"' not in body, (host, status)
    assert _request(port, "GET", "/", host="evil.example.com")[0] == 421


def test_an_explicit_bind_address_is_a_valid_host(server):
    """make_server(host=...) on another loopback address answers to that address too (and still not to others)."""
    port, _ = server(host="127.0.0.2")
    assert _request(port, "GET", "/data/manifest.json", host=f"127.0.0.2:{port}", address="127.0.0.2")[0] == 200
    assert _request(port, "GET", "/data/manifest.json", host=f"evil.example.com:{port}", address="127.0.0.2")[0] == 421


def test_uploads_need_same_origin_and_the_page_token(server, data_dir):
    port, srv = server(window="none")           # what is checked is who may upload, not the windowing
    hdr = (data_dir / "probes" / "grace_latlong_256x128.hdr").read_bytes()
    token = _token(port)
    assert token != _token(server()[0])                             # one per server
    own = f"http://127.0.0.1:{port}"
    url = "/api/probe?order=3&name=grace.hdr"
    refused = [{"Origin": "http://evil.example.com", "Content-Type": "text/plain", "X-Prtkit-Token": token},
               {"Content-Type": "text/plain", "X-Prtkit-Token": token},                      # no Origin
               {"Origin": own, "Content-Type": "text/plain"},                                # no token
               {"Origin": own, "X-Prtkit-Token": token[:-1] + ("A" if token[-1] != "A" else "B")},
               {"Origin": f"http://localhost:{port}", "X-Prtkit-Token": token}]              # other origin
    for headers in refused:
        status, body = _request(port, "POST", url, headers, hdr)
        assert status == 403 and "error" in json.loads(body), headers
    assert not any(u.startswith("probes/user") for u in srv.RequestHandlerClass.payload.blobs)
    status, body = _request(port, "POST", url, {"Origin": own, "X-Prtkit-Token": token}, hdr)
    assert status == 200 and len(json.loads(body)["sh"]) == 9
    # the same page reached as localhost has its own origin, and that works too
    status, _ = _request(port, "POST", url, {"Origin": f"http://localhost:{port}", "X-Prtkit-Token": token}, hdr,
                         host=f"localhost:{port}")
    assert status == 200


def test_uploads_are_kept_in_a_small_lru(server, data_dir):
    """Ten uploads keep the backgrounds of the last three only; the newest stays downloadable."""
    port, srv = server(keep_uploads=3, window="none")   # the background does not depend on the window
    hdr = (data_dir / "probes" / "grace_latlong_256x128.hdr").read_bytes()
    headers = {"Origin": f"http://127.0.0.1:{port}", "X-Prtkit-Token": _token(port)}
    blobs = srv.RequestHandlerClass.payload.blobs
    base = sum(len(b) for b in blobs.values())
    refs = []
    for _ in range(10):
        status, body = _request(port, "POST", "/api/probe?order=3&name=g.hdr", headers, hdr)
        assert status == 200, body
        refs.append(json.loads(body)["background"])
    assert len({r["url"] for r in refs}) == 10                                  # no url reused
    kept = sorted(u for u in blobs if u.startswith("probes/user"))
    assert kept == sorted(r["url"] for r in refs[-3:])
    size = len(blobs[refs[-1]["url"]])
    assert sum(len(b) for b in blobs.values()) - base == 3 * size
    assert _request(port, "GET", "/data/" + refs[-1]["url"])[0] == 200
    assert _request(port, "GET", "/data/" + refs[0]["url"])[0] == 404


def test_idle_connections_time_out_and_are_capped(server):
    """Idle clients are cut after the socket timeout; beyond the cap the server answers 503 at once."""
    port, _ = server(max_connections=4, timeout=0.5)
    idle = [socket.create_connection(("127.0.0.1", port), timeout=10) for _ in range(4)]
    try:
        # once the server has accepted the four (a loaded machine may take a moment), the next one gets 503
        answers = []
        deadline = time.monotonic() + 5
        while time.monotonic() < deadline:
            with socket.create_connection(("127.0.0.1", port), timeout=5) as extra:
                extra.sendall(f"GET /data/manifest.json HTTP/1.0\r\nHost: 127.0.0.1:{port}\r\n\r\n".encode())
                answers.append(extra.recv(64)[:12])
            if answers[-1] == b"HTTP/1.0 503":
                break
            time.sleep(0.05)
        assert answers[-1] == b"HTTP/1.0 503", answers
        t0 = time.monotonic()
        for s in idle:                                           # the server closes each silent client
            assert s.recv(1024) == b""
        assert time.monotonic() - t0 < 8.0
    finally:
        for s in idle:
            s.close()
    deadline = time.monotonic() + 5                              # the slots are free again
    while True:
        status, _ = _request(port, "GET", "/data/manifest.json")
        if status == 200 or time.monotonic() > deadline:
            break
        time.sleep(0.05)
    assert status == 200


def test_malformed_paths_answer_400_without_a_traceback(server, capfd):
    port, _ = server()
    for path in ("/%00", "/assets/%00x.js", "/data/%00", "/%ff%fe", "/a%0ab", "/%7f"):
        status, body = _request(port, "GET", path)
        assert status == 400 and "error" in json.loads(body), path
    assert _request(port, "HEAD", "/%00")[0] == 400
    assert _request(port, "GET", "/data/manifest.json")[0] == 200             # still serving
    err = capfd.readouterr().err
    assert "Traceback" not in err and "Error" not in err, err
