#!/usr/bin/env bash
# The main job: builds everything, then runs a closed-loop FPAS episode on the embedded default
# world (forest-small, 3 goals) and prints its metrics (outputs in ./out/main).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/bin/fpas run --world forest-small --out out/main
