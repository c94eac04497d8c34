#!/usr/bin/env bash
# The test command: installs what is missing, builds Release with tests, runs every test.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh"
"$ROOT/scripts/build.sh"
cd "${LSM_BUILD_DIR:-$ROOT/build}"
ctest --output-on-failure -j 2
