"""The local web server of `prtkit view`: the built page, the payload, and projection of dropped .hdr files.

Routes (all on 127.0.0.1 unless told otherwise):

    GET  /, /assets/*          the viewer bundle (prtkit/viewer/static, built from viewer/ by `make viewer`)
    GET  /data/manifest.json   the payload's manifest; /data/<url> its arrays
    POST /api/probe?order=N&name=F   body: a Radiance .hdr; answers the probe as JSON, or {"error": ...} (400)

A bad request gets a one-line error answer and the server keeps running. The server only talks to pages of
its own origin on the loopback interface:

- DNS rebinding: a request whose Host is not 127.0.0.1, localhost or [::1] (or the explicit address it was
  bound to) with the server's port gets 421, so a foreign name that resolves to 127.0.0.1 cannot read the data.
- Cross-site writes: POST needs the same Origin and the per-server token that index.html carries in
  ``<meta name="prtkit-token">`` (the page sends it as the ``X-Prtkit-Token`` header); a foreign page can
  neither read the token nor send the header without a CORS preflight, which this server never grants.
- Resources: uploads keep their backgrounds in an LRU of `KEEP_UPLOADS`; every connection has a socket
  timeout, and at most `MAX_CONNECTIONS` are served at once (the next ones get 503).
"""

from __future__ import annotations

import errno
import hmac
import itertools
import json
import mimetypes
import secrets
import sys
import threading
from collections import OrderedDict
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import parse_qs, unquote, urlparse

import numpy as np

from ..errors import PrtkitError
from .payload import MANIFEST, Payload

__all__ = ["STATIC", "static_dir", "make_server", "PROBE_API", "MAX_UPLOAD", "TOKEN_HEADER", "KEEP_UPLOADS",
           "MAX_CONNECTIONS", "SOCKET_TIMEOUT"]

STATIC = Path(__file__).resolve().parent / "static"
PROBE_API = "/api/probe"
#: Largest dropped file accepted (bytes).
MAX_UPLOAD = 256 << 20
#: Request header that carries the page's token on POST.
TOKEN_HEADER = "X-Prtkit-Token"
#: Dropped probes whose backgrounds the server keeps (least recently uploaded ones are dropped).
KEEP_UPLOADS = 4
#: Connections served at once; more get 503.
MAX_CONNECTIONS = 32
#: Seconds a connection may stay silent before the server closes it.
SOCKET_TIMEOUT = 20.0
_LOOPBACK = ("127.0.0.1", "localhost", "[::1]")


def static_dir() -> Path:
    """The built viewer bundle; PrtkitError if it was not built."""
    if not (STATIC / "index.html").is_file():
        raise PrtkitError(f"the viewer bundle is missing ({STATIC}); build it with `make viewer`")
    return STATIC


class _BadRequest(Exception):
    """A request that gets a one-line 4xx answer."""

    def __init__(self, code: int, message: str):
        super().__init__(message)
        self.code = code


class _Handler(BaseHTTPRequestHandler):
    server_version = "prtkit-view"
    timeout = SOCKET_TIMEOUT            # socketserver sets it on the connection: idle clients are dropped
    payload: Payload
    static: Path
    lock: threading.Lock
    token: str
    uploads: OrderedDict                # url -> None, oldest first (the LRU of dropped probes)
    keep_uploads: int
    counter: itertools.count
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

    def _check_host(self) -> str:
        """The request's Host if it names this server on the loopback interface; 421 otherwise."""
        host = self.headers.get("Host", "")
        port = self.server.server_address[1]
        names = set(_LOOPBACK)
        bound = self.server.server_address[0]
        if bound not in ("", "0.0.0.0", "::"):          # an explicit other address (make_server(host=...))
            names.add(f"[{bound}]" if ":" in bound else bound)
        if host not in {f"{h}:{port}" for h in names}:
            raise _BadRequest(421, f"Host {host!r}: this server answers only to 127.0.0.1:{port}, "
                                   f"localhost:{port} or [::1]:{port}")
        return host

    def _path(self) -> str:
        """The decoded URL path; 400 for what no file name can hold (NUL, control characters, bad UTF-8)."""
        try:
            path = unquote(urlparse(self.path).path, errors="strict")
        except (UnicodeDecodeError, ValueError):
            raise _BadRequest(400, "the URL path is not valid percent-encoded UTF-8") from None
        if any(ord(ch) < 32 or ord(ch) == 127 for ch in path):
            raise _BadRequest(400, "the URL path holds a control character")
        return path

    def _guarded(self, method):
        try:
            self._check_host()
            method()
        except _BadRequest as e:
            self._drain()
            self._json(e.code, {"error": str(e)})

    def _drain(self):
        """Read a refused request's body (up to MAX_UPLOAD), so that closing the socket does not reset the
        connection before the client has read the answer; then close it."""
        self.close_connection = True
        try:
            left = int(self.headers.get("Content-Length") or 0)
        except ValueError:
            return
        if not 0 < left <= MAX_UPLOAD:
            return
        try:
            while left > 0:
                chunk = self.rfile.read(min(left, 1 << 16))
                if not chunk:
                    break
                left -= len(chunk)
        except OSError:
            pass

    def do_HEAD(self):
        self._guarded(self._get)

    def do_GET(self):
        self._guarded(self._get)

    def do_POST(self):
        self._guarded(self._post)

    def _get(self):
        path = self._path()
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
        body = f.read_bytes()
        if f.name == "index.html":      # the page's token, readable by same-origin scripts only
            body = body.replace(b"<head>", f'<head>\n<meta name="prtkit-token" content="{self.token}">'.encode(), 1)
        return self._send(200, body, ctype)

    def _check_origin(self, host: str):
        origin = self.headers.get("Origin")
        if origin != f"http://{host}":
            raise _BadRequest(403, f"Origin {origin!r}: uploads are accepted from this server's own page only")
        if not hmac.compare_digest(self.headers.get(TOKEN_HEADER, ""), self.token):
            raise _BadRequest(403, f"missing or wrong {TOKEN_HEADER}: reload the page")

    def _post(self):
        url = urlparse(self.path)
        if url.path != PROBE_API:
            return self._json(404, {"error": f"{url.path}: not found"})
        self._check_origin(self.headers.get("Host", ""))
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

            probe = probe_from_bytes(body, name, order, window=self.payload.manifest.get("window", "auto"))
            k, ref = self._keep_background(np.asarray(probe["background"], np.float32))
            entry = {"id": f"{probe['id']}#{k}", "label": probe["label"], "sh": np.asarray(probe["sh"]).tolist(),
                     "background": ref}
            if probe.get("sunSplit"):     # the dropped probe's sun, cut out (payload_sun.py)
                entry["sunSplit"] = probe["sunSplit"]
            return self._json(200, entry)
        except (PrtkitError, ValueError) as e:
            return self._json(400, {"error": str(e)})
        except Exception as e:  # keep serving whatever one request did
            return self._json(500, {"error": f"{name}: {type(e).__name__}: {e}"})

    def _keep_background(self, background: np.ndarray) -> tuple[int, dict]:
        """(k, reference) of an upload's background; the oldest beyond `keep_uploads` leave the payload."""
        with self.lock:
            k = next(self.counter)
            url = f"probes/user{k}.bin"
            ref = self.payload.add_array(url, background)
            self.uploads[url] = None
            while len(self.uploads) > self.keep_uploads:
                old, _ = self.uploads.popitem(last=False)
                self.payload.blobs.pop(old, None)
        return k, ref


class _Server(ThreadingHTTPServer):
    """ThreadingHTTPServer with at most `max_connections` handler threads; the next connections get 503."""

    daemon_threads = True
    block_on_close = False

    def __init__(self, address, handler, max_connections: int):
        self.slots = threading.BoundedSemaphore(max_connections)
        super().__init__(address, handler)

    def process_request(self, request, client_address):
        if not self.slots.acquire(blocking=False):
            try:
                body = b'{"error": "too many connections; try again"}'
                # read what the client sent first (a quarter second at most), so that closing with unread
                # data does not reset the connection before the client has read the 503
                request.settimeout(0.25)
                try:
                    request.recv(1 << 16)
                except OSError:
                    pass
                request.sendall(b"HTTP/1.0 503 Service Unavailable\r\nContent-Type: application/json\r\n"
                                b"Content-Length: %d\r\nConnection: close\r\n\r\n%s" % (len(body), body))
            except OSError:
                pass
            self.shutdown_request(request)
            return
        try:
            super().process_request(request, client_address)
        except BaseException:
            self.slots.release()
            raise

    def process_request_thread(self, request, client_address):
        try:
            super().process_request_thread(request, client_address)
        finally:
            self.slots.release()

    def handle_error(self, request, client_address):
        # one line, not a traceback: a client that hangs up or times out is not the server's fault
        exc = sys.exc_info()[1]
        if not getattr(self.RequestHandlerClass, "quiet", True):
            print(f"prtkit view: {client_address[0]}: {type(exc).__name__}: {exc}", file=sys.stderr)


def make_server(payload: Payload, port: int | None = None, host: str = "127.0.0.1",
                quiet: bool = True, *, max_connections: int = MAX_CONNECTIONS,
                timeout: float = SOCKET_TIMEOUT, keep_uploads: int = KEEP_UPLOADS) -> ThreadingHTTPServer:
    """A threading HTTP server serving the viewer with `payload` (not started: call serve_forever()).

    Parameters
    ----------
    payload : Payload
    port : int, optional
        None or 0 picks a free port. A port in use raises PrtkitError.
    host : str
        The address to bind (default the loopback interface only).
    quiet : bool
        No log line per request.
    max_connections : int
        Connections served at once; more are answered 503 and closed.
    timeout : float
        Socket timeout of every connection, in seconds.
    keep_uploads : int
        Dropped probes whose backgrounds stay downloadable (an LRU).

    Examples
    --------
    >>> srv = make_server(payload)                        # doctest: +SKIP
    >>> url = f"http://127.0.0.1:{srv.server_address[1]}/"  # doctest: +SKIP
    """
    static = static_dir()
    if port is not None and not 0 <= int(port) <= 65535:
        raise PrtkitError(f"--port must be 0..65535, got {port}")
    handler = type("PrtkitViewHandler", (_Handler,), {
        "payload": payload, "static": static, "lock": threading.Lock(), "quiet": quiet,
        "token": secrets.token_urlsafe(24), "uploads": OrderedDict(), "keep_uploads": max(1, int(keep_uploads)),
        "counter": itertools.count(), "timeout": float(timeout)})
    try:
        srv = _Server((host, int(port or 0)), handler, max(1, int(max_connections)))
    except OSError as e:
        if e.errno in (errno.EADDRINUSE, errno.EACCES):
            why = "already in use" if e.errno == errno.EADDRINUSE else "not allowed"
            raise PrtkitError(f"port {port} on {host} is {why}; pick another with --port, "
                              "or leave --port out to get a free one") from None
        raise PrtkitError(f"cannot listen on {host}:{port}: {e.strerror}") from None
    return srv
