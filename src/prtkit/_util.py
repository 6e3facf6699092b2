"""Small shared helpers: atomic file writes, resource limits, progress bars, thread counts. No hidden state.

Writing
-------
Every file prtkit writes goes through `atomic_path` (a directory through `atomic_dir`): the data goes to a
temporary file beside the output, named ``.NAME.PID_XXXXXXXX.tmp.EXT``, which is renamed onto the output only
when complete. So an error, Ctrl-C or SIGTERM never leaves a half-written output. Before any work,
`check_writable` refuses an output whose folder is a file, is not writable or is on a read-only file system;
write errors (full disk, permission) name the output, never the temporary file. Replacing a file keeps its
permission bits, and writing to a symlink replaces the file it points to. A temporary file of that pattern that
a killed process left behind (SIGKILL) is removed on the next write to the same folder, once its writer is gone
or it is older than `STALE_TEMP_S`.

Memory
------
`check_memory` refuses work whose estimated peak memory is above `memory_limit()`: PRTKIT_MAX_MEMORY (bytes, or
with a K/M/G/T suffix) if set, else `MEMORY_FRACTION` of the physical memory (or of a smaller cgroup limit).
"""

from __future__ import annotations

import contextlib
import errno
import os
import re
import shutil
import stat
import tempfile
import time
from pathlib import Path
from typing import Iterator

from tqdm import tqdm

from .errors import PrtkitError

__all__ = ["atomic_path", "atomic_dir", "check_writable", "write_error", "clean_stale_temporaries",
           "memory_limit", "check_memory", "format_bytes", "progress", "n_threads", "STALE_TEMP_S",
           "MEMORY_FRACTION"]

#: Age (s) after which a leftover temporary file of ours is removed even if its writer's PID is still in use.
STALE_TEMP_S = 600.0
#: Default memory limit as a fraction of the physical memory (PRTKIT_MAX_MEMORY overrides it).
MEMORY_FRACTION = 0.75

# .NAME.PID_XXXXXXXX.tmp.EXT (mkstemp's 8 random characters); older prtkit wrote .NAME.XXXXXXXX.tmp.EXT
_TEMP_RE = re.compile(r"^\..+\.(?:(?P<pid>\d+)_)?[a-z0-9_]{8}\.tmp(?:\.[^/]*)?$")
# write failures that are about the output location, whatever file name the OS error carries
_WRITE_ERRNOS = {errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EFBIG, errno.EACCES, errno.EPERM, errno.EIO,
                 errno.ENOTDIR, errno.EISDIR, errno.EEXIST}


def write_error(path, e: OSError) -> PrtkitError:
    """A one-line PrtkitError for an OS error while writing `path`, naming `path` (not a temporary file).

    Examples
    --------
    >>> str(write_error("out/a.prt", OSError(errno.ENOSPC, "No space left on device", "out/.a.1_x.tmp.prt")))
    'out/a.prt: cannot write (No space left on device)'
    """
    reason = e.strerror or type(e).__name__
    return PrtkitError(f"{path}: cannot write ({reason})")


def _first_existing(p: Path) -> Path:
    while not os.path.lexists(p) and p != p.parent:
        p = p.parent
    return p


def _target(path: Path) -> Path:
    """Where a write to `path` lands: the file a symlink points to (resolved), else `path`."""
    return Path(os.path.realpath(path)) if path.is_symlink() else path


def check_writable(path, is_dir: bool = False) -> Path:
    """Refuse, before any work, an output that cannot be written.

    The output must not be a directory (or, with `is_dir`, a file); its nearest existing ancestor folder must be
    a directory, writable and not on a read-only file system (missing folders below it are created on write).

    Parameters
    ----------
    path : path-like
        The output file (or folder, with `is_dir`).
    is_dir : bool

    Returns
    -------
    Path
        `path`, unchanged.

    Raises
    ------
    PrtkitError
        Naming `path` and the reason.

    Examples
    --------
    >>> import tempfile
    >>> a_file = tempfile.NamedTemporaryFile()
    >>> check_writable(Path(a_file.name) / "x.prt")     # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    prtkit.errors.PrtkitError: .../x.prt: cannot write (... is not a directory)
    """
    path = Path(path)
    target = _target(path)
    if not is_dir and target.is_dir():
        raise PrtkitError(f"{path}: cannot write (is a directory)")
    if is_dir and target.exists() and not target.is_dir():
        raise PrtkitError(f"{path}: cannot write a folder there (a file of that name exists)")
    folder = _first_existing(target.parent)
    if not folder.is_dir():
        raise PrtkitError(f"{path}: cannot write ({folder} is not a directory)")
    try:
        read_only = bool(os.statvfs(folder).f_flag & os.ST_RDONLY)
    except (OSError, AttributeError):  # no statvfs (Windows): the write itself will tell
        read_only = False
    if read_only:
        raise PrtkitError(f"{path}: cannot write ({folder} is on a read-only file system)")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise PrtkitError(f"{path}: cannot write ({folder}: permission denied)")
    return path


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError):
        return True
    return True


def clean_stale_temporaries(folder, now: float | None = None) -> list[Path]:
    """Remove leftover temporary files (and folders) of prtkit's own pattern ``.NAME.PID_XXXXXXXX.tmp.EXT`` in
    `folder`: those whose writer PID is gone, and any older than STALE_TEMP_S that are not this process's.

    Nothing else is touched; errors (a file that vanished, no permission) are ignored. Returns what was removed.
    """
    now = time.time() if now is None else now
    removed = []
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    for entry in entries:
        m = _TEMP_RE.match(entry.name)
        if m is None:
            continue
        try:
            st = entry.stat(follow_symlinks=False)
            pid = None if m.group("pid") is None else int(m.group("pid"))
            if pid == os.getpid():
                continue
            gone = pid is not None and not _pid_alive(pid)
            if not (gone or now - st.st_mtime > STALE_TEMP_S):
                continue
            if stat.S_ISDIR(st.st_mode):
                shutil.rmtree(entry.path)
            elif stat.S_ISREG(st.st_mode):
                os.unlink(entry.path)
            else:
                continue
            removed.append(Path(entry.path))
        except OSError:
            continue
    return removed


def _new_mode(target: Path) -> int:
    """The permission bits of the file being replaced, else those a plain open() would give (0666 & ~umask)."""
    try:
        return stat.S_IMODE(target.stat().st_mode)
    except OSError:
        return 0o666 & ~_umask()


def _umask() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return umask


def _prepare(path: Path, is_dir: bool) -> Path:
    target = _target(path)
    check_writable(path, is_dir=is_dir)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise write_error(path, e) from None
    clean_stale_temporaries(target.parent)
    return target


def _is_write_error(e: OSError, tmp: Path) -> bool:
    name = None if e.filename is None else os.fspath(e.filename)
    return name is None or Path(name).name == tmp.name or e.errno in _WRITE_ERRNOS


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike, suffix: str | None = None) -> Iterator[Path]:
    """Yield a temporary path beside `path`; rename it onto `path` only if the block succeeds.

    No half-written output is ever left behind: on an exception (Ctrl-C included) the temporary file is removed.
    The output location is checked first (`check_writable`); an OS error while writing (full disk, read-only,
    permission) becomes a PrtkitError naming `path`. Replacing a file keeps its mode; a symlink is written
    through (its target is replaced, the link stays).

    Examples
    --------
    >>> import numpy as np, tempfile
    >>> out = Path(tempfile.mkdtemp()) / "a.npy"
    >>> with atomic_path(out) as tmp:
    ...     np.save(tmp, np.arange(3))
    >>> np.load(out).tolist(), sorted(p.name for p in out.parent.iterdir())
    ([0, 1, 2], ['a.npy'])
    """
    path = Path(path)
    target = _prepare(path, is_dir=False)
    suffix = target.suffix if suffix is None else suffix
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.stem}.{os.getpid()}_", suffix=".tmp" + suffix,
                                   dir=target.parent)
    except OSError as e:
        raise write_error(path, e) from None
    os.close(fd)
    tmp = Path(tmp)
    try:
        yield tmp
        os.chmod(tmp, _new_mode(target))  # mkstemp makes the file owner-only
        os.replace(tmp, target)
    except OSError as e:
        if _is_write_error(e, tmp):
            raise write_error(path, e) from None
        raise
    finally:
        with contextlib.suppress(OSError):
            tmp.unlink()


@contextlib.contextmanager
def atomic_dir(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary folder beside `path`; it replaces `path` (a folder, or nothing) only if the block succeeds.

    A full disk or Ctrl-C leaves `path` as it was (absent, or the previous complete folder), so a retry works.
    The previous folder is removed only after the new one is complete.

    Examples
    --------
    >>> import tempfile
    >>> out = Path(tempfile.mkdtemp()) / "site"
    >>> with atomic_dir(out) as tmp:
    ...     _ = (tmp / "index.html").write_text("hi")
    >>> [p.name for p in out.iterdir()], sorted(p.name for p in out.parent.iterdir())
    (['index.html'], ['site'])
    """
    path = Path(path)
    target = _prepare(path, is_dir=True)
    try:
        tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.{os.getpid()}_", suffix=".tmp.d", dir=target.parent))
    except OSError as e:
        raise write_error(path, e) from None
    old = None
    try:
        yield tmp
        os.chmod(tmp, _new_mode(target) if target.exists() else 0o777 & ~_umask())  # mkdtemp gives 0700
        if target.exists():
            old = target.with_name(f".{target.name}.{os.getpid()}_old00000.tmp.d")
            os.replace(target, old)
        os.replace(tmp, target)
    except OSError as e:
        if old is not None and not target.exists():
            with contextlib.suppress(OSError):
                os.replace(old, target)
        if _is_write_error(e, tmp):
            raise write_error(path, e) from None
        raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)


def format_bytes(n: float) -> str:
    """'1.5 GiB' style.

    >>> format_bytes(3 * 2 ** 30)
    '3.0 GiB'
    """
    for unit, scale in (("TiB", 2 ** 40), ("GiB", 2 ** 30), ("MiB", 2 ** 20), ("KiB", 2 ** 10)):
        if abs(n) >= scale:
            return f"{n / scale:.1f} {unit}"
    return f"{int(n)} B"


def _parse_bytes(text: str) -> int:
    m = re.fullmatch(r"\s*([0-9.]+)\s*([KMGT]?)i?B?\s*", text, re.IGNORECASE)
    if m is None:
        raise PrtkitError(f"PRTKIT_MAX_MEMORY: expected bytes such as 8G or 512M, got {text!r}")
    scale = {"": 1, "K": 2 ** 10, "M": 2 ** 20, "G": 2 ** 30, "T": 2 ** 40}[m.group(2).upper()]
    return int(float(m.group(1)) * scale)


def _physical_memory() -> int:
    try:
        total = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (AttributeError, ValueError, OSError):  # no sysconf (Windows): psutil is not a dependency; assume 16 GiB
        total = 16 * 2 ** 30
    with contextlib.suppress(OSError, ValueError):  # a container's cgroup v2 limit, when smaller
        text = Path("/sys/fs/cgroup/memory.max").read_text().strip()
        if text != "max":
            total = min(total, int(text))
    return int(total)


def memory_limit() -> tuple[int, str]:
    """(bytes, where it comes from): PRTKIT_MAX_MEMORY if set, else MEMORY_FRACTION of the physical memory."""
    env = os.environ.get("PRTKIT_MAX_MEMORY")
    if env:
        return _parse_bytes(env), "PRTKIT_MAX_MEMORY"
    return int(MEMORY_FRACTION * _physical_memory()), f"{MEMORY_FRACTION:.0%} of the physical memory"


def check_memory(nbytes: float, what: str) -> None:
    """Refuse (PrtkitError) work whose estimated memory `nbytes` is above `memory_limit()`.

    `what` names the input or option responsible, e.g. "--texels 8192x8192".

    Examples
    --------
    >>> check_memory(2 ** 70, "--width 1e15")            # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    prtkit.errors.PrtkitError: --width 1e15: needs about 1073741824.0 TiB of memory, over the limit of ...
    """
    limit, source = memory_limit()
    if nbytes > limit:
        how = "PRTKIT_MAX_MEMORY" if source == "PRTKIT_MAX_MEMORY" else f"{source}; PRTKIT_MAX_MEMORY changes it"
        raise PrtkitError(f"{what}: needs about {format_bytes(nbytes)} of memory, over the limit of "
                          f"{format_bytes(limit)} ({how})")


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
