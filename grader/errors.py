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
    │   ├── NonFiniteMapError     a map with NaN or infinite pixels (grader.sh.envmap)
    │   └── ProjectionError       a probe file its bounded child could not project; `kind`
    │                             says why (grader.probes.projection)
    ├── GLUnavailable             no headless OpenGL context could be created
    ├── WorkerError               the worker pool failed, not the shader
    ├── InvalidSets               an instructor's coefficient file or set the rules refuse;
    │                             `code` and a bilingual `message` (grader.scenes.set_rules)
    └── BoundExceeded             work run in a bounded child process went past its time or
                                  memory, or the child died; `kind` says which
                                  (grader.bounded)

A student's mistake is never an exception that escapes `Engine.grade`: a
`SubmissionError` becomes a `GradeReport` with a status and diagnoses, and so does a
shader that runs past its time limit (status `timeout`, decided by the worker pool,
never raised).  Lower-level errors (moderngl, OSError, multiprocessing) are mapped
onto this hierarchy at one boundary each, with ``raise ... from``.
"""

from __future__ import annotations

from typing import Literal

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


class InvalidSets(GraderError):
    """An instructor's coefficient file or set that cannot be graded with.

    `code` is "bad_sets" when the file is not a coefficient file at all, "invalid_set"
    when one set breaks a rule (`set_name` names it); `message` says what to do."""

    def __init__(self, code: Literal["bad_sets", "invalid_set"], message: Text, set_name: str | None) -> None:
        super().__init__(message.en)
        self.code = code
        self.message = message
        self.set_name = set_name


BoundKind = Literal["timeout", "too_large", "crashed"]


class BoundExceeded(GraderError):
    """Work in a bounded child process (grader.bounded) went past its time ("timeout") or
    memory ("too_large"), or the child died ("crashed")."""

    def __init__(self, kind: BoundKind, message: str) -> None:
        super().__init__(message)
        self.kind: BoundKind = kind


ProjectionFailure = Literal["bad_map", "bad_layout", "too_large", "timeout", "crashed"]


class ProjectionError(EnvMapError):
    """A light-probe file that could not be projected in its bounded child process:
    "bad_map" (unreadable, unknown layout, NaN/inf), "bad_layout" (the layout cannot be
    decided: `text` says why in both languages and names the layouts), or a bound of
    the child's (BoundKind: "too_large", "timeout", "crashed")."""

    def __init__(self, kind: ProjectionFailure, message: str, text: Text | None = None) -> None:
        super().__init__(message)
        self.kind: ProjectionFailure = kind
        self.text = text  # both languages, where the engine wrote them (bad_layout)
