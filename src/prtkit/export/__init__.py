"""Engine-ready exports (docs/exports.md, docs/shaders.md).

    write_glb(path, prtc)                   glTF 2.0 binary: mesh + compressed transfer attributes (gltf.py)
    write_threejs_probe / write_gltf_ibl / write_unity_sh / write_filament_sh   lighting files (lighting.py)
    cluster_constants, shade_vertices       the CPU side of the shipped GLSL/HLSL shaders (shading.py)
    write_glb(path, prtmc)                  the same for compressed transfer matrices: glossy (gltf_glossy.py)
"""

from .gltf import EXTENSION, accessor_array, glb_bytes, read_glb, write_glb
from .lighting import (WRITERS, lighting_documents, write_filament_sh, write_gltf_ibl, write_threejs_probe,
                       write_unity_sh)
from .gltf_glossy import GLOSSY_EXTENSION, glossy_glb_bytes
from .shading import SHADER_DIR, cluster_constants, matrix_constants, shade_glossy_vertices, shade_vertices

__all__ = ["EXTENSION", "accessor_array", "glb_bytes", "read_glb", "write_glb", "WRITERS", "lighting_documents",
           "write_filament_sh", "write_gltf_ibl", "write_threejs_probe", "write_unity_sh", "SHADER_DIR",
           "cluster_constants", "shade_vertices", "GLOSSY_EXTENSION", "glossy_glb_bytes",
           "matrix_constants", "shade_glossy_vertices"]
