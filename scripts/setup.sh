#!/usr/bin/env bash
# Set up bt_pour in ./.venv from PyPI: `scripts/setup.sh` for running, `scripts/setup.sh --test` adds test tools.
# Optional test helpers (Debian's chromium, the MCP Inspector CLI from npm) are installed when possible; if one
# cannot be (apt locked or absent, no npm), set-up says so and carries on, and the tests that need it skip.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
.venv/bin/python -m pip install --quiet --upgrade pip >/dev/null
if [ "${1:-}" != "--test" ]; then
  .venv/bin/python -m pip install --quiet -e .
  exit 0
fi
# torch + torchvision for the YOLO detector: the pair on this machine's disk (pip takes it from there; the
# CPU-only torch 2.13 wheel beside it cannot load PyPI's torchvision ops), asked for first so that nothing
# later resolves a newer torch from the registry.
.venv/bin/python -m pip install --quiet "torch==2.14.1" "torchvision==0.29.1"
.venv/bin/python -m pip install --quiet -e ".[test]"
missing=()
# Debian's Chromium for the viewer's headless screenshot test.
if ! command -v chromium >/dev/null 2>&1; then
  if [ "$(id -u)" = "0" ] && command -v apt-get >/dev/null 2>&1; then
    if ! { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null; } 2>/tmp/bt_pour-apt.log; then
      missing+=("chromium (apt-get failed: $(tail -n 1 /tmp/bt_pour-apt.log))")
    fi
  else
    missing+=("chromium (needs root and apt-get: apt-get install chromium)")
  fi
fi
# The official MCP Inspector CLI, a third-party client the tests drive the server with.
if [ ! -x .cache/inspector/node_modules/.bin/mcp-inspector ]; then
  mkdir -p .cache/inspector
  if ! command -v npm >/dev/null 2>&1 ||
     ! npm install --silent --no-audit --no-fund --prefix .cache/inspector @modelcontextprotocol/inspector@2.12.0 2>/tmp/bt_pour-npm.log; then
    missing+=("the MCP Inspector CLI (npm install failed or npm absent; see /tmp/bt_pour-npm.log)")
  fi
fi
for m in "${missing[@]}"; do
  echo "setup: could not install $m; the tests that need it will skip" >&2
done
exit 0
