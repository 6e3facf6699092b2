"""The interactive web viewer (three.js, WebGL2): `prtkit view` and `prtkit export --web` (docs/viewer.md).

    build_payload(data, ...) -> Payload       manifest + arrays the page downloads (payload.py)
    viewer_probes(order)                      bundled probes + analytic sky as SH + backgrounds (probes.py)
    make_server(payload, port)                the local server, with .hdr projection (server.py)
    write_web_bundle(payload, folder)         static export (bundle.py)

The page itself is TypeScript in viewer/ at the repository root, built into prtkit/viewer/static/.
"""

from .bundle import write_web_bundle
from .payload import Payload, build_payload, load_bake, unshadowed_transfer, write_payload
from .probes import analytic_sky, probe_from_bytes, probe_from_file, viewer_probes
from .server import make_server, static_dir

__all__ = ["Payload", "build_payload", "load_bake", "unshadowed_transfer", "write_payload", "analytic_sky",
           "probe_from_bytes", "probe_from_file", "viewer_probes", "make_server", "static_dir",
           "write_web_bundle"]
