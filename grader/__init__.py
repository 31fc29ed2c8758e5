"""Grading engine for the ggsample10 SH-irradiance homework.

The pure library: it compiles a student's shader in a headless EGL context, renders
the course scene over the SH coefficient sets, scores the result against a float64
reference and says what is wrong.  It never imports a web framework and never reads
environment variables: configuration arrives as frozen dataclasses.

This module is its one public face: the app, the benchmarks and other users import
from `grader` (and the SH toolkit from `grader.sh`), never from the rooms inside.

The names load on first use (PEP 562): `python -m grader grade` and the app's settings
need a few of them, and importing every room (moderngl, the pipelines, the diagnosis)
up front cost a new process about a quarter of its start.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from grader.bounded import ChildLimits, run_bounded
    from grader.config import DEFAULT_POSITION_TOLERANCE, DEFAULT_TOLERANCE, SHADERS_DIR, GradeConfig, Rubric
    from grader.engine import Engine, template_source
    from grader.errors import (
        BoundExceeded,
        EnvMapError,
        GLUnavailable,
        GraderError,
        InvalidSets,
        LinkFailed,
        RejectedSource,
        SceneError,
        SubmissionError,
        UniformError,
        WorkerError,
    )
    from grader.gpu.context import create_gl_context, gl_info
    from grader.gpu.gbuffer import PixelRenderer
    from grader.isolation.pool import PoolConfig, WorkerPool
    from grader.output.images import HEAT_RANGE, encode_png, heat_colours
    from grader.output.preview import preview_frames, preview_from_pictures
    from grader.pipelines.scoring import score_parts_of
    from grader.pipelines.sets import coefficient_sets
    from grader.reference.catalog import load_scene
    from grader.reference.effects import PixelInputs, VertexInputs, evaluate, reference_colours, scene_needs
    from grader.report import (
        REPORT_SCHEMA,
        Diagnosis,
        FrameResult,
        GradeOutcome,
        GradeReport,
        ScorePart,
        course_pictures,
        failure_report,
        picture_name,
    )
    from grader.scenes.catalog import scene_files
    from grader.scenes.coefficients import CoefficientSet, hidden_sets, load_coefficient_sets
    from grader.scenes.frames import Frame, graded_frames
    from grader.scenes.model import Effect, Environment, Scene
    from grader.scenes.set_rules import (
        COEFFICIENT_NAMES,
        check_instructor_sets,
        parse_instructor_sets,
        set_problem,
    )
    from grader.sh.coefficient_files import read_coefficient_file
    from grader.sh.envmap import NonFiniteMapError
    from grader.sh.slide import unit_normals
    from grader.source.compile import CompileResult, compile_shader
    from grader.source.decode import ShaderSource, decode_shader
    from grader.source.lines import code_lines
    from grader.text import Text

# Where each public name lives; tests/grader/test_exported_members.py holds this table,
# the imports above (for type checkers) and __all__ together.
_HOMES = {
    "COEFFICIENT_NAMES": "grader.scenes.set_rules",
    "DEFAULT_POSITION_TOLERANCE": "grader.config",
    "DEFAULT_TOLERANCE": "grader.config",
    "HEAT_RANGE": "grader.output.images",
    "SHADERS_DIR": "grader.config",
    "BoundExceeded": "grader.errors",
    "ChildLimits": "grader.bounded",
    "CoefficientSet": "grader.scenes.coefficients",
    "CompileResult": "grader.source.compile",
    "Diagnosis": "grader.report",
    "Effect": "grader.scenes.model",
    "Engine": "grader.engine",
    "EnvMapError": "grader.errors",
    "Environment": "grader.scenes.model",
    "Frame": "grader.scenes.frames",
    "FrameResult": "grader.report",
    "GLUnavailable": "grader.errors",
    "GradeConfig": "grader.config",
    "GradeOutcome": "grader.report",
    "GradeReport": "grader.report",
    "REPORT_SCHEMA": "grader.report",
    "picture_name": "grader.report",
    "preview_frames": "grader.output.preview",
    "preview_from_pictures": "grader.output.preview",
    "GraderError": "grader.errors",
    "LinkFailed": "grader.errors",
    "NonFiniteMapError": "grader.sh.envmap",
    "PixelInputs": "grader.reference.effects",
    "PixelRenderer": "grader.gpu.gbuffer",
    "PoolConfig": "grader.isolation.pool",
    "RejectedSource": "grader.errors",
    "Rubric": "grader.config",
    "Scene": "grader.scenes.model",
    "SceneError": "grader.errors",
    "ScorePart": "grader.report",
    "ShaderSource": "grader.source.decode",
    "SubmissionError": "grader.errors",
    "Text": "grader.text",
    "UniformError": "grader.errors",
    "VertexInputs": "grader.reference.effects",
    "WorkerError": "grader.errors",
    "WorkerPool": "grader.isolation.pool",
    "code_lines": "grader.source.lines",
    "coefficient_sets": "grader.pipelines.sets",
    "score_parts_of": "grader.pipelines.scoring",
    "course_pictures": "grader.report",
    "compile_shader": "grader.source.compile",
    "create_gl_context": "grader.gpu.context",
    "decode_shader": "grader.source.decode",
    "encode_png": "grader.output.images",
    "evaluate": "grader.reference.effects",
    "failure_report": "grader.report",
    "gl_info": "grader.gpu.context",
    "graded_frames": "grader.scenes.frames",
    "heat_colours": "grader.output.images",
    "hidden_sets": "grader.scenes.coefficients",
    "load_coefficient_sets": "grader.scenes.coefficients",
    "load_scene": "grader.reference.catalog",
    "read_coefficient_file": "grader.sh.coefficient_files",
    "reference_colours": "grader.reference.effects",
    "run_bounded": "grader.bounded",
    "scene_files": "grader.scenes.catalog",
    "scene_needs": "grader.reference.effects",
    "template_source": "grader.engine",
    "unit_normals": "grader.sh.slide",
    "InvalidSets": "grader.errors",
    "check_instructor_sets": "grader.scenes.set_rules",
    "parse_instructor_sets": "grader.scenes.set_rules",
    "set_problem": "grader.scenes.set_rules",
}


def __getattr__(name: str) -> Any:
    home = _HOMES.get(name)
    if home is None:
        raise AttributeError(f"module 'grader' has no attribute {name!r}")
    value = getattr(importlib.import_module(home), name)
    globals()[name] = value  # once loaded, an ordinary attribute
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})


__all__ = [
    "COEFFICIENT_NAMES",
    "DEFAULT_POSITION_TOLERANCE",
    "DEFAULT_TOLERANCE",
    "HEAT_RANGE",
    "REPORT_SCHEMA",
    "SHADERS_DIR",
    "BoundExceeded",
    "ChildLimits",
    "CoefficientSet",
    "CompileResult",
    "Diagnosis",
    "Effect",
    "Engine",
    "EnvMapError",
    "Environment",
    "Frame",
    "FrameResult",
    "GLUnavailable",
    "GradeConfig",
    "GradeOutcome",
    "GradeReport",
    "GraderError",
    "InvalidSets",
    "LinkFailed",
    "NonFiniteMapError",
    "PixelInputs",
    "PixelRenderer",
    "PoolConfig",
    "RejectedSource",
    "Rubric",
    "Scene",
    "SceneError",
    "ScorePart",
    "ShaderSource",
    "SubmissionError",
    "Text",
    "UniformError",
    "VertexInputs",
    "WorkerError",
    "WorkerPool",
    "check_instructor_sets",
    "code_lines",
    "coefficient_sets",
    "compile_shader",
    "course_pictures",
    "create_gl_context",
    "decode_shader",
    "encode_png",
    "evaluate",
    "failure_report",
    "gl_info",
    "graded_frames",
    "heat_colours",
    "hidden_sets",
    "load_coefficient_sets",
    "load_scene",
    "parse_instructor_sets",
    "picture_name",
    "preview_frames",
    "preview_from_pictures",
    "read_coefficient_file",
    "reference_colours",
    "run_bounded",
    "scene_files",
    "scene_needs",
    "score_parts_of",
    "set_problem",
    "template_source",
    "unit_normals",
]
