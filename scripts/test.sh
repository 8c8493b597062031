#!/usr/bin/env bash
# Builds everything with warnings as errors and runs every test (labels: unit, loop).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh -DFPAS_WARNINGS_AS_ERRORS=ON
cd build
ctest --output-on-failure -j"$(nproc)"
