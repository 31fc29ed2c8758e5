"""Instructor coefficient sets: the one parser (bytes in, sets or a bilingual problem
out) and the rules a set must keep to be graded with.

The rules serve the upload (its 4xx names the set and the entry) and grading, which
skips a stored set that breaks them (one stored before these rules existed) instead of
letting it spoil every student's grade.

Why these bounds: the course's probes have coefficients below 10 in magnitude; 1e4 leaves
room for any real HDR probe while keeping every product the shader forms (a coefficient
times k1..k5 times a normal's components, summed) far inside float32's range, so a
correct shader's output stays finite and comparable with the float64 reference.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from grader.errors import InvalidSets, SceneError
from grader.scenes.coefficient_files import parse_coefficient_json
from grader.text import Text

MAX_NAME_CHARS = 80
MAX_ABS_COEFFICIENT = 1e4
COEFFICIENT_NAMES = ("L00", "L1-1", "L10", "L11", "L2-2", "L2-1", "L20", "L21", "L22")
_CHANNELS = (Text("red", "赤"), Text("green", "緑"), Text("blue", "青"))

SetRows = tuple[tuple[float, float, float], ...]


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


def order_problem(name: str, count: int) -> Text | None:
    """Grading feeds sh[0..8]: a set needs the nine coefficients of order 2 at least."""
    if count >= 9:
        return None
    return Text(
        f"Set {name!r} has fewer than nine coefficients (order 2 needs nine).",
        f"セット {name!r} の係数が 9 個未満です（2 次には 9 個必要です）。",
    )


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
    """The first rule a stored or uploaded set breaks, or None when it can be graded with."""
    return name_problem(name) or order_problem(name, len(rows)) or coefficients_problem(name, rows)


def check_instructor_sets(sets: Sequence[tuple[str, ArrayLike]]) -> list[tuple[str, SetRows]]:
    """Each set's name (trimmed) and order-2 rows, or InvalidSets naming the first that
    breaks a rule."""
    checked = []
    for raw_name, given in sets:
        values = np.asarray(given, dtype=np.float64)
        name = raw_name.strip()
        problem = name_problem(name)
        if problem is None and (problem := order_problem(name, len(values))) is not None:
            raise InvalidSets("bad_sets", problem, raw_name[:100])
        rows = tuple((float(r), float(g), float(b)) for r, g, b in values[:9])
        problem = problem or coefficients_problem(name, rows)
        if problem is not None:
            raise InvalidSets("invalid_set", problem, raw_name[:100])
        checked.append((name, rows))
    return checked


def parse_instructor_sets(data: bytes, rename: str | None = None) -> list[tuple[str, SetRows]]:
    """The sets of an uploaded coefficient file (the course's shcoeff.json layout or one
    set as `python -m grader project-env --json` prints it), checked; a file holding one
    set takes the name `rename` when one is given."""
    try:
        # Non-finite numbers come through, to be named per entry by coefficients_problem.
        sets = parse_coefficient_json(data, "sets.json", finite=False)
    except SceneError as exc:
        raise InvalidSets(
            "bad_sets",
            Text(
                f"Not a coefficient file: {exc}. Upload the JSON of 'python -m grader project-env FILE "
                "--json' or a file laid out like the course's shcoeff.json.",
                f"係数ファイルではありません: {exc}。"
                "'python -m grader project-env FILE --json' の JSON か、"
                "授業の shcoeff.json と同じ形のファイルをアップロードしてください。",
            ),
            None,
        ) from exc
    if rename and len(sets) == 1:
        sets = [(rename, sets[0][1])]
    return check_instructor_sets(sets)
