#!/usr/bin/env bash
# Runs every libFuzzer target for a bounded time. Usage:
#   tests/fuzz/run_fuzzers.sh BUILD_DIR [SECONDS_PER_TARGET=60] [TARGET...]
# BUILD_DIR is configured with -DCMAKE_CXX_COMPILER=clang++ -DSKETCHLIFT_FUZZ=ON
# -DSKETCHLIFT_SANITIZE=ON (README, "Sanitizers and fuzzers"). Each target starts from its
# committed corpus (tests/fuzz/corpus/<target>) plus what earlier runs found
# (BUILD_DIR/fuzz/<target>/corpus); crashing, leaking or slow inputs are written to
# BUILD_DIR/fuzz/<target>/ as crash-*, leak-*, timeout-*, slow-unit-*, oom-*. Copy one into
# tests/fuzz/corpus/<target>/ (named crash_<what>) once it is fixed: ctest replays it.
# FUZZ_SEED (default 0: libFuzzer picks one) fixes the seed, so that a run is repeatable.
# Exit status: non-zero when any target found something.
set -u
build=${1:?usage: run_fuzzers.sh BUILD_DIR [SECONDS] [TARGET...]}
seconds=${2:-60}
seed=${FUZZ_SEED:-0}
shift $(( $# >= 2 ? 2 : 1 ))
here=$(cd "$(dirname "$0")" && pwd)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(curves_request obj canvas_request pose_request svg gltf multipart http pose_json strokes_json
                              skeleton_request)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for t in "${targets[@]}"; do
  bin=$build/tests/fuzz/fuzz_$t
  out=$build/fuzz/$t
  mkdir -p "$out/corpus"
  max_len=16384
  case $t in gltf|pose_request|multipart) max_len=65536 ;; esac
  echo "== $t: $seconds s, seed $seed"
  "$bin" "$out/corpus" "$here/corpus/$t" -max_total_time="$seconds" -seed="$seed" -timeout=10 \
      -rss_limit_mb=2048 -max_len=$max_len -print_final_stats=1 -artifact_prefix="$out/" \
      2> "$out/log.txt"
  rc=$?
  grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss)" "$out/log.txt" | tr '\n' ' '
  echo
  if [ $rc -ne 0 ]; then
    status=1
    echo "$t: found a failing input (exit $rc); see $out/log.txt"
    grep -m3 -E "ERROR|SUMMARY|terminate|runtime error" "$out/log.txt"
  fi
done
exit $status
