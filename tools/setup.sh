#!/usr/bin/env bash
# Set up fltp in ./.venv on a fresh machine: torch 2.13.0 first (a CPU build where one is
# at hand; a bare torch requirement would pull a multi-GB CUDA build), then fltp itself.
# Usage: tools/setup.sh [EXTRAS]   e.g. tools/setup.sh dev,flower
set -euo pipefail
cd "$(dirname "$0")/.."
extras="${1:-}"
python3 -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q "torch==2.13.0"
if [ -n "$extras" ]; then
  .venv/bin/python -m pip install -q -e ".[$extras]"
else
  .venv/bin/python -m pip install -q -e .
fi
echo "fltp is set up in .venv ($(.venv/bin/fltp --version))"
