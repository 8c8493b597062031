#!/usr/bin/env bash
# The main job: builds everything, then runs the closed-loop episode on the embedded default
# world and prints its metrics (outputs in ./out/main).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/bin/fpas drive --world flat --path examples/paths/slalom.txt --out out/main
