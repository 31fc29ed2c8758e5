"""Locals that stand for a coefficient (`float L20 = sh[7][c];`, `vec3 L1m1 = sh[1];`),
read from the source as written: the local counterpart of `coefficient_macros`.

A local named as the lecture names a coefficient says which `sh[k]` the student meant;
where its one definition reads another index, that definition is the mistake, not the
lines that use the name.  A name defined twice with different indices says nothing.
"""

from __future__ import annotations

import re
from functools import lru_cache

from grader.source.coefficient_macros import CoefficientMacro, named_index

_COMMENT = re.compile(r"//.*$")


@lru_cache(maxsize=32)
def coefficient_aliases(text: str, uniform: str = "sh") -> tuple[CoefficientMacro, ...]:
    """Every local or constant whose whole value is `uniform[k]`, one channel of it
    (`[c]`, `.r`) allowed, named as the lecture names a coefficient."""
    if f"{uniform}[" not in text.replace(" ", ""):
        return ()
    value = re.compile(
        rf"(?<![\w.])([A-Za-z_]\w*)\s*=(?!=)\s*{re.escape(uniform)}\s*\[\s*(\d+)\s*\]"
        r"\s*(?:\[\s*\w+\s*\]|\.[rgbxyz])?\s*(?=[;,])"
    )
    found: dict[str, list[CoefficientMacro]] = {}
    for number, row in enumerate(text.split("\n"), start=1):
        code = _COMMENT.sub("", row)
        if code.lstrip().startswith("#"):
            continue  # a macro: coefficient_macros reads it
        for match in value.finditer(code):
            name, index = match.group(1), int(match.group(2))
            found.setdefault(name, []).append(
                CoefficientMacro(name, index, named_index(name), number, code.strip())
            )
    kept = [ms[0] for ms in found.values() if len({m.index for m in ms}) == 1]
    return tuple(sorted(kept, key=lambda m: m.line))
