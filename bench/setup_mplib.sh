#!/usr/bin/env bash
# A separate environment for the peer comparison (bench/vs_peers.py): mplib 0.2.1 pins numpy < 2, our main
# env uses numpy 2. bt_pour (with its compiled checker), mplib, pyroboplan and example-robot-data live here
# together so one run times them all.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x bench/.venv-mplib/bin/python ] || python3 -m venv bench/.venv-mplib
P=bench/.venv-mplib/bin/python
$P -m pip install --quiet --upgrade pip >/dev/null
# mplib's wheel is built against numpy 1.x; pinocchio, coal, OMPL and bt_pour's checker run on it too
# (pip may report cmeel-boost's numpy>=2 pin as a conflict; the bench checks every planner works).
$P -m pip install --quiet "numpy>=1.26,<2" "mplib==0.2.1" "example-robot-data>=4" 2>&1 \
    | grep -v -E "dependency resolver|cmeel-boost" || true
$P -m pip install --quiet -e . 2>&1 | grep -v -E "dependency resolver|cmeel-boost" || true
# pyroboplan (pure Python on pinocchio); --no-deps keeps the numpy above, its own needs are already here.
$P -m pip install --quiet "meshcat>=0.3.2" 2>&1 | grep -v -E "dependency resolver" || true
$P -m pip install --quiet --no-deps "pyroboplan==1.3.1" 2>&1 | grep -v -E "dependency resolver" || true
$P -m pip install --quiet "numpy>=1.26,<2" 2>&1 | grep -v -E "dependency resolver|cmeel-boost" || true
