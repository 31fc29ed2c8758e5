"""What an instructor's coefficient set must be to be graded with: the rules and their
messages, shared by the upload (422 naming the entry) and by grading, which skips a
stored set that breaks them (one stored before these rules existed) instead of letting
it spoil every student's grade.

Why these bounds: the course's probes have coefficients below 10 in magnitude; 1e4 leaves
room for any real HDR probe while keeping every product the shader forms (a coefficient
times k1..k5 times a normal's components, summed) far inside float32's range, so a
correct shader's output stays finite and comparable with the float64 reference.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from grader import COEFFICIENT_NAMES, Text

MAX_NAME_CHARS = 80
MAX_ABS_COEFFICIENT = 1e4
_CHANNELS = (Text("red", "赤"), Text("green", "緑"), Text("blue", "青"))


def name_problem(name: str) -> Text | None:
    """What is wrong with a set's name, or None when it is fine.

    A name is a path segment of `DELETE /api/sets/{name}`: with a `/` (or a bare `.`/`..`)
    it could never be addressed again."""
    shown = repr(name[:100])
    if not name.strip():
        return Text("A set's name must not be empty.", "セット名を空にはできません。")
    if len(name) > MAX_NAME_CHARS:
        return Text(
            f"The set name {shown} is longer than {MAX_NAME_CHARS} characters.",
            f"セット名 {shown} が {MAX_NAME_CHARS} 文字を超えています。",
        )
    if not name.isprintable():
        return Text(
            f"The set name {shown} has a control character (a line break, a tab...): use printable "
            "characters only.",
            f"セット名 {shown} に制御文字（改行やタブなど）があります。表示できる文字だけにしてください。",
        )
    if "/" in name or "\\" in name or name.strip() in (".", ".."):
        return Text(
            f"The set name {shown} has '/' or '\\' or is '.' or '..': choose a name without them, "
            "so the set can be addressed as /api/sets/NAME.",
            f"セット名 {shown} に '/' や '\\' があるか、'.' や '..' です。"
            "/api/sets/名前 で扱えるように、それらを含まない名前にしてください。",
        )
    return None


def coefficients_problem(name: str, rows: Sequence[Sequence[float]]) -> Text | None:
    """What names the first coefficient that is not finite or too large."""
    for index, row in enumerate(rows):
        for channel, value in enumerate(row):
            if math.isfinite(value) and abs(value) <= MAX_ABS_COEFFICIENT:
                continue
            where = f"{COEFFICIENT_NAMES[index]} (sh[{index}])" if index < len(COEFFICIENT_NAMES) else ""
            return Text(
                f"Set {name!r}, coefficient {where} {_CHANNELS[channel].en}: {value!r} is not a finite "
                f"number within ±{MAX_ABS_COEFFICIENT:g}. Check the probe's units and exposure.",
                f"セット {name!r} の係数 {where} の{_CHANNELS[channel].ja}: {value!r} は "
                f"±{MAX_ABS_COEFFICIENT:g} 以内の有限の数ではありません。"
                "光源データの単位と露出を確認してください。",
            )
    return None


def set_problem(name: str, rows: Sequence[Sequence[float]]) -> Text | None:
    return name_problem(name) or coefficients_problem(name, rows)
