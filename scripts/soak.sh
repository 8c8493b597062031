#!/usr/bin/env bash
# The soak episode (docs/performance.md, "Soak"): one long fpas run over the 20-goal tour of
# worlds/examples/soak-tour.yaml (300 x 300 m forest-large; goals 11-15 drive a closed circuit,
# 16-20 drive it again over known ground), then a table from the per-leg resource figures of
# metrics.json (goals[].resources, docs/metrics.md): peak RSS, explored (known) area, MiB per
# 1000 m2 (overall, and what the RSS added per 1000 m2 added since the row before) and the global
# graph at goals 5, 10, 15 and 20 (and the last), and what the laps over known ground add.
#
#   scripts/soak.sh [--fpas BIN] [--out DIR] [--planner P] [--seed N] [--laps N] [--] [fpas run options...]
#
#   --fpas     the fpas binary (default build/bin/fpas)
#   --out      the run folder (default out/soak)
#   --planner  default fpas; --seed default 1
#   --laps N   drive the circuit N times after its first lap (default 1: the world's own 20 goals;
#              N > 1 appends laps with --goals, 15 + 5 N goals)
#   --table    only print the table of an existing run folder (--out), do not run
#   anything after the options (or after --) goes to `fpas run` as it is
#
# The checks (exit 1 when one fails, 0 when all hold; 2 on bad usage):
#   every goal reached;
#   peak RSS grows at most in proportion to the known area: MiB per 1000 m2 at goals 10, 15 and the
#   last is at most that at goal 5 (the process's fixed part makes it fall as the area grows);
#   the laps over known ground (the legs after goal 15) add less than 5 % to peak RSS, to RSS now
#   and to the graph's nodes and edges.
# Needs jq (apt-get install jq).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
fpas="$root/build/bin/fpas"
out="$root/out/soak"
planner=fpas
seed=1
laps=1
table_only=0
world="$root/worlds/examples/soak-tour.yaml"
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --fpas) fpas="$2"; shift ;;
    --out) out="$2"; shift ;;
    --planner) planner="$2"; shift ;;
    --seed) seed="$2"; shift ;;
    --laps) laps="$2"; shift ;;
    --table) table_only=1 ;;
    --) shift; extra+=("$@"); break ;;
    *) extra+=("$1") ;;
  esac
  shift
done
command -v jq >/dev/null || { echo "soak: needs jq (apt-get install jq)" >&2; exit 2; }
[[ "$laps" =~ ^[1-9][0-9]*$ ]] || { echo "soak: --laps must be a whole number >= 1 (got '$laps')" >&2; exit 2; }
metrics="$out/metrics.json"

if [ "$table_only" = 0 ]; then
  [ -x "$fpas" ] || { echo "soak: '$fpas' is not built (bash scripts/build.sh)" >&2; exit 2; }
  goals=()
  if [ "$laps" -gt 1 ]; then
    # The world file's goals, one "- [x, y]" per line: the tour (1-15) and the circuit (16-20).
    mapfile -t all < <(sed -n 's/^ *- *\[ *\([-0-9.]*\) *, *\([-0-9.]*\) *\].*/\1,\2/p' "$world")
    [ "${#all[@]}" = 20 ] || { echo "soak: expected 20 goals in $world, read ${#all[@]}" >&2; exit 2; }
    list=("${all[@]:0:15}")
    for ((lap = 0; lap < laps; ++lap)); do list+=("${all[@]:15:5}"); done
    goals=(--goals "$(IFS=';'; echo "${list[*]}")")
  fi
  echo "soak: fpas run --world $world --planner $planner --seed $seed --out $out ${goals[*]:+--goals (15 + 5 x $laps)} ${extra[*]:-}"
  start_s=$(date +%s)
  status=0
  "$fpas" run --world "$world" --planner "$planner" --seed "$seed" --out "$out" "${goals[@]}" "${extra[@]}" || status=$?
  echo "soak: fpas run exit $status after $(( $(date +%s) - start_s )) s of wall time"
  # 1 is a goal not reached (the table still says how far it got); anything else is no result.
  [ "$status" -le 1 ] || exit "$status"
fi
[ -f "$metrics" ] || { echo "soak: no $metrics" >&2; exit 2; }

jq -r '
  def r1: (. * 10 | round) / 10;
  def pct(a; b): if b > 0 then ((a - b) / b * 1000 | round) / 10 else 0 end;
  .goals as $g
  | ($g | map(select(.resources != null))) as $legs
  | ($legs | length) as $n
  | ([5, 10, 15, 20] | map(select(. < $n)) + [$n] | unique) as $marks
  | "world \(.world) (world seed \(.world_seed)), planner \(.planner), seed \(.seed): \(.end_reason)",
    "goals reached \($g | map(select(.reached)) | length) / \($g | length); sim \(.sim_time_s | r1) s, wall \(.wall_time_s | r1) s, travel \(.travel_distance_m | r1) m",
    "",
    "| goal | reached so far | peak RSS MiB | RSS MiB | known area m2 | peak MiB per 1000 m2 | added MiB per added 1000 m2 | graph nodes | graph edges | OcTree MiB |",
    "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    (range(0; $marks | length) as $i | $marks[$i] as $k | $legs[$k - 1].resources as $r
      | (if $i > 0 then $legs[$marks[$i - 1] - 1].resources else null end) as $p
      | "| \($k) | \($g[0:$k] | map(select(.reached)) | length) | \($r.peak_rss_mib | r1) | \($r.rss_mib | r1) | \($r.known_area_m2 | round) | \(if $r.known_area_m2 > 0 then ($r.peak_rss_mib / $r.known_area_m2 * 1000 * 100 | round) / 100 else "-" end) | \(if $p != null and $r.known_area_m2 - $p.known_area_m2 >= 100 then (($r.peak_rss_mib - $p.peak_rss_mib) / ($r.known_area_m2 - $p.known_area_m2) * 1000 * 100 | round) / 100 else "-" end) | \($r.graph_nodes) | \($r.graph_edges) | \($r.octree_mib | r1) |"),
    "",
    (if $n > 15 then
       ($legs[14].resources) as $a | ($legs[$n - 1].resources) as $b
       | "laps over known ground (legs 16-\($n)): peak RSS +\(pct($b.peak_rss_mib; $a.peak_rss_mib)) %, RSS +\(pct($b.rss_mib; $a.rss_mib)) %, graph nodes +\(pct($b.graph_nodes; $a.graph_nodes)) %, edges +\(pct($b.graph_edges; $a.graph_edges)) %, known area +\(pct($b.known_area_m2; $a.known_area_m2)) %, OcTree +\(pct($b.octree_mib; $a.octree_mib)) %"
     else "fewer than 16 legs driven: no laps over known ground to measure" end)
' "$metrics"

# The checks, as the header says.
checks="$(jq -r '
  def pct(a; b): if b > 0 then (a - b) / b * 100 else 0 end;
  (.goals | map(select(.resources != null))) as $legs | ($legs | length) as $n
  | def rate(k): $legs[k - 1].resources | .peak_rss_mib / (.known_area_m2 / 1000);
  (if .success then empty else "not every goal was reached" end),
  (if $n >= 5 then ([10, 15, $n] | map(select(. <= $n)) | unique | .[] as $k
     | if rate($k) > rate(5) then "peak MiB per 1000 m2 at goal \($k) exceeds that at goal 5" else empty end) else empty end),
  (if $n > 15 then ($legs[14].resources) as $a | ($legs[$n - 1].resources) as $b
     | (["peak_rss_mib", "rss_mib", "graph_nodes", "graph_edges"][] as $f
        | if pct($b[$f]; $a[$f]) >= 5 then "the laps over known ground add \(pct($b[$f]; $a[$f]) * 10 | round / 10) % to \($f)" else empty end)
   else "fewer than 16 legs: the laps were not driven" end)
' "$metrics")"
echo
if [ -z "$checks" ]; then
  echo "soak: every check holds"
else
  sed 's/^/soak: FAIL: /' <<<"$checks"
  exit 1
fi
