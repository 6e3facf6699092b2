"""Chunked bakes on Dask: a LocalCluster of 2 worker processes gives the single-process bytes, also when a
worker is killed mid-bake; an unreachable scheduler is one line and exit 2 within seconds."""

import hashlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from prtkit.bake import BakeSettings, bake
from prtkit.bake.chunked import bake_to_store
from prtkit.bake.distributed import dask_runner
from prtkit.io.zarrstore import load_zarr_bake

SCENE = Path(__file__).with_name("test_chunked.py")


def _scene(tmp_path):
    import importlib.util

    spec = importlib.util.spec_from_file_location("chunked_scene", SCENE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    path = tmp_path / "room.toml"
    path.write_text(mod.SCENE)
    return path, mod.KW


def _sha(a):
    return hashlib.sha256(np.ascontiguousarray(a).tobytes()).hexdigest()


def _die_on_last_chunk(folder: Path, n_chunks: int):
    """A worker plugin: the worker that starts executing the last of `n_chunks` chunks (the n-th chunk start,
    counted across workers with exclusively created files in `folder`) kills its own process with SIGKILL
    there and then, and writes `folder / "killed"` first. So a chunk is lost mid-bake whatever the timing on a
    loaded machine (a snapshot of who is busy, taken by the client, can find the chunks all done), and the
    other worker, which has the plan already, can rerun it without waiting for the killed one to restart."""
    from distributed.diagnostics.plugin import WorkerPlugin

    class DieOnLastChunk(WorkerPlugin):      # local class: cloudpickle ships it by value to the workers
        def transition(self, key, start, finish, **kwargs):
            if finish != "executing" or not str(key).startswith("prtkit-chunk-"):
                return
            for i in range(1000):            # this start's number: the first name not yet taken
                try:
                    os.close(os.open(folder / f"start-{i}", os.O_CREAT | os.O_EXCL | os.O_WRONLY))
                    break
                except FileExistsError:
                    continue
            if i == n_chunks - 1:
                (folder / "killed").write_text(str(key))
                os.kill(os.getpid(), signal.SIGKILL)

    return DieOnLastChunk()


def test_two_worker_processes_and_a_killed_worker_give_the_single_process_bytes(tmp_path):
    from distributed import get_client

    path, kw = _scene(tmp_path)
    s = BakeSettings(**kw)
    ref = _sha(bake(path, progress=False, **kw).transfer)
    starts = tmp_path / "starts"
    starts.mkdir()
    links, written = [], []

    def echo(line):   # called once the runner's client is up, before the plan is scattered and chunks submitted
        links.append(line)
        get_client().register_plugin(_die_on_last_chunk(starts, 3))

    r = bake_to_store(path, tmp_path / "d.prt.zarr", s, chunk=1024, progress=False,
                      runner=dask_runner(workers=2, echo=echo, on_chunk=lambda client, k: written.append(k)))
    assert (starts / "killed").exists(), "a worker should have died mid-bake"
    assert (starts / "start-3").exists()             # the lost chunk was started again
    assert r["baked"] == 3 and sorted(written) == [0, 1, 2]
    assert links and links[0].startswith("dask dashboard: http")
    assert _sha(load_zarr_bake(tmp_path / "d.prt.zarr", lazy=False).transfer) == ref


def test_unreachable_scheduler_is_one_line_exit_2_within_seconds(tmp_path):
    path, _ = _scene(tmp_path)
    t = time.time()
    r = subprocess.run([str(Path(sys.executable).with_name("prtkit")), "bake", str(path), "-o",
                        str(tmp_path / "x.prt.zarr"), "--texel-density", "4", "--rays", "16", "--order", "1",
                        "--scheduler", "tcp://127.0.0.1:9", "-q"], capture_output=True, text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and "cannot reach the Dask scheduler" in r.stderr
    assert time.time() - t < 30  # 5 s connect timeout, plus the world setup of the scene

