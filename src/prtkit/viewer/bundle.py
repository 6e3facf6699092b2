"""`prtkit export FILE --web DIR`: the viewer as static files that any static web host can serve.

DIR/index.html and DIR/assets/ are the built page (prtkit/viewer/static); DIR/data/ holds the payload
(docs/viewer.md). Without the local server the page projects a dropped .hdr itself (RGBE decoder in the page).
"""

from __future__ import annotations

import shutil
from pathlib import Path

from .._util import atomic_path
from ..errors import PrtkitError
from .payload import Payload, write_payload
from .server import static_dir

__all__ = ["write_web_bundle"]


def write_web_bundle(payload: Payload, folder) -> Path:
    """Write the page and `payload` under `folder`; returns the path of index.html.

    Files are written one by one through atomic renames, so no file is ever half-written; a folder that
    exists and holds something other than an earlier export is refused.

    Examples
    --------
    >>> write_web_bundle(build_payload(load_bake("bunny.prt"), probes=viewer_probes(3)), "site")  # doctest: +SKIP
    PosixPath('site/index.html')
    """
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise PrtkitError(f"{folder}: exists and is not a folder")
    if folder.is_dir() and any(folder.iterdir()) and not (folder / "index.html").is_file():
        raise PrtkitError(f"{folder}: folder is not empty and holds no earlier viewer export; pick a new one")
    if payload.manifest.get("server"):
        payload.manifest = {k: v for k, v in payload.manifest.items() if k != "server"}
    static = static_dir()
    write_payload(payload, folder / "data")
    shipped = set()
    for f in sorted(static.rglob("*")):
        if f.is_file():
            shipped.add(f.relative_to(static))
            with atomic_path(folder / f.relative_to(static)) as tmp:
                shutil.copyfile(f, tmp)
    # an earlier export's page scripts (other content hashes) are no longer referenced
    for f in (folder / "assets").glob("*"):
        if f.is_file() and f.relative_to(folder) not in shipped:
            f.unlink()
    return folder / "index.html"
