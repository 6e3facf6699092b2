"""Faults around the work: overwrites, leftovers of killed writers, interruption, and the shared helpers behind
them (prtkit._util, scene.raycast.parallel_chunks)."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from prtkit._util import STALE_TEMP_S, atomic_dir, atomic_path, clean_stale_temporaries, memory_limit
from prtkit.cli.main import main
from prtkit.errors import PrtkitError


def test_overwrite_keeps_the_mode(tmp_path):
    out = tmp_path / "a.json"
    out.write_text("old")
    os.chmod(out, 0o640)
    with atomic_path(out) as tmp:
        tmp.write_text("new")
    assert out.read_text() == "new" and (out.stat().st_mode & 0o777) == 0o640


def test_overwrite_through_a_symlink_replaces_its_target(tmp_path):
    target = tmp_path / "real" / "a.json"
    target.parent.mkdir()
    target.write_text("old")
    link = tmp_path / "link.json"
    link.symlink_to(target)
    with atomic_path(link) as tmp:
        tmp.write_text("new")
    assert link.is_symlink() and os.readlink(link) == str(target)
    assert target.read_text() == "new"


def test_a_failed_write_leaves_nothing(tmp_path):
    with pytest.raises(PrtkitError, match=r"out\.npz: cannot write \(No space left on device\)"):
        with atomic_path(tmp_path / "out.npz") as tmp:
            tmp.write_bytes(b"partial")
            raise OSError(28, "No space left on device")
    assert list(tmp_path.iterdir()) == []


def _dead_pid() -> int:
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid


def test_stale_temporaries_of_ours_are_cleaned_on_the_next_write(tmp_path):
    dead = tmp_path / f".bake.{_dead_pid()}_abcd1234.tmp.npz"       # its writer was killed (SIGKILL)
    old = tmp_path / ".bake.zyxw9876.tmp.npz"                        # older naming, no PID, an hour old
    alive = tmp_path / f".bake.{os.getppid()}_live0000.tmp.npz"     # a writer that is still running
    foreign = tmp_path / ".bake.tmp"                                  # not our pattern
    site = tmp_path / f".site.{_dead_pid()}_qwer5678.tmp.d"          # a killed export --web
    for p in (dead, old, alive, foreign):
        p.write_bytes(b"x")
    site.mkdir()
    (site / "index.html").write_text("x")
    hour_ago = time.time() - 3600
    os.utime(old, (hour_ago, hour_ago))
    assert STALE_TEMP_S < 3600
    with atomic_path(tmp_path / "other.json") as tmp:
        tmp.write_text("{}")
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([alive.name, foreign.name, "other.json"])
    assert clean_stale_temporaries(tmp_path) == []


def test_atomic_dir_leaves_the_old_folder_on_failure_and_replaces_it_on_success(tmp_path):
    site = tmp_path / "site"
    with atomic_dir(site) as tmp:
        (tmp / "index.html").write_text("v1")
    with pytest.raises(PrtkitError, match="No space left"):
        with atomic_dir(site) as tmp:
            (tmp / "index.html").write_text("v2")
            raise OSError(28, "No space left on device")
    assert (site / "index.html").read_text() == "v1"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["site"]
    with atomic_dir(site) as tmp:
        (tmp / "index.html").write_text("v3")
    assert (site / "index.html").read_text() == "v3" and sorted(p.name for p in tmp_path.iterdir()) == ["site"]


def test_export_web_on_a_full_disk_leaves_nothing_and_a_retry_works(good_prt, tmp_path, monkeypatch, capsys):
    import shutil

    real = shutil.copyfile
    monkeypatch.setattr(shutil, "copyfile", lambda *a, **k: (_ for _ in ()).throw(OSError(28, "No space left on "
                                                                                                "device")))
    rc = main(["export", str(tmp_path / "b.prt"), "--web", str(tmp_path / "site")])
    err = capsys.readouterr().err
    assert rc == 2 and f"{tmp_path / 'site'}: cannot write (No space left on device)" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["b.prt"]
    monkeypatch.setattr(shutil, "copyfile", real)
    assert main(["export", str(tmp_path / "b.prt"), "--web", str(tmp_path / "site")]) == 0
    assert (tmp_path / "site" / "index.html").is_file() and (tmp_path / "site" / "data" / "manifest.json").is_file()


def test_parallel_chunks_stops_at_once_on_an_interrupt():
    """KeyboardInterrupt in the waiting thread: queued chunks are dropped, only running ones finish."""
    from prtkit.scene.raycast import parallel_chunks

    started = []

    def slow(a, b):
        started.append(a)
        time.sleep(0.2)
        return b - a

    def interrupt(count):
        raise KeyboardInterrupt

    t0 = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        parallel_chunks(slow, 200, 1, threads=2, on_done=interrupt)   # 200 chunks of 0.2 s: 20 s in all
    assert time.perf_counter() - t0 < 1.5
    assert len(started) <= 4


def _rays_done(progress: bytes, bar: str) -> float:
    """Rays the progress bar `bar` last reported in tqdm's stderr output (0 before its first update)."""
    units = {"": 1.0, "k": 1e3, "M": 1e6, "G": 1e9}
    found = re.findall(rb"%s:\s+\d+%%\|[^|]*\|\s*([0-9.]+)([kMG]?)/" % bar.encode(), progress)
    return float(found[-1][0]) * units[found[-1][1].decode()] if found else 0.0


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_ctrl_c_and_sigterm_stop_a_bake_within_a_second(tmp_path, sig):
    """A 4096-ray shadowed bake used to finish its pass first (35 s); now it stops between chunks.

    The signal is sent once the direct pass has finished two chunks of rays (its kernels are compiled or loaded
    from Numba's cache by then, which holds the GIL and can take seconds on a loaded machine), not after a fixed
    sleep: what is timed is stopping a running pass."""
    from prtkit.bake.transport import RAYS_PER_CHUNK

    env = {**os.environ, "PRTKIT_PROGRESS": "1", "PRTKIT_DEBUG": "0"}
    out = tmp_path / "int.prt"
    p = subprocess.Popen([sys.executable, "-m", "prtkit.cli.main", "bake", "demo", "-o", str(out), "-n", "3",
                          "-r", "4096", "--mode", "shadowed"], stderr=subprocess.PIPE, env=env, cwd=tmp_path)
    try:
        buf = b""
        deadline = time.time() + 300           # generous: a cold start under load (imports, scene, JIT)
        while _rays_done(buf, "direct") < 1.5 * RAYS_PER_CHUNK and time.time() < deadline and p.poll() is None:
            buf += p.stderr.read1(4096)
        # the direct pass (160 M rays, many seconds) is running, two chunks done
        assert _rays_done(buf, "direct") >= 1.5 * RAYS_PER_CHUNK, buf[-2000:]
        t0 = time.perf_counter()
        p.send_signal(sig)
        rest = p.stderr.read()
        p.wait(timeout=60)
        elapsed = time.perf_counter() - t0
    finally:
        if p.poll() is None:                   # a failed check: do not leave the bake running
            p.kill()
            p.wait()
    assert p.returncode == 130, rest
    assert elapsed < 2.0, f"exit took {elapsed:.2f} s"   # 0.05-0.2 s measured at load 11; slack for noise
    assert b"Traceback" not in rest
    assert list(tmp_path.iterdir()) == []                # no output, no temporary file


def test_memory_limit_from_the_environment(monkeypatch):
    monkeypatch.setenv("PRTKIT_MAX_MEMORY", "1.5G")
    assert memory_limit() == (int(1.5 * 2 ** 30), "PRTKIT_MAX_MEMORY")
    monkeypatch.setenv("PRTKIT_MAX_MEMORY", "lots")
    with pytest.raises(PrtkitError, match="PRTKIT_MAX_MEMORY"):
        memory_limit()
    monkeypatch.delenv("PRTKIT_MAX_MEMORY")
    limit, source = memory_limit()
    assert 0 < limit < os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") and "physical" in source
