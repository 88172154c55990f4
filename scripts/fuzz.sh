#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for FUZZ_SECONDS
# (default 60), or for FUZZ_RUNS executions when that is set. Each target has
# a dictionary (fuzz/dict/) and a maximum input length big enough for deep and
# long inputs. A crash leaves its input in build-fuzz/; copy it into
# fuzz/regressions/ once fixed, where the test suite replays it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --fuzz
seconds=${FUZZ_SECONDS:-60}
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1"
status=0
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DEOM_BUILD_FUZZ=ON -DEOM_BUILD_TESTS=OFF -DEOM_BUILD_BENCH=OFF -DEOM_BUILD_CLI=OFF -DEOM_BUILD_PYTHON=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined" >/dev/null
cmake --build build-fuzz -j "$(nproc)"
declare -A max_len=([yaml]=65536 [urdf]=65536 [expression]=8192 [hybrid]=16384 [compiled]=65536)
for target in yaml urdf expression hybrid compiled; do
  if [[ -n "${FUZZ_RUNS:-}" ]]; then limit=(-runs="${FUZZ_RUNS}"); else limit=(-max_total_time="${seconds}"); fi
  echo "== fuzz_${target}: ${limit[*]} =="
  mkdir -p "build-fuzz/corpus/${target}"
  if ! (cd build-fuzz && ./fuzz/fuzz_${target} "${limit[@]}" -max_len="${max_len[$target]}" \
          -dict="../fuzz/dict/${target}.dict" -timeout=20 -rss_limit_mb=4096 -print_final_stats=1 \
          "corpus/${target}" "../fuzz/corpus/${target}" > "fuzz_${target}.log" 2>&1); then
    echo "fuzz_${target} found a problem; see build-fuzz/fuzz_${target}.log and build-fuzz/crash-*"
    status=1
  fi
  grep -E "^stat::(number_of_executed_units|new_units_added)" "build-fuzz/fuzz_${target}.log" || true
done
exit $status
