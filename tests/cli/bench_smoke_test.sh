#!/usr/bin/env bash
# The CI smoke sweep: a 1-seed sweep of fpas and fpas-fixed on the smallest world, its report,
# a resume that skips both, an episode killed at its --timeout and recorded as failed, and a
# sweep stopped with SIGINT (children killed, no half-written metrics).
# Usage: bench_smoke_test.sh <fpas binary>
set -u
fpas="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
passes=0
check() {  # check <name> <command...>: passes when the command succeeds
  local name="$1"
  shift
  if "$@"; then echo "ok   $name"; passes=$((passes + 1)); else echo "FAIL $name"; failures=$((failures + 1)); fi
}

# 1. The sweep.
sweep=(--worlds forest-small --planners fpas,fpas-fixed --seeds 1 --jobs 2 --timeout 600 --out "$tmp/sweep")
"$fpas" bench "${sweep[@]}" > "$tmp/sweep.out" 2>&1
status=$?
cat "$tmp/sweep.out"
check "sweep exits 0 (every episode completed)" test "$status" -eq 0
for planner in fpas fpas-fixed; do
  dir="$tmp/sweep/forest-small/$planner/seed-1"
  check "$planner: metrics.json, trajectory.csv, run.log" test -s "$dir/metrics.json" -a -s "$dir/trajectory.csv" -a -s "$dir/run.log"
  check "$planner: status.json says completed" grep -q '"outcome": "completed"' "$dir/status.json"
done
check "bench.json records the machine" grep -q '"cpu_model"' "$tmp/sweep/bench.json"

# 2. The report on it.
"$fpas" report "$tmp/sweep" > "$tmp/report.md" 2> "$tmp/report.err"
check "report exits 0" test $? -eq 0
cat "$tmp/report.md"
check "report has both planners' episode rows" grep -Eq '^\| all \| fpas-fixed \| [01] \|' "$tmp/report.md"
check "report has the ablation" grep -q '^| forest-small | graph nodes |' "$tmp/report.md"
check "report leaves nothing out" test ! -s "$tmp/report.err"

# 3. Resume: both episodes are complete, nothing runs.
"$fpas" bench "${sweep[@]}" > "$tmp/resume.out" 2>&1
check "resume exits 0" test $? -eq 0
check "resume skips both" grep -q "2 episodes, 2 already complete (skipped), 0 to run" "$tmp/resume.out"

# 4. An episode killed at its wall-clock timeout is a failed episode, and the sweep says so.
"$fpas" bench --worlds forest-small --planners fpas --seeds 1 --timeout 1 --out "$tmp/timeout" > "$tmp/timeout.out" 2>&1
check "timed-out sweep exits 1" test $? -eq 1
dir="$tmp/timeout/forest-small/fpas/seed-1"
check "status.json: failed, timed out" grep -q '"reason": "timed out after 1 s of wall time (process group killed)"' "$dir/status.json"
check "no metrics.json left" test ! -e "$dir/metrics.json" -a ! -e "$dir/metrics.json.partial"
check "report counts it as a failed run" sh -c "'$fpas' report '$tmp/timeout' 2>&1 | grep -q 'run failed: timed out after 1 s'"

# 5. SIGINT (Ctrl-C) stops the sweep: children killed, episodes marked interrupted. Job control on,
#    so the background sweep does not start with SIGINT ignored, as a shell's & would give it.
set -m
"$fpas" bench --worlds forest-small --planners fpas,fpas-fixed --seeds 3 --jobs 2 --out "$tmp/int" > "$tmp/int.out" 2>&1 &
bench_pid=$!
set +m
for _ in $(seq 100); do  # both first episodes started (run.log exists; an episode takes >= 5 s)
  [ -e "$tmp/int/forest-small/fpas/seed-1/run.log" ] && [ -e "$tmp/int/forest-small/fpas/seed-2/run.log" ] && break
  sleep 0.1
done
sleep 1
kill -INT "$bench_pid"
wait "$bench_pid"
check "interrupted sweep exits 130" test $? -eq 130
cat "$tmp/int.out"
check "running episodes recorded as interrupted" grep -q '"outcome": "interrupted"' "$tmp/int/forest-small/fpas/seed-1/status.json" \
  "$tmp/int/forest-small/fpas/seed-2/status.json"
check "no half-written metrics" test -z "$(find "$tmp/int" -name '*.partial' -o -name metrics.json)"
# The [t] keeps this grep's own command line from matching itself.
leftover=$(grep -l -- "${tmp}/in[t]/" /proc/[0-9]*/cmdline 2>/dev/null || true)
check "no episode process left running" test -z "$leftover"
check "the other episodes never started" test ! -e "$tmp/int/forest-small/fpas/seed-3" -a ! -e "$tmp/int/forest-small/fpas-fixed"

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
