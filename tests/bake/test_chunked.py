"""Chunked texel bakes (.prt.zarr): same bytes whatever the chunking or threads, resumable after SIGKILL,
refusing a resume against other input, stopping cleanly on a full disk; out-of-core compression."""

import errno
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
from prtkit.bake.chunked import BakePlan, bake_to_store
from prtkit.errors import PrtkitError
from prtkit.io.zarrstore import ZarrBakeStore, load_zarr_bake

SCENE = """
name = "ball on a floor"
[[objects]]
name = "floor"
shape = "plane"
size = [2.0, 2.0]
divisions = 8
albedo = [0.7, 0.5, 0.4]
[[objects]]
name = "ball"
shape = "sphere"
radius = 0.4
subdivisions = 2
translate = [0.3, 0.45, 0.1]
albedo = 0.6
"""
#: 1024 rays: ray batches of 1024 samples, so the ~2,600 texels make 3 chunks of 1024 (or 1 of 3072).
KW = dict(order=2, rays=1024, bounce_rays=64, bounces=1, texel_density=20)
PRTKIT = str(Path(sys.executable).with_name("prtkit"))


@pytest.fixture(scope="module")
def room(tmp_path_factory):
    path = tmp_path_factory.mktemp("scene") / "room.toml"
    path.write_text(SCENE)
    ref = bake(path, progress=False, **KW)
    return path, ref


def _sha(a) -> str:
    return hashlib.sha256(np.ascontiguousarray(a).tobytes()).hexdigest()


def test_same_bytes_whatever_the_chunking_and_threads(room, tmp_path):
    path, ref = room
    s = BakeSettings(**KW)
    assert ref.n_samples > 2048
    small = BakePlan(path, s, chunk=1000)                     # rounded up to 1024 (one ray batch)
    assert (small.chunk, small.n_chunks) == (1024, -(-ref.n_samples // 1024))
    rows = [small.bake_range(*small.bounds(k), threads=1 + k % 2) for k in range(small.n_chunks)]
    assert _sha(np.concatenate(rows)) == _sha(ref.transfer)
    big = BakePlan(path, s, chunk=3072)
    bake_to_store(path, tmp_path / "b.prt.zarr", s, chunk=3072, progress=False)
    z = load_zarr_bake(tmp_path / "b.prt.zarr", lazy=False)
    assert big.n_chunks == 1 and _sha(z.transfer) == _sha(ref.transfer)
    np.testing.assert_array_equal(z.texel_coords, ref.texel_coords)
    np.testing.assert_array_equal(z.mesh_uvs, ref.mesh_uvs)


def test_resume_after_sigkill_equals_an_uninterrupted_bake(room, tmp_path):
    path, ref = room
    out = tmp_path / "k.prt.zarr"
    cmd = [PRTKIT, "bake", str(path), "-o", str(out), "--order", "2", "--rays", "1024", "--bounce-rays", "64",
           "--bounces", "1", "--texel-density", "20", "--chunk", "1024", "-q"]
    p = subprocess.Popen(cmd)
    deadline = time.time() + 120
    while time.time() < deadline and p.poll() is None:
        if (out / "done").is_dir() and any(x.name.isdigit() for x in (out / "done").iterdir()):
            break
        time.sleep(0.02)
    p.send_signal(signal.SIGKILL)
    p.wait()
    done = [x for x in (out / "done").iterdir() if x.name.isdigit()]
    assert 1 <= len(done) < 3, "the kill should land mid-bake"
    with pytest.raises(PrtkitError, match="incomplete"):
        load_zarr_bake(out)
    r = subprocess.run(cmd[:-1], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "(resumed)" in r.stdout
    assert _sha(load_zarr_bake(out, lazy=False).transfer) == _sha(ref.transfer)
    info = subprocess.run([PRTKIT, "info", str(out)], capture_output=True, text=True)
    assert info.returncode == 0 and "chunks        3 of 3 done (1024 samples each)" in info.stdout
    from prtkit.render.source import load_transfer   # what render and view read

    assert _sha(load_transfer(out).transfer) == _sha(ref.transfer)
    # the same command against other settings is refused, naming what differs, and changes nothing
    before = sorted(str(x) for x in out.rglob("*"))
    r = subprocess.run([("512" if x == "1024" and cmd[i - 1] == "--rays" else x) for i, x in enumerate(cmd)],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "cannot resume" in r.stderr and "setting rays: 1024 in the store, 512 now" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    assert sorted(str(x) for x in out.rglob("*")) == before


def test_full_disk_stops_cleanly_and_keeps_finished_chunks(room, tmp_path, monkeypatch):
    path, ref = room
    s = BakeSettings(**KW)
    out = tmp_path / "f.prt.zarr"
    import prtkit.io.zarrstore as zs

    real = os.replace
    calls = []

    def full(src, dst):  # the second chunk's marker hits a full disk (zarr's own writes also rename)
        if Path(dst).parent.name == "done":
            calls.append(dst)
        if len(calls) == 2 and Path(dst).parent.name == "done":
            raise OSError(errno.ENOSPC, "No space left on device")
        return real(src, dst)

    monkeypatch.setattr(zs.os, "replace", full)
    with pytest.raises(PrtkitError, match=r"the disk is full \(1 of 3 chunks finished and kept\)"):
        bake_to_store(path, out, s, chunk=1024, progress=False)
    monkeypatch.setattr(zs.os, "replace", real)
    assert ZarrBakeStore(out, BakePlan(path, s, chunk=1024).manifest(), {}).done() == {0}
    r = bake_to_store(path, out, s, chunk=1024, progress=False)
    assert (r["resumed"], r["baked"]) == (1, 2)
    assert _sha(load_zarr_bake(out, lazy=False).transfer) == _sha(ref.transfer)


def test_resume_against_another_scene_is_refused(room, tmp_path):
    path, _ = room
    out = tmp_path / "s.prt.zarr"
    s = BakeSettings(**KW)
    bake_to_store(path, out, s, chunk=3072, progress=False)
    other = tmp_path / "other.toml"
    other.write_text(SCENE.replace("albedo = 0.6", "albedo = 0.5"))
    with pytest.raises(PrtkitError, match="the scene .* differs"):
        bake_to_store(other, out, s, chunk=3072, progress=False)


def test_out_of_core_compression_matches_in_memory_static_cpca(room, tmp_path):
    """With every sample in the k-means subsample the clusters are the in-memory k-means', and per-cluster
    PCA from accumulated scatter matrices gives the same reconstruction error as the in-memory static CPCA."""
    from prtkit.compress import compress, compression_error, decompress
    from prtkit.compress.outofcore import compress_chunked

    path, ref = room
    out = tmp_path / "c.prt.zarr"
    bake_to_store(path, out, BakeSettings(**KW), chunk=1024, progress=False)
    lazy = load_zarr_bake(out)
    assert not isinstance(lazy.transfer, np.ndarray)          # read chunk by chunk
    ooc = compress_chunked(lazy, clusters=8, vectors=3, show_progress=False)
    mem = compress(ref, clusters=8, vectors=3, mode="static", show_progress=False)
    np.testing.assert_array_equal(ooc.cluster_ids, mem.cluster_ids)
    e_ooc, e_mem = compression_error(ref, ooc)["rel_rms"], compression_error(ref, mem)["rel_rms"]
    assert e_ooc == pytest.approx(e_mem, rel=1e-3)
    assert ooc.metadata["compression"]["rel_rms"] == pytest.approx(e_ooc, rel=1e-3)
    np.testing.assert_allclose(decompress(ooc).transfer, decompress(mem).transfer, atol=1e-5)
