#!/usr/bin/env bash
# Start the grading service on a fresh machine: make a venv with the package if needed,
# check Mesa's EGL, then `python -m app "$@"` (default http://127.0.0.1:8000).
set -euo pipefail
cd "$(dirname "$0")"
PYTHON=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  echo "run.sh: creating .venv and installing the package (first start only)"
  "$PYTHON" -m venv .venv
  .venv/bin/python -m pip install --quiet --upgrade pip
  .venv/bin/python -m pip install --quiet -e .
elif ! .venv/bin/python -c "import app.main, grader.engine" 2>/dev/null; then
  .venv/bin/python -m pip install --quiet -e .
fi
if ! .venv/bin/python - <<'PY'
import sys
try:
    from grader.gpu.context import create_gl_context, gl_info
    ctx = create_gl_context()
    print("run.sh: OpenGL", gl_info(ctx)["gl_version"], "on", gl_info(ctx)["gl_renderer"])
    ctx.release()
except Exception as exc:  # noqa: BLE001
    print(f"run.sh: cannot create a headless OpenGL context through EGL: {exc}", file=sys.stderr)
    sys.exit(1)
PY
then
  cat >&2 <<'MSG'
run.sh: Mesa's EGL and its software renderer (llvmpipe) are missing or broken.
  Debian/Ubuntu: sudo apt-get install libegl1 libgl1-mesa-dri
  Fedora:        sudo dnf install mesa-libEGL mesa-dri-drivers
MSG
  exit 1
fi
echo "run.sh: try it with examples/ggsample10.vert (correct) or examples/wrong-xor.vert"
exec .venv/bin/python -m app "$@"
