#!/usr/bin/env bash
# Every way a firmware project takes in the C core, each tried by a small
# consumer project that builds the core its way and runs the golden vectors:
#
#   cmake_subdir    add_subdirectory() on the repository, aoa3d::aoa3d (gcc, clang)
#   cmake_package   cmake --install, then find_package(aoa3d) from the prefix
#   make            a plain Makefile including aoa3d.mk
#   cmake_subdir_plain  add_subdirectory() after a plain set(AOA_MAX_UAVS 32),
#                   configured twice: 32 both times
#   make_space      aoa3d.mk from a directory whose path holds a space
#   pkgconfig       meson install (meson's default libdir), then
#                   pkg-config --cflags/--libs aoa3d
#   cmake_m4f       cross-compile with cmake/arm-none-eabi-cortex-m4f.cmake
#                   and -std=gnu11 (GCC's FMA-contracting mode): the
#                   target's own flags must leave no vfma in the library
#   cmake_m4f_subdir_release, cmake_m4f_subdir_debug,
#   cmake_m4f_package_release, cmake_m4f_package_debug
#                   a Cortex-M4F image (cmake_m4f_image/: the firmware
#                   example's golden runner, startup code and linker
#                   script) LINKED against aoa3d::aoa3d under the
#                   toolchain file, by add_subdirectory() or by
#                   find_package() after a cross install, Release (-O3)
#                   or Debug (-O0: sqrtf is a libm call), then RUN under
#                   qemu-system-arm -M mps2-an386: every golden case in
#                   f32 and f64 (sqrt from libm), bit for bit
#   make_bare_gcc, make_bare_clang  the Make consumer with none of the
#                   core's required flags (AOA3D_CFLAGS empty) and
#                   contracting, reassociating flags instead
#                   (-std=gnu11 -funsafe-math-optimizations -mfma): the
#                   sources' own pragmas (csrc/aoa_build_guard.h) must keep
#                   the golden bits
#   betaflight_m4f, betaflight_m7  Betaflight's flag order and LTO
#                   (betaflight/Makefile: -ffast-math after the file's
#                   flags, -flto, -Ofast at the link, -nostartfiles) with
#                   -DAOA_UNDO_FAST_MATH on the core's files: the golden
#                   image RUN under qemu-system-arm on the M4F (mps2-an386)
#                   and M7 (mps2-an500), every case bit for bit; and
#                   without the define the core's #error
#   rtos_cmake, rtos_make  the FreeRTOS example (firmware_example/rtos/:
#                   the vendored kernel, static allocation, a feeder task
#                   on a queue of golden bearings, one solver task per call,
#                   a tick-woken FPU task preempting them) built with the
#                   CMake package under the toolchain file and with
#                   aoa3d.mk, both at -O2 (the firmware report's level),
#                   RUN under qemu-system-arm -M mps2-an386 -icount: every
#                   solve bit for bit, each solver task's stack high-water
#                   mark within 16 B under the static bound (the report's
#                   call stack + the task's frames + the 208 B FPU
#                   context), the call stacks and task frames equal to
#                   firmware_example/rtos/stack_measured.json (the recorded
#                   run of docs/INTEGRATION.md); about 15 s each
#   flag_matrix_self_test  flag_matrix.sh classifies a planted case of each
#                   verdict correctly
#   flag_matrix     every flag set of flag_matrix.sh reproduces the golden
#                   bits or stops at the core's own #error
#   fc_flags_self_test  fc_flags.py classifies a planted set of each verdict
#                   (and one with warnings) correctly
#   fc_flags        fc_flags.py --quick: PX4 FMU-v5, ArduPilot H7 --Werror,
#                   Betaflight F4, INAV F4 on their CPUs under QEMU, gcc and
#                   clang for Arm, copy-the-files and aoa3d.mk routes: the
#                   golden bits (or the #error under clang -ffast-math) and
#                   0 warnings in the core's files; and the M4F with
#                   FPSCR.FZ set, which the self-test must catch (the long
#                   form, every set: fc_flags.py --doc, docs/FLAG_MATRIX.md)
#
# Each consumer is configured with a capacity other than the default and
# checks (max_uavs_check.c) that its path delivered that AOA_MAX_UAVS.
# A missing tool skips its consumers with a message, except under CI=true,
# where it is a failure.  Build trees: build/consumers/ (AOA3D_CONSUMERS_BUILD).
# Ends with "run_consumers: N passed, M failed, K skipped".
# `run_consumers.sh NAME...` runs only the named consumers.
set -uo pipefail
cd "$(dirname "$0")/../.."
ROOT=$PWD
B=${AOA3D_CONSUMERS_BUILD:-$ROOT/build/consumers}
C=tests/consumers
mkdir -p "$B"

passed=0 failed=0 skipped=0
# Arguments: run only the consumers of these names (all when none).
only=("$@")

# selected: $name is one of the consumers asked for (all when none).
selected() {
  [ ${#only[@]} -eq 0 ] || [[ " ${only[*]} " == *" $name "* ]]
}

# have TOOL...: all present, or count a skip (a failure under CI=true).
# A consumer not asked for is neither checked nor counted.
have() {
  local t
  selected || return 1
  for t in "$@"; do
    if ! command -v "$t" >/dev/null 2>&1; then
      if [ "${CI:-}" = true ]; then
        echo "FAIL $name: '$t' not found (required under CI=true)"
        failed=$((failed + 1))
      else
        echo "SKIPPED $name: '$t' not found"
        skipped=$((skipped + 1))
      fi
      return 1
    fi
  done
}

# consumer NAME FUNCTION: runs FUNCTION with its output in a log; prints
# the log's tail on failure.
consumer() {
  name=$1
  if [ ${#only[@]} -gt 0 ] && ! [[ " ${only[*]} " == *" $1 "* ]]; then return 0; fi
  local log=$B/$1.log
  rm -rf "${B:?}/$1"
  if "$2" >"$log" 2>&1; then
    echo "ok   $name  ($(grep -oE 'golden: [0-9]+ passed, [0-9]+ failed|vfma.*: [0-9]+|self-test: [0-9]+ passed, [0-9]+ failed|flag_matrix: [0-9]+ sets.*|fc_flags: [0-9]+ rows.*|rtos_stacks: [0-9]+ tasks ok' "$log" | tail -1 || true))"
    passed=$((passed + 1))
  else
    echo "FAIL $name (log: $log)"
    tail -n 30 "$log" | sed 's/^/    /'
    failed=$((failed + 1))
  fi
}

run_ctest() { ctest --test-dir "$1" --output-on-failure -V; }

cmake_subdir() {
  cmake -S $C/cmake_subdir -B "$B/$name" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_C_COMPILER="$CC_UNDER_TEST" \
        -DAOA_MAX_UAVS=40 -DAOA3D_EXPECTED_MAX_UAVS=40 &&
    cmake --build "$B/$name" && run_ctest "$B/$name"
}

# The capacity as a plain set() before add_subdirectory(): the same value on
# the first configure and on a re-configure (CMP0126; CMakeLists.txt).
cmake_subdir_plain() {
  local i
  for i in 1 2; do
    cmake -S $C/cmake_subdir -B "$B/$name" -DCMAKE_BUILD_TYPE=Release \
          -DAOA3D_CONSUMER_PLAIN_MAX_UAVS=32 -DAOA3D_EXPECTED_MAX_UAVS=32 &&
      cmake --build "$B/$name" || return 1
    grep -q '^AOA_MAX_UAVS:STRING=32$' "$B/$name/CMakeCache.txt" ||
      { echo "configure $i: AOA_MAX_UAVS is not 32 in the cache"; return 1; }
  done
  run_ctest "$B/$name"
}

cmake_package() {
  local core=$B/$name/core prefix=$B/$name/prefix
  cmake -S . -B "$core" -DCMAKE_BUILD_TYPE=Release -DAOA_MAX_UAVS=48 \
        -DCMAKE_INSTALL_PREFIX="$prefix" &&
    cmake --build "$core" && cmake --install "$core" &&
    cmake -S $C/cmake_package -B "$B/$name/consumer" -DCMAKE_BUILD_TYPE=Release \
          -DCMAKE_PREFIX_PATH="$prefix" -DAOA3D_EXPECTED_MAX_UAVS=48 &&
    cmake --build "$B/$name/consumer" && run_ctest "$B/$name/consumer"
}

make_consumer() {
  make -C $C/make BUILD="$B/$name" AOA3D_MAX_UAVS=64 check
}

# The runner is compiled and linked at plain -O2: linked with
# -funsafe-math-optimizations it would carry crtfastmath.o (flush-to-zero
# for the process: the subnormal golden cases differ whatever the core
# does; flag_matrix.sh's FLUSH-TO-ZERO BY LINK); the core's objects are
# what is under test here.
make_bare() {
  make -C $C/make BUILD="$B/$name" CC="$CC_UNDER_TEST" AOA3D_CFLAGS= \
       CFLAGS="-std=gnu11 -O2 -funsafe-math-optimizations $BARE_FMA" RUNNER_CFLAGS=-O2 check
}

# meson's default libdir, as a user gets it: lib/x86_64-linux-gnu on Debian,
# lib64 or lib elsewhere.  PKG_CONFIG_PATH is found the documented way
# (docs/INTEGRATION.md), not assumed to be <prefix>/lib/pkgconfig.
# aoa3d.mk from a directory whose path holds a space: included by a relative
# path without one (the documented way) it builds the core; included by a
# path with a space it stops at once with its own one-line error.
make_space() {
  local dir="$B/$name/my firmware"
  mkdir -p "$dir" && ln -s "$ROOT" "$dir/aoa3d" || return 1
  printf '%s\n' 'include aoa3d/aoa3d.mk' \
    'OBJS := $(notdir $(AOA3D_SRCS:.c=.o))' 'vpath %.c aoa3d/csrc' \
    'all: $(OBJS)' \
    '%.o: %.c' \
    '	$(CC) -O2 $(AOA3D_CFLAGS) $(AOA3D_DEFINES) $(AOA3D_INCLUDES) -c $< -o $@' \
    >"$dir/Makefile"
  (cd "$dir" && make) || return 1
  printf '%s\n' 'include my\ firmware/aoa3d/aoa3d.mk' 'all: ; @echo built' \
    >"$B/$name/Makefile"
  local out
  if out=$(cd "$B/$name" && make 2>&1); then
    echo "a path with a space was accepted: $out"; return 1
  fi
  echo "$out"
  grep -q 'aoa3d.mk: cannot find the core at .*spaces' <<<"$out"
}

pkgconfig_consumer() {
  local prefix=$B/$name/prefix pcdir
  meson setup "$B/$name/core" --prefix="$prefix" -Dtests=false -Dmax_uavs=48 &&
    meson install -C "$B/$name/core" || return 1
  pcdir=$(dirname "$(find "$prefix" -name aoa3d.pc | head -n 1)")
  echo "aoa3d.pc in: ${pcdir#"$prefix"/}"
  PKG_CONFIG_PATH="$pcdir" make -C $C/pkgconfig BUILD="$B/$name" EXPECTED_MAX_UAVS=48 check
}

# The library only (the linked and run M4F images are cmake_m4f_image's,
# below): hard-float objects, and no fused multiply-add although
# -std=gnu11 asks GCC to contract.
cmake_m4f() {
  CFLAGS=-std=gnu11 cmake -S . -B "$B/$name" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_TOOLCHAIN_FILE="$ROOT/cmake/arm-none-eabi-cortex-m4f.cmake" &&
    cmake --build "$B/$name" || return 1
  local lib=$B/$name/libaoa3d.a n attrs
  attrs=$(arm-none-eabi-readelf -A "$lib")
  grep -q 'Tag_ABI_VFP_args: VFP registers' <<<"$attrs" ||
    { echo "libaoa3d.a is not hard-float (toolchain file flags lost)"; return 1; }
  n=$(arm-none-eabi-objdump -d "$lib" | grep -cE '\svfn?m[as]\.f32\s' || true)
  echo "vfma/vfms/vfnma/vfnms in libaoa3d.a: $n"
  [ "$n" -eq 0 ]
}

# An M4F image linked through aoa3d::aoa3d and run under QEMU.
# M4F_CORE: subdir | package; M4F_TYPE: Release | Debug.
cmake_m4f_image() {
  local tc=$ROOT/cmake/arm-none-eabi-cortex-m4f.cmake pkg=() log
  if [ "$M4F_CORE" = package ]; then
    local core=$B/$name/core prefix=$B/$name/prefix
    cmake -S . -B "$core" -DCMAKE_TOOLCHAIN_FILE="$tc" -DCMAKE_BUILD_TYPE="$M4F_TYPE" \
          -DAOA_MAX_UAVS=24 -DCMAKE_INSTALL_PREFIX="$prefix" &&
      cmake --build "$core" && cmake --install "$core" || return 1
    pkg=(-DCMAKE_PREFIX_PATH="$prefix")
  else
    pkg=(-DAOA_MAX_UAVS=24)
  fi
  cmake -S $C/cmake_m4f_image -B "$B/$name/image" -DCMAKE_TOOLCHAIN_FILE="$tc" \
        -DCMAKE_BUILD_TYPE="$M4F_TYPE" -DAOA3D_CONSUMER_CORE="$M4F_CORE" \
        -DAOA3D_EXPECTED_MAX_UAVS=24 "${pkg[@]}" &&
    cmake --build "$B/$name/image" || return 1
  log=$B/$name/qemu.log
  run_ctest "$B/$name/image" | tee "$log" || return 1
  # The run must have had f32 AND f64 cases (golden_run.c exits 2 on none).
  grep -qE 'golden: [1-9][0-9]* f32 \+ [1-9][0-9]* f64 cases' "$log" ||
    { echo "the image ran no f32 or no f64 golden case"; return 1; }
}

name=cmake_subdir_gcc
if have cmake gcc; then CC_UNDER_TEST=gcc consumer $name cmake_subdir; fi
name=cmake_subdir_clang
if have cmake clang; then CC_UNDER_TEST=clang consumer $name cmake_subdir; fi
name=cmake_subdir_plain
if have cmake gcc; then consumer $name cmake_subdir_plain; fi
name=cmake_package
if have cmake; then consumer $name cmake_package; fi
name=make
if have make; then consumer $name make_consumer; fi
name=make_space
if have make; then consumer $name make_space; fi
case $(uname -m) in x86_64) BARE_FMA="-mfma -march=haswell" ;; *) BARE_FMA="" ;; esac
name=make_bare_gcc
if have make gcc; then CC_UNDER_TEST=gcc consumer $name make_bare; fi
name=make_bare_clang
if have make clang; then CC_UNDER_TEST=clang consumer $name make_bare; fi
name=pkgconfig
if have meson make pkg-config; then consumer $name pkgconfig_consumer; fi
name=cmake_m4f
if have cmake arm-none-eabi-gcc; then consumer $name cmake_m4f; fi
for M4F_CORE in subdir package; do
  for M4F_TYPE in Release Debug; do
    name=cmake_m4f_${M4F_CORE}_$(tr '[:upper:]' '[:lower:]' <<<"$M4F_TYPE")
    if have cmake arm-none-eabi-gcc qemu-system-arm; then consumer $name cmake_m4f_image; fi
  done
done

# Betaflight's compile and link lines (tests/consumers/betaflight/Makefile).
betaflight() {
  make -C $C/betaflight BUILD="$B/$name" CPU="$BF_CPU" check error-check
}
for BF_CPU in m4f m7; do
  name=betaflight_$BF_CPU
  if have make arm-none-eabi-gcc qemu-system-arm; then consumer $name betaflight; fi
done

# The FreeRTOS example, built by CMake (RTOS_BUILD=cmake) or Make, run
# under QEMU by ctest / `make run`, then its stacks checked.
rtos_image() {
  local fw=firmware_example/rtos log=$B/$name/run.log su rc
  mkdir -p "$B/$name"
  if [ "$RTOS_BUILD" = cmake ]; then
    cmake -S $fw -B "$B/$name" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_FLAGS_RELEASE=-O2 \
          -DCMAKE_TOOLCHAIN_FILE="$ROOT/cmake/arm-none-eabi-cortex-m4f.cmake" &&
      cmake --build "$B/$name" || return 1
    ctest --test-dir "$B/$name" --output-on-failure -V >"$log" 2>&1; rc=$?
    su=$B/$name/CMakeFiles/rtos_image.dir/rtos_main.c.su
  else
    make -C $fw BUILD="$B/$name" all || return 1
    make -s -C $fw BUILD="$B/$name" run >"$log" 2>&1; rc=$?
    su=$B/$name/app/rtos_main.su
  fi
  cat "$log"
  echo "QEMU run: exit status $rc"
  "${PYTHON:-python3}" $fw/rtos_stacks.py "$log" --su "$su" --build "$RTOS_BUILD" --check && [ "$rc" -eq 0 ]
}
for RTOS_BUILD in cmake make; do
  name=rtos_$RTOS_BUILD
  if have $RTOS_BUILD arm-none-eabi-gcc qemu-system-arm timeout; then consumer $name rtos_image; fi
done

# The flag-set matrix's verdicts (flag_matrix.sh; the matrix itself is run
# on its own): one planted case per verdict must be classified right.
name=flag_matrix_self_test
flag_matrix_self_test() { bash $C/flag_matrix.sh --self-test; }
if have cmake gcc; then consumer $name flag_matrix_self_test; fi
name=flag_matrix
flag_matrix() { bash $C/flag_matrix.sh; }
if have cmake gcc clang; then consumer $name flag_matrix; fi

# The flight-controller flag sets on their CPUs (fc_flags.py).
name=fc_flags_self_test
fc_flags_self_test() { FC_FLAGS_BUILD="$B/$name" "${PYTHON:-python3}" $C/fc_flags.py --self-test; }
if have python3 make arm-none-eabi-gcc qemu-system-arm; then consumer $name fc_flags_self_test; fi
name=fc_flags
fc_flags() { FC_FLAGS_BUILD="$B/$name" "${PYTHON:-python3}" $C/fc_flags.py --quick; }
if have python3 make arm-none-eabi-gcc qemu-system-arm clang; then consumer $name fc_flags; fi

echo "run_consumers: $passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ]
