"""Small shared helpers: atomic file writes, progress bars, thread counts. No hidden state."""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path
from typing import Iterator

from tqdm import tqdm

__all__ = ["atomic_path", "progress", "n_threads"]


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike, suffix: str | None = None) -> Iterator[Path]:
    """Yield a temporary path beside `path`; rename it onto `path` only if the block succeeds.

    No half-written output is ever left behind: on an exception the temporary file is removed.

    Examples
    --------
    >>> with atomic_path("out.npz") as tmp:          # doctest: +SKIP
    ...     np.savez(tmp, a=1)
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    suffix = path.suffix if suffix is None else suffix
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=".tmp" + suffix, dir=path.parent)
    os.close(fd)
    tmp = Path(tmp)
    try:
        yield tmp
        # mkstemp makes the file owner-only; give it the permissions a plain open() would.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def progress(total: int, desc: str, unit: str = "it", disable: bool | None = None) -> tqdm:
    """A tqdm bar (on stderr) with rate and time left; PRTKIT_PROGRESS=0 hides it."""
    if disable is None:
        disable = os.environ.get("PRTKIT_PROGRESS", "") == "0"
    return tqdm(total=total, desc=desc, unit=unit, unit_scale=True, dynamic_ncols=True, disable=disable,
                mininterval=0.5)


def n_threads() -> int:
    """Worker threads to use: PRTKIT_THREADS if set, else every core."""
    env = os.environ.get("PRTKIT_THREADS")
    if env:
        return max(1, int(env))
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1)
