#!/usr/bin/env bash
# CI's sanitizer and fuzzing pass (after the ordinary build and tests):
# builds with Debian's clang-14, ASan+UBSan and libFuzzer coverage
# (RIDGELINE_FUZZ=ON), runs the core and wire tests (every test that
# tests/core/CMakeLists.txt and tests/proto/CMakeLists.txt register) and
# the fuzz regressions under the sanitizers (accuracy_test, the slow
# end-to-end accuracy suite, runs only in the ordinary build), then each
# fuzz target for FUZZ_SECONDS (default 45) from the seed corpora. Any sanitizer report,
# test failure or fuzz crash exits non-zero.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${FUZZ_SECONDS:-45}"
build=build-fuzz

CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRIDGELINE_FUZZ=ON \
  -DRIDGELINE_BUILD_BENCHMARKS=OFF ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER}
fuzzers=(draco_decode_fuzzer mesh_reader_fuzzer detect_upload_fuzzer)
wire_tests=$(sed -n 's/^ridgeline_add_test(\([a-z0-9_]*\).*/\1/p' tests/proto/CMakeLists.txt)
core_tests=$(sed -n 's/^ridgeline_add_test(\([a-z0-9_]*\).*/\1/p' tests/core/CMakeLists.txt | grep -v accuracy_test)
cmake --build "$build" -j2 --target "${fuzzers[@]}" ridgeline-fuzz-seeds \
  fuzz_regression_test $wire_tests $core_tests

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in $core_tests $wire_tests fuzz_regression_test; do
  bin=$(find "$build/tests" -type f -name "$t" -perm -u+x | head -1)
  echo "== sanitized: $t"
  "$bin" --gtest_brief=1
done

corpus="$build/fuzz-corpus"
rm -rf "$corpus" && "$build/tests/fuzz/ridgeline-fuzz-seeds" "$corpus"
declare -A seeds=([draco_decode_fuzzer]=draco [mesh_reader_fuzzer]=reader
                  [detect_upload_fuzzer]=upload)
# A crash prints its sanitizer report and the input itself (base64), so
# that a CI log alone is enough to add it to tests/fuzz/regressions.
for f in "${fuzzers[@]}"; do
  echo "== fuzzing: $f for ${seconds}s"
  log="$build/$f.log"
  if "$build/tests/fuzz/$f" -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -artifact_prefix="$build/$f-" -print_final_stats=1 \
    "$corpus/${seeds[$f]}" >"$log" 2>&1; then
    tail -n 12 "$log"
    continue
  fi
  # From the first report line on (ASan, UBSan or libFuzzer's own).
  awk '/ERROR|DEADLYSIGNAL|runtime error/ {p = 1} p' "$log" | head -n 150
  tail -n 20 "$log"
  for crash in "$build/$f"-*; do
    [ -f "$crash" ] || continue
    echo "== $crash ($(stat -c %s "$crash") bytes), base64:"
    head -c 65536 "$crash" | base64 -w 0
    echo
  done
  exit 1
done
