#!/usr/bin/env bash
# Set up bt_pour in ./.venv from PyPI: `scripts/setup.sh` for running, `scripts/setup.sh --test` adds test tools.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
.venv/bin/python -m pip install --quiet --upgrade pip >/dev/null
if [ "${1:-}" = "--test" ]; then
  # torch + torchvision for the YOLO detector: the pair on this machine's disk (pip takes it from there; the
  # CPU-only torch 2.13 wheel beside it cannot load PyPI's torchvision ops), asked for first so that nothing
  # later resolves a newer torch from the registry.
  .venv/bin/python -m pip install --quiet "torch==2.14.1" "torchvision==0.29.1"
  .venv/bin/python -m pip install --quiet -e ".[test]"
  # Debian's Chromium for the viewer's headless screenshot test.
  if ! command -v chromium >/dev/null 2>&1; then
    if [ "$(id -u)" = "0" ]; then
      apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
    else
      echo "setup: install Debian's chromium (apt-get install chromium) for the viewer screenshot test" >&2
    fi
  fi
  # The official MCP Inspector CLI, a third-party client the tests drive the server with.
  if [ ! -x .cache/inspector/node_modules/.bin/mcp-inspector ]; then
    mkdir -p .cache/inspector
    npm install --silent --no-audit --no-fund --prefix .cache/inspector @modelcontextprotocol/inspector@2.12.0
  fi
else
  .venv/bin/python -m pip install --quiet -e .
fi
