"""Grading engine for the ggsample10 SH-irradiance homework.

The pure library: it compiles a student's shader in a headless EGL context, renders
the course scene over the SH coefficient sets, scores the result against a float64
reference and says what is wrong.  It never imports a web framework and never reads
environment variables: configuration arrives as frozen dataclasses.

This module is its one public face: the app, the benchmarks and other users import
from `grader` (and the SH toolkit from `grader.sh`), never from the rooms inside.
"""

from grader.config import DEFAULT_POSITION_TOLERANCE, DEFAULT_TOLERANCE, SHADERS_DIR, GradeConfig, Rubric
from grader.engine import Engine, template_source
from grader.errors import (
    EnvMapError,
    GLUnavailable,
    GraderError,
    LinkFailed,
    RejectedSource,
    SceneError,
    SubmissionError,
    UniformError,
    WorkerError,
)
from grader.gpu.context import create_gl_context, gl_info
from grader.gpu.gbuffer import PixelRenderer
from grader.isolation.pool import PoolConfig, WorkerPool, failure_report
from grader.output.images import HEAT_RANGE, encode_png, heat_colours
from grader.pipelines.sets import coefficient_sets
from grader.reference.catalog import load_scene
from grader.reference.effects import PixelInputs, VertexInputs, evaluate, reference_colours, scene_needs
from grader.report import Diagnosis, FrameResult, GradeOutcome, GradeReport, ScorePart, course_pictures
from grader.scenes.catalog import scene_files
from grader.scenes.coefficients import COEFFICIENT_NAMES, CoefficientSet, hidden_sets, load_coefficient_sets
from grader.scenes.frames import Frame, graded_frames
from grader.scenes.model import Effect, Environment, Scene
from grader.sh.coefficient_files import read_coefficient_file
from grader.sh.envmap import NonFiniteMapError
from grader.sh.slide import unit_normals
from grader.source.compile import CompileResult, compile_shader
from grader.source.decode import ShaderSource, decode_shader
from grader.source.lines import code_lines
from grader.text import Text

__all__ = [
    "COEFFICIENT_NAMES",
    "DEFAULT_POSITION_TOLERANCE",
    "DEFAULT_TOLERANCE",
    "HEAT_RANGE",
    "SHADERS_DIR",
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
    "read_coefficient_file",
    "reference_colours",
    "scene_files",
    "scene_needs",
    "template_source",
    "unit_normals",
]
