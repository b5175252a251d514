#!/usr/bin/env bash
# The C test suite under sanitizers and under valgrind:
#
#   bash tests/sanitize.sh
#
#  (a) build/asan: meson, -Db_sanitize=address,undefined -Db_lundef=false,
#      --buildtype=debugoptimized, compiler $SANITIZE_CC (default gcc, the
#      compiler of the native build; else clang); `meson test` with every
#      UBSan report fatal and leak checking on.
#  (b) build/valgrind: a plain debugoptimized build; every NATIVE C test
#      binary (tests whose command is a program built in the tree, not the
#      python3 scripts) under
#        valgrind --error-exitcode=1 --leak-check=full
#      through `meson test --wrapper`.  AOA_SINCOS_QUICK=1 makes the sincos
#      accuracy scan ~100x shorter there (same checks).
#
# A missing valgrind is skipped with a message, except under CI=true.
# Exit status non-zero on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."

section() { printf '\n===== %s =====\n' "$*"; }

# meson setup, or reconfigure an existing build dir with the same options.
setup() {
  local dir=$1
  shift
  if [ -f "$dir/build.ninja" ]; then
    meson setup --reconfigure "$dir" "$@" >/dev/null
  else
    meson setup "$dir" "$@" >/dev/null
  fi
}

t0=$(date +%s)
section "sanitize (a): ASan + UBSan build, meson test (build/asan)"
CC_SAN=${SANITIZE_CC:-}
if [ -z "$CC_SAN" ]; then
  if command -v gcc >/dev/null 2>&1; then CC_SAN=gcc; else CC_SAN=clang; fi
fi
echo "compiler: $CC_SAN ($("$CC_SAN" --version | head -1))"
# A compiler switch needs a fresh directory (meson pins the compiler).
if [ -f build/asan/meson-info/intro-compilers.json ] &&
   ! grep -q "\"$CC_SAN\"" build/asan/meson-info/intro-compilers.json; then
  rm -rf build/asan
fi
CC=$CC_SAN setup build/asan --buildtype=debugoptimized \
  -Db_sanitize=address,undefined -Db_lundef=false
meson compile -C build/asan
# Every test but `symbols`: the allow-list of the core's external symbols
# cannot hold in an instrumented build (__asan_*, __ubsan_*).
asan_tests=$(meson introspect --tests build/asan | python3 -c '
import json, sys
print(" ".join(t["name"] for t in json.load(sys.stdin) if t["name"] != "symbols"))
')
echo "tests: $asan_tests"
# halt_on_error: a UBSan report fails the test (meson's b_sanitize does not
# add -fno-sanitize-recover); abort_on_error gives a core-style exit.
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1} \
UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1} \
  meson test -C build/asan --print-errorlogs $asan_tests
t1=$(date +%s)
echo "sanitize (a): passed in $((t1 - t0)) s"

section "sanitize (b): valgrind memcheck of the native C tests (build/valgrind)"
if ! command -v valgrind >/dev/null 2>&1; then
  if [ "${CI:-}" = "true" ]; then
    echo "FAILED: valgrind not found (CI=true: memcheck is required)"
    exit 1
  fi
  echo "SKIPPED: valgrind not found"
  exit 0
fi
valgrind --version
setup build/valgrind --buildtype=debugoptimized
meson compile -C build/valgrind
# The tests whose first command word is a file built in build/valgrind.
native=$(meson introspect --tests build/valgrind | python3 -c '
import json, os, sys
root = os.path.realpath(sys.argv[1])
for t in json.load(sys.stdin):
    exe = os.path.realpath(t["cmd"][0])
    if exe.startswith(root + os.sep):
        print(t["name"])
' build/valgrind)
if [ -z "$native" ]; then
  echo "FAILED: no native C test found in build/valgrind"
  exit 1
fi
echo "native tests under valgrind: $(echo $native | tr '\n' ' ')"
AOA_SINCOS_QUICK=1 meson test -C build/valgrind --print-errorlogs \
  --timeout-multiplier=10 \
  --wrapper='valgrind --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=all --track-origins=yes -q' \
  $native
t2=$(date +%s)
echo "sanitize (b): passed in $((t2 - t1)) s"
echo "sanitize: passed"
