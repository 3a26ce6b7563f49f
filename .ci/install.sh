#!/usr/bin/env bash
# Installs the outside programs the tests use (idempotent): Debian packages (RTKLIB, Chromium
# for the report test, the libraries SUMO's binaries link), and one Python virtualenv `.venv`
# with SUMO (version pinned in sumo/requirements.txt) and the independent checkers
# (tests/py/requirements.txt).
set -euo pipefail
cd "$(dirname "$0")/.."

if command -v apt-get >/dev/null; then
  need=()
  for p in rtklib chromium libatomic1 libx11-6 libxext6 libxrender1 libgl1 python3-venv; do
    dpkg -s "$p" >/dev/null 2>&1 || need+=("$p")
  done
  if [ ${#need[@]} -gt 0 ]; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
  fi
fi

if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/pip install -q --disable-pip-version-check -r sumo/requirements.txt -r tests/py/requirements.txt
