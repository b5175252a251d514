#!/usr/bin/env bash
# Flag-set matrix: the core built through the CMake add_subdirectory()
# consumer (tests/consumers/cmake_subdir) with the project-wide flags that
# real flight-controller builds use, then the golden vectors run.
#
#   bash tests/consumers/flag_matrix.sh [--report-only] [SET ...]
#
# Every set ends in one of:
#   REPRODUCED         the golden bits come out exactly
#   STOPPED BY #error  the build of the core stopped at an #error directive of
#                      the core's own sources or header (a named refusal)
#   SILENT DIFFERENCE  the core built and ran, and golden cases differ
#   FLUSH-TO-ZERO BY LINK
#                      golden cases differ only because the set's flags on
#                      the LINK line pulled in crtfastmath.o (its constructor
#                      sets flush-to-zero and denormals-are-zero for the
#                      whole process: the subnormal golden cases differ):
#                      the runner holds set_fast_math, the same objects
#                      linked without the flags reproduce every case, and
#                      the boot-time self-test built and linked with the
#                      set's flags (selftest_probe.c) returns
#                      AOA_ERR_SELFTEST in both precisions; not a failure
#                      (a program that calls the self-test refuses to run),
#                      a SILENT DIFFERENCE if any of the three does not hold
#   FOREIGN FAILURE    anything else: configure failed, a warning made an
#                      error, a compiler error, the runner failed to build
#                      or crashed
#   SKIPPED            a -m32 set where the compiler cannot link 32-bit
#                      programs (a FOREIGN FAILURE under CI=true)
# Exit status 1 if any set is a SILENT DIFFERENCE or a FOREIGN FAILURE
# (0 with --report-only), 2 on a usage error.  The flags go into
# CMAKE_C_FLAGS, so they apply to the whole consumer project as a vendor's
# would; the golden runner itself is compiled with -w (its own warnings are
# not under test).  Logs: build/flag-matrix/<set>/*.log.
set -uo pipefail
cd "$(dirname "$0")/../.."
ROOT=$PWD
B=${AOA3D_MATRIX_BUILD:-$ROOT/build/flag-matrix}
GOLDEN_DIR=$ROOT/tests/golden

case $(uname -m) in
  x86_64 | i?86) FMA_FLAGS="-mfma -march=haswell" ;;
  *) FMA_FLAGS="" ;; # AArch64, RISC-V with D: FMA is in the base ISA
esac

# PX4's, ArduPilot's and INAV's sets come from the one place that holds
# them with their provenance, tests/consumers/fc_flags.py (which runs them
# on their CPUs under QEMU): here their flags less the target options
# (-m..., --specs), on the host.  px4: PX4 main (its fp subset, -Os),
# ardupilot: the ChibiOS F4 set, ardupilot-werror: the H7 set with
# --Werror, inav: the STM32F4 set (-fsingle-precision-constant
# -Wdouble-promotion -Werror).
fc_flags() { "${PYTHON:-python3}" "$ROOT/tests/consumers/fc_flags.py" --host-flags "$1"; }

# PX4's code-generation flags alone (no warnings): what its
# -funsafe-math-optimizations does once the warning set passes.
PX4_MATH_FLAGS="-std=gnu11 -O2 -fomit-frame-pointer -funsafe-math-optimizations
 -fno-strict-aliasing -fno-math-errno"

ALL_SETS="gcc-O2 clang-O2 px4 px4-math ardupilot ardupilot-werror inav gnu11-fma
 clang-unsafe-math gcc-fast-math gcc-fast-math-undo clang-fast-math gcc-finite-math gcc-x87
 gcc-m32-sse2 gcc-plain clang-ooo-O3"

# set_def NAME: sets CC_OF and FLAGS_OF for a set, or returns 1.
set_def() {
  case $1 in
    gcc-O2) CC_OF=gcc FLAGS_OF="-O2" ;; # control: the default flags
    clang-O2) CC_OF=clang FLAGS_OF="-O2" ;;
    # the scheduling switch of aoa_internal.h both ways: the plain code that
    # the Cortex-M builds run, and the host's masks and paired UAVs at -O3
    gcc-plain) CC_OF=gcc FLAGS_OF="-O2 -DAOA_TUNE_OOO=0" ;;
    clang-ooo-O3) CC_OF=clang FLAGS_OF="-O3 -DAOA_TUNE_OOO=1" ;;
    px4) CC_OF=gcc FLAGS_OF=$(fc_flags px4-fmu-v4) ;;
    px4-math) CC_OF=gcc FLAGS_OF=$PX4_MATH_FLAGS ;;
    ardupilot) CC_OF=gcc FLAGS_OF=$(fc_flags ardupilot-f4) ;;
    ardupilot-werror) CC_OF=gcc FLAGS_OF=$(fc_flags ardupilot-h7-werror) ;;
    inav) CC_OF=gcc FLAGS_OF=$(fc_flags inav-f4) ;;
    # --self-test only: each must give its verdict whatever the sources do
    selftest-reproduced) CC_OF=gcc FLAGS_OF="-O0" ;;
    selftest-error) CC_OF=gcc FLAGS_OF="-O2 -DAOA_MAX_UAVS=1" ;; # the header's range #error
    selftest-foreign) CC_OF=gcc FLAGS_OF="-O2 -fno-such-flag-aoa3d" ;;
    gnu11-fma) CC_OF=gcc FLAGS_OF="-std=gnu11 -O2 $FMA_FLAGS" ;;
    gcc-fast-math) CC_OF=gcc FLAGS_OF="-O2 -ffast-math" ;;
    # the define opens -ffast-math to GCC for Arm bare metal only (there the
    # Betaflight consumers prove it); on this host crtfastmath.o would set
    # FTZ/DAZ, so it must still stop at the #error
    gcc-fast-math-undo) CC_OF=gcc FLAGS_OF="-O2 -ffast-math -DAOA_UNDO_FAST_MATH" ;;
    clang-fast-math) CC_OF=clang FLAGS_OF="-O2 -ffast-math" ;;
    clang-unsafe-math) CC_OF=clang FLAGS_OF="-std=gnu11 -O2 -funsafe-math-optimizations $FMA_FLAGS" ;;
    gcc-finite-math) CC_OF=gcc FLAGS_OF="-O2 -ffinite-math-only" ;;
    # 32-bit x86: x87 arithmetic (FLT_EVAL_METHOD 2) must stop the build;
    # SSE2 arithmetic, the remedy the #error names, must reproduce.
    gcc-x87) CC_OF=gcc FLAGS_OF="-m32 -mfpmath=387 -O2" ;;
    gcc-m32-sse2) CC_OF=gcc FLAGS_OF="-m32 -msse2 -mfpmath=sse -O2" ;;
    *) return 1 ;;
  esac
  FLAGS_OF=$(echo $FLAGS_OF) # one line
}

# is_core_error_directive FILE LINE: the diagnostic points at an #error of
# the core's own sources or public header.
is_core_error_directive() {
  local file
  file=$(realpath -m "$1")
  case $file in "$ROOT"/csrc/* | "$ROOT"/include/*) ;; *) return 1 ;; esac
  [ -f "$file" ] && sed -n "${2}p" "$file" | grep -qE '^[[:space:]]*#[[:space:]]*error'
}

# classify_build_log LOG: prints "error-directive<TAB>message" when every
# error of the log is a core #error, else "foreign<TAB>first error".
classify_build_log() {
  local log=$1 line file ln n_err=0 n_dir=0 first="" msg=""
  while IFS= read -r line; do
    n_err=$((n_err + 1))
    [ -n "$first" ] || first=$line
    if [[ $line =~ ^([^:]+):([0-9]+):([0-9]+):\ (fatal\ )?error:\ (.*)$ ]]; then
      file=${BASH_REMATCH[1]} ln=${BASH_REMATCH[2]}
      if is_core_error_directive "$file" "$ln"; then
        n_dir=$((n_dir + 1))
        [ -n "$msg" ] || msg="$(basename "$file"):$ln: ${BASH_REMATCH[5]}"
      fi
    fi
  done < <(grep -E '(^|: )(fatal )?error: ' "$log")
  [ -n "$first" ] || first="no error line in $log"
  if [ "$n_err" -gt 0 ] && [ "$n_err" -eq "$n_dir" ]; then
    printf 'error-directive\t%s\n' "$msg"
  else
    printf 'foreign\t%s\n' "${first//$ROOT\//}"
  fi
}

# links_m32 CC: the compiler builds 32-bit x86 programs (gcc-multilib).
links_m32() {
  echo 'int main(void) { return 0; }' |
    "$1" -m32 -x c - -o "$B/m32-probe" >/dev/null 2>&1
}

# run_set NAME: configure, build the core, build and run the runner;
# prints "RESULT<TAB>detail".
run_set() {
  local d=$B/$1 out verdict detail
  rm -rf "$d" && mkdir -p "$d"
  if ! cmake -S tests/consumers/cmake_subdir -B "$d/build" -DCMAKE_BUILD_TYPE= \
       -DCMAKE_C_COMPILER="$CC_OF" -DCMAKE_C_FLAGS="$FLAGS_OF" \
       -DAOA3D_RUNNER_NO_WARNINGS=ON -DAOA3D_GOLDEN_DIR="$GOLDEN_DIR" \
       >"$d/configure.log" 2>&1; then
    printf 'FOREIGN FAILURE\tconfigure failed (%s)\n' "$d/configure.log"
    return
  fi
  if ! cmake --build "$d/build" --target aoa3d >"$d/core.log" 2>&1; then
    IFS=$'\t' read -r verdict detail < <(classify_build_log "$d/core.log")
    if [ "$verdict" = error-directive ]; then
      printf 'STOPPED BY #error\t%s\n' "$detail"
    else
      printf 'FOREIGN FAILURE\tcore build: %s\n' "$detail"
    fi
    return
  fi
  if ! cmake --build "$d/build" --target golden_runner >"$d/runner.log" 2>&1; then
    printf 'FOREIGN FAILURE\trunner build failed (%s)\n' "$d/runner.log"
    return
  fi
  "$d/build/golden_runner" >"$d/golden.log" 2>&1
  out=$(grep -oE '^golden: [0-9]+ passed, [0-9]+ failed' "$d/golden.log" | tail -1)
  if [ -z "$out" ]; then
    printf 'FOREIGN FAILURE\trunner ended without its summary (%s)\n' "$d/golden.log"
  elif [[ $out =~ ^golden:\ 0\ passed ]]; then
    # no case ran (no golden file found): that proves nothing
    printf 'FOREIGN FAILURE\tno golden case ran (%s)\n' "$d/golden.log"
  elif [[ $out =~ \ 0\ failed$ ]]; then
    printf 'REPRODUCED\t%s\n' "${out#golden: }"
  elif detail=$(link_flush_to_zero "$d"); then
    printf 'FLUSH-TO-ZERO BY LINK\t%s; %s\n' "${out#golden: }" "$detail"
  else
    printf 'SILENT DIFFERENCE\t%s\n' "${out#golden: }"
  fi
}

# link_flush_to_zero DIR: the three conditions of FLUSH-TO-ZERO BY LINK
# (see the top); prints what it measured.
link_flush_to_zero() {
  local d=$1 objs relinked probe
  nm "$d/build/golden_runner" 2>/dev/null | grep -qw set_fast_math || return 1
  mapfile -t objs < <(find "$d/build/CMakeFiles/golden_runner.dir" -name '*.o' | sort)
  "$CC_OF" "${objs[@]}" "$d/build/aoa3d/libaoa3d.a" -lm -o "$d/runner-plain-link" \
    >"$d/relink.log" 2>&1 || return 1
  relinked=$("$d/runner-plain-link" 2>&1 | grep -oE '^golden: [0-9]+ passed, 0 failed$') ||
    return 1
  # shellcheck disable=SC2086  # the set's flags are words
  "$CC_OF" $FLAGS_OF -w -I"$ROOT/include" "$ROOT/tests/consumers/selftest_probe.c" \
    "$d/build/aoa3d/libaoa3d.a" -lm -o "$d/selftest-probe" >"$d/probe.log" 2>&1 || return 1
  probe=$("$d/selftest-probe" 2>&1)
  [ "$probe" = "selftest_probe: f32 AOA_ERR_SELFTEST, f64 AOA_ERR_SELFTEST" ] || return 1
  printf 'crtfastmath.o linked; without the flags at the link: %s; %s' \
    "${relinked#golden: }" "${probe#selftest_probe: }" | sed 's/, f64/ and f64/; s/f32 AOA/self-test f32 AOA/'
}

# --self-test: one set per verdict, the silent difference from a golden
# directory with one output bit flipped.
self_test() {
  local tmp=$B/selftest-golden want got detail fails=0
  mkdir -p "$B" && rm -rf "$tmp" && cp -r "$ROOT/tests/golden" "$tmp"
  for want in "REPRODUCED:selftest-reproduced" "STOPPED BY #error:selftest-error" \
              "FOREIGN FAILURE:selftest-foreign"; do
    set_def "${want#*:}"
    IFS=$'\t' read -r got detail < <(run_set "${want#*:}")
    echo "${want#*:}: $got ($detail)"
    [ "$got" = "${want%%:*}" ] || { echo "  expected ${want%%:*}"; fails=$((fails + 1)); }
  done
  # flip the lowest bit of the first position value of msd_ls_f64.txt
  local f=$tmp/msd_ls_f64.txt v
  v=$(grep -m1 -oE '^position 0x[0-9a-f]{16}' "$f" | cut -d' ' -f2)
  sed -i "0,/$v/s//${v%?}$(printf '%x' $((16#${v: -1} ^ 1)))/" "$f"
  cmp -s "$f" "$ROOT/tests/golden/msd_ls_f64.txt" && { echo "could not plant a bit flip"; return 1; }
  GOLDEN_DIR=$tmp
  set_def selftest-reproduced
  IFS=$'\t' read -r got detail < <(run_set selftest-silent)
  echo "selftest-silent (one golden bit flipped): $got ($detail)"
  [ "$got" = "SILENT DIFFERENCE" ] || { echo "  expected SILENT DIFFERENCE"; fails=$((fails + 1)); }
  echo "flag_matrix --self-test: $((4 - fails)) passed, $fails failed"
  [ "$fails" -eq 0 ]
}

main() {
  local report_only=0 sets=() name result detail bad=0
  for a in "$@"; do
    case $a in
      --report-only) report_only=1 ;;
      --self-test) self_test; return ;;
      -h | --help) sed -n '2,22p' "$0"; return 0 ;;
      *) if set_def "$a"; then sets+=("$a"); else
           echo "flag_matrix: unknown set '$a' (known: $ALL_SETS)" >&2; return 2; fi ;;
    esac
  done
  [ ${#sets[@]} -gt 0 ] || read -r -a sets <<<"$(echo $ALL_SETS)"
  mkdir -p "$B"
  command -v cmake >/dev/null || { echo "flag_matrix: cmake not found" >&2; return 1; }
  echo "| set | compiler | result | detail |"
  echo "|---|---|---|---|"
  for name in "${sets[@]}"; do
    set_def "$name"
    if ! command -v "$CC_OF" >/dev/null; then
      result="FOREIGN FAILURE" detail="$CC_OF not found"
    elif [[ " $FLAGS_OF " == *" -m32 "* ]] && ! links_m32 "$CC_OF"; then
      detail="$CC_OF cannot link -m32 programs (Debian: apt-get install gcc-12-multilib)"
      if [ "${CI:-}" = true ]; then result="FOREIGN FAILURE"; else result=SKIPPED; fi
    else
      IFS=$'\t' read -r result detail < <(run_set "$name")
    fi
    echo "| $name | $CC_OF $("$CC_OF" -dumpversion 2>/dev/null) | $result | $detail |"
    case $result in "SILENT DIFFERENCE" | "FOREIGN FAILURE") bad=$((bad + 1)) ;; esac
  done
  echo
  for name in "${sets[@]}"; do set_def "$name"; echo "$name: $FLAGS_OF"; done
  echo
  echo "flag_matrix: ${#sets[@]} sets, $bad silent difference(s) or foreign failure(s)"
  [ "$bad" -eq 0 ] || [ "$report_only" -eq 1 ]
}

main "$@"
