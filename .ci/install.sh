#!/usr/bin/env bash
# Installs the outside programs the tests use. Idempotent.
set -euo pipefail
cd "$(dirname "$0")/.."
