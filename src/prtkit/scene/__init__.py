"""Scenes: meshes with transforms, albedo and roles, and ray casting through Embree.

    Scene, SceneObject     plain world-space data (objects.py)
    load_scene(path)       a scene file (.toml/.json) or a bare mesh file (scenefile.py)
    demo_scene()           the built-in bunny on a ground plane (demo.py)
    repair_mesh            checks and repairs: winding, degenerate faces, normals (repair.py)
    RayCaster              Embree queries (raycast.py)
"""

from .demo import demo_scene
from .objects import ROLES, Scene, SceneObject
from .repair import repair_mesh
from .scenefile import load_scene, object_from_arrays

__all__ = ["ROLES", "Scene", "SceneObject", "demo_scene", "load_scene", "object_from_arrays", "repair_mesh"]
