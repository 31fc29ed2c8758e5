"""The engine is a library of its own: it must not need the web framework."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

PROBE = """
import sys
sys.modules['fastapi'] = None  # any import of fastapi now fails
sys.modules['starlette'] = None
import pkgutil, importlib, grader
for module in pkgutil.walk_packages(grader.__path__, 'grader.'):
    importlib.import_module(module.name)
print('ok', len(list(pkgutil.walk_packages(grader.__path__, 'grader.'))))
"""


def test_every_grader_module_imports_without_fastapi() -> None:
    done = subprocess.run(
        [sys.executable, "-c", PROBE], cwd=ROOT, capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("ok")


def test_grader_reads_no_environment_variables() -> None:
    offenders = [
        str(path.relative_to(ROOT))
        for path in (ROOT / "grader").rglob("*.py")
        if "os.environ" in path.read_text(encoding="utf-8") or "getenv" in path.read_text(encoding="utf-8")
    ]
    assert offenders == []


LAZY_PROBE = """
import sys
from grader import GradeConfig, template_source
from grader.engine import Engine
FITS = ('grader.diagnosis.explain', 'grader.diagnosis.linear_messages', 'grader.diagnosis.normal_vector',
        'grader.diagnosis.models', 'grader.probes.projection', 'grader.probes.mapfiles', 'multiprocessing',
        'grader.diagnosis.program', 'grader.source.reading')
config = GradeConfig(images=False, strict_compiler=False)
engine = Engine()
scene = 'ggsample10'
from grader import load_scene
answer = load_scene(scene).read_shader(load_scene(scene).reference_shader).encode()
assert engine.grade(answer, 'a.vert', config).report.passed
print('passed', sorted(m for m in FITS if m in sys.modules))
failed = engine.grade(template_source(scene), 't.vert', config).report
assert not failed.passed and failed.diagnoses, failed.codes
print('failed', sorted(m for m in FITS if m in sys.modules))
engine.close()
"""


def test_a_passing_grade_loads_no_fit_and_no_sh_file_reader() -> None:
    """A new process's first verdict pays only for what a grade needs: the diagnosis's
    fits and messages load when a grade first fails, the SH toolkit's map readers and
    projection job never (docs/engine-bench.md, the cold start)."""
    done = subprocess.run(
        [sys.executable, "-c", LAZY_PROBE], cwd=ROOT, capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, done.stderr
    passed, failed = done.stdout.splitlines()[-2:]
    assert passed == "passed []"
    assert failed == (
        "failed ['grader.diagnosis.explain', 'grader.diagnosis.linear_messages', "
        "'grader.diagnosis.models', 'grader.diagnosis.normal_vector', 'grader.diagnosis.program', "
        "'grader.source.reading']"
    )  # the program's reading too: for a failing grade only (docs/engine-bench.md).  The parse
    # tree itself (tree_sitter) is built for every grade: the verdict by meaning asks it
    # whether a path skips the output's write or a loop cannot end (docs/grading.md).


ENGINE_PROBE = """
import sys
import grader.engine
from grader.report import DIAGNOSIS_SCHEMA, FRAME_SCHEMA, REPORT_SCHEMA, SCORE_PART_SCHEMA, GradeReport
schemas = (DIAGNOSIS_SCHEMA, FRAME_SCHEMA, REPORT_SCHEMA, SCORE_PART_SCHEMA)
LATE = ('PIL', 'pcpp', 'grader.pipelines.per_pixel', 'grader.source.outputs')
print('import', [s.pydantic_complete for s in schemas], sorted(m for m in LATE if m in sys.modules))
GradeReport(file='a.vert', status='graded').to_dict()
from grader.output.images import difference_map
from grader.source.lines import code_lines
import numpy as np
difference_map(np.zeros((4, 64), np.float32), 1e-3)
code_lines('#define L sh[0]\\nvoid main() { idiff = L; }\\n')
print('used', REPORT_SCHEMA.pydantic_complete, sorted(m for m in LATE if m in sys.modules))
"""


def test_importing_the_engine_defers_what_a_verdict_does_not_need() -> None:
    """The pool's fork server imports the engine before its first worker: the report's
    schemas are built by the first report written out (a worker sends its reports
    pickled), Pillow loads with the first legend or animation, pcpp with the first
    source that has macros to expand, the per-pixel pipeline with the first per-pixel
    scene and the outputs' reading with the first failed link (docs/engine-bench.md,
    the cold start)."""
    done = subprocess.run(
        [sys.executable, "-c", ENGINE_PROBE], cwd=ROOT, capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0, done.stderr
    imported, used = done.stdout.splitlines()[-2:]
    assert imported == "import [False, False, False, False] []"
    assert used == "used True ['PIL', 'pcpp']"
