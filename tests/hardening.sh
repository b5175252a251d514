#!/usr/bin/env bash
# Hardening checks of the C core, in order, stopping at the first failure:
#
#   bash tests/hardening.sh
#
#  1. static analysis   tests/static/run_static.sh   (cppcheck, clang-tidy,
#                                                     clang --analyze, and
#                                                     their planted-defect
#                                                     self-test)
#  2. sanitizers        tests/sanitize.sh            (ASan+UBSan meson test,
#                                                     valgrind memcheck)
#  3. fuzzing           tests/fuzz/run_fuzz.sh       (libFuzzer, bounded: ~3
#                                                     min on 2 cores; FUZZ_RUNS
#                                                     for longer runs)
#
# A missing tool is a skip with a message, except under CI=true (failure).
set -euo pipefail
cd "$(dirname "$0")/.."

phase() {
  local name=$1 start rc
  shift
  printf '\n########## hardening: %s ##########\n' "$name"
  start=$(date +%s)
  set +e
  "$@"
  rc=$?
  set -e
  printf '########## hardening: %s %s in %d s ##########\n' "$name" \
    "$([ "$rc" -eq 0 ] && echo passed || echo FAILED)" $(( $(date +%s) - start ))
  if [ "$rc" -ne 0 ]; then
    echo "hardening: FAILED at $name"
    exit "$rc"
  fi
}

t0=$(date +%s)
phase "static analysis" bash tests/static/run_static.sh
phase "sanitizers" bash tests/sanitize.sh
phase "fuzzing" bash tests/fuzz/run_fuzz.sh
echo "hardening: all passed in $(( $(date +%s) - t0 )) s"
