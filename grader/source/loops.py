"""Notice when the driver cut a loop short.

llvmpipe runs at most about 65535 loop iterations in one shader invocation (one
vertex), summed over the loops it did not unroll, and then carries on as if every loop
had ended: `while (true) { ...; if (never) break; }` finishes and may even pass, while
on a GPU the same program hangs.  Nothing in the output says so.

The graded program can tell: the student's `main` is renamed and called from a new
`main` that then runs a sentinel loop of two iterations whose bound the compiler cannot
see (a uniform that is always 0, plus 2).  If the student's loops used up the driver's
budget, the sentinel runs fewer than two iterations, and an extra transform-feedback
output says so for each vertex.  The student's own code is not touched (no line
moves, nothing is unrolled differently), so its outputs are the ones graded.

Which loop: only when a cut was seen, a second variant counts the iterations of each
loop with a brace-enclosed body and reports the busiest one; its line is the line in
the student's file (the instrumentation adds no line before it).  The GL side is
grader.pipelines.loop_limit.  See docs/grading.md.

A hand-written scanner, not a GLSL parser: it needs identifiers, parentheses and braces
outside comments, and must keep every character's position; the preprocessor is left
to the driver (a loop hidden in a macro still uses up the budget the sentinel sees).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from grader.report import Diagnosis
from grader.text import Text

DRIVER_LOOP_LIMIT = 65536  # what the messages say; llvmpipe cuts at 65535 or 65536 passes
CUT_OUTPUT = "_grader_loop_cut"
# Added to the sentinel's vertex output, and to the kept variant's (grader.source.endless):
# where a loop has no exit the compiler drops the code after it, and the capture then
# holds whatever the buffer held, so a value without the mark was never written (a cut).
WRITTEN = 1000.0
BUSIEST_OUTPUT = "_grader_busiest_loop"
STUDENT_MAIN = "_grader_student_main"
_COUNTS = "_grader_loop_passes"

_TOKEN = re.compile(r"[A-Za-z_]\w*|\d+\.?\d*(?:[eE][+-]?\d+)?\w*|\S")


@dataclass(frozen=True)
class Loop:
    keyword: str  # "for" | "while" | "do"
    line: int  # 1-based, in the student's file
    body_open: int | None  # offset of the body's "{", when the body is a block


def blank_comments(text: str) -> str:
    """The text with every comment character replaced by a space (newlines kept), so
    offsets and line numbers stay those of the file."""
    out = list(text)
    i, n = 0, len(text)
    while i < n:
        if text.startswith("//", i):
            end = text.find("\n", i)
            end = n if end < 0 else end
        elif text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
        else:
            i += 1
            continue
        for k in range(i, end):
            if out[k] != "\n":
                out[k] = " "
        i = end
    return "".join(out)


def code_tokens(code: str) -> list[tuple[str, int]]:
    """(token, offset) of the code outside preprocessor lines."""
    found: list[tuple[str, int]] = []
    offset = 0
    for raw in code.split("\n"):
        if not raw.lstrip().startswith("#"):
            found.extend((m.group(), offset + m.start()) for m in _TOKEN.finditer(raw))
        offset += len(raw) + 1
    return found


def _closing(tokens: list[tuple[str, int]], start: int) -> int:
    """Index of the ")" that closes the "(" at `start` (or the last token)."""
    depth = 0
    for k in range(start, len(tokens)):
        depth += {"(": 1, ")": -1}.get(tokens[k][0], 0)
        if depth == 0:
            return k
    return len(tokens) - 1


def find_loops(text: str) -> list[Loop]:
    """Every for, while and do loop of the code, with the line it starts on."""
    code = blank_comments(text)
    tokens = code_tokens(code)
    loops: list[Loop] = []
    for k, (token, offset) in enumerate(tokens):
        if token not in ("for", "while", "do"):
            continue
        line = code.count("\n", 0, offset) + 1
        if token == "do":
            after = tokens[k + 1] if k + 1 < len(tokens) else ("", 0)
            loops.append(Loop("do", line, after[1] if after[0] == "{" else None))
            continue
        if k + 1 >= len(tokens) or tokens[k + 1][0] != "(":
            continue
        close = _closing(tokens, k + 1)
        after = tokens[close + 1] if close + 1 < len(tokens) else ("", 0)
        if token == "while" and after[0] == ";" and _ends_do_body(tokens, k):
            continue  # the tail of a do-while, counted at its "do"
        loops.append(Loop(token, line, after[1] if after[0] == "{" else None))
    return loops


def _ends_do_body(tokens: list[tuple[str, int]], k: int) -> bool:
    """Whether the `while` at k follows the body of a `do` (a "}" closing a do-block, or
    a one-statement do body: `do x++; while (c);`)."""
    if k == 0:
        return False
    if tokens[k - 1][0] == "}":
        depth = 0
        for j in range(k - 1, -1, -1):
            depth += {"}": 1, "{": -1}.get(tokens[j][0], 0)
            if depth == 0:
                return j > 0 and tokens[j - 1][0] == "do"
        return False
    for j in range(k - 2, -1, -1):  # back past the body statement to its start
        if tokens[j][0] in (";", "{", "}"):
            return j + 1 < k and tokens[j + 1][0] == "do"
    return False


def rename_main(text: str) -> str | None:
    """The text with `main` renamed (every token), so a new main can call it; None: no main."""
    code = blank_comments(text)
    spots = [offset for token, offset in code_tokens(code) if token == "main"]
    if not spots:
        return None
    out, last = [], 0
    for offset in spots:
        out += [text[last:offset], STUDENT_MAIN]
        last = offset + len("main")
    out.append(text[last:])
    return "".join(out)


def with_loop_sentinel(text: str, stage: str = "vertex") -> str | None:
    """The student's shader with the sentinel after its `main` (None: no main found).

    The extra output `_grader_loop_cut` is 0 where the sentinel ran both iterations and
    1 or 2 where the loops before it had used up the driver's iteration budget (plus
    `WRITTEN` in the vertex stage, so an output never written shows as a cut): one
    more transform-feedback float per vertex, or for a fragment shader a second colour
    output (location 1: the student's own output keeps location 0), one per pixel.
    """
    renamed = rename_main(text)
    if renamed is None:
        return None
    where = "layout (location = 1) " if stage == "fragment" else ""
    mark = "" if stage == "fragment" else f" + {WRITTEN}"
    return (
        f"{renamed}\n"
        "uniform int _grader_zero;\n"
        f"{where}out float {CUT_OUTPUT};\n"
        "void main(void) {\n"
        f"  {STUDENT_MAIN}();\n"
        "  int passes = 0;\n"
        "  for (int i = 0; i < _grader_zero + 2; ++i) ++passes;\n"
        f"  {CUT_OUTPUT} = float(2 - passes){mark};\n"
        "}\n"
    )


def _counted(text: str, loops: list[Loop]) -> str | None:
    """The text with a pass counter in each loop with a block body (a global array, so
    loops in helpers count too) and main renamed; None: nothing to count, or no main."""
    counted = [k for k, loop in enumerate(loops) if loop.body_open is not None]
    tokens = code_tokens(blank_comments(text))
    if not counted or not tokens:
        return None
    inserts = {tokens[0][1]: f"int {_COUNTS}[{len(loops)}]; "}
    for k in counted:
        body_open = loops[k].body_open
        assert body_open is not None
        inserts[body_open + 1] = f" ++{_COUNTS}[{k}];"
    out, last = [], 0
    for offset in sorted(inserts):
        out += [text[last:offset], inserts[offset]]
        last = offset
    out.append(text[last:])
    return rename_main("".join(out))


def with_loop_counters(text: str, loops: list[Loop]) -> str | None:
    """A variant that counts the passes through each loop with a block body and writes
    the index of the busiest (+1; 0: none counted) to `_grader_busiest_loop`."""
    renamed = _counted(text, loops)
    if renamed is None:
        return None
    size = len(loops)
    return (
        f"{renamed}\n"
        f"out float {BUSIEST_OUTPUT};\n"
        "void main(void) {\n"
        f"  for (int k = 0; k < {size}; ++k) {_COUNTS}[k] = 0;\n"
        f"  {STUDENT_MAIN}();\n"
        "  int busiest = -1, most = 0;\n"
        f"  for (int k = 0; k < {size}; ++k)\n"
        f"    if ({_COUNTS}[k] > most) {{ most = {_COUNTS}[k]; busiest = k; }}\n"
        f"  {BUSIEST_OUTPUT} = float(busiest + 1);\n"
        "}\n"
    )


def mentions_loops(text: str) -> bool:
    """Whether the code (directives included: a macro may hold the loop) has a loop keyword."""
    return re.search(r"\b(for|while|do)\b", blank_comments(text)) is not None


def loop_limit_diagnosis(
    loops: list[Loop], busiest: int | None, cut: int, frames: int, per: str = "vertex"
) -> Diagnosis:
    """The report's error: which loop (the student's own line), and what it means on a GPU.
    `cut` counts the vertices (or, with per="pixel", the pixels) whose loops were cut."""
    unit = Text("pixel", "1 画素") if per == "pixel" else Text("vertex", "1 頂点")
    line = busiest if busiest is not None else (loops[0].line if len(loops) == 1 else None)
    where = Text(f"The loop on line {line}", f"{line} 行目のループ") if line else Text("A loop", "ループ")
    others = ", ".join(str(loop.line) for loop in loops if loop.line != line)
    also = (
        Text(f" (other loops: line {others})", f"（ほかのループ: {others} 行目）")
        if others and line
        else None
    )
    where += also or Text("", "")
    return Diagnosis.of(
        "loop_limit",
        "error",
        Text(
            f"{where.en} did not end after {DRIVER_LOOP_LIMIT} iterations for one {unit.en}: the "
            "grader's driver stops loops there and goes on, so the result is not what your program "
            "computes. On a GPU a loop that never ends hangs the program. Check the loop's condition "
            "and what changes it; the expected shader needs no loop this long.",
            f"{where.ja}が{unit.ja}あたり {DRIVER_LOOP_LIMIT} 回繰り返しても終わりませんでした。"
            "採点のドライバはそこでループを打ち切って先に進むため、結果はプログラム本来の計算では"
            "ありません。GPU では終わらないループはプログラムを止めてしまいます。ループの条件と、"
            "それを変える処理を確認してください。正解のシェーダにこれほど長いループは要りません。",
            line,
        ),
        detail={
            "limit": DRIVER_LOOP_LIMIT,
            f"{'pixels' if per == 'pixel' else 'vertices'}_cut": cut,
            "frames_cut": frames,
            "loop_lines": [loop.line for loop in loops],
        },
    )
