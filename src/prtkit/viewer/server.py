"""The local web server of `prtkit view`: the built page, the payload, and projection of dropped .hdr files.

Routes (all on 127.0.0.1 unless told otherwise):

    GET  /, /assets/*          the viewer bundle (prtkit/viewer/static, built from viewer/ by `make viewer`)
    GET  /data/manifest.json   the payload's manifest; /data/<url> its arrays
    POST /api/probe?order=N&name=F   body: a Radiance .hdr; answers the probe as JSON, or {"error": ...} (400)

A bad request gets a one-line error answer and the server keeps running.
"""

from __future__ import annotations

import errno
import json
import mimetypes
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import parse_qs, unquote, urlparse

import numpy as np

from ..errors import PrtkitError
from .payload import MANIFEST, Payload

__all__ = ["STATIC", "static_dir", "make_server", "PROBE_API", "MAX_UPLOAD"]

STATIC = Path(__file__).resolve().parent / "static"
PROBE_API = "/api/probe"
#: Largest dropped file accepted (bytes).
MAX_UPLOAD = 256 << 20


def static_dir() -> Path:
    """The built viewer bundle; PrtkitError if it was not built."""
    if not (STATIC / "index.html").is_file():
        raise PrtkitError(f"the viewer bundle is missing ({STATIC}); build it with `make viewer`")
    return STATIC


class _Handler(BaseHTTPRequestHandler):
    server_version = "prtkit-view"
    payload: Payload
    static: Path
    lock: threading.Lock
    quiet = True

    def log_message(self, fmt, *args):  # one line per request only when asked
        if not self.quiet:
            super().log_message(fmt, *args)

    def _send(self, code: int, body: bytes, ctype: str):
        self.send_response(code)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(body)

    def _json(self, code: int, obj):
        self._send(code, json.dumps(obj).encode("utf-8"), "application/json")

    def do_HEAD(self):
        self.do_GET()

    def do_GET(self):
        path = unquote(urlparse(self.path).path)
        if path.startswith("/data/"):
            url = path[len("/data/"):]
            if url == MANIFEST:
                return self._send(200, self.payload.manifest_bytes(), "application/json")
            with self.lock:
                blob = self.payload.blobs.get(url)
            if blob is None:
                return self._json(404, {"error": f"{url}: not in this payload"})
            return self._send(200, blob, "application/octet-stream")
        rel = "index.html" if path in ("", "/") else path.lstrip("/")
        f = (self.static / rel).resolve()
        if self.static not in f.parents or not f.is_file():
            return self._json(404, {"error": f"{path}: not found"})
        ctype = mimetypes.guess_type(f.name)[0] or "application/octet-stream"
        if f.suffix == ".js":
            ctype = "text/javascript"
        return self._send(200, f.read_bytes(), ctype)

    def do_POST(self):
        url = urlparse(self.path)
        if url.path != PROBE_API:
            return self._json(404, {"error": f"{url.path}: not found"})
        q = parse_qs(url.query)
        name = q.get("name", ["dropped.hdr"])[0]
        try:
            order = int(q.get("order", [self.payload.manifest["order"]])[0])
            length = int(self.headers.get("Content-Length", "0"))
            if length <= 0:
                raise PrtkitError(f"{name}: empty upload")
            if length > MAX_UPLOAD:
                raise PrtkitError(f"{name}: {length} bytes is more than the {MAX_UPLOAD >> 20} MiB accepted")
            body = self.rfile.read(length)
            from .probes import probe_from_bytes

            probe = probe_from_bytes(body, name, order)
            with self.lock:
                k = sum(1 for u in self.payload.blobs if u.startswith("probes/user"))
                ref = self.payload.add_array(f"probes/user{k}.bin", np.asarray(probe["background"], np.float32))
            entry = {"id": f"{probe['id']}#{k}", "label": probe["label"],
                     "sh": np.asarray(probe["sh"]).tolist(), "background": ref}
            return self._json(200, entry)
        except (PrtkitError, ValueError) as e:
            return self._json(400, {"error": str(e)})
        except Exception as e:  # keep serving whatever one request did
            return self._json(500, {"error": f"{name}: {type(e).__name__}: {e}"})


def make_server(payload: Payload, port: int | None = None, host: str = "127.0.0.1",
                quiet: bool = True) -> ThreadingHTTPServer:
    """A ThreadingHTTPServer serving the viewer with `payload` (not started: call serve_forever()).

    Parameters
    ----------
    payload : Payload
    port : int, optional
        None or 0 picks a free port. A port in use raises PrtkitError.
    host : str
        The address to bind (default the loopback interface only).

    Examples
    --------
    >>> srv = make_server(payload)                        # doctest: +SKIP
    >>> url = f"http://127.0.0.1:{srv.server_address[1]}/"  # doctest: +SKIP
    """
    static = static_dir()
    if port is not None and not 0 <= int(port) <= 65535:
        raise PrtkitError(f"--port must be 0..65535, got {port}")
    handler = type("PrtkitViewHandler", (_Handler,), {
        "payload": payload, "static": static, "lock": threading.Lock(), "quiet": quiet})
    try:
        srv = ThreadingHTTPServer((host, int(port or 0)), handler)
    except OSError as e:
        if e.errno in (errno.EADDRINUSE, errno.EACCES):
            why = "already in use" if e.errno == errno.EADDRINUSE else "not allowed"
            raise PrtkitError(f"port {port} on {host} is {why}; pick another with --port, "
                              "or leave --port out to get a free one") from None
        raise PrtkitError(f"cannot listen on {host}:{port}: {e.strerror}") from None
    srv.daemon_threads = True
    return srv
