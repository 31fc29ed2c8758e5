"""Fail a grade whose output is left unwritten on some vertex's path (grader.source.paths).

Where the parse tree says a path through main may skip writing the output, the linked
program first writes a sentinel into it; a captured value still equal to the sentinel
was written by no statement of the student's on that vertex's path.  GLSL leaves such an
output undefined (llvmpipe's optimizer often writes it anyway, a GPU may not), so the
grade fails with `output_not_written` on the line that lets the path skip the write,
however the driver compiled it.  Where no graded vertex took the skipping path, the
program runs once more on a frame of other inputs it must handle too (`elsewhere`: every
coefficient 0, the camera turned round): an `if (length(e) > 0.0)` or `if (gl_Position.w
> 0.0)` that the course's frames always pass fails there, while a test no input can fail
(`if (n.z > -2.0)` on a unit normal) passes, its values graded as they are.
"""

from __future__ import annotations

from dataclasses import replace

import moderngl
import numpy as np
from numpy.typing import NDArray

from grader.gpu.renderer import ProgramArrays, SceneRenderer
from grader.report import Diagnosis, GradeReport
from grader.scenes.frames import Frame
from grader.source.paths import SENTINEL, Skip
from grader.text import Text

# (when the path skips the write, what to do), by how grader.source.paths found it
_HOW = {
    "branch": (
        Text("the condition on line {line} is false", "{line} 行目の条件が偽のとき"),
        Text(
            "give it a value before the if, or add an else that assigns it",
            "if の前に値を入れておくか、代入する else を書いてください",
        ),
    ),
    "loop": (
        Text("the loop on line {line} runs zero times", "{line} 行目のループが 1 回も回らないとき"),
        Text("give it a value before the loop", "ループの前に値を入れておいてください"),
    ),
    "switch": (
        Text(
            "no case of the switch on line {line} assigns it",
            "{line} 行目の switch のどの case も代入しないとき",
        ),
        Text("add a default case that assigns it", "代入する default を書いてください"),
    ),
    "return": (
        Text("main returns on line {line}", "{line} 行目で main から return したとき"),
        Text("assign it before that return", "その return より前に代入してください"),
    ),
    "partial": (
        Text(
            "some of its components are never assigned (line {line})",
            "一部の成分に代入していない（{line} 行目）とき",
        ),
        Text(
            "assign all its components, e.g. idiff = vec3(...)",
            "idiff = vec3(...) のようにすべての成分に代入してください",
        ),
    ),
    "unseen": (
        Text("no statement assigns it", "どの文も代入しないとき"),
        Text("assign it in main", "main で代入してください"),
    ),
}


def unwritten(outputs: NDArray[np.float32], graded: int) -> NDArray[np.bool_]:
    """(graded frames, vertices): where the captured output still holds the sentinel."""
    return np.asarray((outputs[:graded] == np.float32(SENTINEL)).any(axis=2))


def unwritten_diagnosis(skip: Skip, vertices: int, frames: int, total_frames: int) -> Diagnosis:
    """`vertices` = 0: no graded vertex took the path, the frame of `elsewhere` did."""
    how, fix = _HOW.get(skip.kind, _HOW["branch"])
    when = Text(how.en.format(line=skip.line), how.ja.format(line=skip.line))
    name = skip.output
    if vertices:
        seen = Text(
            f"At {vertices} vertices (summed over {frames} of {total_frames} frames) nothing "
            f"writes the output '{name}': when {when.en}, main ends without assigning it. "
            "GLSL leaves the output undefined there: the grader's driver happened to write a "
            "value, but a GPU may show ",
            f"{vertices} 個の頂点（{total_frames} 枚中 {frames} 枚の合計）で出力 '{name}' に何も書かれて"
            f"いません。{when.ja}、代入しないまま main が終わります。GLSL ではそのときの出力は不定"
            "です。採点のドライバはたまたま値を書きましたが、GPU では",
        )
    else:
        seen = Text(
            f"When {when.en}, main ends without assigning the output '{name}'. No vertex of "
            "the graded frames took that path, but the same model under a black environment "
            "(every coefficient 0) seen from a camera turned round did: another scene takes it, "
            "and GLSL leaves the output undefined there: a GPU may show ",
            f"{when.ja}、出力 '{name}' に代入しないまま main が終わります。採点のフレームではその経路を"
            "通る頂点はありませんでしたが、同じモデルを真っ暗な環境（係数がすべて 0）で、逆向きのカメラ"
            "から見ると通りました。別の場面ではその経路を通り、GLSL ではそのときの出力は不定です。GPU では",
        )
    return Diagnosis.of(
        "output_not_written",
        "error",
        Text(
            f"{seen.en}black, garbage or another vertex's colour. Assign '{name}' on every path: {fix.en}.",
            f"{seen.ja}黒や無意味な色、別の頂点の色になることがあります。"
            f"どの経路でも '{name}' に代入してください: {fix.ja}。",
            skip.line,
        ),
        detail={
            "output": name,
            "path": skip.kind,
            "components": list(skip.components),
            "vertices": vertices,
            "frames": frames,
        },
    )


def fail_unwritten(skip: Skip, outputs: NDArray[np.float32], graded: int, report: GradeReport) -> bool:
    """If the sentinel survived on a vertex of a graded frame, the grade fails with
    `output_not_written` first (True: the caller skips the colour diagnosis, which would
    explain the sentinel's numbers, not the student's mistake)."""
    found = unwritten(outputs, graded)
    if not found.any():
        return False
    frames = int(found.any(axis=1).sum())
    report.passed = False
    report.diagnoses.insert(0, unwritten_diagnosis(skip, int(found.sum()), frames, graded))
    return True


def elsewhere(frame: Frame) -> Frame:
    """A frame of other inputs the program must handle too: a black environment (every
    coefficient 0) seen by a camera turned round (clip w < 0 on every vertex).  A path
    skipped only there is skipped for a real scene: a dark probe, a vertex behind the
    camera.  Normals need no such frame: the mesh's point every way."""
    return replace(frame, sh=np.zeros_like(frame.sh), projection=-frame.projection)


def fail_unwritten_elsewhere(
    skip: Skip,
    renderer: SceneRenderer,
    program: moderngl.Program,
    arrays: ProgramArrays,
    frame: Frame,
    report: GradeReport,
    width: int,
) -> bool:
    """Where no graded vertex took the skipping path: the program once more on
    `elsewhere(frame)`; a sentinel left there fails the grade as on a graded frame (an
    `if (length(e) > 0.0)` or `if (gl_Position.w > 0.0)` the course's frames always
    pass), while a test no input can fail (`n.z > -2.0`) still passes.  `width`: the
    floats the program captures a vertex (the output's three first)."""
    values = renderer.capture_values(program, elsewhere(frame), arrays, width)
    left = int((values[:, :3] == np.float32(SENTINEL)).any(axis=1).sum())
    if not left:
        return False
    report.passed = False
    diagnosis = unwritten_diagnosis(skip, 0, 0, 0)
    report.diagnoses.insert(0, replace(diagnosis, detail={**diagnosis.detail, "elsewhere_vertices": left}))
    return True
