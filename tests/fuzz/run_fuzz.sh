#!/usr/bin/env bash
# Bounded libFuzzer runs of every C entry point, both precisions.
#
#   bash tests/fuzz/run_fuzz.sh                 # CI: all targets, ~3 min on 2 cores
#   bash tests/fuzz/run_fuzz.sh cis_f32 ...     # only these targets
#   FUZZ_RUNS=10000000 bash tests/fuzz/run_fuzz.sh   # long run: N executions each
#   FUZZ_SCALE=10 bash tests/fuzz/run_fuzz.sh   # every default budget times 10
#
# For each target: build build/fuzz/fuzz_<target> with clang + libFuzzer +
# ASan + UBSan (-fno-sanitize-recover: any UB is a crash), replay every
# saved crash in tests/fuzz/regressions/<target>/, then fuzz for a bounded
# number of executions starting from a COPY of the seed corpus
# tests/fuzz/corpus/<target>/ (the committed corpus never grows here; the
# copy and the inputs found are in build/fuzz/work/<target>/).  A crash
# input lands in build/fuzz/artifacts/<target>/: see tests/fuzz/README.md
# for turning it into a regression input.
#
# Environment:
#   FUZZ_RUNS    executions per target (default: per-target budgets below,
#                sized so all targets together take ~3 minutes on 2 cores)
#   FUZZ_SCALE   multiplies the default budgets (ignored with FUZZ_RUNS)
#   FUZZ_JOBS    targets built and fuzzed at once (default: number of cores)
#   FUZZ_SEED    libFuzzer -seed (default: random; the log prints it)
#   FUZZ_CC      compiler (default clang)
#   CI=true      a missing clang/libFuzzer is a failure, not a skip
#
# Exit status: 0 when every target passed (or the toolchain is missing
# outside CI), 1 otherwise.  Last line: "fuzz: N passed, M failed".
set -uo pipefail
cd "$(dirname "$0")/../.."
ROOT=$PWD
OUT=$ROOT/build/fuzz
CC=${FUZZ_CC:-clang}
CORE="csrc/aoa_f32.c csrc/aoa_f64.c csrc/sincos.c csrc/status.c"
CFLAGS="-std=c99 -O1 -g -ffp-contract=off -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -Iinclude"

# Default executions per target: each about 20-40 CPU seconds (measured:
# 300 CPU-s for all ten, so ~2.5 min of fuzzing + ~20 s of building on 2
# cores; the summary prints each target's CPU time; the six simd_* targets
# add about 60 CPU-s, measured on a loaded 2-core machine, and ~40 s of
# building).  The targets' speeds
# differ by 100x: CIS runs up to 1000 iterations over up to 258 UAVs,
# sincos is a few dozen flops.
declare -A BUDGET=(
  [msd_ls_f32]=1000000    [msd_ls_f64]=1000000
  [cis_f32]=150000        [cis_f64]=150000
  [msd_wls_f32]=300000    [msd_wls_f64]=300000
  [incremental_f32]=70000  [incremental_f64]=70000
  [sincos_f32]=7000000    [sincos_f64]=7000000
  [msd_ls_dir_f32]=300000 [msd_ls_dir_f64]=300000
  [cis_dir_f32]=60000     [cis_dir_f64]=60000
  [msd_wls_dir_f32]=100000 [msd_wls_dir_f64]=100000
  [fde_f32]=100000        [fde_f64]=100000
  [fde_dir_f32]=60000     [fde_dir_f64]=60000
  [frames_f32]=2000000    [frames_f64]=2000000
  [simd_msd_ls_f32]=100000 [simd_msd_ls_f64]=100000
  [simd_cis_f32]=20000    [simd_cis_f64]=20000
  [simd_msd_wls_f32]=20000 [simd_msd_wls_f64]=20000
  [track_f32]=150000      [track_f64]=150000
)
ALL="msd_ls_f32 msd_ls_f64 cis_f32 cis_f64 msd_wls_f32 msd_wls_f64 incremental_f32 incremental_f64 sincos_f32 sincos_f64 msd_ls_dir_f32 msd_ls_dir_f64 cis_dir_f32 cis_dir_f64 msd_wls_dir_f32 msd_wls_dir_f64 fde_f32 fde_f64 fde_dir_f32 fde_dir_f64 frames_f32 frames_f64 simd_msd_ls_f32 simd_msd_ls_f64 simd_cis_f32 simd_cis_f64 simd_msd_wls_f32 simd_msd_wls_f64 track_f32 track_f64"

skip_or_fail() {
  if [ "${CI:-}" = "true" ]; then
    echo "FAILED: $* (CI=true: the fuzz toolchain is required)"
    echo "fuzz: 0 passed, 1 failed"
    exit 1
  fi
  echo "SKIPPED: $*"
  exit 0
}

command -v "$CC" >/dev/null 2>&1 || skip_or_fail "$CC not found (fuzzing needs clang with libFuzzer)"
mkdir -p "$OUT"
probe=$OUT/.probe
printf 'int LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n);\nint LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n) { (void)d; (void)n; return 0; }\n' >"$probe.c"
if ! "$CC" $CFLAGS "$probe.c" -o "$probe" >"$probe.log" 2>&1; then
  cat "$probe.log"
  skip_or_fail "$CC cannot build with -fsanitize=fuzzer,address,undefined (on Debian: apt-get install libclang-rt-14-dev)"
fi
rm -f "$probe" "$probe.c" "$probe.log"

TARGETS=${*:-$ALL}
for t in $TARGETS; do
  [ -f "tests/fuzz/fuzz_$t.c" ] || { echo "unknown target: $t (one of: $ALL)"; exit 2; }
done
JOBS=${FUZZ_JOBS:-$(nproc 2>/dev/null || echo 2)}
SCALE=${FUZZ_SCALE:-1}

echo "=== fuzz: build ($CC $CFLAGS) ==="
t0=$(date +%s)
build_fail=""
pids=()
# The simd_* targets also link the Python extension's SIMD batch path
# (pyaoa/simd/): its kernels built once, with their ISA's flags (x86-64:
# AVX2 without FMA; AArch64: NEON, the baseline), the dispatch with the
# rest.
SIMD_EXTRA=""
case " $TARGETS " in
  *" simd_"*)
    case $(uname -m) in
      x86_64) kflags="-mavx2 -mno-fma -DKERNEL_ISA=avx2"; have=-DAOA_SIMD_HAVE_AVX2 ;;
      aarch64) kflags="-DKERNEL_ISA=neon"; have=-DAOA_SIMD_HAVE_NEON ;;
      *) kflags=""; have="" ;;
    esac
    if [ -n "$kflags" ]; then
      "$CC" ${CFLAGS/-fsanitize=fuzzer,/-fsanitize=fuzzer-no-link,} $kflags \
        -Icsrc -Ipyaoa/simd -c pyaoa/simd/kernels.c -o "$OUT/simd_kernels.o"
      SIMD_EXTRA="$have $OUT/simd_kernels.o"
    fi
    SIMD_EXTRA="-Icsrc -Ipyaoa/simd pyaoa/simd/dispatch.c $SIMD_EXTRA" ;;
esac
for t in $TARGETS; do
  extra=""
  case $t in simd_*) extra=$SIMD_EXTRA ;; esac
  ( "$CC" $CFLAGS $CORE $extra "tests/fuzz/fuzz_$t.c" -o "$OUT/fuzz_$t" -lm \
      >"$OUT/build_$t.log" 2>&1 || { cat "$OUT/build_$t.log"; exit 1; } ) &
  pids+=("$!:$t")
  if [ "${#pids[@]}" -ge "$JOBS" ]; then
    p=${pids[0]}; pids=("${pids[@]:1}")
    wait "${p%%:*}" || build_fail="$build_fail ${p#*:}"
  fi
done
for p in "${pids[@]}"; do wait "${p%%:*}" || build_fail="$build_fail ${p#*:}"; done
echo "built in $(( $(date +%s) - t0 )) s${build_fail:+; FAILED to build:$build_fail}"

# One target: replay regressions, then fuzz from a copy of the seeds.
# Writes $OUT/logs/<t>.log and $OUT/logs/<t>.result ("PASS runs secs" or
# "FAIL why").
run_target() {
  local t=$1 runs=$2 bin=$OUT/fuzz_$t log=$OUT/logs/$t.log
  local work=$OUT/work/$t art=$OUT/artifacts/$t start rc n
  start=$(date +%s)
  rm -rf "$work" "$art"
  mkdir -p "$work/corpus" "$art"
  : >"$log"
  if [ -d "tests/fuzz/regressions/$t" ] && ls "tests/fuzz/regressions/$t"/* >/dev/null 2>&1; then
    n=$(ls "tests/fuzz/regressions/$t" | wc -l)
    echo "--- replay of $n regression input(s)" >>"$log"
    if ! "$bin" -runs=1 "tests/fuzz/regressions/$t"/* >>"$log" 2>&1; then
      echo "FAIL regression input crashes again" >"$OUT/logs/$t.result"
      return
    fi
  fi
  if [ -d "tests/fuzz/corpus/$t" ]; then
    cp -r "tests/fuzz/corpus/$t/." "$work/corpus/"
  elif [ -d "tests/fuzz/corpus/${t#simd_}" ]; then
    cp -r "tests/fuzz/corpus/${t#simd_}/." "$work/corpus/"  # the one-shot's seeds
  fi
  echo "--- fuzzing, -runs=$runs" >>"$log"
  local TIMEFORMAT='%U' # user CPU seconds of the fuzzing, for calibration
  { time "$bin" -runs="$runs" -max_len=4096 -timeout=30 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$art/" \
      ${FUZZ_SEED:+-seed=$FUZZ_SEED} "$work/corpus" >>"$log" 2>&1 ; } 2>"$work/cpu"
  rc=$?
  n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  if [ "$rc" -ne 0 ]; then
    echo "FAIL libFuzzer exit $rc after ${n:-?} executions; crash input: $(ls "$art" | head -1)" >"$OUT/logs/$t.result"
  else
    echo "PASS ${n:-?} $(( $(date +%s) - start )) $(cut -d. -f1 "$work/cpu")" >"$OUT/logs/$t.result"
  fi
}

echo "=== fuzz: run (jobs $JOBS) ==="
t1=$(date +%s)
mkdir -p "$OUT/logs"
pids=()
for t in $TARGETS; do
  rm -f "$OUT/logs/$t.result"
  case " $build_fail " in *" $t "*) echo "FAIL did not build" >"$OUT/logs/$t.result"; continue ;; esac
  runs=${FUZZ_RUNS:-$(( ${BUDGET[$t]} * SCALE ))}
  run_target "$t" "$runs" &
  pids+=("$!")
  if [ "${#pids[@]}" -ge "$JOBS" ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
done
for p in "${pids[@]}"; do wait "$p"; done

passed=0
failed=0
for t in $TARGETS; do
  res=$(cat "$OUT/logs/$t.result" 2>/dev/null || echo "FAIL no result")
  case $res in
    PASS*)
      set -- $res
      printf '%-16s PASS  %10s executions  %4s s (cpu %s s)\n' "$t" "$2" "$3" "${4:-?}"
      passed=$((passed + 1)) ;;
    *)
      printf '%-16s %s\n' "$t" "$res"
      echo "  log: $OUT/logs/$t.log (last lines below)"
      grep -E 'PROMISE VIOLATED|ERROR: |runtime error|SUMMARY' "$OUT/logs/$t.log" | head -5 | sed 's/^/  | /'
      failed=$((failed + 1)) ;;
  esac
done
echo "fuzzing took $(( $(date +%s) - t1 )) s"
echo "fuzz: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
