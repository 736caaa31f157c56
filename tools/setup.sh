#!/usr/bin/env bash
# Set up fltp in ./.venv on a fresh machine: torch 2.13.0 first (a CPU build where one is
# at hand; a bare torch requirement would pull a multi-GB CUDA build), then fltp itself at
# the pinned versions of constraints.txt.
# Usage: tools/setup.sh [EXTRAS]   e.g. tools/setup.sh dev,flower
set -euo pipefail
cd "$(dirname "$0")/.."
extras="${1:-}"
python3 -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q "torch==2.13.0"
# setuptools notes every editable install of a mapped layout ("Editable installation ...
# folders with the same name"), which is informational: keep it from looking like a failure.
target="."
[ -n "$extras" ] && target=".[$extras]"
# constraints.txt pins every other package to the versions CI and the benchmarks run with
# (tools/lock.sh refreshes it)
PYTHONWARNINGS="ignore::UserWarning" .venv/bin/python -m pip install -q -c constraints.txt -e "$target"
echo "fltp is set up in .venv ($(.venv/bin/fltp --version))"
