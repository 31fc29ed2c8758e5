"""How the engine does on shaders written apart from it: verdict, main code, main line.

    python benchmarks/bench_heldout.py [--dir benchmarks/heldout2] [--only w0 c0] [--json out.json]
        [--without repair values]   (what the set gives without those locators)

Grades every shader of benchmarks/heldout/ (or of the set `--dir` names, in the same
format) through the engine's public face.  Each file
says what it expects in comments under its `#version` line, written before the engine
ever saw it:

    // heldout: fail term_mismatch     (or `// heldout: pass`)
    // line: sh[2] * x + sh[0] * y     (text on the wrong line; " | " between accepted ones)
    // debatable: ...                  (optional: where another answer is defensible)
    // why: ...

The main diagnosis is the report's first `error` diagnosis.  Counted:

* verdict: `passed` is what the file expects;
* main code: a passing file has no error diagnosis, a failing one's main code is the
  expected code;
* main line (failing files only): the main diagnosis's `line` is one of the lines
  that hold the expected text (outside the header).

Prints the figures and a table of misses; `--json` writes them with every case.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from benchlib import machine  # noqa: E402

from grader import GradeConfig, GradeReport  # noqa: E402
from grader.engine import Engine  # noqa: E402

CORPUS = Path(__file__).resolve().parent / "heldout"


@dataclass(frozen=True)
class Expected:
    passes: bool
    code: str | None
    lines: tuple[int, ...]  # accepted lines, 1-based; the first holds the first text
    debatable: str


def expectation(text: str) -> Expected:
    header: dict[str, str] = {}
    body_from = 0
    rows = text.splitlines()
    for number, row in enumerate(rows):
        for key in ("heldout", "line", "debatable", "why"):
            if row.startswith(f"// {key}:"):
                header[key] = row.split(":", 1)[1].strip()
                body_from = number + 1
    verdict, _, code = header["heldout"].partition(" ")
    wanted = [part.strip() for part in header.get("line", "").split(" | ") if part.strip()]
    lines = tuple(
        number + 1
        for part in wanted
        for number, row in enumerate(rows)
        if number >= body_from and part in row
    )
    if wanted and not lines:
        raise ValueError(f"no line holds {wanted}")
    return Expected(verdict == "pass", code.strip() or None, lines, header.get("debatable", ""))


def judge(name: str, expected: Expected, report: GradeReport) -> dict[str, Any]:
    main = next((d for d in report.diagnoses if d.severity == "error"), None)
    got_code = main.code if main else None
    got_line = main.line if main else None
    verdict_ok = report.passed == expected.passes
    code_ok = verdict_ok and got_code == expected.code
    line_ok = None if expected.passes else got_line in expected.lines
    return {
        "file": name,
        "expected": {
            "passed": expected.passes,
            "code": expected.code,
            "line": expected.lines[0] if expected.lines else None,
            "accepted_lines": list(expected.lines),
        },
        "got": {
            "passed": report.passed,
            "status": report.status,
            "code": got_code,
            "line": got_line,
            "lines": list(main.lines) if main else [],
            "message": main.message if main else "",
            "warnings": [d.code for d in report.diagnoses if d.severity == "warning"],
        },
        "verdict_ok": verdict_ok,
        "code_ok": code_ok,
        "line_ok": line_ok,
        "debatable": expected.debatable,
    }


def rate(cases: list[dict[str, Any]], key: str) -> dict[str, Any]:
    counted = [c[key] for c in cases if c[key] is not None]
    right = sum(1 for ok in counted if ok)
    return {"right": right, "of": len(counted), "rate": round(right / len(counted), 3) if counted else None}


def describe(side: dict[str, Any]) -> str:
    if side["passed"]:
        return "pass"
    return f"{side['code']} @ {side['line']}"


def missed(case: dict[str, Any]) -> bool:
    return not (case["verdict_ok"] and case["code_ok"] and case["line_ok"] is not False)


def grade_all(corpus: Path, only: tuple[str, ...], without: tuple[str, ...] = ()) -> list[dict[str, Any]]:
    engine = Engine()
    config = GradeConfig(images=False, strict_compiler=False, **dict.fromkeys(without, False))
    cases = []
    for path in sorted(corpus.glob("*.vert")):
        if only and not path.name.startswith(only):
            continue
        expected = expectation(path.read_text(encoding="utf-8"))
        report = engine.grade(path.read_bytes(), path.name, config).report
        case = judge(path.name, expected, report)
        cases.append(case)
        mark = "MISS" if missed(case) else "ok  "
        expected_text, got_text = describe(case["expected"]), describe(case["got"])
        print(f"{path.name:34s} {mark} expected {expected_text}, got {got_text}", flush=True)
    return cases


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--dir", type=Path, default=CORPUS, help="the held-out set to grade")
    parser.add_argument("--only", nargs="*", default=(), help="file name prefixes to grade")
    parser.add_argument("--json", type=Path, help="write the figures and every case here")
    parser.add_argument(
        "--without", nargs="*", default=(), choices=("repair", "values"), help="line locators to turn off"
    )
    args = parser.parse_args(argv)
    about = machine()
    started = time.perf_counter()
    cases = grade_all(args.dir, tuple(args.only), tuple(args.without))
    figures = {key: rate(cases, f"{key}_ok") for key in ("verdict", "code", "line")}
    print()
    for key, figure in figures.items():
        print(f"{key:8s} {figure['right']}/{figure['of']} = {figure['rate']}")
    print("\n| file | expected | got | debatable |\n|---|---|---|---|")
    for case in filter(missed, cases):
        expected, got = describe(case["expected"]), describe(case["got"])
        print(f"| {case['file']} | {expected} | {got} | {case['debatable']} |")
    if args.json:
        seconds = round(time.perf_counter() - started, 1)
        result = {
            "machine": about,
            "corpus": args.dir.name,
            "without": list(args.without),
            "seconds": seconds,
            "figures": figures,
            "cases": cases,
        }
        args.json.write_text(json.dumps(result, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
