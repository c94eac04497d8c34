#!/usr/bin/env bash
# Configures and builds lsm (Release, ccache, -j2) into build/. Used by demo.sh and test.sh.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${LSM_BUILD_DIR:-$ROOT/build}"
JOBS="${LSM_JOBS:-2}"
cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j "$JOBS"
