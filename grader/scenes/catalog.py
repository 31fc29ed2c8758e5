"""The scenes shipped under `shaders/`: one folder per scene, each with a `scene.json`.

This reads and validates a scene as data only.  Its effect list is checked against
the effects' registry where that registry lives (`grader.reference.load_scene`), so
scene data never imports the reference renderer.
"""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path

from pydantic import ValidationError

from grader.config import SHADERS_DIR
from grader.errors import SceneError
from grader.scenes.model import Scene


def scene_files(scenes_dir: Path = SHADERS_DIR) -> dict[str, Path]:
    """Every scene shipped: one folder per scene, each with a `scene.json`."""
    return {path.parent.name: path for path in sorted(scenes_dir.glob("*/scene.json"))}


@lru_cache(maxsize=32)
def read_scene(name: str, scenes_dir: Path = SHADERS_DIR) -> Scene:
    """A scene's file parsed and validated as data; its effects are not resolved here."""
    files = scene_files(scenes_dir)
    if name not in files:
        known = ", ".join(files) or "none"
        raise SceneError(f"unknown scene {name!r}; known scenes: {known}")
    path = files[name]
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        return Scene.model_validate({**data, "folder": path.parent})
    except (OSError, json.JSONDecodeError, ValidationError) as exc:
        raise SceneError(f"scene file {path.name} of {name!r} is invalid: {exc}") from exc
