#!/usr/bin/env bash
# Static analysis of the C core:   bash tests/static/run_static.sh
#
#  1. cppcheck (warning, style, performance, portability; C99) on csrc/,
#     suppressions in tests/static/cppcheck.supp (each with its reason).
#     The *.template.c files are not translation units: they are analysed
#     through the files that include them (aoa_f32.c, aoa_f64.c, sincos.c),
#     so they are not passed on their own (-i).
#  2. clang-tidy on each translation unit of csrc/ with the repo's
#     .clang-tidy (every warning an error; the template files' diagnostics
#     included through HeaderFilterRegex).
#
# A missing tool is skipped with a message, except under CI=true (failure).
# Exit status non-zero on any finding.
set -uo pipefail
cd "$(dirname "$0")/../.."

fail=0
ran=0

missing() {
  if [ "${CI:-}" = "true" ]; then
    echo "FAILED: $1 not found (CI=true: static analysis is required)"
    fail=1
  else
    echo "SKIPPED: $1 not found"
  fi
}

echo "--- cppcheck"
if command -v cppcheck >/dev/null 2>&1; then
  cppcheck --version
  if cppcheck --enable=warning,style,performance,portability --std=c99 \
      --error-exitcode=1 --inline-suppr -Iinclude --quiet \
      --suppressions-list=tests/static/cppcheck.supp \
      $(for t in csrc/*.template.c; do printf -- '-i %s ' "$t"; done) \
      csrc/; then
    echo "cppcheck: clean"
  else
    echo "cppcheck: FINDINGS (above)"
    fail=1
  fi
  ran=$((ran + 1))
else
  missing cppcheck
fi

echo "--- clang-tidy"
TIDY=${CLANG_TIDY:-clang-tidy}
if command -v "$TIDY" >/dev/null 2>&1; then
  "$TIDY" --version | head -2
  tidy_fail=0
  for f in csrc/aoa_f32.c csrc/aoa_f64.c csrc/sincos.c csrc/status.c; do
    # (clang-tidy's "N warnings generated." counts the disabled checks too:
    # dropped; every real finding is an error line.)
    if "$TIDY" --quiet "$f" -- -std=c99 -Iinclude -DAOA_MAX_UAVS=256 \
        2> >(grep -v '^[0-9]* warnings\? generated\.$' >&2); then
      echo "clang-tidy $f: clean"
    else
      echo "clang-tidy $f: FINDINGS (above)"
      tidy_fail=1
    fi
  done
  [ "$tidy_fail" -eq 0 ] || fail=1
  ran=$((ran + 1))
else
  missing "$TIDY"
fi

if [ "$fail" -ne 0 ]; then
  echo "static: FAILED"
  exit 1
fi
echo "static: passed ($ran tool(s) ran)"
