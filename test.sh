#!/usr/bin/env bash
# Run every test: make a venv with the package and its test tools if needed, install
# Debian's chromium and Mesa's EGL when missing (root only), then pytest on tests/.
set -euo pipefail
cd "$(dirname "$0")"
PYTHON=${PYTHON:-python3}
missing=()
command -v chromium >/dev/null || missing+=(chromium)
[ -e /usr/lib/x86_64-linux-gnu/libEGL.so.1 ] || [ -e /usr/lib/aarch64-linux-gnu/libEGL.so.1 ] || missing+=(libegl1 libgl1-mesa-dri)
command -v curl >/dev/null || missing+=(curl)
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
  else
    echo "test.sh: missing ${missing[*]}; install them (sudo apt-get install ${missing[*]})" >&2
  fi
fi
if [ ! -x .venv/bin/python ]; then
  "$PYTHON" -m venv .venv
  .venv/bin/python -m pip install --quiet --upgrade pip
fi
.venv/bin/python -m pip install --quiet -e '.[test]'
exec .venv/bin/python -m pytest tests "$@"
