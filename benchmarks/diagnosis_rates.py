"""How often the diagnosis gives the code an instructor would, on the lines they would.

    python benchmarks/diagnosis_rates.py [--only ho_ correct_ho_]

Grades every shader of tests/grader/corpus that has an expected code and phrase in
tests/grader/test_corpus.py and counts:

* codes right: the expected codes are all given (for a correct shader: no diagnosis
  of its colours at all);
* lines right (rule): the named diagnosis points at a code line of the student's file,
  and a coefficient diagnosis (term_mismatch, uses_sh9) has among its `lines` one that
  reads `sh` (a constant's diagnosis points first at the constant's definition);
* lines right (strict): it points at the very line the expectation names.
"""

from __future__ import annotations

import argparse
import importlib.util
import re
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from grader import GradeConfig  # noqa: E402
from grader.engine import Engine  # noqa: E402
from grader.source.lines import code_lines  # noqa: E402

COEFFICIENT_CODES = {"term_mismatch", "uses_sh9"}


def _cases() -> Any:
    spec = importlib.util.spec_from_file_location(
        "corpus_cases", ROOT / "tests" / "grader" / "test_corpus.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up while it loads
    spec.loader.exec_module(module)
    return module


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--only", nargs="*", default=(), help="file name prefixes to count")
    args = parser.parse_args(argv)
    cases = _cases()
    engine = Engine()
    config = GradeConfig(images=False, strict_compiler=False)
    codes_right = lines_rule = lines_strict = graded = located = 0
    for name, expected in sorted(cases.CASES.items()):
        if args.only and not name.startswith(tuple(args.only)):
            continue
        if expected.status != "graded":
            continue
        path = cases.CORPUS / name
        report = engine.grade(path.read_bytes(), name, config).report
        got = set(report.codes)
        graded += 1
        ok = expected.codes <= got and not (expected.absent & got)
        codes_right += ok
        mark = "ok  " if ok else "MISS"
        detail = ""
        if expected.phrase:
            located += 1
            named = next((d for d in report.diagnoses if d.code == cases.FIRST_CODE[name]), None)
            lines = path.read_text(encoding="utf-8").split("\n")
            text = lines[named.line - 1] if named and named.line and named.line <= len(lines) else ""
            code_line = bool(text.strip()) and not text.strip().startswith("//")
            expanded = dict(code_lines(path.read_text(encoding="utf-8")).lines)  # macros expanded
            reads = [expanded.get(n, "") for n in (named.lines if named else ())]
            reads_sh = named is not None and (
                named.code not in COEFFICIENT_CODES or any(re.search(r"\bsh\s*\[", t) for t in reads)
            )
            lines_rule += code_line and reads_sh
            lines_strict += expected.line_has in text
            detail = f"line {named.line if named else None}: {text.strip()[:60]}"
        print(f"{mark} {name:34} {sorted(got)} {detail}")
    print(f"codes right: {codes_right}/{graded} = {100 * codes_right / max(graded, 1):.0f} %")
    print(f"lines right (rule): {lines_rule}/{located} = {100 * lines_rule / max(located, 1):.0f} %")
    print(f"lines right (strict): {lines_strict}/{located} = {100 * lines_strict / max(located, 1):.0f} %")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
