"""Scenes: meshes with transforms, albedo and roles, and ray casting through Embree."""
