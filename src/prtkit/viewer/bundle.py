"""`prtkit export FILE --web DIR`: the viewer as static files that any static web host can serve.

DIR/index.html and DIR/assets/ are the built page (prtkit/viewer/static); DIR/data/ holds the payload
(docs/viewer.md). Without the local server the page projects a dropped .hdr itself (RGBE decoder in the page).
"""

from __future__ import annotations

import shutil
from pathlib import Path

from .._util import atomic_dir
from ..errors import PrtkitError
from .payload import Payload, write_payload
from .server import static_dir

__all__ = ["write_web_bundle"]


def write_web_bundle(payload: Payload, folder) -> Path:
    """Write the page and `payload` under `folder`; returns the path of index.html.

    The site is built in a temporary folder beside `folder` and renamed onto it when complete, so a full disk
    or Ctrl-C leaves nothing (or the earlier export) and a retry works. A folder that exists and holds something
    other than an earlier export is refused.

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
    with atomic_dir(folder) as tmp:
        write_payload(payload, tmp / "data")
        for f in sorted(static.rglob("*")):
            if f.is_file():
                dest = tmp / f.relative_to(static)
                dest.parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(f, dest)
    return folder / "index.html"
