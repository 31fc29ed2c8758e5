"""An output declared under a name close to the one the fixed shader reads.

A link that fails because the fixed fragment shader's input (`idiff`) has no
matching output is, most often, the output renamed: `out vec3 Idiff;`, `out vec3
i_diff;`, `out vec3 idif;`.  The declaration whose name differs from the expected
one only by case, underscores or a slip of a letter or two is where the student
must look (loaded by a failed link only).
"""

from __future__ import annotations

import re

_QUALIFIERS = r"(?:(?:highp|mediump|lowp|flat|smooth|noperspective)\s+)*"
_OUT = re.compile(rf"(?:^|[;\s)])out\s+{_QUALIFIERS}\w+\s+(\w+)\s*;")


def _distance(a: str, b: str) -> int:
    """Edit distance (insert, delete, substitute, swap two neighbours)."""
    rows = [list(range(len(b) + 1))]
    for i, ca in enumerate(a, 1):
        row = [i] + [0] * len(b)
        for j, cb in enumerate(b, 1):
            row[j] = min(rows[-1][j] + 1, row[j - 1] + 1, rows[-1][j - 1] + (ca != cb))
            if i > 1 and j > 1 and ca == b[j - 2] and a[i - 2] == cb:
                row[j] = min(row[j], rows[-2][j - 2] + 1)
        rows.append(row)
    return rows[-1][-1]


def near_name(name: str, expected: str) -> bool:
    """Whether `name` reads as `expected` mistyped (never `expected` itself)."""
    if name == expected:
        return False
    plain, wanted = name.lower().replace("_", ""), expected.lower().replace("_", "")
    return plain == wanted or (len(wanted) >= 4 and _distance(plain, wanted) <= 2)


def misnamed_output(text: str, expected: str) -> tuple[int, str] | None:
    """The line (1-based) and name of the first `out` declaration named like `expected`."""
    for number, row in enumerate(text.split("\n"), 1):
        code = row.split("//", 1)[0]
        for match in _OUT.finditer(code):
            if near_name(match.group(1), expected):
                return number, match.group(1)
    return None
