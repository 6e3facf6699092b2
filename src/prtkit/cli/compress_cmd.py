"""`prtkit compress`: clustered PCA compression of a .prt into a .prtc, and the error-against-bytes sweep."""

from __future__ import annotations

from pathlib import Path

import click

from ..errors import PrtkitError
from .params import FINITE, OUTPUT_FILE

_SWEEP_K = (1, 4, 16, 64, 256)
_SWEEP_N = (1, 2, 4, 8, 12, 16, 24)


def _int_list(text: str, name: str) -> list[int]:
    try:
        vals = [int(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise PrtkitError(f"--{name} must be comma-separated integers, got {text!r}") from None
    if not vals or min(vals) < 0:
        raise PrtkitError(f"--{name} must list integers >= 0, got {text!r}")
    return vals


@click.command("compress")
@click.argument("input", type=click.Path(dir_okay=True, path_type=Path))  # a .prt, .prtc or a .prt.zarr store
@click.option("-o", "--output", type=OUTPUT_FILE,
              help="Output .prtc (or, with --sweep, the PNG plot).")
@click.option("-k", "--clusters", type=int, default=None, help="Clusters K (default 64; searched with a target).")
@click.option("-n", "--vectors", type=int, default=None,
              help="PCA vectors N per cluster (default 8; searched with a target).")
@click.option("--mode", type=click.Choice(["static", "iterative"]), default="static", show_default=True,
              help="static: k-means then PCA (fast); iterative: refit to affine subspaces (more accurate).")
@click.option("--weights", type=click.Choice(["float32", "int16"]), default="float32", show_default=True,
              help="Per-sample weight storage; int16 is D3DX's normalised layout (N=4: one short4 + 1 byte id).")
@click.option("--uneven", is_flag=True, help="Spread the K*N vectors over clusters by eigenvalue.")
@click.option("--max-error", type=FINITE, default=None, help="Target relative RMS error (searches K and N).")
@click.option("--max-bytes", type=int, default=None, help="Target payload bytes (searches K and N).")
@click.option("--seed", type=int, default=0, show_default=True, help="k-means++ seed.")
@click.option("--max-iter", type=int, default=30, show_default=True, help="Iterative rounds at most.")
@click.option("--sweep", is_flag=True, help="Tabulate and plot error against bytes for static and iterative.")
@click.option("--sweep-clusters", default=",".join(map(str, _SWEEP_K)), show_default=True,
              help="K values of the sweep.")
@click.option("--sweep-vectors", default=",".join(map(str, _SWEEP_N)), show_default=True,
              help="N values of the sweep.")
def compress_cmd(input, output, clusters, vectors, mode, weights, uneven, max_error, max_bytes, seed, max_iter,
                 sweep, sweep_clusters, sweep_vectors):
    """Compress INPUT (.prt) with clustered PCA into OUTPUT (.prtc).

    Prints the total squared error, the relative RMS error against the uncompressed transfer, the bytes and
    the ratio. With --sweep, prints an error/size table over K and N (and plots it to -o PNG).
    """
    from ..io.prtfile import load_prt
    from ..render.source import file_format

    matrices = input.exists() and file_format(input) == "prtm"
    if matrices and not sweep:
        return _compress_matrices(input, output, clusters, vectors, mode, weights, uneven, max_error, max_bytes,
                                  seed, max_iter)
    if sweep:
        _sweep(input, output, weights, seed, _int_list(sweep_clusters, "sweep-clusters"),
               _int_list(sweep_vectors, "sweep-vectors"))
        return
    if output is None:
        raise click.UsageError("missing option -o/--output (the .prtc to write)")
    if output.suffix.lower() != ".prtc":
        raise PrtkitError(f"{output}: the output must end in .prtc")
    from ..compress import compress
    from ..io.prtcfile import save_prtc

    from ..io.zarrstore import is_zarr_bake, load_zarr_bake

    if is_zarr_bake(input):  # a chunked store: static CPCA out of core, one chunk in memory at a time
        from ..compress.outofcore import compress_chunked

        if mode != "static" or uneven or max_error is not None or max_bytes is not None:
            raise PrtkitError(f"{input}: a chunked .prt.zarr is compressed out of core with static CPCA at a "
                              f"given --clusters/--vectors (no --mode iterative, --uneven or targets)")
        prt = load_zarr_bake(input, lazy=True)
        prtc = compress_chunked(prt, clusters=64 if clusters is None else clusters,
                                vectors=8 if vectors is None else vectors, weights=weights, seed=seed)
    else:
        prt = load_prt(input)
        prtc = compress(prt, clusters=clusters, vectors=vectors, mode=mode, weights=weights, uneven=uneven,
                        max_error=max_error, max_bytes=max_bytes, seed=seed, max_iter=max_iter)
    save_prtc(output, prtc)
    m = prtc.metadata["compression"]
    m.setdefault("sse", float("nan"))
    click.echo(f"{input} -> {output}: {prt.n_samples} samples, {prt.n_channels} channel(s), order {prt.order}")
    click.echo(f"  mode {m['mode']}, K {m['clusters']}, N {m['vectors']}{' (uneven)' if m['uneven'] else ''}, "
               f"weights {m['weights']}, iterations {m['iterations']}, {m['time_s']:.2f} s")
    click.echo(f"  total squared error {m['sse']:.6g}")
    click.echo(f"  relative RMS error  {m['rel_rms']:.6g}")
    click.echo(f"  bytes {m['payload_bytes']} (uncompressed {m['uncompressed_bytes']}), ratio {m['ratio']:.2f}:1, "
               f"file {output.stat().st_size} bytes")


def _sweep(input, output, weights, seed, ks, ns):
    import numpy as np

    from .._util import atomic_path, progress
    from ..compress.encode import flatten_transfer
    from ..compress.ratedistortion import sweep
    from ..io.prtfile import load_prt

    if output is not None and output.suffix.lower() != ".png":
        raise PrtkitError(f"{output}: the sweep plot must be a .png")
    if output is not None:
        try:    # checked before the sweep's work; matplotlib is optional (the `plot` extra)
            import matplotlib  # noqa: F401
        except ImportError:
            raise PrtkitError(f"{output}: plotting the sweep needs matplotlib: pip install 'prtkit[plot]' "
                              "(or leave out -o to print the table only)") from None
    from ..render.source import file_format

    if file_format(input) == "prtm":   # transfer matrices: the flattened matrices (docs/glossy.md)
        from ..io.matrixfile import load_prtm

        t = load_prtm(input).transfer
        x = np.ascontiguousarray(t.reshape(len(t), -1), dtype=np.float32)
    else:
        x = flatten_transfer(load_prt(input))
    ks = [k for k in ks if 1 <= k <= x.shape[0]]
    ns = [v for v in ns if v <= x.shape[1]]
    if not ks or not ns:
        raise PrtkitError(f"{input}: no sweep point fits {x.shape[0]} samples of dimension {x.shape[1]}")
    bar = progress(len(ks) * len(ns), "sweep", "point")
    rows = sweep(x, ks, ns, weights=weights, seed=seed, on_step=lambda: bar.update(1))
    bar.close()
    click.echo(f"{'mode':<10}{'K':>5}{'N':>4}{'total sq. error':>18}{'rel. RMS':>12}{'bytes':>12}{'ratio':>9}")
    for r in rows:
        click.echo(f"{r['mode']:<10}{r['clusters']:>5}{r['vectors']:>4}{r['sse']:>18.6g}{r['rel_rms']:>12.5g}"
                   f"{r['bytes']:>12}{r['ratio']:>9.2f}")
    if output is None:
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 5.5))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, k in enumerate(ks):
        for mode, style in (("static", "--o"), ("iterative", "-s")):
            pts = [(r["bytes"], r["rel_rms"]) for r in rows if r["clusters"] == k and r["mode"] == mode]
            if pts:
                b, e = np.array(pts).T
                ax.plot(b, np.maximum(e, 1e-12), style, color=colors[i % len(colors)], ms=4,
                        label=f"{mode} K={k}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("bytes (means + basis + ids + weights)")
    ax.set_ylabel("relative RMS error")
    ax.set_title(f"CPCA rate-distortion: {Path(input).name}\n{x.shape[0]} samples, D = {x.shape[1]}, "
                 f"{weights} weights", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    with atomic_path(output) as tmp:
        fig.savefig(tmp, format="png", dpi=120)
    plt.close(fig)
    click.echo(f"wrote {output}")


def _compress_matrices(input, output, clusters, vectors, mode, weights, uneven, max_error, max_bytes, seed,
                       max_iter):
    """`prtkit compress scene.prtm -o scene.prtmc`: CPCA of transfer matrices (prtkit.compress.matrices)."""
    from ..compress.matrices import compress_matrices, save_prtmc
    from ..io.matrixfile import load_prtm

    if output is None:
        raise click.UsageError("missing option -o/--output (the .prtmc to write)")
    if output.suffix.lower() != ".prtmc":
        raise PrtkitError(f"{output}: compressed transfer matrices are written as .prtmc")
    if uneven:
        raise PrtkitError("--uneven: not available for transfer matrices (give -k and -n, or a target)")
    data = load_prtm(input)
    targeted = max_error is not None or max_bytes is not None      # then K and N left out are searched
    c = compress_matrices(data, clusters=32 if clusters is None and not targeted else clusters,
                          vectors=8 if vectors is None and not targeted else vectors, mode=mode,
                          seed=seed, max_iter=max_iter, weights=weights, max_error=max_error, max_bytes=max_bytes,
                          show_progress=True)
    save_prtmc(output, c)
    m = c.metadata["compression"]
    click.echo(f"{input} -> {output}: {data.n_samples} samples, {data.n_channels} channel(s), matrices "
               f"{data.order_out ** 2}x{data.order ** 2}")
    click.echo(f"  mode {m['mode']}, K {m['clusters']}, N {m['vectors']}, weights {m['weights']}, "
               f"{m['time_s']:.2f} s")
    click.echo(f"  relative RMS error  {m['rel_rms']:.6g}")
    click.echo(f"  bytes {m['payload_bytes']} (uncompressed {m['uncompressed_bytes']}), ratio {m['ratio']:.2f}:1, "
               f"file {output.stat().st_size} bytes")


COMMANDS = [compress_cmd]
