#!/usr/bin/env bash
# The behaviour fixture: a set of seed-1 episodes whose metrics.json (without wall-clock timings
# and versions), trajectory.csv and graph.json must stay bit for bit the same across a change that
# is meant not to change behaviour (a refactor). tests/behaviour/README.md says what is in each set.
#
#   scripts/behaviour-fixture.sh [--full] [--record] [--fpas BIN] [--digest BIN] [--jobs N]
#
#   (default)  the CI set: forest-small and garage for every planner, tunnel cut to 120 s of sim
#              time for every planner; compared with tests/behaviour/fixture-ci.txt
#   --full     forest, garage and tunnel in full for every planner (outside CI: about 25 min on
#              2 cores); compared with tests/behaviour/fixture-full.txt
#   --record   write the fixture file instead of comparing (for a change that is meant to change
#              behaviour: say so in its commit message)
# Exit 0 when every line matches, 1 with a diff when not, 2 on bad usage.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
fpas="$root/build/bin/fpas"
digest="$root/build/bin/fpas_fixture_digest"
set_name=ci
record=0
jobs="$(nproc)"
while [ $# -gt 0 ]; do
  case "$1" in
    --full) set_name=full ;;
    --record) record=1 ;;
    --fpas) fpas="$2"; shift ;;
    --digest) digest="$2"; shift ;;
    --jobs) jobs="$2"; shift ;;
    *) echo "behaviour-fixture: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
for bin in "$fpas" "$digest"; do
  [ -x "$bin" ] || { echo "behaviour-fixture: '$bin' is not built (bash scripts/build.sh)" >&2; exit 2; }
done
fixture="$root/tests/behaviour/fixture-$set_name.txt"
planners=fpas,fpas-paper,fpas-fixed,dsvp-rrt,far,grid,oracle
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

sweep() {  # sweep NAME bench-options...
  local name="$1"; shift
  if ! "$fpas" bench --planners "$planners" --seeds 1 --jobs "$jobs" --out "$work/$name" "$@" >"$work/$name.log" 2>&1; then
    # A failed goal is a result (exit 1 with every episode completed); a failed episode is not.
    if ! grep -q ", 0 failed;" "$work/$name.log"; then
      cat "$work/$name.log" >&2
      echo "behaviour-fixture: the sweep '$name' had failed episodes" >&2
      exit 1
    fi
  fi
}

if [ "$set_name" = ci ]; then
  sweep full-length --worlds forest-small,garage
  sweep tunnel-120s --worlds tunnel --max-sim-time 120
else
  sweep full-length --worlds forest,garage,tunnel
fi
"$digest" "$work" >"$work/digest.txt"

if [ "$record" = 1 ]; then
  cp "$work/digest.txt" "$fixture"
  echo "behaviour-fixture: recorded $(wc -l <"$fixture") lines into $fixture"
  exit 0
fi
[ -f "$fixture" ] || { echo "behaviour-fixture: no fixture $fixture (record it with --record)" >&2; exit 2; }
if diff -u "$fixture" "$work/digest.txt"; then
  echo "behaviour-fixture: $set_name set unchanged ($(wc -l <"$fixture") lines)"
else
  echo "behaviour-fixture: behaviour changed (lines above: - fixture, + this build)" >&2
  exit 1
fi
