"""Scene files (TOML or JSON) and bare mesh files -> `Scene` (docs/scenes.md).

A scene file lists objects; each names a mesh file (relative to the scene file) or a built-in shape, a role, an
optional albedo overriding the mesh's material, an orientation policy and a transform::

    name = "bunny on a plane"

    [[objects]]
    name = "bunny"
    mesh = "bun_zipper.ply"
    role = "receiver"            # receiver (baked) | blocker (shadows and bounces only)
    albedo = [0.8, 0.8, 0.8]     # linear RGB, or one number; default: the mesh's material, else 0.8
    orient = "auto"              # auto | keep | flip (default: auto for meshes, keep for shapes)
    scale = 1.0                  # number or [sx, sy, sz]
    rotate = [0, 0, 0]           # degrees about x, then y, then z
    translate = [0, 0, 0]
    subsurface = "marble"        # translucent (docs/subsurface.md): a material name or a table
    brdf = { kind = "phong", exponent = 32, specular = 0.5 }   # glossy (docs/glossy.md); default Lambertian
    emission = [0, 0, 0]         # emitted radiance of the front faces (default: the material's Ke / emissive)

    [[objects]]
    name = "ground"
    shape = "plane"              # plane | box | sphere | disk, with that shape's parameters
    size = [1.0, 1.0]
    divisions = 64
    albedo = [0.6, 0.45, 0.35]

    [[lights]]                   # local lights (prtkit.scene.local_lights, docs/scenes.md "Lights")
    name = "lamp"
    kind = "point"               # point | spot | quad
    position = [0, 1, 0]
    power = 10                   # or intensity (point, spot) / radiance (quad); color = [r, g, b] multiplies

A bare mesh file (or a glTF with several nodes) gives a scene where every mesh part is a receiver.
"""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

import numpy as np

from ..errors import PrtkitError
from ..io.meshes import MESH_SUFFIXES, MeshPart, load_mesh_file
from .brdf import brdf_from_spec
from .local_lights import lights_from_spec
from .objects import ROLES, Scene, SceneObject
from .repair import repair_mesh
from .shapes import SHAPES
from .texture import sample_texture

__all__ = ["load_scene", "object_from_arrays", "DEFAULT_ALBEDO", "SCENE_SUFFIXES"]

#: Albedo of a mesh with no material, colours or scene-file albedo.
DEFAULT_ALBEDO = 0.8
SCENE_SUFFIXES = (".toml", ".json")
_OBJECT_KEYS = {"name", "mesh", "shape", "role", "albedo", "orient", "scale", "rotate", "translate", "matrix",
                "size", "divisions", "inward", "radius", "subdivisions", "segments", "subsurface", "brdf",
                "emission"}


def _albedo_value(value, where: str) -> np.ndarray:
    if isinstance(value, bool) or (isinstance(value, (list, tuple)) and any(isinstance(x, bool) for x in value)):
        raise PrtkitError(f"{where}: albedo must be one number or three numbers in [0, 1] (linear RGB), "
                          f"got {value!r}")
    try:
        a = np.asarray(value, dtype=np.float64).ravel()
    except (TypeError, ValueError):
        raise PrtkitError(f"{where}: albedo must be one number or three numbers in [0, 1] (linear RGB), "
                          f"got {value!r}") from None
    if a.size == 1:
        a = np.repeat(a, 3)
    if a.size != 3 or not np.all(np.isfinite(a)) or a.min() < 0 or a.max() > 1:
        raise PrtkitError(f"{where}: albedo must be one number or three numbers in [0, 1], got {value!r}")
    return a


def _emission_value(value, where: str) -> np.ndarray:
    """An object's `emission`: one number or three, >= 0 (radiance, linear RGB)."""
    try:
        e = np.asarray(value, dtype=np.float64).ravel()
    except (TypeError, ValueError):
        e = np.zeros(0)
    if isinstance(value, bool) or e.size not in (1, 3) or not np.all(np.isfinite(e)):
        raise PrtkitError(f"{where}: emission must be one number or three (radiance, linear RGB), got {value!r}")
    if e.min() < 0:
        raise PrtkitError(f"{where}: negative emission {value!r} (a light emits power >= 0)")
    return np.repeat(e, 3) if e.size == 1 else e


def object_from_arrays(name, vertices, faces, *, normals=None, uvs=None, albedo=None, vertex_colors=None,
                       base_color=None, texture=None, role="receiver", orient="auto", source="",
                       notes=(), lightmap_uvs=None) -> SceneObject:
    """Repair a world-space mesh and resolve its albedo into a `SceneObject`.

    Albedo precedence: `albedo` (explicit) > texture (times base_color) through UVs > vertex colours >
    base_color > DEFAULT_ALBEDO.

    Examples
    --------
    >>> from prtkit.scene.shapes import sphere_mesh
    >>> v, f, _ = sphere_mesh(1.0, 1)
    >>> object_from_arrays("ball", v, f, albedo=0.5).albedo[0]
    array([0.5, 0.5, 0.5])
    """
    if role not in ROLES:
        raise PrtkitError(f"object {name!r}: role must be one of {', '.join(ROLES)}, got {role!r}")
    # errors name the file (full path) when the object came from one
    if not source or source.startswith("shape:"):
        label = f"object {name!r}"
    else:
        label = source if str(name) == Path(source).stem else f"{source} ({name})"
    v, f, n, active, repairs = repair_mesh(vertices, faces, normals, name=label, orient=orient)
    repairs = list(notes) + repairs
    nv = len(v)
    tex = None
    if albedo is not None:
        alb = np.broadcast_to(_albedo_value(albedo, f"object {name!r}"), (nv, 3)).copy()
    elif texture is not None and uvs is not None:
        factor = np.ones(3) if base_color is None else np.asarray(base_color, dtype=np.float64)
        tex = (np.asarray(texture, dtype=np.float32) * factor.astype(np.float32)).astype(np.float32)
        alb = sample_texture(tex, uvs)
    elif vertex_colors is not None:
        alb = np.asarray(vertex_colors, dtype=np.float64)
    elif base_color is not None:
        alb = np.broadcast_to(np.asarray(base_color, dtype=np.float64), (nv, 3)).copy()
    else:
        alb = np.full((nv, 3), DEFAULT_ALBEDO)
    alb = np.clip(alb, 0.0, 1.0)
    uv = None if uvs is None else np.asarray(uvs, dtype=np.float64)
    if uv is not None and not np.all(np.isfinite(uv)):
        raise PrtkitError(f"object {name!r}: UVs contain NaN or infinite values")
    lm = None if lightmap_uvs is None else np.asarray(lightmap_uvs, dtype=np.float64)
    if lm is not None and not np.all(np.isfinite(lm)):
        raise PrtkitError(f"object {name!r}: light-map UVs (TEXCOORD_1) contain NaN or infinite values")
    return SceneObject(name=str(name), vertices=v, faces=f, normals=n, uvs=uv, albedo=alb, role=role,
                       texture=tex, active=active, source=source, repairs=repairs, lightmap_uvs=lm)


def _transform(spec: dict, where: str) -> np.ndarray:
    """4x4 matrix of an object entry: `matrix`, or translate * Rz * Ry * Rx * scale."""
    if "matrix" in spec:
        try:
            m = np.asarray(spec["matrix"], dtype=np.float64)
        except (TypeError, ValueError):
            m = np.zeros(0)
        if m.shape != (4, 4) or not np.all(np.isfinite(m)):
            raise PrtkitError(f"{where}: matrix must be 4x4 numbers (row-major)")
        return m
    try:
        s = np.broadcast_to(np.asarray(spec.get("scale", 1.0), dtype=np.float64), (3,))
        rx, ry, rz = np.radians(np.asarray(spec.get("rotate", [0, 0, 0]), dtype=np.float64).reshape(3))
        t = np.asarray(spec.get("translate", [0, 0, 0]), dtype=np.float64).reshape(3)
    except (ValueError, TypeError):
        raise PrtkitError(f"{where}: scale, rotate and translate must be numbers (rotate, translate: 3 each)") \
            from None
    if not (np.all(np.isfinite(s)) and np.all(np.isfinite(t)) and np.all(np.isfinite([rx, ry, rz]))):
        raise PrtkitError(f"{where}: scale, rotate and translate must be finite numbers")
    if np.any(s == 0):
        raise PrtkitError(f"{where}: scale must not be zero")
    cx, sx, cy, sy, cz, sz = np.cos(rx), np.sin(rx), np.cos(ry), np.sin(ry), np.cos(rz), np.sin(rz)
    r = (np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]]) @ np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
         @ np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]]))
    m = np.eye(4)
    m[:3, :3] = r * s
    m[:3, 3] = t
    return m


def _apply(m: np.ndarray, part: MeshPart) -> MeshPart:
    if np.allclose(m, np.eye(4)):
        return part
    m3 = m[:3, :3]
    part.vertices = part.vertices @ m3.T + m[:3, 3]
    if part.normals is not None:
        part.normals = part.normals @ np.linalg.inv(m3)
    if np.linalg.det(m3) < 0:
        part.faces = part.faces[:, ::-1].copy()
    return part


def _objects_from_entry(spec: dict, base: Path, where: str) -> list[SceneObject]:
    unknown = set(spec) - _OBJECT_KEYS
    if unknown:
        raise PrtkitError(f"{where}: unknown key(s) {', '.join(sorted(unknown))} "
                          f"(known: {', '.join(sorted(_OBJECT_KEYS))})")
    for key in ("name", "mesh", "shape", "role", "orient"):
        if key in spec and not isinstance(spec[key], str):
            raise PrtkitError(f"{where}: `{key}` must be a string, got {spec[key]!r}")
    role = spec.get("role", "receiver")
    # built-in shapes wind as documented (a box with inward = true faces in); only files need the auto test
    orient = spec.get("orient", "keep" if "shape" in spec else "auto")
    albedo = spec.get("albedo")
    m = _transform(spec, where)
    if ("mesh" in spec) == ("shape" in spec):
        raise PrtkitError(f"{where}: give exactly one of `mesh` (a file) or `shape` ({', '.join(SHAPES)})")
    if "shape" in spec:
        shape = spec["shape"]
        if shape not in SHAPES:
            raise PrtkitError(f"{where}: unknown shape {shape!r} (known: {', '.join(SHAPES)})")
        fn, params = SHAPES[shape]
        extra = {k for k in ("size", "divisions", "inward", "radius", "subdivisions", "segments")
                 if k in spec and k not in params}
        if extra:
            raise PrtkitError(f"{where}: shape {shape!r} takes {', '.join(params)}, not {', '.join(sorted(extra))}")
        try:
            v, f, uv = fn(**{k: spec[k] for k in params if k in spec})
        except (TypeError, ValueError) as e:
            raise PrtkitError(f"{where}: bad {shape} parameters ({e})") from None
        name = spec.get("name", shape)
        part = _apply(m, MeshPart(name=name, vertices=v, faces=f, uvs=uv))
        return [object_from_arrays(name, part.vertices, part.faces, uvs=part.uvs, albedo=albedo, role=role,
                                   orient=orient, source=f"shape:{shape}")]
    mesh_path = Path(spec["mesh"])
    if not mesh_path.is_absolute():
        mesh_path = base / mesh_path
    parts = load_mesh_file(mesh_path)
    name = spec.get("name", mesh_path.stem)
    out = []
    for part in parts:
        part = _apply(m, part)
        pname = name if len(parts) == 1 else f"{name}/{part.name}"
        out.append(object_from_arrays(pname, part.vertices, part.faces, normals=part.normals, uvs=part.uvs,
                                      albedo=albedo, vertex_colors=part.vertex_colors, base_color=part.base_color,
                                      texture=part.texture, role=role, orient=orient, source=str(mesh_path),
                                      notes=part.notes, lightmap_uvs=part.lightmap_uvs))
        out[-1].emission = part.emission
    return out


def _read_scene_file(path: Path) -> dict:
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise PrtkitError(f"{path}: cannot read scene file ({e})") from None
    try:
        return tomllib.loads(text) if path.suffix.lower() == ".toml" else json.loads(text)
    except (tomllib.TOMLDecodeError, json.JSONDecodeError) as e:
        raise PrtkitError(f"{path}: not a valid {path.suffix[1:].upper()} scene file ({e})") from None
    except RecursionError:
        raise PrtkitError(f"{path}: nested too deeply to be a scene file") from None


def load_scene(path) -> Scene:
    """Load a scene file (.toml / .json) or a bare mesh file into a `Scene`.

    Examples
    --------
    >>> scene = load_scene("tests/data/meshes/bun_zipper.ply")          # doctest: +SKIP
    >>> scene.objects[0].repairs[0]                                          # doctest: +SKIP
    '1113 vertices are used by no triangle: kept in place, zero transfer'
    """
    path = Path(path)
    if not path.exists():
        raise PrtkitError(f"{path}: no such file")
    suffix = path.suffix.lower()
    if suffix in MESH_SUFFIXES:
        parts = load_mesh_file(path)
        objs = []
        for part in parts:
            objs.append(object_from_arrays(part.name if len(parts) > 1 else path.stem, part.vertices, part.faces,
                                           normals=part.normals, uvs=part.uvs, vertex_colors=part.vertex_colors,
                                           base_color=part.base_color, texture=part.texture, source=str(path),
                                           notes=part.notes, lightmap_uvs=part.lightmap_uvs))
            objs[-1].emission = part.emission
        names = [o.name for o in objs]
        for i, o in enumerate(objs):  # glTF node names may repeat
            if names.count(o.name) > 1:
                o.name = f"{o.name}.{i}"
        return Scene(objects=objs, name=path.stem, source=str(path))
    if suffix not in SCENE_SUFFIXES:
        raise PrtkitError(f"{path}: unknown scene format {suffix or '(no suffix)'!r} "
                          f"(a scene file is .toml or .json; meshes: {', '.join(MESH_SUFFIXES)})")
    spec = _read_scene_file(path)
    if not isinstance(spec, dict) or not isinstance(spec.get("objects"), list) or not spec["objects"]:
        raise PrtkitError(f"{path}: a scene file needs a non-empty `objects` list ([[objects]] in TOML)")
    unknown = set(spec) - {"name", "objects", "lights"}
    if unknown:
        raise PrtkitError(f"{path}: unknown top-level key(s) {', '.join(sorted(unknown))} "
                          f"(known: name, objects, lights)")
    lights = lights_from_spec(spec["lights"], str(path)) if "lights" in spec else []
    objs = []
    for i, entry in enumerate(spec["objects"]):
        if not isinstance(entry, dict):
            raise PrtkitError(f"{path}: objects[{i}] must be a table")
        where = f"{path}: objects[{i}]" + (f" ({entry['name']!r})" if isinstance(entry.get("name"), str) else "")
        try:
            new = _objects_from_entry(entry, path.parent, where)
        except PrtkitError as e:
            msg = str(e)
            own = f"object {entry.get('name')!r}: "   # the object is already named in `where`
            msg = msg[len(own):] if msg.startswith(own) and isinstance(entry.get("name"), str) else msg
            raise PrtkitError(msg if msg.startswith(where) else f"{where}: {msg}") from None
        brdf = brdf_from_spec(entry["brdf"], where) if "brdf" in entry else None
        emission = _emission_value(entry["emission"], where) if "emission" in entry else None
        for o in new:  # a translucent material, read by the baker (prtkit.bake.subsurface.materials)
            o.subsurface = entry.get("subsurface")
            o.brdf = brdf
            if emission is not None:
                o.emission = emission if np.any(emission > 0) else None
        objs.extend(new)
    try:
        return Scene(objects=objs, name=str(spec.get("name", path.stem)), source=str(path), lights=lights)
    except PrtkitError as e:
        raise PrtkitError(f"{path}: {e}") from None
