"""Mesh files through trimesh: OBJ (+MTL), PLY, STL, OFF, glTF/GLB (docs/scenes.md, "Mesh files").

`load_mesh_file` returns plain arrays in world space, one `MeshPart` per mesh instance of the file (a glTF node,
an OBJ material group), with the node transform applied. Nothing is merged or reordered beyond what the format
forces (`process=False`): PLY, OFF and glTF keep the file's vertex order; an OBJ gets one vertex per distinct
v/vt pair (trimesh), an STL one vertex per triangle corner (STL stores no shared vertices).

Albedo sources, all turned into linear RGB: a glTF material's baseColorFactor (linear) times its
baseColorTexture (sRGB), an OBJ material's Kd (linear) times its map_Kd (sRGB), 8-bit vertex colours (sRGB).
"""

from __future__ import annotations

import io
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import PrtkitError

__all__ = ["MESH_SUFFIXES", "MeshPart", "load_mesh_file", "srgb_to_linear"]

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
    vertex_colors : (V, 3) float64 or None
        Linear RGB in [0, 1].
    base_color : (3,) float64 or None
        Linear RGB factor of the material (multiplies the texture).
    texture : (H, W, 3) float32 or None
        Linear RGB albedo texture, row 0 = top of the image (v = 1).
    notes : list of str
        What the loader noticed (e.g. a texture it could not read).
    """

    name: str
    vertices: np.ndarray
    faces: np.ndarray
    normals: np.ndarray | None = None
    uvs: np.ndarray | None = None
    vertex_colors: np.ndarray | None = None
    base_color: np.ndarray | None = None
    texture: np.ndarray | None = None
    notes: list = field(default_factory=list)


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
    if not np.allclose(transform, np.eye(4)):
        m3 = transform[:3, :3]
        v = v @ m3.T + transform[:3, 3]
        if normals is not None:
            normals = normals @ np.linalg.inv(m3)  # inverse transpose, applied to row vectors
        if np.linalg.det(m3) < 0:  # a mirroring transform turns the winding inside out: undo it
            f = f[:, ::-1].copy()
    return MeshPart(name=name, vertices=v, faces=f, normals=normals, uvs=uvs, vertex_colors=colors,
                    base_color=base, texture=texture, notes=notes)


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


def _load_trimesh(path: Path, suffix: str):
    import trimesh

    if suffix == ".stl":  # trimesh decodes ASCII STL with charset_normalizer when it is not UTF-8
        return trimesh.load(io.BytesIO(_stl_bytes(path.read_bytes())), file_type="stl", process=False)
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
