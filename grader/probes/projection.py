"""Project a light-probe file in a child process, under a wall-clock and a memory limit.

A probe uploaded to the service is someone else's file: a decoder can take minutes or
gigabytes on a crafted one (an RLE header claiming 30000×30000 pixels, a huge EXR data
window), and the web process must survive it.  So the file is read and projected in a
child process (grader.bounded): the child sets an address-space limit (RLIMIT_AS) on
itself first, the parent waits at most `timeout_s` and kills it after that.  What comes
back is the coefficients, or a ProjectionError whose `kind` says what went wrong:
"bad_map" (unreadable, unknown layout, NaN/inf), "bad_layout" (the layout detection
cannot decide: `text` says why in both languages and names the layouts), "too_large"
(the child ran out of its memory), "timeout", or "crashed" (it died).  The child reads
and projects through probe_reading.py, the command line's path, so the service answers
the same layout, exposure and notes.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from grader.bounded import ChildLimits, run_bounded
from grader.errors import BoundExceeded, BoundKind, EnvMapError, ProjectionError
from grader.probes.probe_reading import ProbeOptions
from grader.text import Text


@dataclass(frozen=True)
class ProjectedProbe:
    name: str
    layout: str  # the concrete layout it was read in (layouts.LAYOUTS)
    width: int
    height: int
    order: int
    coefficients: tuple[tuple[float, float, float], ...]  # index order l(l+1)+m, exposure applied
    negative_pixels: int
    exposure: float = 1.0  # the factor applied
    notes: tuple[Text, ...] = ()


def _project(paths: list[str], options: ProbeOptions) -> ProjectedProbe | Text:
    """In the child: the projected probe, or why its layout cannot be decided (a Text
    crosses the pipe where LayoutUndecided, built from one, would not unpickle)."""
    from grader.probes.probe_reading import read_and_project
    from grader.sh.layouts import LayoutUndecided

    try:
        reading = read_and_project(paths, options)
    except LayoutUndecided as exc:
        return exc.text
    env = reading.envmap
    rows = tuple((float(r), float(g), float(b)) for r, g, b in reading.coefficients)
    return ProjectedProbe(
        env.name, env.layout, env.width, env.height, options.order, rows,
        reading.report.negative, reading.exposure, reading.notes,
    )  # fmt: skip


_MESSAGES: dict[BoundKind, str] = {
    "timeout": "projecting the map took longer than {timeout:g} s",
    "too_large": "reading and projecting it needs more than {memory} MiB",
    "crashed": "the map reader stopped ({why}); the file is probably malformed",
}


def project_probe_file(
    path: str | Path | list[Path],
    *,
    layout: str | None = None,
    order: int = 2,
    limits: ChildLimits | None = None,
    options: ProbeOptions | None = None,
) -> ProjectedProbe:
    """The SH coefficients of a probe file (or six face files), computed in a child
    process under `limits` (grader.bounded's, the one runner of bounded work); blocking.
    `options` (layout, order, frame, exposure) win over `layout` and `order`, which stay
    for callers of one file."""
    limits = limits or ChildLimits()
    options = options or ProbeOptions(layout=layout, order=order)
    paths = [str(p) for p in path] if isinstance(path, list) else [str(path)]
    try:
        projected = run_bounded(_project, paths, options, limits=limits)
    except EnvMapError as exc:
        raise ProjectionError("bad_map", str(exc)) from None
    except BoundExceeded as exc:
        why = str(exc).removeprefix("the child process stopped (").removesuffix(")")
        message = _MESSAGES[exc.kind].format(timeout=limits.timeout_s, memory=limits.memory_limit_mb, why=why)
        raise ProjectionError(exc.kind, message) from None
    except Exception as exc:  # a decoder's own failure (it ended the child before run_bounded)
        why = f"{type(exc).__name__}: {exc}"
        raise ProjectionError("crashed", _MESSAGES["crashed"].format(why=why)) from None
    if isinstance(projected, Text):
        raise ProjectionError("bad_layout", projected.en, projected)
    return projected
