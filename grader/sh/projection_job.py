"""Project a light-probe file in a child process, under a wall-clock and a memory limit.

A probe uploaded to the service is someone else's file: a decoder can take minutes or
gigabytes on a crafted one (an RLE header claiming 30000×30000 pixels, a huge EXR data
window), and the web process must survive it.  So the file is read and projected in a
child process, as the grading workers do it (grader/isolation/pool.py): the child sets an
address-space limit (RLIMIT_AS) on itself first, the parent waits at most `timeout_s`
and kills it after that.  What comes back is the coefficients, or a ProjectionError
whose `kind` says what went wrong: "bad_map" (unreadable, unknown layout, NaN/inf),
"too_large" (the child ran out of its memory), "timeout", or "crashed" (it died).
"""

from __future__ import annotations

import multiprocessing
import multiprocessing.connection
import resource
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from grader.errors import EnvMapError

ProjectionFailure = Literal["bad_map", "too_large", "timeout", "crashed"]


@dataclass(frozen=True)
class ProjectionLimits:
    timeout_s: float = 120.0
    memory_limit_mb: int | None = 4096  # address space of the child; None: no limit
    start_method: str = "forkserver"


@dataclass(frozen=True)
class ProjectedProbe:
    name: str
    layout: str  # the concrete layout it was read in (layouts.LAYOUTS)
    width: int
    height: int
    order: int
    coefficients: tuple[tuple[float, float, float], ...]  # index order l(l+1)+m
    negative_pixels: int


class ProjectionError(EnvMapError):
    def __init__(self, kind: ProjectionFailure, message: str) -> None:
        super().__init__(message)
        self.kind: ProjectionFailure = kind


def _project_in_child(
    conn: multiprocessing.connection.Connection,
    path: str,
    layout: str | None,
    order: int,
    memory_limit_mb: int | None,
) -> None:
    if memory_limit_mb:
        limit = memory_limit_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    try:
        from grader.sh.envmap import require_finite
        from grader.sh.mapfiles import read_envmap
        from grader.sh.project import project

        env = read_envmap(path, layout)
        report = require_finite(env)
        values = project(env, order)
        rows = tuple((float(r), float(g), float(b)) for r, g, b in values)
        result = ProjectedProbe(env.name, env.layout, env.width, env.height, order, rows, report.negative)
        conn.send(("ok", result))
    except MemoryError:
        conn.send(("too_large", f"reading and projecting it needs more than {memory_limit_mb} MiB"))
    except EnvMapError as exc:
        conn.send(("bad_map", str(exc)))
    finally:
        conn.close()


def project_probe_file(
    path: str | Path,
    *,
    layout: str | None = None,
    order: int = 2,
    limits: ProjectionLimits | None = None,
) -> ProjectedProbe:
    """The SH coefficients of a probe file, computed in a child process; blocking."""
    limits = limits or ProjectionLimits()
    mp: Any = multiprocessing.get_context(limits.start_method)  # typeshed lacks Process on BaseContext
    receiver, sender = mp.Pipe(duplex=False)
    child = mp.Process(
        target=_project_in_child,
        args=(sender, str(path), layout, order, limits.memory_limit_mb),
        daemon=True,
    )
    child.start()
    sender.close()
    try:
        if not receiver.poll(limits.timeout_s):
            raise ProjectionError("timeout", f"projecting the map took longer than {limits.timeout_s:g} s")
        try:
            kind, payload = receiver.recv()
        except (EOFError, OSError):
            child.join(timeout=5)
            raise ProjectionError(
                "crashed",
                f"the map reader stopped (exit code {child.exitcode}); the file is probably malformed",
            ) from None
    finally:
        if child.is_alive():
            child.kill()
        child.join(timeout=5)
        receiver.close()
    if kind == "ok":
        assert isinstance(payload, ProjectedProbe)
        return payload
    raise ProjectionError(kind, payload)
