#!/usr/bin/env bash
# Hostile input, by category: every file format fpas reads and every kind of option. Each case
# must be refused with exit 2 and a message naming the source (file, field, option) and the value,
# within a time and memory budget (no hang, no blow-up), and must leave nothing behind: no output
# file, no `.partial`, no empty folder, and no file it was not asked to write replaced.
# Usage: hostile_input_test.sh <fpas binary> <source dir>
set -u
fpas="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
src="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
passes=0
# Budgets for one refusal: a bad input is answered in seconds, within 3 GiB of address space
# (ulimit -v is per process, in KiB; the binary maps a few hundred MiB of libraries at start).
time_limit_s=20
memory_limit_kib=$((3 * 1024 * 1024))
# Under AddressSanitizer (scripts/sanitize.sh sets ASAN_OPTIONS) the shadow memory needs terabytes
# of address space and everything runs slower: the budgets are the normal build's to check.
if [ -n "${ASAN_OPTIONS:-}" ]; then memory_limit_kib=unlimited; time_limit_s=120; fi

listing() { (cd "$tmp/work" && find . -mindepth 1 -printf '%p %s %y\n' | LC_ALL=C sort); }

# refuse <category> <name> <regex the output must match> -- command...
# Runs the command in $tmp/work; inputs live in $tmp/in, so any file in $tmp/work afterwards
# that was not there before is debris.
refuse() {
  local category="$1" name="$2" pattern="$3"
  shift 4
  local before after output status
  before=$(listing)
  output=$(cd "$tmp/work" && ulimit -v "$memory_limit_kib" && timeout -k 5 "$time_limit_s" "$@" 2>&1)
  status=$?
  after=$(listing)
  local label="[$category] $name"
  if [ "$status" -eq 124 ] || [ "$status" -eq 137 ]; then
    echo "FAIL $label: no answer within ${time_limit_s}s"; failures=$((failures + 1)); return
  fi
  if [ "$status" -ne 2 ]; then
    echo "FAIL $label: exit $status, expected 2"; echo "$output" | head -5; failures=$((failures + 1)); return
  fi
  if ! grep -Eq -- "$pattern" <<<"$output"; then
    echo "FAIL $label: message lacks /$pattern/"; echo "$output" | head -5; failures=$((failures + 1)); return
  fi
  if [ -n "${forbid:-}" ] && grep -Eq -- "$forbid" <<<"$output"; then
    echo "FAIL $label: message has /$forbid/"; echo "$output" | head -5; failures=$((failures + 1)); return
  fi
  if grep -q "internal error" <<<"$output"; then
    echo "FAIL $label: an internal error, not a message about the input"; echo "$output" | head -3
    failures=$((failures + 1)); return
  fi
  if [ "$before" != "$after" ]; then
    echo "FAIL $label: left something behind:"; diff <(echo "$before") <(echo "$after") | head -5
    failures=$((failures + 1)); return
  fi
  echo "ok   $label"; passes=$((passes + 1))
}

mkdir -p "$tmp/in" "$tmp/work"
in="$tmp/in"

# ---------------------------------------------------------------------------------------------
# World files (YAML)
world() { printf '%s\n' "$2" > "$in/$1.yaml"; }
world ok 'bounds: {min: [-20, -20], max: [20, 20]}
start: {position: [0, 0]}
goals: [[5, 0]]'
world dup_bounds 'bounds: {min: [-20, -20], max: [20, 20]}
bounds: {min: [-30, -30], max: [30, 30]}
goals: [[5, 0]]'
world dup_boxes 'bounds: {min: [-20, -20], max: [20, 20]}
boxes: [{pose: [8, 8, 1], size: [1, 1, 2]}]
boxes: [{pose: [9, 9, 1], size: [1, 1, 2]}]
goals: [[5, 0]]'
world dup_nested 'bounds: {min: [-20, -20], max: [20, 20], min: [-10, -10]}
goals: [[5, 0]]'
world typo 'bounds: {min: [-20, -20], max: [20, 20]}
goals: [[5, 0]]
cylindres: []'
world huge_box 'bounds: {min: [-20, -20], max: [20, 20]}
boxes: [{pose: [0, 0, 0], size: [1e30, 1e30, 1e30]}]
goals: [[5, 0]]'
world covering_box 'bounds: {min: [-20, -20], max: [20, 20]}
boxes: [{pose: [0, 0, 1], size: [1e9, 1e9, 2]}]
goals: [[5, 0]]'
world huge_bounds 'bounds: {min: [-1e7, -1e7], max: [1e7, 1e7]}
goals: [[5, 0]]'
world nan_goal 'bounds: {min: [-20, -20], max: [20, 20]}
goals: [[.nan, 0]]'
world neg_octaves 'bounds: {min: [-20, -20], max: [20, 20]}
terrain: {type: noise, cell: 2.0, amplitude: 0.6, wavelength: 40, octaves: -2}
goals: [[5, 0]]'
world many_octaves 'bounds: {min: [-20, -20], max: [20, 20]}
terrain: {type: noise, cell: 2.0, amplitude: 0.6, wavelength: 40, octaves: 1000000000}
goals: [[5, 0]]'
world tiny_cell 'bounds: {min: [-20, -20], max: [20, 20]}
terrain: {type: noise, cell: 1e-9, amplitude: 0.6, wavelength: 40, octaves: 2}
goals: [[5, 0]]'
world missing_mesh 'bounds: {min: [-20, -20], max: [20, 20]}
meshes: [{file: nowhere.dae, pose: [3, 3, 0]}]
goals: [[5, 0]]'
world goal_in_box 'bounds: {min: [-20, -20], max: [20, 20]}
boxes: [{pose: [5, 0, 1], size: [2, 2, 2]}]
goals: [[5, 0]]'
world start_in_wall 'bounds: {min: [-20, -20], max: [20, 20]}
boxes: [{pose: [0.4, 0, 1], size: [0.2, 2, 2]}]
start: {position: [0, 0]}
goals: [[-5, 0]]'
world goal_off_map 'bounds: {min: [-20, -20], max: [20, 20]}
goals: [[50, 0]]'
world not_a_map '- just
- a list'
world malformed 'bounds: {min: [-20, -20], max: [20, 20]
goals: [[5, 0]]'

refuse world "duplicate top-level key"  "dup_bounds.yaml:2: .*duplicate key 'bounds'"        -- "$fpas" world show "$in/dup_bounds.yaml"
refuse world "duplicate list key"       "dup_boxes.yaml:3: .*duplicate key 'boxes'"          -- "$fpas" world show "$in/dup_boxes.yaml"
refuse world "duplicate nested key"     "dup_nested.yaml:1: .*duplicate key 'min'"           -- "$fpas" world show "$in/dup_nested.yaml"
refuse world "unknown key, did you mean" "unknown key 'cylindres'.*did you mean 'cylinders'" -- "$fpas" world show "$in/typo.yaml"
refuse world "box of 1e30 m"            "huge_box.yaml.*size.*1e\+30"                         -- "$fpas" run --world "$in/huge_box.yaml" --no-record
refuse world "box of 1e9 m over all"    "covering_box.yaml.*(size|box).*1e\+09"               -- "$fpas" run --world "$in/covering_box.yaml" --no-record
refuse world "bounds of 1e7 m"          "huge_bounds.yaml.*bounds"                            -- "$fpas" run --world "$in/huge_bounds.yaml" --no-record
refuse world "NaN goal"                 "nan_goal.yaml:2.*goals.*nan"                         -- "$fpas" world show "$in/nan_goal.yaml"
refuse world "negative octaves"         "neg_octaves.yaml.*octaves.*-2"                       -- "$fpas" world show "$in/neg_octaves.yaml"
refuse world "1e9 octaves"              "many_octaves.yaml.*octaves.*1000000000"              -- "$fpas" world show "$in/many_octaves.yaml"
refuse world "terrain cell of 1e-9 m"   "tiny_cell.yaml.*cell.*1e-09"                         -- "$fpas" world show "$in/tiny_cell.yaml"
refuse world "missing mesh"             "missing_mesh.yaml.*nowhere.dae"                      -- "$fpas" world show "$in/missing_mesh.yaml"
refuse world "goal inside a box"        "goal 1 .*(inside|obstacle|blocked)"                                              -- "$fpas" run --world "$in/goal_in_box.yaml" --no-record
refuse world "start whose body overlaps a wall" "at the start \(0, 0\).*body overlaps an obstacle by 0.1" -- "$fpas" run --world "$in/start_in_wall.yaml" --no-record
refuse world "goal off the map"         "goal 1.*outside"                                     -- "$fpas" run --world "$in/goal_off_map.yaml" --no-record
refuse world "not a map"                "not_a_map.yaml"                                      -- "$fpas" world show "$in/not_a_map.yaml"
refuse world "malformed YAML"           "malformed.yaml:[0-9]+:[0-9]+: malformed YAML"        -- "$fpas" world show "$in/malformed.yaml"
refuse world "missing file"             "nowhere.yaml"                                        -- "$fpas" world show "$in/nowhere.yaml"

# ---------------------------------------------------------------------------------------------
# MovingAI maps and scenarios
printf 'type octile\nheight 100000\nwidth 100000\nmap\n....\n....\n' > "$in/giant.map"
printf 'type octile\nheight 2\nwidth 4\nmap\n....\n.?..\n' > "$in/badchar.map"
printf 'type octile\nheight 2\nwidth 4\nmap\n....\n....\n....\n' > "$in/extrarow.map"
printf 'type octile\nheight 3\nwidth 4\nmap\n....\n....\n' > "$in/shortrows.map"
printf 'type octile\nheight 2\nwidth 4\nmap\n....\n......\n' > "$in/longrow.map"
printf 'type octile\nheight -2\nwidth 4\nmap\n....\n' > "$in/negheight.map"
printf 'type octile\nheight 2\nwidth 4\nmap\n....\n....\n' > "$in/small.map"
refuse movingai "header claims 1e10 cells"  "giant.map.*100000"              -- "$fpas" world show "$in/giant.map"
refuse movingai "unknown cell character"   "badchar.map:6.*'\?'"            -- "$fpas" world show "$in/badchar.map"
refuse movingai "rows beyond the height"   "extrarow.map:7.*(row|height)"   -- "$fpas" world show "$in/extrarow.map"
refuse movingai "fewer rows than height"   "shortrows.map.*(row|height)"    -- "$fpas" world show "$in/shortrows.map"
refuse movingai "row longer than width"    "longrow.map:6.*width"           -- "$fpas" world show "$in/longrow.map"
refuse movingai "negative height"          "negheight.map:2.*height.*-2"    -- "$fpas" world show "$in/negheight.map"
refuse movingai "cell size NaN"            "--map-cell.*nan.*finite"        -- "$fpas" world show "$in/small.map" --map-cell nan
printf 'type octile\nheight 1\nwidth 30\nmap\n..............................\n' > "$in/long.map"
refuse movingai "map over 2000 m a side"   "long.map:4: .*3000 m a side"    -- "$fpas" world show "$in/long.map" --map-cell 100

# ---------------------------------------------------------------------------------------------
# ROS map_server maps
printf 'P2\n4 4\n255\n255 255 255 255\n255 0 0 255\n255 255 255 255\n255 255 255 255\n' > "$in/map.pgm"
printf 'image: map.pgm\nresolution: 0.5\norigin: [.nan, 0, 0]\n' > "$in/nan_origin.yaml"
printf 'image: map.pgm\nresolution: 1e-300\norigin: [0, 0, 0]\n' > "$in/tiny_res.yaml"
printf 'resolution: 0.5\norigin: [0, 0, 0]\n' > "$in/no_image.yaml"
printf 'image: missing.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n' > "$in/missing_image.yaml"
printf 'image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0]\noccupied_thresh: 7\n' > "$in/bad_thresh.yaml"
refuse rosmap "NaN origin"           "nan_origin.yaml.*origin.*nan"            -- "$fpas" world show "$in/nan_origin.yaml"
refuse rosmap "1e-300 resolution"    "tiny_res.yaml.*resolution.*1e-300"       -- "$fpas" world show "$in/tiny_res.yaml"
refuse rosmap "no image key"         "no_image.yaml.*image"                    -- "$fpas" world show "$in/no_image.yaml"
refuse rosmap "missing image"        "missing.pgm"                             -- "$fpas" world show "$in/missing_image.yaml"
refuse rosmap "threshold above 1"    "bad_thresh.yaml.*occupied_thresh.*7"     -- "$fpas" world show "$in/bad_thresh.yaml"

# ---------------------------------------------------------------------------------------------
# Bench suites (YAML) and options files (JSON)
printf 'entries:\n  - world: %s\n    label: a\n    lable: b\n' "$in/ok.yaml" > "$in/typo_suite.yaml"
printf 'entries:\n  - world: %s\nentries:\n  - world: %s\n' "$in/ok.yaml" "$in/ok.yaml" > "$in/dup_suite.yaml"
printf '{"lidar": {"rate_hz": "fast"}}' > "$in/bad_options.json"
printf '{"lidar": {"rate_hz": 5' > "$in/cut_options.json"
printf '{"lidar": {"rate_hz": 5, "rate_hz": 10}}' > "$in/dup_options.json"
refuse suite "unknown key, did you mean" "typo_suite.yaml:4: .*'lable'.*did you mean 'label'" -- "$fpas" bench --suite "$in/typo_suite.yaml" --planners grid --out "$tmp/work/b"
refuse suite "duplicate key"             "dup_suite.yaml:3: .*duplicate key 'entries'"        -- "$fpas" bench --suite "$in/dup_suite.yaml" --planners grid --out "$tmp/work/b"
refuse options "options value of the wrong type" "bad_options.json.*rate_hz.*fast"           -- "$fpas" run --world flat --goals 6,2 --options "$in/bad_options.json" --no-record
refuse options "options key given twice"  "dup_options.json.*'rate_hz' twice"                   -- "$fpas" run --world flat --goals 6,2 --options "$in/dup_options.json" --no-record
refuse options "options file cut short"  "cut_options.json"                                   -- "$fpas" run --world flat --goals 6,2 --options "$in/cut_options.json" --no-record

# ---------------------------------------------------------------------------------------------
# Numbers on the command line: every kind of option
refuse option "negative --seed"              "seed.*-5"                    -- "$fpas" run --world flat --goals 6,2 --seed -5 --no-record
refuse option "negative --world-seed"        "world.seed.*-5"              -- "$fpas" run --world flat --goals 6,2 --world-seed -5 --no-record
refuse option "fractional --seed"            "seed.*1\.5"                  -- "$fpas" run --world flat --goals 6,2 --seed 1.5 --no-record
refuse option "NaN odometry scale error"     "odometry.*nan"               -- "$fpas" run --world flat --goals 6,2 --odometry-scale-error nan --no-record
refuse option "inf odometry yaw drift"       "odometry.*inf"               -- "$fpas" run --world flat --goals 6,2 --odometry-yaw-drift inf --no-record
refuse option "NaN stage dwell"              "dwell.*nan"                  -- "$fpas" run --world flat --goals 6,2 --stage-dwell nan --no-record
refuse option "speed 1e9"                    "speed.*1e\+09"               -- "$fpas" run --world flat --goals 6,2 --speed 1e9 --no-record
refuse option "--map-threads 100000"         "map.threads.*100000"         -- "$fpas" run --world flat --goals 6,2 --map-threads 100000 --no-record
refuse option "--lidar-azimuth-samples 1e8"  "azimuth.samples.*100000000"  -- "$fpas" run --world flat --goals 6,2 --lidar-azimuth-samples 100000000 --no-record
refuse option "--vehicle-radius 1e6"         "vehicle.radius.*1000000"      -- "$fpas" world show flat --vehicle-radius 1e6
refuse option "--vehicle-radius -1"          "vehicle.radius.*-1"          -- "$fpas" world show flat --vehicle-radius -1
refuse option "--goals with NaN"             "goals.*nan"                  -- "$fpas" run --world flat --goals nan,2 --no-record
refuse option "unknown --set key"            "stage_dwel_s.*closest: planner_options.fpas.stage_dwell_m"                -- "$fpas" run --world flat --goals 6,2 --set planner.fpas.stage_dwel_s=1 --no-record
refuse option "--camera bogus"               "camera.*bogus"               -- "$fpas" run --world flat --goals 6,2 --camera bogus --no-record
refuse option "bench --jobs 0"               "--jobs.*'0'.*must be from 1"                        -- "$fpas" bench --worlds flat --planners grid --seeds 1 --jobs 0 --out "$tmp/work/b"
refuse option "bench --seeds -1"             "seeds.*-1"                   -- "$fpas" bench --worlds flat --planners grid --seeds -1 --out "$tmp/work/b"
refuse option "bench --jobs 100000"          "jobs.*100000.*must be from 1" -- "$fpas" bench --worlds flat --planners grid --seeds 1 --jobs 100000 --out "$tmp/work/b"
refuse option "bench --timeout inf"          "timeout.*inf"                -- "$fpas" bench --worlds flat --planners grid --seeds 1 --timeout inf --out "$tmp/work/b"
refuse option "bench --max-sim-time 1e300"   "max-sim-time.*must be from 0" -- "$fpas" bench --worlds flat --planners grid --seeds 1 --max-sim-time 1e300 --out "$tmp/work/b"

# ---------------------------------------------------------------------------------------------
# Input files that are not regular files (a device or a fifo read line by line never ends)
mkfifo "$in/fifo.yaml"
refuse input "--path /dev/zero"          "path file '/dev/zero' is a character device"    -- "$fpas" drive --path /dev/zero
refuse input "--options /dev/zero"       "/dev/zero.*not a regular file"                  -- "$fpas" run --world flat --goals 6,2 --options /dev/zero --no-record
refuse input "--scen /dev/zero"          "MovingAI scenario '/dev/zero' is a character device" -- "$fpas" world show "$in/small.map" --scen /dev/zero
refuse input "world file that is a fifo" "fifo.yaml' is a fifo, not a regular file"      -- "$fpas" world show "$in/fifo.yaml"
ln -s loop.yaml "$in/loop.yaml"
refuse input "world file that loops"     "loop.yaml' cannot be resolved"                  -- "$fpas" world show "$in/loop.yaml"

# ---------------------------------------------------------------------------------------------
# Episode logs (fpas render) and run folders
"$fpas" run --world flat --goals 6,2 --out "$tmp/in/run" >/dev/null 2>&1 || echo "FAIL could not make a run folder"
cp -r "$tmp/in/run" "$tmp/in/truncated"
log="$tmp/in/truncated/episode.fpaslog"
head -c $(( $(stat -c %s "$log") / 2 )) "$log" > "$log.cut" && mv "$log.cut" "$log"
refuse log "truncated episode log"     "episode.fpaslog"                    -- "$fpas" render "$tmp/in/truncated" --video "$tmp/work/v.mp4"
printf 'not a log at all' > "$tmp/in/truncated/episode.fpaslog"
refuse log "foreign episode log"       "episode.fpaslog"                    -- "$fpas" render "$tmp/in/truncated" --video "$tmp/work/v.mp4"
forbid="video-fps"
refuse log "corrupt log not blamed on --video-fps" "episode.fpaslog"       -- "$fpas" render "$tmp/in/truncated" --video "$tmp/work/v.mp4"
forbid=""

# ---------------------------------------------------------------------------------------------
# Output that must never destroy anything
mkdir -p "$tmp/work/existing_dir"
refuse output "report --out /dev/full"       "/dev/full.*(not a regular file|special)" -- "$fpas" report "$src/tests/fixtures/report" --out /dev/full
refuse output "report --out a directory"     "existing_dir.*(directory)"              -- "$fpas" report "$src/tests/fixtures/report" --out "$tmp/work/existing_dir"
ln -s "$tmp/in/map.pgm" "$tmp/work/link.md"
refuse output "report --out a symlink"       "link.md.*(symbolic link|symlink)"       -- "$fpas" report "$src/tests/fixtures/report" --out "$tmp/work/link.md"
if [ "$(head -1 "$tmp/in/map.pgm")" = "P2" ]; then echo "ok   [output] symlink target untouched"; passes=$((passes + 1)); else echo "FAIL [output] symlink target replaced"; failures=$((failures + 1)); fi
refuse output "render --video /dev/full"     "/dev/full"                             -- "$fpas" render "$tmp/in/run" --video /dev/full
refuse output "run --save-map to a directory" "existing_dir.*is a directory"          -- "$fpas" run --world flat --goals 6,2 --no-record --save-map "$tmp/work/existing_dir"
refuse output "run --save-map /dev/null"     "/dev/null.*character device"             -- "$fpas" run --world flat --goals 6,2 --no-record --save-map /dev/null
mkdir -p "$tmp/work/taken.mp4"
cp -r "$tmp/in/run" "$tmp/work/old_run"
refuse output "run --video onto a folder, into an old run folder" "taken.mp4.*is a directory" -- "$fpas" run --world flat --goals 6,2 --out "$tmp/work/old_run" --video "$tmp/work/taken.mp4"
refuse output "run --video not .mp4"         "adir.*must end in .mp4"                  -- "$fpas" run --world flat --goals 6,2 --out "$tmp/work/new_run" --video "$tmp/work/adir"
echo precious > "$tmp/work/victim.txt"
ln -s victim.txt "$tmp/work/export.png"
refuse output "world export --png onto a symlink" "export.png.*symbolic link"          -- "$fpas" world export flat --png "$tmp/work/export.png"
if [ "$(cat "$tmp/work/victim.txt")" = "precious" ]; then echo "ok   [output] the symlink's target is untouched"; passes=$((passes + 1)); else echo "FAIL [output] world export wrote through a symlink"; failures=$((failures + 1)); fi

# A run into an old run folder never leaves the old run's files to be mistaken for the new run.
cp -r "$tmp/in/run" "$tmp/in/reused"
"$fpas" run --world flat --goals 3,1 --no-record --out "$tmp/in/reused" >/dev/null 2>&1
if [ ! -e "$tmp/in/reused/episode.fpaslog" ] && [ -s "$tmp/in/reused/metrics.json" ]; then
  echo "ok   [output] --no-record into an old run folder removes its episode log"; passes=$((passes + 1))
else
  echo "FAIL [output] an old episode.fpaslog survived a --no-record run"; failures=$((failures + 1))
fi
refuse output "render of a folder without a log" "has no episode.fpaslog"  -- "$fpas" render "$tmp/in/reused" --video "$tmp/work/v.mp4"

# ---------------------------------------------------------------------------------------------
# What must keep loading: every shipped world file and the public maps the suites read (CRLF
# line ends, no final newline, big MovingAI maps). Strictness must never refuse real data.
accept() {  # accept <name> -- command...: the file reads (a goal the rover cannot reach at the
  local name="$1"  # map's native scale is the scenario's business, not a refusal of the file)
  shift 2
  local output status
  output=$("$@" 2>&1)
  status=$?
  local errors
  errors=$(grep "fpas: error:" <<<"$output" | grep -Ev "(goal [0-9]+|the start) \(.*\) (lies inside|is closer|cannot be reached|lies outside)")
  if [ "$status" -eq 0 ] || { [ "$status" -eq 2 ] && [ -z "$errors" ]; }; then echo "ok   [accept] $name"; passes=$((passes + 1));
  else echo "FAIL [accept] $name: exit $status"; echo "$output" | tail -3; failures=$((failures + 1)); fi
}
for f in "$src"/worlds/examples/*.yaml; do
  case "$f" in *aede-*) [ -d "$src/../shared/data/aede" ] || continue ;; esac
  accept "$(basename "$f")" -- "$fpas" world show "$f"
done
shared="$src/../shared/data/external"
if [ -d "$shared" ]; then
  for f in "$shared"/movingai/*.map; do accept "$(basename "$f") at 0.4 m" -- "$fpas" world show "$f" --map-cell 0.4; done
  for f in "$shared"/mrpb/*/*.yaml; do accept "mrpb $(basename "$(dirname "$f")")" -- "$fpas" world show "$f"; done
  for f in "$src"/worlds/suites/*.yaml; do
    accept "suite $(basename "$f")" -- "$fpas" bench --suite "$f" --planners grid --seeds 1 --shard 999/1000 --out "$tmp/suite-$(basename "$f")"
  done
else
  echo "skip [accept] the public maps: $shared not found (the data lives beside the project)"
fi

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
