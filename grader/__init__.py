"""Grading engine for the ggsample10 SH-irradiance homework.

The pure library: it compiles a student's shader in a headless EGL context, renders
the course scene over the SH coefficient sets, scores the result against a float64
reference and says what is wrong.  It never imports a web framework and never reads
environment variables: configuration arrives as frozen dataclasses.

This module is its one public face: the app imports from `grader`, never from the
modules inside.
"""

from grader.coefficients import COEFFICIENT_NAMES, load_coefficient_sets, read_coefficient_file
from grader.config import GradeConfig, Rubric
from grader.errors import SceneError
from grader.report import Diagnosis, FrameResult, GradeReport
from grader.scene import load_scene
from grader.source import RejectedSource, decode_shader
from grader.worker import PoolConfig, WorkerPool, failure_report

__all__ = [
    "COEFFICIENT_NAMES",
    "Diagnosis",
    "FrameResult",
    "GradeConfig",
    "GradeReport",
    "PoolConfig",
    "RejectedSource",
    "Rubric",
    "SceneError",
    "WorkerPool",
    "decode_shader",
    "failure_report",
    "load_coefficient_sets",
    "load_scene",
    "read_coefficient_file",
]
