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
