"""`prtkit view` (the interactive web viewer) and `prtkit export` (static web bundle, glTF, engine lighting).

docs/viewer.md and docs/exports.md.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import click
import numpy as np

from ..errors import PrtkitError
from .params import OUTPUT_DIR, OUTPUT_FILE, FiniteFloat
from .params_cmd import wrinkle_drive_options
from .window_option import window_option

__all__ = ["COMMANDS", "view_cmd", "export_cmd", "resolve_lighting"]


def _load(path: Path):
    from ..viewer import load_bake

    return load_bake(path)


def _is_light_maps(data) -> bool:
    """Light maps of local lights (.prtl, .prtlc; docs/lights.md)."""
    from ..compress.lightmaps import CompressedLightMaps
    from ..io.lightmapfile import LightMapData

    return isinstance(data, (LightMapData, CompressedLightMaps))


def _rows(data, window: str):
    """Transfer rows that 'auto' keeps non-negative (prtkit.render.window_transfer); None: the light itself."""
    from ..lighting.relighting import parse_window
    from ..render.window_transfer import window_transfer

    return window_transfer(data) if parse_window(window)[0] == "auto" else None


def _probes(order: int, extra: tuple[Path, ...], window: str = "auto", transfer=None):
    from ..viewer import viewer_probes

    return viewer_probes(order, extra=extra, window=window, transfer=transfer)


def resolve_lighting(spec: str, order: int, window: str = "auto", transfer=None) -> tuple[str, np.ndarray]:
    """(name, (order**2, 3) SH) of --lighting: a bundled probe name, 'sky', or an image file (windowed by
    `window` against the exit radiance of `transfer` rows when given, prtkit.lighting.relighting)."""
    from ..viewer.probes import analytic_sky, probe_from_file

    if spec == "sky":
        return "sky", np.asarray(analytic_sky(order)["sh"])
    p = Path(spec)
    if p.exists():
        return p.stem, np.asarray(probe_from_file(p, order, window=window, transfer=transfer)["sh"])
    from ..lighting import BUNDLED_PROBES, bundled_probe

    if spec in BUNDLED_PROBES:
        probe = probe_from_file(bundled_probe(spec), order, window=window, transfer=transfer)
        return spec, np.asarray(probe["sh"])
    raise PrtkitError(f"--lighting {spec!r}: not a file, nor a bundled probe ({', '.join(BUNDLED_PROBES)}) "
                      "nor 'sky'")


DAYLIGHT_HELP = ("The page's time-of-day slider: time=DAY (UTC start, e.g. 2026-06-21),lat=,lon=[,turbidity=]"
                 "[,albedo=]; the Preetham sky and the sun through that day (docs/sky.md).")


def _daylight(text: str | None, order: int):
    if not text:
        return None
    from ..viewer.daylight import daylight_tables, parse_daylight_option

    return daylight_tables(order, **parse_daylight_option(text))


def _check_port(port: int, host: str = "127.0.0.1") -> None:
    import socket

    if not 0 <= int(port) <= 65535:
        raise PrtkitError(f"--port must be 0..65535, got {port}")
    with socket.socket() as s:
        try:
            s.bind((host, int(port)))
        except OSError:
            raise PrtkitError(f"port {port} on {host} is already in use; pick another with --port, "
                              "or leave --port out to get a free one") from None


@click.command("view")
@click.argument("file", type=click.Path(dir_okay=True, path_type=Path))
@click.option("--port", type=int, default=None, help="Port on 127.0.0.1 (default: a free one).")
@click.option("--probe", "probes", multiple=True, type=click.Path(dir_okay=False, exists=True, path_type=Path),
              help="Extra light probe image(s) to offer (any layout prtkit reads).")
@click.option("--clusters", default=64, show_default=True, type=click.IntRange(min=1),
              help="CPCA clusters for a .prt.")
@click.option("--vectors", default=8, show_default=True, type=click.IntRange(min=1),
              help="CPCA vectors per cluster for a .prt.")
@click.option("--open/--no-open", "open_browser", default=False, help="Open the page in a browser.")
@click.option("--verbose", is_flag=True, help="Log every request.")
@window_option
@click.option("--daylight", default=None, help=DAYLIGHT_HELP)
@click.option("--volume", "volume_file", default=None, type=click.Path(dir_okay=False, path_type=Path),
              help="The scene's probe volume (.vol, `prtkit volume bake`, grid layout) or PRV "
                   "(.prv, `prtkit volume fit`) that lights --object.")
@click.option("--object", "object_file", default=None, type=click.Path(dir_okay=False, path_type=Path),
              help="A moving object's own vertex bake (.prt or .prtc), dragged through the scene (needs --volume).")
@click.option("--object-at", default=None, metavar="X,Y,Z", help="Where --object starts [default: low in the volume].")
@click.option("--object-scale", default=1.0, show_default=True, type=float, help="--object's scale.")
@click.option("--mesh", default="bunny", show_default=True,
              help="A translucency .prtp: bunny, leaf or a mesh file (as `prtkit params render`).")
@click.option("--mm-per-unit", type=FiniteFloat(0.0, min_open=True, unit="mm"), default=None,
              help="A translucency .prtp: millimetres per scene unit (default: bunny 1000, leaf 100, files 1).")
@click.option("--thickness", "thickness_file", type=click.Path(exists=True, dir_okay=False, path_type=Path),
              default=None, help="A translucency .prtp: painted thickness per vertex (.npy, mm).")
@click.option("--wrinkles", "n_wrinkles", type=click.IntRange(1, 64), default=6, show_default=True,
              help="A wrinkle .prtp: wrinkles across the forehead.")
@wrinkle_drive_options
def view_cmd(file: Path, port, probes, clusters, vectors, open_browser, verbose, window, daylight, volume_file,
             object_file, object_at, object_scale, mesh, mm_per_unit, thickness_file, n_wrinkles, drive):
    """Serve FILE (.prt, .prtc, .ldprt, .prtp, or a .prtm/.prtmc matrix bake) in the viewer on 127.0.0.1 until
    Ctrl-C.

    In the page: drag to orbit, shift+drag or right-drag to rotate the light, drop a .hdr to light with it.
    With --volume and --object: drag the object (or use the arrow keys, PageUp/PageDown) through the scene,
    lit by the volume (docs/volume.md).
    """
    from ..params.paramfile import is_params_file
    from ..viewer import build_payload, make_server
    from ..viewer.payload_ldprt import build_ldprt_payload, is_ldprt_file
    from ..viewer.server import PROBE_API

    if is_params_file(file):    # a parameterised model: thickness / amplitude sliders (viewer/src/params*.ts)
        from ..params.paramfile import load_params
        from .params_cmd import params_view_payload

        if port:
            _check_port(port)
        payload = params_view_payload(file, mesh, mm_per_unit, thickness_file, n_wrinkles,
                                      _probes(load_params(file).order, probes, window), drive=drive)
    elif is_ldprt_file(file):     # LDPRT: the glTF with its skin and animations (viewer/src/ldprt*.ts)
        from ..ldprt.model import load_ldprt

        model = load_ldprt(file)
        if port:
            _check_port(port)
        payload = build_ldprt_payload(model, name=file.name, probes=_probes(model.order, probes, window),
                                      server_api=PROBE_API)
    else:
        data = _load(file)
        if port:
            _check_port(port)  # before the compression, which can take a while
        lights = _is_light_maps(data)   # local lights: a slider per light (prtkit.viewer.payload_lights)
        day = None if lights else _daylight(daylight, data.order)
        moving = None  # read (and checked) before the scene's compression, which can take a while
        if volume_file is not None or object_file is not None:
            moving = _moving_object(data, volume_file, object_file, object_at, object_scale)
        click.echo(f"prtkit view: preparing {file.name} ...", err=True)
        if lights:
            from ..viewer.payload_lights import build_light_payload

            payload = build_light_payload(data, name=file.name, clusters=clusters, vectors=vectors)
        else:
            payload = build_payload(data, name=file.name, probes=_probes(data.order, probes, window,
                                                                         _rows(data, window)),
                                    clusters=clusters, vectors=vectors, server_api=PROBE_API, daylight=day,
                                    window=window)
        if moving is not None:
            moving(payload)
    payload.manifest.setdefault("window", window)   # how a dropped .hdr is windowed (every payload kind)
    srv = make_server(payload, port=port, quiet=not verbose)
    url = f"http://127.0.0.1:{srv.server_address[1]}/"
    click.echo(f"prtkit view: {file.name} at {url}  ({payload.total_bytes() / 2**20:.2f} MiB of data; "
               "Ctrl-C to stop)")
    sys.stdout.flush()
    if open_browser:
        import webbrowser

        webbrowser.open(url)
    try:
        srv.serve_forever(poll_interval=0.2)
    except KeyboardInterrupt:
        click.echo("prtkit view: stopped", err=True)
    finally:
        srv.server_close()


def _moving_object(data, volume_file, object_file, object_at, object_scale):
    """`prtkit view --volume --object`: read both files; returns payload -> payload with them added."""
    from ..viewer.payload_volume import add_volume, check_volume, load_object_bake
    from ..volume.store import load_volume

    if volume_file is None or object_file is None:
        raise click.BadParameter("--volume and --object go together", param_hint="--volume/--object")
    if volume_file.suffix.lower() == ".prv":                 # a parameterised radiance volume (payload_prv.py)
        from ..viewer.payload_prv import add_prv as add_volume, check_prv as check_volume
        from ..volume.prv.store import load_prv as load_volume
    vol = load_volume(volume_file)
    check_volume(vol, volume_file.name)
    order_in = vol.order_in if hasattr(vol, "order_in") else vol.samples.order_in
    if order_in > data.order:
        click.echo(f"note: the page lights {volume_file.name} with the scene's {data.order} bands of light; "
                   f"its higher bands (order_in {order_in}) see none", err=True)
    start = None
    if object_at is not None:
        from .volume_cmd import path_points

        start = path_points(object_at, "--object-at")
        if len(start) != 1:
            raise click.BadParameter(f"expected one point X,Y,Z, got {object_at!r}", param_hint="--object-at")
        start = start[0]
    if not np.isfinite(object_scale) or object_scale <= 0:
        raise click.BadParameter(f"must be > 0, got {object_scale}", param_hint="--object-scale")
    obj = load_object_bake(object_file)
    return lambda payload: add_volume(payload, vol, obj, name=object_file.name, start=start, scale=object_scale,
                                      volume_name=volume_file.name)


@click.command("export")
@click.argument("file", type=click.Path(dir_okay=True, path_type=Path))  # or a .prt.zarr store
@click.option("--web", "web_dir", type=OUTPUT_DIR,
              help="Write the viewer as a static site (index.html + assets + data) into this folder.")
@click.option("--gltf", "gltf_path", type=OUTPUT_FILE,
              help="Write a .glb: the mesh with the compressed transfer as vertex attributes.")
@click.option("--lighting", default=None,
              help="Probe for the lighting files: uffizi, grace, sky, or an image file (default uffizi).")
@click.option("--threejs-probe", type=OUTPUT_FILE,
              help="three.js LightProbe JSON (ObjectLoader) of the lighting.")
@click.option("--gltf-ibl", type=OUTPUT_FILE,
              help="EXT_lights_image_based block (irradianceCoefficients) of the lighting, JSON.")
@click.option("--unity-sh", type=OUTPUT_FILE,
              help="Unity SphericalHarmonicsL2 numbers of the lighting, JSON.")
@click.option("--filament-sh", type=OUTPUT_FILE,
              help="Filament IndirectLight irradiance (cmgen sh.txt lines).")
@click.option("--shaders", "shader_dir", type=OUTPUT_DIR,
              help="Copy the GLSL and HLSL decoding shaders into this folder.")
@click.option("--clusters", default=64, show_default=True, type=click.IntRange(min=1),
              help="CPCA clusters when FILE is a .prt.")
@click.option("--vectors", default=8, show_default=True, type=click.IntRange(min=1),
              help="CPCA vectors per cluster when FILE is a .prt.")
@click.option("--weights", type=click.Choice(["float32", "int16"]), default="float32", show_default=True,
              help="Weight storage in the .glb when FILE is a .prt.")
@window_option
@click.option("--daylight", default=None, help="With --web: " + DAYLIGHT_HELP)
@click.option("--json", "json_out", type=OUTPUT_FILE,
              help="FILE a .prv or .vol: its control points or probes lit by --lighting, as JSON for engines.")
@click.option("--transfer", is_flag=True, help="With --json and a .prv: the control points' transfer, unlit.")
def export_cmd(file: Path, web_dir, gltf_path, lighting, threejs_probe, gltf_ibl, unity_sh, filament_sh,
               shader_dir, clusters, vectors, weights, window, daylight, json_out, transfer):
    """Export FILE (.prt, .prtc, a matrix bake .prtm / .prtmc, or a volume .prv / .vol) for the web and for
    engines."""
    if file.suffix.lower() in (".prv", ".vol") or json_out or transfer:  # volumes (cli/prv_cmd.py, docs/prv.md)
        from .prv_cmd import export_volume

        others = {"--web": web_dir, "--gltf": gltf_path, "--threejs-probe": threejs_probe, "--gltf-ibl": gltf_ibl,
                  "--unity-sh": unity_sh, "--filament-sh": filament_sh, "--shaders": shader_dir}
        export_volume(file, json_out, lighting, transfer, [k for k, v in others.items() if v])
        return
    lighting_outs = {"threejs": threejs_probe, "gltf_ibl": gltf_ibl, "unity": unity_sh, "filament": filament_sh}
    if not (web_dir or gltf_path or shader_dir or any(lighting_outs.values())):
        raise click.UsageError("nothing to export: give --web, --gltf, --threejs-probe, --gltf-ibl, --unity-sh, "
                               "--filament-sh or --shaders")
    data = _load(file)
    matrices = getattr(data, "order_out", None) is not None        # a .prtm / .prtmc: glossy exports
    from ..io.prtcfile import PRTCData

    light_name, light = resolve_lighting(lighting or "uffizi", data.order, window, _rows(data, window)) \
        if (lighting or gltf_path or any(lighting_outs.values())) else (None, None)
    if web_dir:
        from ..viewer import build_payload, write_web_bundle

        if _is_light_maps(data):
            from ..viewer.payload_lights import build_light_payload

            payload = build_light_payload(data, name=file.name, clusters=clusters, vectors=vectors)
        else:
            probes = _probes(data.order, (), window, _rows(data, window))
            payload = build_payload(data, name=file.name, probes=probes,
                                    clusters=clusters, vectors=vectors, daylight=_daylight(daylight, data.order),
                                    window=window)
        payload.manifest.setdefault("window", window)   # the page windows a dropped .hdr the same way
        index = write_web_bundle(payload, web_dir)
        click.echo(f"prtkit export: viewer site in {web_dir} ({payload.total_bytes() / 2**20:.2f} MiB of data); "
                   f"serve it with any static server, e.g. `python -m http.server -d {web_dir}` ({index.name})")
    if gltf_path and matrices:
        from ..export import write_glb

        from ..compress.matrices import CompressedMatrices, compress_matrices

        comp = data if isinstance(data, CompressedMatrices) else compress_matrices(
            data, clusters=max(1, min(clusters, data.n_samples)), vectors=vectors)
        write_glb(gltf_path, comp, name=file.stem, extras={"prtkit": {
            "source": file.name, "lighting": {"name": light_name, "sh": np.asarray(light).tolist()}}})
        click.echo(f"prtkit export: {gltf_path} ({gltf_path.stat().st_size / 2**20:.2f} MiB)")
    elif gltf_path:
        from ..export import write_glb

        prtc = data
        if not isinstance(data, PRTCData):
            from ..compress import compress

            K = max(1, min(clusters, data.n_samples))
            prtc = compress(data, clusters=K, vectors=min(vectors, data.n_channels * data.order ** 2),
                            weights=weights)
        extras = {"prtkit": {"source": file.name, "lighting": {"name": light_name,
                                                               "sh": np.asarray(light).tolist()}}}
        write_glb(gltf_path, prtc, name=file.stem, extras=extras)
        click.echo(f"prtkit export: {gltf_path} ({gltf_path.stat().st_size / 2**20:.2f} MiB)")
    if any(lighting_outs.values()):
        from ..export import WRITERS

        for kind, out in lighting_outs.items():
            if out:
                WRITERS[kind](out, light, light_name)
                click.echo(f"prtkit export: {kind} lighting ({light_name}) -> {out}")
    if shader_dir:
        from ..export import SHADER_DIR

        from .._util import atomic_path

        # the CPCA decoders (prtkit ldprt export has its own); matrices: the glossy ones + the shared fragment
        names = ("prt_glossy.vert.glsl", "prt_glossy.hlsl", "prt_cpca.frag.glsl") if matrices else None
        for f in sorted(SHADER_DIR.glob("prt_cpca*")) if names is None else [SHADER_DIR / n for n in names]:
            if f.is_file():
                with atomic_path(shader_dir / f.name) as tmp:
                    shutil.copyfile(f, tmp)
        click.echo(f"prtkit export: shaders -> {shader_dir}")


COMMANDS = [view_cmd, export_cmd]
