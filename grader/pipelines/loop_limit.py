"""Run the loop check of grader.source.loops inside a grade.

Per vertex, the graded program carries the sentinel (one more transform-feedback float
per vertex); when any graded frame shows a cut, a counting variant is linked and run on
that frame alone to name the loop, and the grade fails with `loop_limit`: status
`timeout` (on a GPU the program may hang), score 0, the frames kept for instructors.
Per pixel, the student's fragment shader carries it as a second colour output, read
where the mesh covers a pixel; the loop is named when there is one (no counting pass).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from grader.errors import LinkFailed
from grader.gpu.context import link_program
from grader.gpu.gbuffer import PixelRenderer
from grader.gpu.renderer import SceneRenderer
from grader.report import GradeReport
from grader.scenes.frames import Frame
from grader.scenes.model import Scene
from grader.source.endless import with_loops_kept
from grader.source.loops import (
    BUSIEST_OUTPUT,
    CUT_OUTPUT,
    WRITTEN,
    Loop,
    loop_limit_diagnosis,
    with_loop_counters,
)


@dataclass(frozen=True)
class LoopCheck:
    """What the check needs of the student's source: the compiled text and its loops."""

    compiler_text: str
    loops: list[Loop]
    # Lines of the loops not plainly counted (grader.source.endless.unproven_loops): the
    # driver may have removed one that never ends, which the sentinel then cannot see.
    endless: tuple[int, ...] = ()


def cut_vertices(extra: NDArray[np.float32] | None, graded: int) -> tuple[int, int, int | None]:
    """(vertices cut, frames with a cut, first such frame) among the graded frames."""
    if extra is None:
        return 0, 0, None
    flag, written = marked(extra[:graded, :, 0], 2)
    cut = ~written | (flag > 0.5)
    frames = np.flatnonzero(cut.any(axis=1))
    return int(cut.sum()), len(frames), (int(frames[0]) if len(frames) else None)


def busiest_loop_line(
    renderer: SceneRenderer,
    scene: Scene,
    source_text: str,
    loops: list[Loop],
    frame: Frame,
) -> int | None:
    """The student's line of the loop that ran most often in `frame` (None: unknown)."""
    variant = with_loop_counters(source_text, loops)
    if variant is None:
        return None
    shaders = {name: scene.read_shader(path) for name, path in scene.fixed_shaders.items()}
    shaders["vertex"] = variant
    try:
        program = link_program(renderer.ctx, shaders, (BUSIEST_OUTPUT,))
    except LinkFailed:
        return None
    arrays = renderer.vertex_arrays(program)
    try:
        values = renderer.capture_values(program, frame, arrays, 1)[:, 0]
    finally:
        arrays.release()
        program.release()
    # Only counts that name a loop (1..n): where Mesa proved a loop endless it drops the
    # code behind it, and the counter output then holds whatever it holds (NaN, < 0).
    named = values[np.isfinite(values) & (values > 0.5) & (values < len(loops) + 0.5)]
    indices = np.rint(named).astype(np.int64)
    if not len(indices):
        return None
    return loops[int(np.bincount(indices).argmax()) - 1].line


def fail_cut_loops(
    renderer: SceneRenderer,
    scene: Scene,
    check: LoopCheck,
    extra: NDArray[np.float32] | None,
    frames: list[Frame],
    report: GradeReport,
) -> None:
    """If the sentinel saw a cut in a graded frame, the grade fails with `loop_limit`."""
    vertices, cut_frames, first = cut_vertices(extra, len(frames))
    if first is None:
        return
    from grader.source.unstepped import never_stepped  # a failing grade only

    line = never_stepped(check.compiler_text) or busiest_loop_line(
        renderer, scene, check.compiler_text, check.loops, frames[first]
    )
    report.status, report.passed, report.score = "timeout", False, 0.0
    report.diagnoses.insert(0, loop_limit_diagnosis(check.loops, line, vertices, cut_frames))


def fail_cut_pixels(
    check: LoopCheck, cuts: list[NDArray[np.float32]], masks: list[NDArray[np.bool_]], report: GradeReport
) -> None:
    """If the fragment sentinel saw a cut on a covered pixel of a graded frame (one cut
    map and mask per graded frame), the grade fails with `loop_limit`."""
    per_frame = [int((cut[mask] > 0.5).sum()) for cut, mask in zip(cuts, masks, strict=False)]
    pixels, cut_frames = sum(per_frame), sum(1 for n in per_frame if n)
    if not pixels:
        return
    report.status, report.passed, report.score = "timeout", False, 0.0
    report.diagnoses.insert(0, loop_limit_diagnosis(check.loops, None, pixels, cut_frames, per="pixel"))


def kept_loops_cut(
    renderer: SceneRenderer, scene: Scene, check: LoopCheck, frame: Frame
) -> tuple[int, int | None]:
    """(vertices of `frame` that run past the driver's budget with every loop kept, the
    line of the loop that ran most on them) by grader.source.endless.with_loops_kept;
    (0, None) where the variant does not link."""
    made = with_loops_kept(check.compiler_text)
    if made is None:
        return 0, None
    variant, lines = made
    shaders = {name: scene.read_shader(path) for name, path in scene.fixed_shaders.items()}
    shaders["vertex"] = variant
    try:
        program = link_program(renderer.ctx, shaders, (CUT_OUTPUT, BUSIEST_OUTPUT))
    except LinkFailed:
        return 0, None
    arrays = renderer.vertex_arrays(program)
    try:
        values = renderer.capture_values(program, frame, arrays, 2)
    finally:
        arrays.release()
        program.release()
    cut, busy = never_finished(values, len(lines))
    indices = busy[cut]
    indices = indices[(indices >= 0) & (indices < len(lines))]
    busiest = lines[int(np.bincount(indices).argmax())] if len(indices) else None
    return int(cut.sum()), busiest


def never_finished(values: NDArray[np.float32], loops: int) -> tuple[NDArray[np.bool_], NDArray[np.int64]]:
    """Per vertex of the kept variant's capture: whether its loops ran past the budget,
    and the index of its busiest loop (-1: unknown).  Outputs without the `WRITTEN` mark
    were never written (the code after the student's main never ran), which is a cut."""
    cut, cut_written = marked(values[:, 0], 6)
    busiest, busiest_written = marked(values[:, 1], loops)
    written = cut_written & busiest_written
    indices = np.where(written, np.rint(busiest), 0.0).astype(np.int64) - 1
    return ~written | (written & (cut > 0.5)), indices


def marked(values: NDArray[np.float32], most: int) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """A variant's captured values less `WRITTEN` (-1 where unmarked), and where they carry
    the mark: a whole number 0..`most` after it.  An output never written holds anything."""
    with np.errstate(invalid="ignore", over="ignore"):
        off = values.astype(np.float64) - WRITTEN
        whole = np.isfinite(off) & (np.abs(off - np.rint(off)) < 1e-3) & (off > -0.5) & (off < most + 0.5)
    return np.where(whole, off, -1.0), whole


def fail_endless_loops(
    renderer: SceneRenderer, scene: Scene, check: LoopCheck, frames: list[Frame], report: GradeReport
) -> None:
    """A loop that may not end, which the driver removed (its result unused) and so never
    cut: run with every loop kept on the first graded frame, it fails the grade with
    `loop_limit` where it runs past the budget there."""
    if not check.endless or not frames or any(d.code == "loop_limit" for d in report.diagnoses):
        return
    vertices, line = kept_loops_cut(renderer, scene, check, frames[0])
    if not vertices:
        return
    report.status, report.passed, report.score = "timeout", False, 0.0
    from grader.source.unstepped import never_stepped

    line = never_stepped(check.compiler_text) or line or check.endless[0]
    diagnosis = loop_limit_diagnosis(check.loops, line, vertices, 1)
    report.diagnoses.insert(0, replace(diagnosis, detail={**diagnosis.detail, "removed_by_driver": True}))


def fail_endless_pixels(
    renderer: PixelRenderer,
    scene: Scene,
    check: LoopCheck,
    frame: Frame,
    mask: NDArray[np.bool_],
    report: GradeReport,
) -> None:
    """Per pixel, as `fail_endless_loops`: the fragment shader with every loop kept,
    drawn once for the first graded frame; a cut on a covered pixel fails the grade."""
    if not check.endless or any(d.code == "loop_limit" for d in report.diagnoses):
        return
    made = with_loops_kept(check.compiler_text, stage="fragment")
    if made is None:
        return
    shaders = {name: scene.read_shader(path) for name, path in scene.fixed_shaders.items()}
    shaders["fragment"] = made[0]
    try:
        program = link_program(renderer.ctx, shaders)
    except LinkFailed:
        return
    arrays = renderer.vertex_arrays(program)
    try:
        _, cuts = renderer.draw_frames_and_cuts(program, arrays, [frame])
    finally:
        arrays.release()
        program.release()
    pixels = int((cuts[0][mask] > 0.5).sum())
    if not pixels:
        return
    line = check.endless[0] if len(check.endless) == 1 else None
    report.status, report.passed, report.score = "timeout", False, 0.0
    diagnosis = loop_limit_diagnosis(check.loops, line, pixels, 1, per="pixel")
    report.diagnoses.insert(0, replace(diagnosis, detail={**diagnosis.detail, "removed_by_driver": True}))
