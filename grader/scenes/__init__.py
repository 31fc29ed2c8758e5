"""Scenes as data: the scene model and catalog, meshes, frames, transforms, coefficient sets, environments.

Nothing here imports a renderer or the reference: the rooms above read this data.
"""
