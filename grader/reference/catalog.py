"""Scenes ready to grade: read as data, then their effect lists checked against the registry."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from grader.config import SHADERS_DIR
from grader.reference.effects import check_effects
from grader.scenes.catalog import read_scene
from grader.scenes.model import Scene


@lru_cache(maxsize=32)
def load_scene(name: str, scenes_dir: Path = SHADERS_DIR) -> Scene:
    """The scene `name`, with every effect known and its parameters valid (else SceneError)."""
    scene = read_scene(name, scenes_dir)
    check_effects(scene)
    return scene
