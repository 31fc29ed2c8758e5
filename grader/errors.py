"""Errors the engine raises.

    GraderError                  everything below; never a student's mistake
    ├── SceneError               a scene, coefficient file or mesh that cannot be loaded
    ├── EnvMapError              an environment map file or spec that cannot be used
    │   └── NonFiniteMapError    a map with NaN or infinite pixels (grader.sh.envmap)
    ├── GLUnavailable            no headless OpenGL context could be created
    └── WorkerError              the worker pool failed, not the shader
        └── WorkerTimeout        a job ran past its wall-clock limit

A student's mistake is never an exception that escapes `grade_source`: it becomes a
`GradeReport` with a status and diagnoses.  Lower-level errors (moderngl, OSError,
multiprocessing) are mapped onto this hierarchy at one boundary each, with
``raise ... from``.
"""


class GraderError(Exception):
    """Base class of all engine errors."""


class SceneError(GraderError):
    """A scene description, coefficient file or mesh is missing or malformed."""


class EnvMapError(GraderError):
    """An environment map file or spec that cannot be read or is not equirectangular."""


class GLUnavailable(GraderError):
    """No headless OpenGL 4.1+ context could be created."""


class WorkerError(GraderError):
    """A grading worker died or misbehaved."""


class WorkerTimeout(WorkerError):
    """A grading job ran past its wall-clock limit and its worker was killed."""
