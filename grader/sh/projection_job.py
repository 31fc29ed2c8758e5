"""Project a light-probe file in a child process, under a wall-clock and a memory limit.

A probe uploaded to the service is someone else's file: a decoder can take minutes or
gigabytes on a crafted one (an RLE header claiming 30000×30000 pixels, a huge EXR data
window), and the web process must survive it.  So the file is read and projected in a
child process (grader.bounded): the child sets an address-space limit
(RLIMIT_AS) on itself first, the parent waits at most `timeout_s` and kills it after
that.  What comes back is the coefficients, or a ProjectionError whose `kind` says
what went wrong: "bad_map" (unreadable, unknown layout, NaN/inf), "too_large" (the
child ran out of its memory), "timeout", or "crashed" (it died).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from grader.bounded import BoundExceeded, BoundKind, ChildLimits, run_bounded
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


def _project(path: str, layout: str | None, order: int) -> ProjectedProbe:
    from grader.sh.envmap import require_finite
    from grader.sh.mapfiles import read_envmap
    from grader.sh.project import project

    env = read_envmap(path, layout)
    report = require_finite(env)
    values = project(env, order)
    rows = tuple((float(r), float(g), float(b)) for r, g, b in values)
    return ProjectedProbe(env.name, env.layout, env.width, env.height, order, rows, report.negative)


_MESSAGES: dict[BoundKind, str] = {
    "timeout": "projecting the map took longer than {timeout:g} s",
    "too_large": "reading and projecting it needs more than {memory} MiB",
    "crashed": "the map reader stopped ({why}); the file is probably malformed",
}


def project_probe_file(
    path: str | Path,
    *,
    layout: str | None = None,
    order: int = 2,
    limits: ProjectionLimits | None = None,
) -> ProjectedProbe:
    """The SH coefficients of a probe file, computed in a child process; blocking."""
    limits = limits or ProjectionLimits()
    bounds = ChildLimits(limits.timeout_s, limits.memory_limit_mb, limits.start_method)
    try:
        return run_bounded(_project, str(path), layout, order, limits=bounds)
    except EnvMapError as exc:
        raise ProjectionError("bad_map", str(exc)) from None
    except BoundExceeded as exc:
        why = str(exc).removeprefix("the child process stopped (").removesuffix(")")
        message = _MESSAGES[exc.kind].format(timeout=limits.timeout_s, memory=limits.memory_limit_mb, why=why)
        raise ProjectionError(exc.kind, message) from None
    except Exception as exc:  # a decoder's own failure (it ended the child before run_bounded)
        why = f"{type(exc).__name__}: {exc}"
        raise ProjectionError("crashed", _MESSAGES["crashed"].format(why=why)) from None
