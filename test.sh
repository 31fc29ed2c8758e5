#!/usr/bin/env bash
# Runs the whole test suite on a fresh machine: installs what it needs first.
#   ./test.sh            all tests
#   ./test.sh -k corpus  extra arguments go to pytest
set -euo pipefail
cd "$(dirname "$0")"

# System packages: Mesa's EGL and llvmpipe (headless OpenGL), glslangValidator, Chromium.
need=()
ldconfig -p | grep -q 'libEGL.so.1' || need+=(libegl1)
ldconfig -p | grep -q 'libEGL_mesa' || need+=(libegl-mesa0 libgl1-mesa-dri)
command -v glslangValidator >/dev/null || need+=(glslang-tools)
command -v chromium >/dev/null || need+=(chromium)
if [ ${#need[@]} -gt 0 ]; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    echo "installing ${need[*]} with apt-get"
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
  else
    echo "missing system packages: ${need[*]} (Debian: sudo apt-get install ${need[*]})" >&2
    exit 2
  fi
fi

# Python packages, in a virtual environment of the project's own.
python=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$python" -m venv .venv
fi
# `scale`: PostgreSQL, Celery and Redis clients for tests/app/scale (they skip without the servers).
.venv/bin/python -m pip install -q --disable-pip-version-check -e '.[test,scale]'

# The code's own checks first: a lint or type error fails the run before any test does.
echo "ruff check"
.venv/bin/ruff check grader app tests benchmarks
echo "mypy --strict (pyproject.toml)"
.venv/bin/mypy

set +e
.venv/bin/python -m pytest "$@"
status=$?
set -e
if [ "$status" = 5 ]; then
  echo "pytest collected no tests: that is a failure here" >&2
  exit 1
fi
exit "$status"
