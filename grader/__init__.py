"""Grading engine for the ggsample10 SH-irradiance homework.

The pure library: it compiles a student's shader in a headless EGL context, renders
the course scene over the SH coefficient sets, scores the result against a float64
reference and says what is wrong.  It never imports a web framework and never reads
environment variables: configuration arrives as frozen dataclasses.

This module is the service's contract with the engine: `__all__` is what `app/` uses
(tests/grader/test_exported_members.py reads app/'s imports and holds the two equal)
and the error tree of grader/errors.py, which a caller catches; the service's probe
uploads included, it is the engine's one face.  Benchmarks, tests and the engine's own
commands import the rooms they measure or drive (`grader.engine`, `grader.sh.project`,
`grader.probes.mapfiles`, ...).

The names are listed once, in `__init__.pyi` (mypy reads it); `lazy_loader` reads the
same file and loads each name on first use (PEP 562): `python -m grader grade` and the
app's settings need a few of them, and importing every room (moderngl, the pipelines,
the diagnosis) up front cost a new process about a quarter of its start.
"""

import lazy_loader

# attach_stub, not attach with a dict: one list of names, and no slower than the former
# hand-written loader (benchmarks/bench_face_import.py, 2 shared cores: `import grader`
# 14.2 ms against 19.0 ms, 1.2 against 1.7 ms once typing and dataclasses are loaded, as
# in every grading or serving process; a dict would save 0.4 ms more there and write each
# name twice, for the runtime and for mypy).  docs/engine-bench.md, "The faces' loader".
__getattr__, __dir__, __all__ = lazy_loader.attach_stub(__name__, __file__)
