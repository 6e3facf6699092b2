"""Chunked bakes on Dask (docs/distributed.md): `prtkit bake ... -o out.prt.zarr --workers N` (a LocalCluster of
N worker processes on this machine) or `--scheduler tcp://HOST:8786` (an existing cluster).

The client builds the `BakePlan` once (world, samples, bounce chain) and scatters it to every worker
(`broadcast=True`): each worker unpickles it once and builds one Embree scene from it, kept for all its chunks.
Each task bakes one chunk (a sample range) with all the worker's threads (Embree releases the GIL) and returns
its rows; the client writes them into the Zarr store as they arrive, so the store, its markers and the resume
logic are the single-process ones. A worker that dies loses only its running chunks: the scheduler reruns them
elsewhere (`retries`), and since a chunk's bytes depend only on the seed and the sample ids the result is
identical.
"""

from __future__ import annotations

import os

from ..errors import PrtkitError

__all__ = ["dask_runner", "CONNECT_TIMEOUT_S", "RETRIES"]

#: Seconds to wait for a --scheduler before giving up.
CONNECT_TIMEOUT_S = 5
#: Times the scheduler reruns a chunk whose worker died.
RETRIES = 5


def _bake_chunk(plan, k: int, threads: int | None):
    """Task: (k, rows) of chunk k (runs on a worker; `plan` is the worker's unpickled copy, kept in memory)."""
    a, b = plan.bounds(k)
    return k, plan.bake_range(a, b, threads=threads)


def _probe(address: str) -> None:
    """PrtkitError unless a TCP connection to the scheduler's tcp://HOST:PORT opens within CONNECT_TIMEOUT_S."""
    import socket
    from urllib.parse import urlparse

    u = urlparse(address if "://" in address else f"tcp://{address}")
    if u.scheme not in ("tcp", "tls") or not u.hostname:
        raise PrtkitError(f"--scheduler {address}: expected tcp://HOST:PORT")
    try:
        with socket.create_connection((u.hostname, u.port or 8786), timeout=CONNECT_TIMEOUT_S):
            pass
    except OSError as e:
        raise PrtkitError(f"--scheduler {address}: cannot reach the Dask scheduler within {CONNECT_TIMEOUT_S} s "
                          f"({e.strerror or type(e).__name__})") from None


def _client(workers: int | None, scheduler: str | None):
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise PrtkitError("--workers/--scheduler need Dask: pip install 'prtkit[dask]'") from None
    if scheduler is not None:
        try:
            return Client(scheduler, timeout=f"{CONNECT_TIMEOUT_S}s"), None, None
        except (OSError, TimeoutError, ValueError) as e:
            why = str(e).splitlines()[0][:120] if str(e) else type(e).__name__
            raise PrtkitError(f"--scheduler {scheduler}: cannot reach the Dask scheduler within "
                              f"{CONNECT_TIMEOUT_S} s ({why})") from None
    if workers < 1:
        raise PrtkitError(f"--workers must be >= 1, got {workers}")
    threads = max(1, (os.cpu_count() or 1) // workers)
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0",
                           silence_logs=40)
    return Client(cluster), cluster, threads


def dask_runner(workers: int | None = None, scheduler: str | None = None, echo=None, on_chunk=None):
    """A `runner` for `prtkit.bake.chunked.bake_to_store` that bakes the missing chunks on Dask.

    Parameters
    ----------
    workers : int, optional
        Start a LocalCluster of this many worker processes (each bakes with cpu_count // workers threads).
    scheduler : str, optional
        Address of a running scheduler (tcp://HOST:8786); its workers' threads are used as they are.
    echo : callable(str) or None
        Where to print the dashboard link (called once the client is up, before the plan is scattered).
    on_chunk : callable(client, k) or None
        Called after chunk k is written (monitoring; the tests record the chunks written).

    Examples
    --------
    >>> bake_to_store("room.glb", "room.prt.zarr", settings, runner=dask_runner(workers=2))   # doctest: +SKIP
    """
    if (workers is None) == (scheduler is None):
        raise PrtkitError("give exactly one of workers (a local cluster) or scheduler (an address)")
    if scheduler is not None:
        _probe(scheduler)  # fail in seconds, before the world is built

    def run(plan, todo, write):
        from distributed import as_completed

        client, cluster, threads = _client(workers, scheduler)
        try:
            if echo is not None:
                echo(f"dask dashboard: {client.dashboard_link}")
            shipped = client.scatter(plan, broadcast=True, hash=False)  # the scene travels once per worker
            futures = [client.submit(_bake_chunk, shipped, k, threads, key=f"prtkit-chunk-{k}-{id(plan):x}",
                                     retries=RETRIES, pure=False) for k in todo]
            for fut in as_completed(futures):
                k, rows = fut.result()
                write(k, rows)
                fut.release()
                if on_chunk is not None:
                    on_chunk(client, k)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()

    return run
