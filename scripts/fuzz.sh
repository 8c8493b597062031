#!/usr/bin/env bash
# Fuzzes the readers of fpas's file formats with libFuzzer (docs/hardening.md).
#
#   bash scripts/fuzz.sh TARGET|all SECONDS [--merge] [--build-only|--no-build] [-- LIBFUZZER_ARGS...]
#
# Builds the fuzz build (clang, FPAS_FUZZ=ON: libFuzzer + ASan + UBSan) into ./build-fuzz, then
# fuzzes each target for SECONDS, one at a time, in one process (one core), from its committed corpus
# (fuzz/corpus/TARGET) and regressions (fuzz/regressions/TARGET). New inputs go to a scratch
# folder (build-fuzz/found/TARGET); with --merge the ones that add coverage are merged back into
# fuzz/corpus/TARGET (-merge=1 keeps that small). A crash, leak, timeout (> 10 s) or an input
# over 2 GB of memory stops the target: the input is written to build-fuzz/crashes/TARGET/,
# minimised there (-minimize_crash=1), and the script exits 1 at the end. A finding that is
# fixed becomes a regression input: copy the minimised file to fuzz/regressions/TARGET/.
# The log of each target is build-fuzz/logs/TARGET.log; its last lines give execs, exec/s, cov, ft.
set -euo pipefail
cd "$(dirname "$0")/.."

targets_all=(world_yaml sdf movingai_map movingai_scen mrpb_config ros_map episode_log suite)
usage() { echo "usage: $0 TARGET|all SECONDS [--merge] [--build-only|--no-build] [-- LIBFUZZER_ARGS...]; targets: ${targets_all[*]}" >&2; exit 2; }
[ $# -ge 2 ] || usage
which=$1 seconds=$2
shift 2
merge=0 build_only=0 build=1 extra=()
while [ $# -gt 0 ]; do
  case $1 in
    --merge) merge=1 ;;
    --build-only) build_only=1 ;;
    --no-build) build=0 ;;
    --) shift; extra=("$@"); break ;;
    *) usage ;;
  esac
  shift
done
[[ $seconds =~ ^[0-9]+$ ]] || usage
if [ "$which" = all ]; then targets=("${targets_all[@]}"); else
  [[ " ${targets_all[*]} " == *" $which "* ]] || usage
  targets=("$which")
fi

if [ $build -eq 1 ]; then
  bash scripts/install-deps.sh --fuzz
  launcher=()
  if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache); fi
  # -O1 -g1: libFuzzer's recommendation (fast enough, line numbers in reports, quicker to build).
  cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1 -DNDEBUG" \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DFPAS_FUZZ=ON \
    -DFPAS_BUILD_TESTS=OFF -DFPAS_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
  # Only the libraries the fuzz targets link (worlds; film and sweep pull in the rest of the
  # modules, never the command line, the tests or the benchmarks).
  cmake --build build-fuzz --target fpas_fuzz -j"$(nproc)"
fi
[ $build_only -eq 0 ] || exit 0

# Leaks of third-party libraries (none of these readers reach fontconfig or OSMesa, but keep one list).
export LSAN_OPTIONS="suppressions=$PWD/tools/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1"
mkdir -p build-fuzz/logs
status=0
for t in "${targets[@]}"; do
  found=build-fuzz/found/$t crashes=build-fuzz/crashes/$t log=build-fuzz/logs/$t.log
  mkdir -p "$found" "$crashes"
  echo "fuzz: $t for ${seconds} s (log $log)"
  rc=0
  # -close_fd_mask=2: the readers' own warnings (an SDF mesh not found) stay out of the log; libFuzzer
  # and the sanitizers still report there.
  build-fuzz/bin/fuzz_"$t" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 -close_fd_mask=2 \
    -artifact_prefix="$crashes/" "${extra[@]}" "$found" "fuzz/corpus/$t" "fuzz/regressions/$t" >"$log" 2>&1 || rc=$?
  grep -E '^#[0-9]+ +DONE|^stat::|cov: ' "$log" | tail -3 || true
  if [ $rc -ne 0 ]; then
    status=1
    echo "fuzz: $t FOUND something (exit $rc); see $log and $crashes/"
    for c in "$crashes"/crash-* "$crashes"/leak-* "$crashes"/timeout-* "$crashes"/oom-*; do
      [ -f "$c" ] || continue
      case $c in *.min) continue ;; esac
      build-fuzz/bin/fuzz_"$t" -minimize_crash=1 -max_total_time=60 -rss_limit_mb=2048 -timeout=10 \
        -exact_artifact_path="$c.min" "$c" >>"$log.minimize" 2>&1 || true
    done
  fi
  if [ $merge -eq 1 ]; then
    build-fuzz/bin/fuzz_"$t" -merge=1 -rss_limit_mb=2048 -timeout=10 "fuzz/corpus/$t" "$found" >>"$log.merge" 2>&1 || status=1
  fi
done
exit $status
