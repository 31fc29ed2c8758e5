"""What each form of a report costs between the worker and the answer, on the bunny.

One passing grade's report (14 frames, the course's bunny) is put through each step it
takes on its way to a student (docs/architecture.md, "The report's forms"): the pool's
pickle, the stored JSON written and read back (as the service does it, through a dict,
and in one step through pydantic's JSON), the public report.  The medians of `--rounds`
repetitions of each, interleaved.

    python benchmarks/bench_report_forms.py --mesh ../shared/ggsample10/bunny.obj --rounds 300
"""

from __future__ import annotations

import argparse
import json
import pickle
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app.exports.public import public_report  # noqa: E402
from app.storage.repository import stored_json  # noqa: E402
from benchmarks.benchlib import machine  # noqa: E402
from grader import GradeConfig, GradeReport  # noqa: E402
from grader.engine import Engine  # noqa: E402
from grader.report import REPORT_SCHEMA  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--mesh", type=Path, default=ROOT.parent / "shared" / "ggsample10" / "bunny.obj")
    parser.add_argument("--rounds", type=int, default=300)
    args = parser.parse_args()
    described = machine()
    engine = Engine()
    source = (ROOT / "examples" / "ggsample10.vert").read_bytes()
    config = GradeConfig(mesh=args.mesh.resolve(), images=False)
    report = engine.grade(source, "ggsample10.vert", config).report
    engine.close()
    text = stored_json(report)
    steps: dict[str, Callable[[], Any]] = {
        "pickle over the pool's pipe (dumps + loads)": lambda: pickle.loads(pickle.dumps(report)),
        "stored JSON, as stored (dump_python + json.dumps)": lambda: stored_json(report),
        "stored JSON, in one step (REPORT_SCHEMA.dump_json)": lambda: REPORT_SCHEMA.dump_json(report),
        "read back, as read (json.loads + validate_python)": lambda: GradeReport.from_dict(json.loads(text)),
        "read back, in one step (REPORT_SCHEMA.validate_json)": lambda: REPORT_SCHEMA.validate_json(text),
        "public report": lambda: public_report(report),
    }
    times: dict[str, list[float]] = {name: [] for name in steps}
    for _ in range(args.rounds):
        for name, step in steps.items():
            started = time.perf_counter()
            step()
            times[name].append((time.perf_counter() - started) * 1000.0)
    figures = {
        "machine": described,
        "report_json_chars": len(text),
        "median_ms": {name: round(statistics.median(values), 3) for name, values in times.items()},
    }
    print(json.dumps(figures, indent=2, ensure_ascii=False))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
