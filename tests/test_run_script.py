"""`./run.sh`, the README's one command to start the service, checks Mesa's EGL with a
Python snippet before it starts the app; that snippet must run against the engine as it
is now (it imported a module the layout move had renamed, so `./run.sh` refused to start
on every machine and blamed Mesa)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_the_run_scripts_egl_check_runs_against_this_engine() -> None:
    script = (ROOT / "run.sh").read_text()
    found = re.search(r"<<'PY'\n(.*?)\nPY\n", script, re.S)
    assert found, "run.sh has no Python check between <<'PY' and PY"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run(
        [sys.executable, "-"], input=found.group(1), text=True, capture_output=True, cwd=ROOT, env=env,
        timeout=120,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("run.sh: OpenGL "), done.stdout
