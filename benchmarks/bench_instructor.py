"""How long the instructor's batch page takes to compute: similar pairs and the two charts.

A class is made of the test corpus's shaders and the similarity fixtures (mostly variants
of one correct answer), each handed in by several "students" with renamed identifiers and
other comments, half of them edited a little more, so that many pairs are found and many
must be compared: a class far more alike than a real one.

    PYTHONPATH=. python benchmarks/bench_instructor.py [--sizes 50 100 200 300] [--repeat 3]
"""

from __future__ import annotations

import argparse
import random
import re
import statistics
import time
from collections import Counter
from pathlib import Path

from app.plots import code_chart, score_histogram
from app.similarity import Document, similar_pairs
from grader import template_source

ROOT = Path(__file__).resolve().parents[1]
SOURCES = sorted((ROOT / "tests" / "grader" / "corpus").glob("*.vert")) + sorted(
    (ROOT / "tests" / "app" / "similar").glob("*.vert")
)
LABELS = {"passed": "passed", "failed": "failed", "score": "score", "count": "count", "empty": "none"}


def disguised(text: str, k: int) -> str:
    """The same shader by another hand: local names renamed, comments replaced, spacing changed."""
    renamed = re.sub(r"\b(n|e|x|y|z|c[1-5]|k[1-5]|irradiance|nrm|h)\b", lambda m: f"{m.group(1)}_{k}", text)
    recommented = re.sub(r"//[^\n]*", f"// student {k}", renamed)
    if k % 2:  # and half of them edited too: a number written another way, so not one text
        recommented = recommented.replace("0.8", "0.80", 1).replace("2.0", "2.00", 1)
        recommented = recommented.replace(";", f"; float unused_{k} = {k}.0;", 1)
    return recommented.replace("  ", " " * (1 + k % 3))


def make_class(size: int) -> list[Document]:
    random.seed(size)
    documents = []
    for k in range(size):
        source = SOURCES[k % len(SOURCES)].read_text()
        documents.append(Document(f"id{k}", f"s{k}.vert", f"p{k}", disguised(source, k)))
    return documents


def timed(function: object, repeat: int) -> tuple[str, object]:
    """Median wall and CPU seconds ("wall / cpu"): on a shared machine the CPU time says
    what the work costs, the wall time what a page waited."""
    walls, cpus, result = [], [], None
    for _ in range(repeat):
        started, cpu = time.perf_counter(), time.process_time()
        result = function()  # type: ignore[operator]
        walls.append(time.perf_counter() - started)
        cpus.append(time.process_time() - cpu)
    return f"{statistics.median(walls):.3f} / {statistics.median(cpus):.3f}", result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[50, 100, 200, 300])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    template = template_source("ggsample10").decode()
    similar_pairs(make_class(4), template, 0.8)  # imports and first-use costs out of the figures
    print("Seconds, median of the repeats, as wall / cpu.\n")
    print("| submissions | similar pairs | pairs found | score histogram | code chart |")
    print("|---:|---:|---:|---:|---:|")
    for size in args.sizes:
        documents = make_class(size)
        seconds, pairs = timed(lambda d=documents: similar_pairs(d, template, 0.8), args.repeat)
        scores = [(random.choice([0.0, 35.0, 70.0, 100.0]), random.random() < 0.6) for _ in range(size)]
        codes = Counter({f"code_{k}": random.randint(1, size // 4 + 1) for k in range(12)})
        hist_s, _ = timed(lambda s=scores: score_histogram(s, LABELS), args.repeat)
        code_s, _ = timed(lambda c=codes: code_chart(c, LABELS), args.repeat)
        print(f"| {size} | {seconds} | {len(pairs)} | {hist_s} | {code_s} |")  # type: ignore[arg-type]


if __name__ == "__main__":
    main()
