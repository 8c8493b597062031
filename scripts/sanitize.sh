#!/usr/bin/env bash
# The sanitizer build (docs/hardening.md): everything built with AddressSanitizer +
# UndefinedBehaviorSanitizer (FPAS_SANITIZE=ON, -O1 -g1, no benchmarks) into ./build-asan, then the
# unit tests (ctest -L unit: the corpus replays of fuzz/ included) and one short closed-loop
# episode (forest-small, its first goal). Any ASan, UBSan or leak report fails the script.
# The closed-loop ctest tests (label loop) are left to the normal build: under ASan they take
# longer than CI's budget (docs/hardening.md gives the numbers). Extra arguments go to the configure step.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1 -DNDEBUG" \
  -DFPAS_SANITIZE=ON -DFPAS_BUILD_BENCHMARKS=OFF "${launcher[@]}" "$@"
cmake --build build-asan -j"$(nproc)"

FPAS_ROOT=$PWD
# shellcheck source=../tools/sanitizers/options.sh
. tools/sanitizers/options.sh
echo "sanitize: ASAN_OPTIONS=$ASAN_OPTIONS UBSAN_OPTIONS=$UBSAN_OPTIONS LSAN_OPTIONS=$LSAN_OPTIONS"

(cd build-asan && ctest -L unit --output-on-failure -j"$(nproc)")

# One closed loop under the sanitizers: LiDAR -> OctoMap -> FPAS -> pure pursuit -> Bullet, recorded
# (episode log written), the first goal of forest-small only.
out=build-asan/episode
rm -rf "$out"
# Goal 1 of forest-small (`fpas world show forest-small`): 30.8 m, 16 s of sim time in the normal build.
./build-asan/bin/fpas run --world forest-small --goals "12.88,-12.20" --max-sim-time 60 --out "$out"
echo "sanitize: clean (unit tests and the forest-small episode)"
