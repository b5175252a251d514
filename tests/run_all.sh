#!/usr/bin/env bash
# Every test of the project, in one command:   bash tests/run_all.sh
#
#  1. C core + C tests (meson, warnings as errors): unit, sincos accuracy,
#     symbol allow-list, golden vectors.
#  2. pip-installs pyaoa (the Cython extension) into the current Python and
#     runs pytest against the INSTALLED package, from outside the source tree.
#  3. The Cortex-M4F firmware example under QEMU, checked against the golden
#     vectors (skipped with a message if the ARM toolchain or QEMU is
#     missing, except under CI=true where that is a failure).
#  4. The integration consumers (tests/consumers/run_consumers.sh): CMake
#     add_subdirectory and installed package, aoa3d.mk, pkg-config, the M4F
#     CMake cross-build (no vfma); the host ones run the golden vectors (skipped
#     with a message if cmake is missing, except under CI=true).
#  5. The target matrix (firmware_example/run_matrix.py): the golden vectors
#     on Cortex-M3 (soft float), M4F, M7 (double FPU), M33 and M55 under
#     QEMU, and on the host with gcc and clang at several -O levels.
#  6. Hardening: cppcheck + clang-tidy on the core, the C tests under
#     ASan+UBSan and under valgrind, a bounded libFuzzer run of every entry
#     point (each skipped with a message if its tool is missing, except
#     under CI=true).
#
# Build trees go to build/ (delete it for a from-scratch run).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
PY=${PYTHON:-python3}

step() { printf '\n=== %s ===\n' "$*"; }

step "C core and C tests (meson)"
if [ -f build/native/build.ninja ]; then
  meson setup --reconfigure build/native >/dev/null
else
  meson setup build/native >/dev/null
fi
meson compile -C build/native
meson test -C build/native --print-errorlogs

step "pyaoa: pip install ."
"$PY" -m pip install --quiet --no-build-isolation "$ROOT"

step "Python tests (pytest, installed package)"
cd "$(mktemp -d)"
"$PY" -m pytest "$ROOT/tests/python" -q -p no:cacheprovider
cd "$ROOT"

step "Firmware example under QEMU (Cortex-M4F)"
bash firmware_example/run_qemu.sh

step "Integration paths: CMake, Make, pkg-config consumers + golden vectors"
bash tests/consumers/run_consumers.sh

step "Target matrix: golden vectors on Cortex-M3/M4F/M7/M33/M55 (QEMU), host gcc + clang"
"$PY" firmware_example/run_matrix.py

step "Hardening: static analysis, sanitizers + valgrind, bounded fuzzing"
bash tests/hardening.sh

step "all tests passed"
