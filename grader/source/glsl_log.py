"""Parse GLSL compiler and linker logs into structured messages.

Drivers format their logs differently; these are the forms understood:

    Mesa        0:36(25): error: LHS of '^' must be an integer
                0:1(4): preprocessor error: syntax error, unexpected HASH_TOKEN
    NVIDIA      0(36) : error C1008: undefined variable "x"
    glslang,    ERROR: 0:36: 'x' : undeclared identifier
    Apple, AMD  WARNING: ggsample10.vert:12: '' : ...

Lines that match none of them (a linker's free text, say) are kept as messages
without a line, so nothing the driver said is lost.
"""

from __future__ import annotations

import re
from dataclasses import asdict, dataclass
from typing import Any

_MESA = re.compile(
    r"^\s*(?P<string>\d+):(?P<line>\d+)\((?P<col>\d+)\):\s*"
    r"(?P<sev>(?:preprocessor )?(?:error|warning|info))\s*:\s*(?P<text>.*)$",
    re.IGNORECASE,
)
_NVIDIA = re.compile(
    r"^\s*(?P<string>\d+)\((?P<line>\d+)\)\s*:\s*(?P<sev>error|warning|info)\s*"
    r"(?P<code>[A-Z]\d+)?\s*:\s*(?P<text>.*)$",
    re.IGNORECASE,
)
_GLSLANG = re.compile(
    r"^\s*(?P<sev>ERROR|WARNING|INFO):\s*(?:(?P<file>[^:]+):)?(?P<line>\d+):\s*(?P<text>.*)$"
)
_NOISE = re.compile(
    r"^\s*(GLSL (Compiler|Linker) failed|vertex_shader|fragment_shader|geometry_shader|"
    r"Program|=+|\d+ compilation errors?\..*|ERROR: \d+ compilation errors.*)\s*$",
    re.IGNORECASE,
)


@dataclass(frozen=True)
class CompilerMessage:
    severity: str  # "error" | "warning" | "info"
    text: str
    line: int | None = None
    column: int | None = None

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    def with_source(self, source_lines: list[str]) -> str:
        """The message, the offending source line and a caret under the column."""
        head = f"{self.line}:{self.column or ''} {self.severity}: {self.text}"
        if self.line is None or not 1 <= self.line <= len(source_lines):
            return head
        code = source_lines[self.line - 1].expandtabs(4)
        caret_at = max((self.column or 1) - 1, 0)
        return f"{head}\n{self.line:4d} | {code}\n     | {' ' * caret_at}^"


def _severity(raw: str) -> str:
    raw = raw.lower()
    if "error" in raw:
        return "error"
    if "warning" in raw:
        return "warning"
    return "info"


def parse_log(log: str) -> list[CompilerMessage]:
    messages: list[CompilerMessage] = []
    for raw_line in log.splitlines():
        if not raw_line.strip() or _NOISE.match(raw_line):
            continue
        match = _MESA.match(raw_line)
        if match:
            severity = _severity(match["sev"])
            text = match["text"].strip()
            if match["sev"].lower().startswith("preprocessor"):
                text = f"preprocessor: {text}"
            messages.append(CompilerMessage(severity, text, int(match["line"]), int(match["col"])))
            continue
        match = _NVIDIA.match(raw_line)
        if match:
            code = f"{match['code']}: " if match["code"] else ""
            messages.append(
                CompilerMessage(_severity(match["sev"]), code + match["text"].strip(), int(match["line"]))
            )
            continue
        match = _GLSLANG.match(raw_line)
        if match:
            messages.append(
                CompilerMessage(_severity(match["sev"]), match["text"].strip(), int(match["line"]))
            )
            continue
        text = raw_line.strip()
        severity = "error" if text.lower().startswith("error") else "info"
        if text.lower().startswith("error:"):
            text = text[len("error:") :].strip()
        messages.append(CompilerMessage(severity, text))
    return messages
