"""Scenes as data: what the course program draws, read from a file under `shaders/`.

A scene names its mesh, camera, projection, viewport, clear colour, depth and culling,
animation timeline, normal-matrix convention, coefficient sets, material constants,
the uniforms it feeds and the effects its reference is built from.  Code never
hard-codes any of these.
"""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from grader.errors import SceneError

SHADERS_DIR = Path(__file__).resolve().parent.parent / "shaders"


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class MeshSpec(_Frozen):
    kind: Literal["sphere", "blob", "obj"]
    subdivisions: int = 4
    radius: float = 0.5
    bumpiness: float = 0.12  # for "blob"
    path: str | None = None  # for "obj", relative to the scene's folder


class Camera(_Frozen):
    eye: tuple[float, float, float]
    target: tuple[float, float, float]
    up: tuple[float, float, float]


class Projection(_Frozen):
    fovy: float
    near: float
    far: float


class Animation(_Frozen):
    period_s: float
    turns_per_period: float
    sets_per_period: int


class Material(_Frozen):
    kdiff: tuple[float, float, float]
    ldiff: tuple[float, float, float] = (1.0, 1.0, 1.0)
    light_position: tuple[float, float, float, float] = (3.0, 4.0, 5.0, 1.0)


class Effect(_Frozen):
    model_config = ConfigDict(frozen=True, extra="allow")
    kind: str


class Scene(_Frozen):
    name: str
    title: str
    title_ja: str
    student_stage: Literal["vertex", "fragment"]
    student_file: str
    fixed_shaders: dict[str, str]
    reference_shader: str
    template_shader: str | None = None
    output: str
    mesh: MeshSpec
    viewport: tuple[int, int]
    clear_color: tuple[float, float, float, float]
    depth_test: bool
    cull_face: Literal["back", "front", "none"]
    camera: Camera
    projection: Projection
    animation: Animation
    normal_matrix: Literal["cofactor", "inverse_transpose"]
    material: Material
    coefficients: str
    sh_uniform_length: int = 10
    uniforms: dict[str, str]
    effects: tuple[Effect, ...] = Field(min_length=1)
    folder: Path = Path(".")

    def shader_path(self, name: str) -> Path:
        return self.folder / name

    def read_shader(self, name: str) -> str:
        try:
            return self.shader_path(name).read_text(encoding="utf-8")
        except OSError as exc:
            raise SceneError(f"scene {self.name}: cannot read {name}") from exc


def scene_files(scenes_dir: Path = SHADERS_DIR) -> dict[str, Path]:
    """Every scene shipped: one folder per scene, each with a `scene.json`."""
    return {path.parent.name: path for path in sorted(scenes_dir.glob("*/scene.json"))}


@lru_cache(maxsize=32)
def load_scene(name: str, scenes_dir: Path = SHADERS_DIR) -> Scene:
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
