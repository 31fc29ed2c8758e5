"""Which parser the diagnosis reads the program with: tree-sitter's GLSL grammar
in-process, or glslang's AST (`glslangValidator -i`, a process per source).

    python benchmarks/bench_parsers.py [--rounds 5] [--json out.json]

For every shader of tests/grader/corpus and tests/grader/located: the time to a tree
(tree-sitter: parsing the expanded source, uncached; `read_program`: the whole reading
the diagnosis uses, tree included, uncached; glslang: the process's wall clock, since
that is what the grader would pay), the medians over the rounds, and what each gives:
whether a tree comes at all (glslang gives none for a source that does not compile),
whether the names of constants survive (glslang folds `k2` into its value, so an
expression cannot be named as the student wrote it), and whether lines stay the
student's under `#line` (glslang renumbers them).
"""

from __future__ import annotations

import argparse
import json
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
FOLDERS = (ROOT / "tests" / "grader" / "corpus", ROOT / "tests" / "grader" / "located")

# In a process of its own (the benchmarks use only the engine's public face, and these
# are its insides): per source named on stdin, the median ms of a tree-sitter parse of
# the expanded code and of the whole reading (both uncached), and whether a tree came.
WORKER = """
import json, statistics, sys, time
from grader.source.lines import expanded_rows
from grader.source.reading import read_program
from grader.source.syntax import _parser
rounds = int(sys.argv[1])
for line in sys.stdin:
    text = open(line.strip(), encoding="utf-8").read()
    code, _ = expanded_rows(text)
    parse, reading = [], []
    for _ in range(rounds):
        start = time.perf_counter()
        tree = _parser().parse(code.encode("utf-8"))
        parse.append((time.perf_counter() - start) * 1000)
        start = time.perf_counter()
        read_program.__wrapped__(text)
        reading.append((time.perf_counter() - start) * 1000)
    print(json.dumps({"parse": statistics.median(parse), "reading": statistics.median(reading),
                      "tree": tree.root_node.child_count > 0}), flush=True)
"""
PROBE_WORKER = """
import json, sys
from grader.source.reading import read_program
reading = read_program(sys.stdin.read())
(term,) = reading.terms_of(3)
print(json.dumps({"text": term.text, "line": reading.outputs[0].line}))
"""


def _ms(start: float) -> float:
    return (time.perf_counter() - start) * 1000.0


def _glslang(path: Path) -> tuple[float, subprocess.CompletedProcess[str]]:
    start = time.perf_counter()
    done = subprocess.run(["glslangValidator", "-i", "-S", "vert", str(path)], capture_output=True, text=True)
    return _ms(start), done


def measure(paths: list[Path], rounds: int) -> dict[str, Any]:
    names = "".join(f"{p}\n" for p in paths)
    done = subprocess.run(
        [sys.executable, "-c", WORKER, str(rounds)], input=names, capture_output=True, text=True, check=True
    )
    inside = [json.loads(row) for row in done.stdout.splitlines()]
    glslang: list[float] = []
    without = 0
    for path in paths:
        times = []
        for _ in range(rounds):
            elapsed, ran = _glslang(path)
            times.append(elapsed)
        glslang.append(statistics.median(times))
        without += ran.returncode != 0 or "Sequence" not in ran.stdout
    return {
        "sources": len(paths),
        "tree_sitter_parse_ms": _summary([r["parse"] for r in inside]),
        "read_program_ms": _summary([r["reading"] for r in inside]),
        "glslang_ast_process_ms": _summary(glslang),
        "sources_without_a_tree": {"tree-sitter": sum(not r["tree"] for r in inside), "glslang": without},
    }


def _summary(values: list[float]) -> dict[str, float]:
    ordered = sorted(values)
    return {
        "p50": round(statistics.median(ordered), 3),
        "p95": round(ordered[min(len(ordered) - 1, int(0.95 * len(ordered)))], 3),
        "max": round(ordered[-1], 3),
    }


PROBE = """#version 410 core
uniform vec3 sh[10];
out vec3 idiff;
void main() {
  const float k2 = 0.511664;
#line 100
  idiff = k2 * sh[3];
}
"""


def what_each_gives() -> dict[str, Any]:
    """Constant names and `#line` on one small source."""
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "probe.vert"
        path.write_text(PROBE, encoding="utf-8")
        _, done = _glslang(path)
    read = subprocess.run(
        [sys.executable, "-c", PROBE_WORKER], input=PROBE, capture_output=True, text=True, check=True
    )
    tree = json.loads(read.stdout)
    return {
        "glslang_keeps_constant_name": "'k2'" in done.stdout.split("idiff")[-1],
        "glslang_line_of_output": next(
            (int(row.split(":")[1].split()[0]) for row in done.stdout.splitlines() if "'idiff'" in row), None
        ),
        "tree_sitter_term_text": tree["text"],
        "tree_sitter_line_of_output": tree["line"],
        "students_line_of_output": PROBE.split("\n").index("  idiff = k2 * sh[3];") + 1,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    if shutil.which("glslangValidator") is None:
        raise SystemExit("glslangValidator is not installed")
    paths = sorted(p for folder in FOLDERS for p in folder.glob("*.vert"))
    figures = {**measure(paths, args.rounds), **what_each_gives()}
    print(json.dumps(figures, indent=2))
    if args.json:
        args.json.write_text(json.dumps(figures, indent=2) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
