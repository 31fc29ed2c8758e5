"""Errors the engine raises, all under one base.

    GraderError                   everything below
    ├── SubmissionError           the student's file cannot be graded as it is; caught
    │   │                         inside the engine and turned into a report's status
    │   ├── RejectedSource        not a shader we can read (grader.source.decode)
    │   ├── LinkFailed            the stages do not link (grader.gpu.context)
    │   └── UniformError          a uniform's type differs from what the scene feeds
    │                             (grader.gpu.renderer)
    ├── SceneError                a scene, coefficient file or mesh that cannot be loaded
    ├── EnvMapError               an environment map file or spec that cannot be used
    │   └── NonFiniteMapError     a map with NaN or infinite pixels (grader.sh.envmap)
    ├── GLUnavailable             no headless OpenGL context could be created
    └── WorkerError               the worker pool failed, not the shader

A student's mistake is never an exception that escapes `Engine.grade`: a
`SubmissionError` becomes a `GradeReport` with a status and diagnoses, and so does a
shader that runs past its time limit (status `timeout`, decided by the worker pool,
never raised).  Lower-level errors (moderngl, OSError, multiprocessing) are mapped
onto this hierarchy at one boundary each, with ``raise ... from``.
"""

from __future__ import annotations

from grader.text import Text


class GraderError(Exception):
    """Base class of all engine errors."""


class SubmissionError(GraderError):
    """The student's file cannot be graded as it is; the engine reports it, never raises it."""


class RejectedSource(SubmissionError):
    """The upload is not a shader we can grade; `message` says why, in both languages."""

    def __init__(self, message: Text) -> None:
        super().__init__(message.en)
        self.message = message


class LinkFailed(SubmissionError):
    """Linking the student's stage with the fixed ones failed; `log` is the linker's."""

    def __init__(self, log: str) -> None:
        super().__init__(log)
        self.log = log


class UniformError(SubmissionError):
    """A uniform's type does not match what the scene feeds (e.g. `vec4 sh[10]`)."""


class SceneError(GraderError):
    """A scene description, coefficient file or mesh is missing or malformed."""


class EnvMapError(GraderError):
    """An environment map file or spec that cannot be read or is not equirectangular."""


class GLUnavailable(GraderError):
    """No headless OpenGL 4.1+ context could be created."""


class WorkerError(GraderError):
    """A grading worker died or misbehaved."""
