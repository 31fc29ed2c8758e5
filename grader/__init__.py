"""Grading engine for the ggsample10 SH-irradiance homework.

The pure library: it compiles a student's shader in a headless EGL context, renders
the course scene over the SH coefficient sets, scores the result against a float64
reference and says what is wrong.  It never imports a web framework and never reads
environment variables: configuration arrives as frozen dataclasses.
"""

from grader.config import GradeConfig, Rubric
from grader.report import Diagnosis, FrameResult, GradeReport

__all__ = ["Diagnosis", "FrameResult", "GradeConfig", "GradeReport", "Rubric"]
