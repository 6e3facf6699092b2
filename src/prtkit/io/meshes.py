"""Mesh files through trimesh: OBJ (+MTL), PLY, STL, OFF, glTF/GLB (docs/scenes.md, "Mesh files").

`load_mesh_file` returns plain arrays in world space, one `MeshPart` per mesh instance of the file (a glTF node,
an OBJ material group), with the node transform applied. Nothing is merged or reordered beyond what the format
forces (`process=False`): PLY, OFF and glTF keep the file's vertex order; an OBJ gets one vertex per distinct
v/vt pair (trimesh), an STL one vertex per triangle corner (STL stores no shared vertices).

glTF: TEXCOORD_1 (the light-map UV set by convention) is read into `MeshPart.lightmap_uvs`; image URIs are
percent-decoded (`textures%2Fgrass.webp`), so WebP textures (EXT_texture_webp, decoded by Pillow) load.

Albedo sources, all turned into linear RGB: a glTF material's baseColorFactor (linear) times its
baseColorTexture (sRGB), an OBJ material's Kd (linear) times its map_Kd (sRGB), 8-bit vertex colours (sRGB).
"""

from __future__ import annotations

import io
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import PrtkitError

__all__ = ["MESH_SUFFIXES", "MeshPart", "load_mesh_file", "srgb_to_linear", "uv_area"]

#: File suffixes read as meshes.
MESH_SUFFIXES = (".obj", ".ply", ".stl", ".off", ".gltf", ".glb")


@dataclass
class MeshPart:
    """One mesh instance from a file, in world space.

    Attributes
    ----------
    name : str
    vertices : (V, 3) float64
    faces : (F, 3) int64
    normals : (V, 3) float64 or None
        Normals stored in the file (transformed with the inverse transpose), else None.
    uvs : (V, 2) float64 or None
        TEXCOORD_0 (texture lookups), v = 0 at the bottom of the image.
    lightmap_uvs : (V, 2) float64 or None
        glTF TEXCOORD_1 (a light-map layout), same convention.
    vertex_colors : (V, 3) float64 or None
        Linear RGB in [0, 1].
    base_color : (3,) float64 or None
        Linear RGB factor of the material (multiplies the texture).
    texture : (H, W, 3) float32 or None
        Linear RGB albedo texture, row 0 = top of the image (v = 1).
    notes : list of str
        What the loader noticed (e.g. a texture it could not read).
    emission : (3,) float64 or None
        Emitted radiance of the material (OBJ ``Ke``; glTF ``emissiveFactor`` times
        ``KHR_materials_emissive_strength``), None when it emits nothing.
    """

    name: str
    vertices: np.ndarray
    faces: np.ndarray
    normals: np.ndarray | None = None
    uvs: np.ndarray | None = None
    vertex_colors: np.ndarray | None = None
    lightmap_uvs: np.ndarray | None = None
    base_color: np.ndarray | None = None
    texture: np.ndarray | None = None
    notes: list = field(default_factory=list)
    emission: np.ndarray | None = None


def srgb_to_linear(c) -> np.ndarray:
    """sRGB-encoded values in [0, 1] to linear (IEC 61966-2-1 EOTF), float64."""
    c = np.asarray(c, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def _image_to_linear(img) -> np.ndarray:
    a = np.asarray(img.convert("RGB"), dtype=np.float32) / 255.0
    return srgb_to_linear(a).astype(np.float32)


def _material_albedo(mesh, notes: list) -> tuple[np.ndarray | None, np.ndarray | None, np.ndarray | None]:
    """(base_color, texture, uvs) of a trimesh mesh's material, or Nones."""
    import trimesh

    vis = mesh.visual
    if not isinstance(vis, trimesh.visual.TextureVisuals) or vis.material is None:
        return None, None, None
    mat = vis.material
    uvs = None if vis.uv is None else np.asarray(vis.uv, dtype=np.float64)
    base = None
    image = None
    if isinstance(mat, trimesh.visual.material.PBRMaterial):
        if mat.baseColorFactor is not None:
            base = np.asarray(mat.baseColorFactor, dtype=np.float64)[:3] / 255.0
        image = mat.baseColorTexture
    else:  # SimpleMaterial (OBJ/MTL): the float Kd survives in kwargs; `diffuse` is rounded to 8 bits
        kd = getattr(mat, "kwargs", {}).get("kd")
        if kd is not None and len(kd) >= 3:
            base = np.asarray([float(x) for x in kd[:3]])
        elif getattr(mat, "diffuse", None) is not None:
            base = np.asarray(mat.diffuse, dtype=np.float64)[:3] / 255.0
        image = getattr(mat, "image", None)
    texture = None
    if image is not None:
        try:
            texture = _image_to_linear(image)
        except Exception as e:  # a texture PIL cannot decode: bake with the factor alone, and say so
            notes.append(f"texture not readable ({type(e).__name__}); using the material colour only")
    if texture is not None and uvs is None:
        notes.append("material has a texture but the mesh has no UVs; texture ignored")
        texture = None
    return base, texture, uvs


def _material_emission(mesh) -> np.ndarray | None:
    """Emitted radiance (3,) of a trimesh mesh's material (OBJ ``Ke``, glTF ``emissiveFactor``, already times
    its ``KHR_materials_emissive_strength``: see `_gltf_json_for_trimesh`), or None when it emits nothing."""
    import trimesh

    mat = getattr(mesh.visual, "material", None)
    if mat is None:
        return None
    if isinstance(mat, trimesh.visual.material.PBRMaterial):
        e = mat.emissiveFactor
    else:
        e = getattr(mat, "kwargs", {}).get("ke")
    try:
        e = np.asarray([float(x) for x in np.ravel(e)[:3]]) if e is not None else None
    except (TypeError, ValueError):
        return None
    if e is None or e.shape != (3,) or not np.all(np.isfinite(e)) or not np.any(e > 0):
        return None
    return np.maximum(e, 0.0)


def uv_area(uv: np.ndarray, faces: np.ndarray) -> float:
    """Total unsigned UV-space area of the faces (half the |cross product| of each triangle's UV edges).

    Examples
    --------
    >>> uv_area(np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]), np.array([[0, 1, 2]]))
    0.5
    """
    a, b, c = uv[faces[:, 0]], uv[faces[:, 1]], uv[faces[:, 2]]
    return float(0.5 * np.abs((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1])
                              - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])).sum())


def _vertex_colors(mesh) -> np.ndarray | None:
    import trimesh

    vis = mesh.visual
    if isinstance(vis, trimesh.visual.ColorVisuals) and vis.kind == "vertex":
        c = np.asarray(vis.vertex_colors, dtype=np.float64)[:, :3] / 255.0
        return srgb_to_linear(c)
    return None


def _part_from_trimesh(name: str, mesh, transform: np.ndarray) -> MeshPart:
    notes: list[str] = []
    v = np.asarray(mesh.vertices, dtype=np.float64)
    f = np.asarray(mesh.faces, dtype=np.int64).reshape(-1, 3)
    normals = None
    if "vertex_normals" in mesh._cache:  # normals that came from the file (trimesh caches them on load)
        normals = np.asarray(mesh._cache["vertex_normals"], dtype=np.float64)
        if normals.shape != v.shape:
            normals = None
    base, texture, uvs = _material_albedo(mesh, notes)
    colors = _vertex_colors(mesh)
    lightmap = mesh.vertex_attributes.get(_TEXCOORD_1)
    if lightmap is not None:
        lightmap = np.asarray(lightmap, dtype=np.float64).reshape(-1, 2).copy()
        lightmap[:, 1] = 1.0 - lightmap[:, 1]  # glTF's origin is the top left; trimesh's (and ours) bottom left
        if len(lightmap) != len(v):
            lightmap = None
        elif uv_area(lightmap, f) <= 0.0:  # e.g. every vertex at one point (Godot's mannequiny exports that)
            notes.append("TEXCOORD_1 has zero UV area (a placeholder, not a light-map layout); ignored")
            lightmap = None
    if not np.allclose(transform, np.eye(4)):
        m3 = transform[:3, :3]
        v = v @ m3.T + transform[:3, 3]
        if normals is not None:
            normals = normals @ np.linalg.inv(m3)  # inverse transpose, applied to row vectors
        if np.linalg.det(m3) < 0:  # a mirroring transform turns the winding inside out: undo it
            f = f[:, ::-1].copy()
    return MeshPart(name=name, vertices=v, faces=f, normals=normals, uvs=uvs, vertex_colors=colors,
                    lightmap_uvs=lightmap, base_color=base, texture=texture, notes=notes,
                    emission=_material_emission(mesh))


def _normalise_obj(text: str) -> str:
    """OBJ text that trimesh 5.2 reads right: single spaces, absolute face indices.

    trimesh's OBJ reader skips `v<TAB>x y z` lines and mis-resolves relative (negative) indices (the Cornell
    box's `f -4 -3 -2 -1` picks vertices of another object), so both are rewritten first: index -k refers to
    the k-th most recent v / vt / vn.
    """
    counts = {"v": 0, "vt": 0, "vn": 0}
    kinds = ("v", "vt", "vn")
    out = []
    for line in text.splitlines():
        toks = line.split()
        head = toks[0] if toks else ""
        if head in counts or head in ("f", "g", "o", "usemtl", "mtllib", "s"):
            line = " ".join(toks)
        if head in counts:
            counts[head] += 1
        elif head == "f" and "-" in line:
            items = []
            for tok in line.split()[1:]:
                comps = tok.split("/")
                for k, c in enumerate(comps[:3]):
                    if c.startswith("-"):
                        comps[k] = str(counts[kinds[k]] + int(c) + 1)
                items.append("/".join(comps))
            line = "f " + " ".join(items)
        out.append(line)
    return "\n".join(out) + "\n"


def _stl_bytes(data: bytes) -> bytes:
    """An STL as trimesh can read it without charset_normalizer: ASCII STL text re-encoded as UTF-8 (bytes that
    are not UTF-8, e.g. a Latin-1 name on the `solid` line, become U+FFFD); binary STL unchanged."""
    n = int.from_bytes(data[80:84], "little") if len(data) >= 84 else -1
    if len(data) == 84 + 50 * n or not data.lstrip().lower().startswith(b"solid"):
        return data  # binary (its size matches its triangle count), or not ASCII STL at all
    return data.decode("utf-8", errors="replace").encode("utf-8")


def _check_gltf_json(path: Path) -> None:
    import json

    try:
        doc = json.loads(path.read_bytes())
    except (ValueError, RecursionError) as e:
        raise PrtkitError(f"{path}: not a readable GLTF mesh (not valid JSON: {e})") from None
    if not isinstance(doc, dict) or "asset" not in doc:
        raise PrtkitError(f"{path}: not a readable GLTF mesh (no glTF `asset` object)")


#: Name under which trimesh keeps TEXCOORD_1 (it reads TEXCOORD_0 only, and custom attributes starting "_").
_TEXCOORD_1 = "_TEXCOORD_1"


def _gltf_json_for_trimesh(tree: dict) -> dict:
    """The glTF JSON with TEXCOORD_1 renamed to `_TEXCOORD_1` (trimesh then keeps it as a vertex attribute) and
    image URIs percent-decoded (glTF URIs are URI-encoded; trimesh's file resolver looks them up verbatim)."""
    from urllib.parse import unquote

    for mesh in tree.get("meshes", []):
        for prim in mesh.get("primitives", []):
            attrs = prim.get("attributes", {})
            if "TEXCOORD_1" in attrs and _TEXCOORD_1 not in attrs:
                attrs[_TEXCOORD_1] = attrs.pop("TEXCOORD_1")
    for mat in tree.get("materials", []):  # trimesh drops the extension: fold the strength into the factor
        ext = mat.get("extensions", {}) if isinstance(mat, dict) else {}
        strength = ext.get("KHR_materials_emissive_strength", {}).get("emissiveStrength") \
            if isinstance(ext, dict) and isinstance(ext.get("KHR_materials_emissive_strength"), dict) else None
        if isinstance(strength, (int, float)) and not isinstance(strength, bool) and "emissiveFactor" in mat:
            mat["emissiveFactor"] = [float(x) * float(strength) for x in mat["emissiveFactor"]]
    for image in tree.get("images", []):
        uri = image.get("uri")
        if isinstance(uri, str) and not uri.startswith("data:"):
            image["uri"] = unquote(uri)
    return tree


def _rewrite_glb(data: bytes) -> bytes:
    """A GLB container with its JSON chunk passed through `_gltf_json_for_trimesh` (binary chunk unchanged)."""
    import json
    import struct

    magic, version, _ = struct.unpack_from("<4sII", data, 0)
    length, kind = struct.unpack_from("<I4s", data, 12)
    if magic != b"glTF" or kind != b"JSON":
        return data  # not a GLB trimesh understands either; let it report the error
    tree = _gltf_json_for_trimesh(json.loads(data[20:20 + length]))
    chunk = json.dumps(tree, separators=(",", ":")).encode()
    chunk += b" " * (-len(chunk) % 4)  # chunks are 4-byte aligned, JSON padded with spaces
    rest = data[20 + length:]
    return struct.pack("<4sII", b"glTF", version, 20 + len(chunk) + len(rest)) + \
        struct.pack("<I4s", len(chunk), b"JSON") + chunk + rest


def _load_trimesh(path: Path, suffix: str):
    import json

    import trimesh

    if suffix == ".stl":  # trimesh decodes ASCII STL with charset_normalizer when it is not UTF-8
        return trimesh.load(io.BytesIO(_stl_bytes(path.read_bytes())), file_type="stl", process=False)
    if suffix == ".glb":
        return trimesh.load(io.BytesIO(_rewrite_glb(path.read_bytes())), file_type="glb", process=False,
                            force=None)
    if suffix == ".gltf":
        tree = _gltf_json_for_trimesh(json.loads(path.read_text(encoding="utf-8")))
        resolver = trimesh.resolvers.FilePathResolver(str(path))  # buffers and images beside the file
        return trimesh.load(io.BytesIO(json.dumps(tree).encode()), file_type="gltf", resolver=resolver,
                            process=False, force=None)
    if suffix != ".obj":
        return trimesh.load(str(path), process=False, force=None)
    text = path.read_text(encoding="utf-8", errors="replace")
    resolver = trimesh.resolvers.FilePathResolver(str(path))  # finds the .mtl and textures beside the file
    return trimesh.load(io.StringIO(_normalise_obj(text)), file_type="obj", resolver=resolver,
                        process=False)


def load_mesh_file(path) -> list[MeshPart]:
    """Read a mesh file into world-space parts.

    Parameters
    ----------
    path : str or Path
        .obj, .ply, .stl, .off, .gltf or .glb.

    Returns
    -------
    list of MeshPart, at least one, each with at least one face.

    Raises
    ------
    PrtkitError
        Missing file, unknown suffix, unreadable or empty mesh (the message names the file).

    Examples
    --------
    >>> parts = load_mesh_file("bun_zipper.ply")     # doctest: +SKIP
    >>> parts[0].vertices.shape                        # doctest: +SKIP
    (35947, 3)
    """
    import trimesh

    path = Path(path)
    if not path.exists():
        raise PrtkitError(f"{path}: no such file")
    if not path.is_file():
        raise PrtkitError(f"{path}: not a file")
    suffix = path.suffix.lower()
    if suffix not in MESH_SUFFIXES:
        raise PrtkitError(f"{path}: unknown mesh format {suffix or '(no suffix)'!r} "
                          f"(known: {', '.join(MESH_SUFFIXES)})")
    if path.stat().st_size == 0:
        raise PrtkitError(f"{path}: the file is empty (0 bytes), not a {suffix[1:].upper()} mesh")
    if suffix == ".gltf":  # trimesh reports broken glTF JSON as "FileNotFoundError: model.gltf"
        _check_gltf_json(path)
    try:
        loaded = _load_trimesh(path, suffix)
    except Exception as e:  # trimesh raises many types on corrupt input; all mean "unreadable"
        raise PrtkitError(f"{path}: not a readable {suffix[1:].upper()} mesh ({type(e).__name__}: {e})") from None
    parts: list[MeshPart] = []
    if isinstance(loaded, trimesh.Scene):
        for node in loaded.graph.nodes_geometry:
            transform, geom_name = loaded.graph[node]
            mesh = loaded.geometry.get(geom_name)
            if isinstance(mesh, trimesh.Trimesh) and len(mesh.faces):
                name = str(node if node != geom_name else geom_name)
                parts.append(_part_from_trimesh(name, mesh, np.asarray(transform, dtype=np.float64)))
    elif isinstance(loaded, trimesh.Trimesh):
        if len(loaded.faces):
            parts.append(_part_from_trimesh(path.stem, loaded, np.eye(4)))
    else:
        raise PrtkitError(f"{path}: the mesh is empty (no triangles; trimesh read a {type(loaded).__name__})")
    if not parts:
        raise PrtkitError(f"{path}: the mesh is empty (no triangles)")
    return parts
