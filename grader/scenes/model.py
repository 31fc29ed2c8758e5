"""Scenes as data: what the course program draws, read from a file under `shaders/`.

A scene names its mesh, camera, projection, viewport, clear colour, depth and culling,
animation timeline, normal-matrix convention, coefficient sets, material constants,
the uniforms it feeds and the effects its reference is built from.  Code never
hard-codes any of these.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from grader.errors import SceneError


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


Vec3 = tuple[float, float, float]


class Material(_Frozen):
    """Material constants an effect refers to by name (e.g. `"albedo": "kdiff"`)."""

    kdiff: Vec3
    ldiff: Vec3 = (1.0, 1.0, 1.0)
    light_position: tuple[float, float, float, float] = (3.0, 4.0, 5.0, 1.0)
    kamb: Vec3 | None = None  # ambient reflectance c_amb
    kspec: Vec3 | None = None  # mirror reflectance R_spec of the blend

    def colour(self, name: str) -> Vec3:
        value = getattr(self, name, None)
        if not (isinstance(value, tuple) and len(value) == 3):
            raise SceneError(f"material has no colour constant {name!r}")
        return value


class Effect(_Frozen):
    """One entry of a scene's effect list: its kind and that kind's parameters."""

    model_config = ConfigDict(frozen=True, extra="allow")
    kind: str


class Environment(_Frozen):
    """A procedural environment: a sky gradient and a soft sun, in eye space.

    It is generated when a scene that needs it is loaded, never read from a data file;
    `layout` and `size` say how the student's shader receives it as a texture.
    """

    layout: Literal["equirect", "cube"]
    size: int = Field(gt=0)  # equirect: width (height is half); cube: a face's side
    zenith: Vec3
    horizon: Vec3
    ground: Vec3
    horizon_width: float = Field(gt=0)  # how soft the sky-to-ground edge is (in y)
    sun_direction: Vec3
    sun_colour: Vec3
    sun_sharpness: float = Field(gt=0)  # lobe exp(sharpness · (cos γ − 1))


class GBuffer(_Frozen):
    """The fixed vertex shader's outputs a per-pixel reference reads back."""

    normal: str  # vec3, eye space, not necessarily unit after interpolation
    position: str  # vec4, eye space


class Scene(_Frozen):
    name: str
    title: str
    title_ja: str
    student_stage: Literal["vertex", "fragment"]
    # Where the student's output is compared: at each vertex (transform feedback) or at
    # each covered pixel (the rendered image against a G-buffer reference).
    grading: Literal["per_vertex", "per_pixel"] = "per_vertex"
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
    environment: Environment | None = None
    gbuffer: GBuffer | None = None
    # A scene's own colour tolerance where its measurement asks for one (see docs/scenes.md);
    # None: the grade's configured tolerance.
    tolerance: float | None = Field(default=None, gt=0)
    folder: Path = Path(".")

    @model_validator(mode="after")
    def _stage_fits_grading(self) -> Scene:
        if self.grading == "per_pixel" and self.gbuffer is None:
            raise ValueError("a per_pixel scene needs a gbuffer (the fixed vertex shader's outputs)")
        if self.grading == "per_vertex" and self.student_stage != "vertex":
            raise ValueError("per_vertex grading captures a student's vertex shader")
        return self

    def shader_path(self, name: str) -> Path:
        return self.folder / name

    def read_shader(self, name: str) -> str:
        try:
            return self.shader_path(name).read_text(encoding="utf-8")
        except OSError as exc:
            raise SceneError(f"scene {self.name}: cannot read {name}") from exc
