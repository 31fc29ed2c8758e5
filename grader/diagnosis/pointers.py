"""The student's lines each kind of finding points at (see docs/grading.md, "What a
diagnosis carries").  Built on `grader.source_lines`; every function returns the
student's physical line numbers, the most specific first, possibly none."""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cached_property

from grader.source.lines import (
    CodeLines,
    alias_lines,
    assignment_lines,
    call_lines,
    code_lines,
    coefficient_lines,
    definition_lines,
    swizzle_lines,
    uses_of,
    variables_assigned_from,
)


def _merge(*groups: list[int]) -> list[int]:
    out: list[int] = []
    for group in groups:
        out += [n for n in group if n not in out]
    return out


@dataclass(frozen=True)
class Pointers:
    text: str
    uniform: str = "sh"  # the coefficients' uniform
    output: str = "idiff"  # the student's output
    normal: str = "nv"  # the normal attribute
    light: str = "pl"  # the template's light position

    @cached_property
    def code(self) -> CodeLines:
        return code_lines(self.text)

    def output_lines(self) -> list[int]:
        return assignment_lines(self.code, self.output)

    def writes(self, variable: str) -> list[int]:
        return assignment_lines(self.code, variable)

    def _declared(self) -> set[int]:
        return set(self.code.matching(rf"\buniform\b[^;]*\b{self.uniform}\s*\["))

    def coefficient(self, *indices: int) -> list[int]:
        direct = _merge(*(coefficient_lines(self.code, k, self.uniform) for k in indices))
        aliases = _merge(*(alias_lines(self.code, k, self.uniform) for k in indices))
        declared = self._declared()
        found = [n for n in _merge(direct, aliases) if n not in declared]
        literal = any(self.code.matching(rf"(?<![\w.]){self.uniform}\s*\[\s*0*{k}\s*\]") for k in indices)
        if found and not literal:
            # Read in a loop: the term is the loop's basis entry (`Y[4] = ...`), if written by index.
            entries = _merge(*(self.code.matching(rf"\b\w+\s*\[\s*0*{k}\s*\]\s*=(?!=)") for k in indices))
            return _merge([n for n in entries if n not in declared], found)
        return found

    def any_coefficient(self) -> list[int]:
        declared = self._declared()
        return [n for n in self.code.matching(rf"(?<![\w.]){self.uniform}\s*\[") if n not in declared]

    def constant(self, name: str, indices: tuple[int, ...]) -> list[int]:
        """Where a constant k1..k5 gets its value (named k1, K1, c1 or C1; an integer
        division first), then the lines reading its coefficients."""
        digit = name[-1]
        defined = _merge(*(definition_lines(self.code, f"{letter}{digit}") for letter in "kKcC"))
        divided = [
            n for n in defined if re.search(r"(?<![\w.])\d+\s*/\s*\d+(?![\w.])", dict(self.code.lines)[n])
        ]
        return _merge(divided, defined, self.coefficient(*indices))

    def additions(self) -> list[int]:
        """Lines that add a constant colour: `+ vec3(0.1)`, `+= vec3(...)`, `kamb +`."""
        pattern = r"(\+=?\s*vec3\s*\(\s*[\d.]+[\d.\s,]*\))|(\b\w*amb\w*\s*\+)|(\+\s*\w*amb\w*\b)"
        return _merge(self.code.matching(pattern), self.output_lines())

    def channels(self, indices: tuple[int, ...]) -> list[int]:
        """Lines picking colour components among the coefficients' and the output's."""
        relevant = set(self.coefficient(*indices)) | set(self.output_lines())
        picked = [n for n in swizzle_lines(self.code) if n in relevant or self._reads_vector_part(n)]
        return _merge(picked, self.output_lines())

    def _reads_vector_part(self, number: int) -> bool:
        text = dict(self.code.lines).get(number, "")
        return bool(re.search(rf"{self.uniform}\s*\[[^\]]*\]\s*(\.\s*[rgbxyz]{{1,4}}\b|\[)", text))

    def normal_lines(self) -> list[int]:
        """Where the normal is computed from the attribute (not its declaration)."""
        declaration = re.compile(rf"\bin\s+vec[34]\s+{self.normal}\b")
        return [
            n for n in uses_of(self.code, self.normal) if not declaration.search(dict(self.code.lines)[n])
        ]

    def light_lines(self) -> list[int]:
        """Where the light vector is read as if it were the normal, else where it is made."""
        names = variables_assigned_from(self.code, self.light)
        parts = _merge(*(self.code.matching(rf"(?<![\w.]){n}\s*\.\s*[xyz]\b") for n in names))
        made = _merge(*(assignment_lines(self.code, n) for n in names))
        return _merge(parts, made)

    def axes_lines(self) -> list[int]:
        """Lines that take the normal's components in another order or sign."""
        names = [*variables_assigned_from(self.code, self.normal), self.normal]
        found: list[int] = []
        for name in names:
            swapped = re.compile(rf"\b\w*?([xyz])\w*\s*=\s*(-?)\s*{re.escape(name)}\s*\.\s*([xyz])\b")
            for number, text in self.code.lines:
                if any(m.group(1) != m.group(3) or m.group(2) for m in swapped.finditer(text)) or (
                    re.search(rf"-\s*{re.escape(name)}\b|-\s*normalize\s*\(", text) and number not in found
                ):
                    found.append(number)
        return _merge(found, self.normal_lines())

    def calls(self, *functions: str) -> list[int]:
        """Lines calling one of `functions` outside the normal's computation."""
        normal = set(self.normal_lines())
        found = _merge(*(call_lines(self.code, f) for f in functions))
        return _merge([n for n in found if n not in normal], self.output_lines())
