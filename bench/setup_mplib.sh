#!/usr/bin/env bash
# A separate environment for the mplib comparison: mplib 0.2.1 pins numpy < 2, our main env uses numpy 2.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x bench/.venv-mplib/bin/python ] || python3 -m venv bench/.venv-mplib
bench/.venv-mplib/bin/python -m pip install --quiet --upgrade pip >/dev/null
bench/.venv-mplib/bin/python -m pip install --quiet -e . "example-robot-data>=4"
# mplib's wheel is built against numpy 1.x and takes numpy 1.26; pinocchio and coal run on it too
# (pip reports cmeel-boost's numpy>=2 pin as a conflict; the bench checks both planners work).
bench/.venv-mplib/bin/python -m pip install --quiet "mplib==0.2.1" 2>&1 | grep -v -E "dependency resolver|cmeel-boost" || true
