#!/usr/bin/env bash
# End-to-end checks of the fpas command line: exit codes and messages for bad input, and that a
# good run writes its outputs. Usage: cli_test.sh <fpas binary> <source dir>
set -u
fpas="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
src="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
passes=0

expect() {  # expect <name> <exit code> <regex on stderr+stdout> -- command...
  local name="$1" code="$2" pattern="$3"
  shift 4
  local output status
  output=$("$@" 2>&1)
  status=$?
  if [ "$status" -ne "$code" ]; then
    echo "FAIL $name: exit $status, expected $code"; echo "$output" | head -5; failures=$((failures + 1)); return
  fi
  if ! grep -Eq -- "$pattern" <<<"$output"; then
    echo "FAIL $name: output lacks /$pattern/"; echo "$output" | head -5; failures=$((failures + 1)); return
  fi
  echo "ok   $name"; passes=$((passes + 1))
}

printf '0 0\n1 abc\n' > "$tmp/bad.txt"
printf '0 0\nnan 2\n' > "$tmp/nan.txt"
printf '0 0\n500 0\n' > "$tmp/outside.txt"
printf -- '-0.3 0\n6 0\n' > "$tmp/short.txt"

expect "help"               0 "drive"                       -- "$fpas" --help
expect "version"            0 "^fpas [0-9]+\.[0-9]+\.[0-9]+( \(git [^)]+\))?$" -- "$fpas" --version
expect "drive help"         0 "--path"                      -- "$fpas" drive --help
expect "no subcommand"      2 "subcommand"                  -- "$fpas"
expect "missing --path"     2 "--path is required"          -- "$fpas" drive
expect "missing path file"  2 "path file '$tmp/none.txt' does not exist" -- "$fpas" drive --path "$tmp/none.txt"
expect "unparsable line"    2 "bad.txt:2: 'abc' is not a number" -- "$fpas" drive --path "$tmp/bad.txt"
expect "nan waypoint"       2 "nan.txt:2: 'nan' is not finite" -- "$fpas" drive --path "$tmp/nan.txt"
expect "outside world"      2 "waypoint 2 .* outside the bounds of world 'flat'" -- "$fpas" drive --path "$tmp/outside.txt"
expect "unknown world"      2 "unknown world 'mars'; built-in worlds: .*flat" -- "$fpas" drive --world mars --path "$tmp/short.txt"
expect "bad lidar option"   2 "lidar.azimuth_samples = '0': must be from 1" -- "$fpas" drive --path "$tmp/short.txt" --lidar-azimuth-samples 0
expect "unknown vehicle"    2 "unknown vehicle preset 'tank'" -- "$fpas" drive --path "$tmp/short.txt" --vehicle tank
expect "not a number arg"   2 "speed"                       -- "$fpas" drive --path "$tmp/short.txt" --speed fast
expect "negative speed"     2 "follower.cruise_speed_mps = '-1'"      -- "$fpas" drive --path "$tmp/short.txt" --speed -1
expect "negative budget"    2 "max_sim_time_s = '-5'"         -- "$fpas" drive --path "$tmp/short.txt" --max-sim-time -5
expect "unwritable out"     2 "cannot create output directory" -- "$fpas" drive --path "$tmp/short.txt" --out /proc/nope
expect "good drive"         0 "reached end +yes"            -- "$fpas" drive --path "$tmp/short.txt" --out "$tmp/run"
if [ -f "$tmp/run/trajectory.csv" ] && head -1 "$tmp/run/trajectory.csv" | grep -q '^t,x,y,z,yaw,speed$' \
   && [ "$(wc -l < "$tmp/run/trajectory.csv")" -gt 100 ]; then
  echo "ok   trajectory.csv written"; passes=$((passes + 1))
else
  echo "FAIL trajectory.csv missing or short"; failures=$((failures + 1))
fi
expect "example path"       0 "collisions +0"               -- "$fpas" drive --path "$src/examples/paths/slalom.txt"

# fpas run on a small goal in the flat world, then its figures.
expect "run"                0 "result: success"             -- "$fpas" run --world flat --goals "6,2" --out "$tmp/episode"
for f in metrics.json trajectory.csv graph.json planner_trace.csv; do
  if [ -s "$tmp/episode/$f" ]; then echo "ok   run wrote $f"; passes=$((passes + 1)); else echo "FAIL run did not write $f"; failures=$((failures + 1)); fi
done
expect "plot"               0 "wrote .*trajectory.png"      -- "$fpas" plot "$tmp/episode" --width 400
# PNG signature, then the IHDR width as a big-endian 32-bit number at byte 16 (400 px map + 110 px colour bar).
png_width=$(od -An -tu1 -j16 -N4 "$tmp/episode/trajectory.png" 2>/dev/null | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}')
if [ "$(head -c 8 "$tmp/episode/trajectory.png" | od -An -tx1 | tr -d ' ')" = "89504e470d0a1a0a" ] && [ "$png_width" = "510" ]; then
  echo "ok   trajectory.png is a PNG of the requested width"; passes=$((passes + 1))
else
  echo "FAIL trajectory.png is not a 510 px wide PNG (width $png_width)"; failures=$((failures + 1))
fi
# run.json describes the run; plot and render work from any directory on a run made elsewhere
# (a world file named relative to where the run started).
if grep -q '"schema": "fpas.run/1"' "$tmp/episode/run.json" && grep -q '"fpas_version": "' "$tmp/episode/metrics.json"; then
  echo "ok   run wrote run.json and versioned metrics.json"; passes=$((passes + 1))
else
  echo "FAIL run.json or metrics.json fpas_version missing"; failures=$((failures + 1))
fi
mkdir -p "$tmp/here/worlds" "$tmp/elsewhere"
printf 'bounds: {min: [-5, -5], max: [15, 15]}\nboxes:\n  - {pose: [5, 4, 0.5], size: [1, 1, 1]}\nstart: {position: [0, 0]}\ngoals: [[8, 2]]\n' > "$tmp/here/worlds/small.yaml"
(cd "$tmp/here" && "$fpas" run --world worlds/small.yaml --out run --record-fps 5 >/dev/null 2>&1)
expect "plot elsewhere"     0 "wrote .*trajectory.png"      -- bash -c "cd '$tmp/elsewhere' && '$fpas' plot '$tmp/here/run' --width 300"
expect "render elsewhere"   0 "wrote .*v.mp4"               -- bash -c "cd '$tmp/elsewhere' && '$fpas' render '$tmp/here/run' --camera top --resolution 320x240 --video '$tmp/elsewhere/v.mp4'"
# A refused run leaves an earlier run's folder as it was.
expect "refused keeps folder" 2 "lidar.rate_hz \\(--lidar-rate\\)" -- "$fpas" run --world flat --goals "6,2" --out "$tmp/episode" --lidar-rate 7
if [ -s "$tmp/episode/metrics.json" ]; then echo "ok   refused run kept the old metrics.json"; passes=$((passes + 1)); else echo "FAIL refused run removed the old run"; failures=$((failures + 1)); fi
expect "negative seed"      2 "--seed: seed = '-5': must be an integer in range" -- "$fpas" run --world flat --goals "6,2" --seed -5
expect "negative world seed" 2 "--world-seed: seed = '-5': must be an integer in range" -- "$fpas" world show forest --world-seed -5
expect "negative bench seed" 2 "--world-seed: seed = '-5'" -- "$fpas" bench --worlds flat --world-seed -5 --out "$tmp/neverbench"
# A run without a log into an old run folder leaves no stale log for render to film.
expect "no-record reuse"    0 "result: success"             -- "$fpas" run --world flat --goals "6,2" --out "$tmp/here/run" --no-record
expect "render no log"      2 "has no episode.fpaslog"      -- "$fpas" render "$tmp/here/run"
# Every option declared once: fpas options is docs/options.md; --set and --options reach every field.
if diff -q <("$fpas" options --markdown) "$src/docs/options.md" >/dev/null; then
  echo "ok   docs/options.md is fpas options --markdown"; passes=$((passes + 1))
else
  echo "FAIL docs/options.md differs from fpas options --markdown (regenerate it)"; failures=$((failures + 1))
fi
expect "set unknown key"    2 "no option 'lidar.rate' \(closest: lidar.rate_hz" -- "$fpas" run --world flat --goals "6,2" --set lidar.rate=10
expect "set out of range"   2 "--set: lidar.threads = '1000': must be from 1 to 64" -- "$fpas" run --world flat --goals "6,2" --set lidar.threads=1000
expect "set not key=value"  2 "--set 'oops': expected KEY=VALUE" -- "$fpas" run --world flat --goals "6,2" --set oops
printf '{"lidar": {"rate_hz": "fast"}}' > "$tmp/bad_options.json"
expect "options bad value"  2 "lidar.rate_hz = '\"fast\"': must be a number" -- "$fpas" run --world flat --goals "6,2" --options "$tmp/bad_options.json"
expect "options from run"   0 "result: success"             -- "$fpas" run --world flat --goals "6,2" --options "$tmp/episode/run.json" --set follower.cruise_speed_mps=1.5 --out "$tmp/again"
if grep -q '"cruise_speed_mps": 1.5' "$tmp/again/run.json"; then echo "ok   --set recorded in run.json"; passes=$((passes + 1)); else echo "FAIL --set not in run.json"; failures=$((failures + 1)); fi
# Hardening: every flag's value passes its field's range check; nothing is silently clamped;
# options a call does not use are still checked.
expect "nan drift"          2 "drift.scale_error = 'nan': must be a finite number" -- "$fpas" run --world flat --goals "6,2" --odometry-scale-error nan
expect "nan stage dwell"    2 "stage_dwell_m = 'nan': must be a finite number" -- "$fpas" run --world flat --goals "6,2" --stage-dwell nan
expect "speed too high"     2 "follower.cruise_speed_mps \(--speed\) 1e\+09 m/s .*must not exceed vehicle 'rover': max_speed_mps 3" -- "$fpas" run --world flat --goals "6,2" --speed 1e9
expect "camera unused"      2 "camera"                      -- "$fpas" run --world flat --goals "6,2" --camera bogus --out "$tmp/never"
if [ -e "$tmp/never" ]; then echo "FAIL a rejected run created its --out folder"; failures=$((failures + 1)); else echo "ok   a rejected run creates nothing"; passes=$((passes + 1)); fi
expect "plot missing dir"   2 "run folder '$tmp/nope' does not exist" -- "$fpas" plot "$tmp/nope"
mkdir -p "$tmp/empty"
expect "plot neither"       2 "neither a run folder .* nor a bench folder" -- "$fpas" plot "$tmp/empty"

png_size() {  # WIDTHxHEIGHT from the IHDR chunk, or "not a PNG"
  if [ "$(head -c 8 "$1" 2>/dev/null | od -An -tx1 | tr -d ' ')" != "89504e470d0a1a0a" ]; then echo "not a PNG"; return; fi
  od -An -tu1 -j16 -N8 "$1" | awk '{printf "%dx%d", $1*16777216 + $2*65536 + $3*256 + $4, $5*16777216 + $6*65536 + $7*256 + $8}'
}
expect_png() {  # expect_png <file> <WIDTHxHEIGHT>
  local size; size=$(png_size "$1")
  if [ "$size" = "$2" ]; then echo "ok   $(basename "$1") is a $2 PNG"; passes=$((passes + 1));
  else echo "FAIL $(basename "$1") is $size, expected a $2 PNG"; failures=$((failures + 1)); fi
}

# The episode log and fpas render (docs/rendering.md).
if [ -s "$tmp/episode/episode.fpaslog" ]; then echo "ok   run recorded episode.fpaslog"; passes=$((passes + 1)); else echo "FAIL run did not record episode.fpaslog"; failures=$((failures + 1)); fi
expect "render"             0 "wrote .*video-top.mp4: [1-9][0-9]* frames at 320x180, 30 fps, camera top" -- "$fpas" render "$tmp/episode" --camera top --resolution 320x180
expect "render to a file"   0 "wrote $tmp/clip.mp4: [1-9][0-9]* frames at 160x90, 10 fps" -- "$fpas" render "$tmp/episode" --video "$tmp/clip.mp4" --resolution 160x90 --video-fps 10
expect "render missing dir" 2 "run folder '$tmp/nope' does not exist" -- "$fpas" render "$tmp/nope"
expect "render no log dir"  2 "run folder '$tmp/run' has no episode.fpaslog" -- "$fpas" render "$tmp/run"
expect "render bad camera"  2 "unknown camera 'drone'"      -- "$fpas" render "$tmp/episode" --camera drone
expect "render odd size"    2 "--resolution '641x360'"      -- "$fpas" render "$tmp/episode" --resolution 641x360
expect "render unwritable"  2 "cannot .*/proc/nope/clip.mp4" -- "$fpas" render "$tmp/episode" --video /proc/nope/clip.mp4
expect "render not mp4"     2 "must end in .mp4"            -- "$fpas" render "$tmp/episode" --video "$tmp/clip.avi"
mkdir -p "$tmp/cut" && cp "$tmp/episode/metrics.json" "$tmp/cut/" && head -c 3000 "$tmp/episode/episode.fpaslog" > "$tmp/cut/episode.fpaslog"
expect "render truncated"   2 "episode log '$tmp/cut/episode.fpaslog' is (truncated|corrupt)" -- "$fpas" render "$tmp/cut"
# A world file: the log names it by its absolute path (render works from any folder) and refuses
# it once edited.
printf 'name: yard\nbounds: {min: [-10, -10], max: [10, 10]}\nterrain: flat\nboxes:\n  - {pose: [4, 0, 1], size: [0.4, 4, 2]}\nstart: {position: [0, 0], yaw: 0}\ngoals: [[7, 1]]\n' > "$tmp/yard.yaml"
fpas_abs=$(realpath "$fpas")
(cd "$tmp" && "$fpas_abs" run --world yard.yaml --out "$tmp/yard" > /dev/null 2>&1)
expect "render a world file" 0 "wrote .*video-top.mp4"      -- "$fpas" render "$tmp/yard" --camera top --resolution 160x90
sed -i 's/size: \[0.4, 4, 2\]/size: [0.4, 5, 2]/' "$tmp/yard.yaml"
expect "render edited world" 2 "world '$tmp/yard.yaml' .* no longer matches" -- "$fpas" render "$tmp/yard" --resolution 160x90
expect "run bad record fps" 2 "--record-fps 0"              -- "$fpas" run --world flat --goals "6,2" --out "$tmp/r0" --record-fps 0
expect "run no record"      0 "result: success"             -- "$fpas" run --world flat --goals "6,2" --out "$tmp/norec" --no-record
if [ ! -e "$tmp/norec/episode.fpaslog" ]; then echo "ok   --no-record writes no log"; passes=$((passes + 1)); else echo "FAIL --no-record wrote a log"; failures=$((failures + 1)); fi

# A tiny bench folder (WORLD/PLANNER/seed-N) and its figures.
for planner in fpas fpas-fixed; do
  "$fpas" run --world flat --goals "6,2" --planner "$planner" --out "$tmp/bench/flat/$planner/seed-1" --no-record > /dev/null 2>&1
done
expect "bench plot"         0 "wrote .*graphs-flat-seed-1.png" -- "$fpas" plot "$tmp/bench" --width 600
expect_png "$tmp/bench/graphs-flat-seed-1.png" 600x300
expect_png "$tmp/bench/planner-time.png" 600x360
expect_png "$tmp/bench/travel-distance.png" 600x360
expect "bench plot narrow"  2 "at least 200 px"             -- "$fpas" plot "$tmp/bench" --width 150
expect "run bad goals"      2 "--goals: item 2 '7' is not 'x,y'" -- "$fpas" run --world flat --goals "6,2;7"
expect "run bad camera"     2 "unknown camera 'drone'"      -- "$fpas" run --world flat --goals "6,2" --video "$tmp/v.mp4" --camera drone
expect "run odd resolution" 2 "--resolution '641x360'"      -- "$fpas" run --world flat --goals "6,2" --video "$tmp/v.mp4" --resolution 641x360
expect "run unknown planner" 2 "fpas"                       -- "$fpas" run --world flat --goals "6,2" --planner magic
expect "run bad stage margin" 2 "--stage-margin: .*sideways" -- "$fpas" run --world flat --goals "6,2" --stage-margin sideways
expect "run negative dwell"  2 "--stage-dwell"              -- "$fpas" run --world flat --goals "6,2" --stage-dwell -1
expect "run planner trace"   0 "planner_trace.csv"          -- "$fpas" run --world flat --goals "6,2" --out "$tmp/trace" --no-record
if head -1 "$tmp/trace/planner_trace.csv" | grep -q '^t,goal,x,y,yaw,status,stage,' && [ "$(wc -l < "$tmp/trace/planner_trace.csv")" -gt 2 ]; then
  echo "ok   planner_trace.csv has its header and rows"; passes=$((passes + 1))
else
  echo "FAIL planner_trace.csv header or rows missing"; failures=$((failures + 1))
fi

# fpas bench: bad input is refused before anything runs or is written.
expect "bench unknown world"    2 "--worlds: unknown name 'mars'; valid: .*forest-small" -- "$fpas" bench --worlds mars --planners fpas --out "$tmp/b"
expect "bench unknown planner"  2 "--planners: unknown name 'magic'; valid: fpas.*fpas-fixed" -- "$fpas" bench --planners fpas,magic --out "$tmp/b"
expect "bench twice a planner"  2 "'fpas' is listed twice"  -- "$fpas" bench --planners fpas,fpas --out "$tmp/b"
expect "bench shard too high"   2 "--shard '4/4': the shard index is 0-based" -- "$fpas" bench --planners fpas --shard 4/4 --out "$tmp/b"
expect "bench shard malformed"  2 "--shard '1-4' is not 'i/N'" -- "$fpas" bench --planners fpas --shard 1-4 --out "$tmp/b"
expect "bench zero jobs"        2 "--jobs: jobs = '0': must be from 1" -- "$fpas" bench --planners fpas --jobs 0 --out "$tmp/b"
expect "bench jobs not a number" 2 "jobs"                   -- "$fpas" bench --planners fpas --jobs many --out "$tmp/b"
expect "bench zero seeds"       2 "--seeds: seeds = '0': must be from 1" -- "$fpas" bench --planners fpas --seeds 0 --out "$tmp/b"
expect "bench negative timeout" 2 "--timeout: timeout_s = '-1': must be from 0" -- "$fpas" bench --planners fpas --timeout -1 --out "$tmp/b"
expect "bench needs --out"      2 "--out is required"       -- "$fpas" bench --planners fpas
expect "bench bad run args"     2 "--run-args '--stage-margin sideways'" -- "$fpas" bench --planners fpas --run-args "--stage-margin sideways" --out "$tmp/b"
expect "bench run args reserved" 2 "--seed is set by fpas bench itself" -- "$fpas" bench --planners fpas --run-args "--seed 4" --out "$tmp/b"
# Hardening: a thread count far beyond the hardware is refused (it aborted in std::thread), and
# run options given through --run-args parse into storage that lives (it was a use-after-free).
expect "map threads too many"   2 "--map-threads: planner_options.shared.map.key_threads = .100000.: must be from 1 to 64" -- "$fpas" run --map-threads 100000 --out "$tmp/t"
expect "bench good run args"    0 "fpas bench: 1 episodes" -- "$fpas" bench --worlds flat --planners grid --seeds 1 --max-sim-time 1 --run-args "--goals 5,0 --stage-margin cost-to-go --map-threads 2" --out "$tmp/bra"
# Scenario indices and suites (docs/worlds.md "Scenarios", docs/benchmark.md "Worlds").
data="$(cd "$src" && pwd)/tests/worlds/data"  # absolute: the suites live in $tmp
expect "scenario index"          0 "start \(5\.50, 3\.50\)|leg 1" -- "$fpas" world show "$data/tiny.map" --scenario-index 1
expect "scenario index too high" 2 "scenario index 7 is out of range: '.*tiny.map.scen' has 2 scenarios \(indices 0..1\)" -- "$fpas" run --world "$data/tiny.map" --scenario-index 7 --out "$tmp/b"
expect "scenario index negative" 2 "--scenario-index" -- "$fpas" run --world "$data/tiny.map" --scenario-index -1 --out "$tmp/b"
expect "run scenario index"      1 "result: failure" -- "$fpas" run --world "$data/tiny.map" --scenario-index 1 --planner grid --max-sim-time 1 --out "$tmp/si"
if grep -q '"scenario_index": 1' "$tmp/si/run.json"; then
  echo "ok   run.json records the scenario index"; passes=$((passes + 1))
else
  echo "FAIL run.json lacks the scenario index"; failures=$((failures + 1))
fi
expect "plot scenario run"       0 "trajectory.png" -- "$fpas" plot "$tmp/si"
printf 'entries:\n  - world: nope.yaml\n' > "$tmp/missing_world.yaml"
printf 'entries:\n  - world: %s\n    scale: 2\n' "$data/mrpb_room/map.yaml" > "$tmp/unknown_key.yaml"
printf 'entries:\n  - world: %s\n    scenarios: [9]\n' "$data/mrpb_room/map.yaml" > "$tmp/bad_index.yaml"
printf 'entries:\n  - world: %s\n    label: room\n    options: {scale: 2}\n    scenarios: [1]\n' "$data/mrpb_room/map.yaml" > "$tmp/suite.yaml"
expect "suite missing world"     2 "missing_world.yaml:2: entries\[0\].world 'nope.yaml' does not exist" -- "$fpas" bench --suite "$tmp/missing_world.yaml" --planners grid --out "$tmp/b"
expect "suite unknown key"       2 "unknown_key.yaml:3: entries\[0\] has an unknown key 'scale' \(allowed: world, label, options, scenarios\)" -- "$fpas" bench --suite "$tmp/unknown_key.yaml" --planners grid --out "$tmp/b"
expect "suite bad index"         2 "bad_index.yaml:3: entries\[0\].scenarios\[0\] is scenario index 9, out of range: '.*config.txt' has 2 scenarios" -- "$fpas" bench --suite "$tmp/bad_index.yaml" --planners grid --out "$tmp/b"
expect "suite missing file"      2 "suite file '$tmp/none.yaml' does not exist" -- "$fpas" bench --suite "$tmp/none.yaml" --planners grid --out "$tmp/b"
expect "suite and worlds"        2 "excludes" -- "$fpas" bench --suite "$tmp/suite.yaml" --worlds flat --planners grid --out "$tmp/b"
expect "bench world file missing" 2 "--worlds: world file 'nowhere.yaml' does not exist" -- "$fpas" bench --worlds nowhere.yaml --planners grid --out "$tmp/b"
expect "bench suite"             0 "fpas bench: 1 episodes" -- "$fpas" bench --suite "$tmp/suite.yaml" --planners grid --seeds 1 --max-sim-time 1 --out "$tmp/suite"
if grep -q '^name: room-s1$' "$tmp/suite/worlds/room-s1.yaml" && grep -q '"world": "room-s1"' "$tmp/suite/room-s1/grid/seed-1/metrics.json"; then
  echo "ok   suite episode runs in its world file under its label"; passes=$((passes + 1))
else
  echo "FAIL suite world file or metrics label missing"; failures=$((failures + 1))
fi
expect "bench suite resumes"     0 "1 skipped" -- "$fpas" bench --suite "$tmp/suite.yaml" --planners grid --seeds 1 --max-sim-time 1 --out "$tmp/suite"
expect "report suite"            0 "\| room-s1 \| grid \|" -- "$fpas" report "$tmp/suite"
expect "bench world file"        0 "fpas bench: 1 episodes" -- "$fpas" bench --worlds "$data/tiny.yaml" --planners grid --seeds 1 --max-sim-time 1 --out "$tmp/wf"
expect "report world file"       0 "\| tiny \| grid \|" -- "$fpas" report "$tmp/wf"
if [ ! -e "$tmp/b" ]; then echo "ok   bad bench input wrote nothing"; passes=$((passes + 1)); else echo "FAIL bad bench input created $tmp/b"; failures=$((failures + 1)); fi

# fpas report on the hand-made fixture: names the bad files, reports the rest (tests/app/report_test.cpp checks the cells).
expect "report fixture"         0 "garage/fpas/seed-2/metrics.json field 'travel_distance_m' is not a number; left out" -- "$fpas" report "$src/tests/fixtures/report/sweep"
expect "report fixture to file" 0 "wrote $tmp/report/report.md" -- "$fpas" report "$src/tests/fixtures/report/sweep" --out "$tmp/report/report.md"
if diff -q "$tmp/report/report.md" "$src/tests/fixtures/report/expected.md" >/dev/null; then
  echo "ok   report --out writes the expected table"; passes=$((passes + 1))
else
  echo "FAIL report --out differs from tests/fixtures/report/expected.md"; failures=$((failures + 1))
fi
expect "report csv"             0 "^paper,forest,all,fpas,travel_distance_m,2,430," -- "$fpas" report "$src/tests/fixtures/report/sweep" --format csv
expect "report missing folder"  2 "sweep folder '$tmp/nope' does not exist" -- "$fpas" report "$tmp/nope"
expect "report no episodes"     2 "holds no episode folder" -- "$fpas" report "$src/tests/fixtures"
expect "report bad format"      2 "--format 'xml': use md or csv" -- "$fpas" report "$src/tests/fixtures/report/sweep" --format xml

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
