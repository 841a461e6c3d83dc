#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (AddressSanitizer + UBSan + libFuzzer) and runs each
# one for SECONDS seconds (default 60; CI passes a short time) on a copy of its seed corpus.
# Prints executions and findings per target; exits non-zero on any finding.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=${SPLINECELL_FUZZ_BUILD_DIR:-build/fuzz}

CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
  -DSPLINECELL_FUZZ=ON -DSPLINECELL_WERROR=OFF -DSPLINECELL_BUILD_TESTS=OFF \
  -DSPLINECELL_SANITIZE="address,undefined,fuzzer-no-link" >/dev/null
targets=$(cd tests/fuzz && ls fuzz_*.cpp | sed 's/\.cpp$//')
cmake --build "$build" -j"$(nproc)" --target $targets

status=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for t in $targets; do
  name=${t#fuzz_}
  mkdir -p "$work/$name"
  if [ -d "tests/fuzz/corpus/$name" ]; then cp -r "tests/fuzz/corpus/$name/." "$work/$name/"; fi
  log="$work/$name.log"
  if "$build/tests/fuzz/$t" -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$work/$name-" \
       "$work/$name" >"$log" 2>&1; then
    result="no findings"
  else
    result="FINDING (see below)"; status=1
  fi
  execs=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}')
  echo "fuzz $name: ${execs:-?} executions in ${seconds}s, $result"
  if [ "$result" != "no findings" ]; then tail -40 "$log"; ls "$work" | grep -E "^$name-" || true; fi
done
exit $status
