#!/usr/bin/env bash
# Every test of the project, in one command:   bash tests/run_all.sh
#
#  1. C core + C tests (meson, warnings as errors): unit, sincos accuracy,
#     symbol allow-list, golden vectors.
#  2. pip-installs pyaoa (the Cython extension) into the current Python and
#     runs pytest against the INSTALLED package, from outside the source tree.
#  3. The sdist (tests/sdist_check.sh): its metadata, the firmware example
#     built from it, and pip install from it into a fresh venv.
#  4. The Cortex-M4F firmware example under QEMU, checked against the golden
#     vectors (skipped with a message if the ARM toolchain or QEMU is
#     missing, except under CI=true where that is a failure).
#  5. The integration consumers (tests/consumers/run_consumers.sh): CMake
#     add_subdirectory and installed package, aoa3d.mk, pkg-config, the M4F
#     CMake cross-build (no vfma), the FreeRTOS example under QEMU (task
#     stacks); the host ones run the golden vectors (skipped with a message
#     if cmake is missing, except under CI=true); the flight-controller
#     flag sets on their CPUs under QEMU, bounded (fc_flags.py --quick,
#     about a minute; the long form: fc_flags.py --doc).
#  6. Every command the README and docs/ tell a user to type, run as typed
#     in a copy of the checkout (tests/doc_commands.py): the main job, the
#     installs, the quick tier, the integration recipes, the tools, the
#     documentation site's build (Sphinx with -W -n: no warning, every
#     reference resolved; the C API page from Doxygen; docs/conf.py), and
#     the target matrix (firmware_example/run_matrix.py --readme: the golden
#     vectors on Cortex-M3 (soft float), M4F, M7 (double FPU), M33 and M55
#     under QEMU, and on the host with gcc and clang at several -O levels;
#     then the core built by clang for Arm under -freciprocal-math,
#     -funsafe-math-optimizations, PX4's fp subset, -ffp-contract=fast and
#     -ffast-math, with -Werror too, each golden image run under QEMU).
#  7. Hardening: cppcheck + clang-tidy on the core, the C tests under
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

# Preflight: every tool the steps below need, checked before any of them
# runs, so that a fresh environment gets one line saying what is missing
# and how to install it (exit 2), never a traceback half-way through.
preflight() {
  local fix="$PY -m pip install -r .ci/requirements.txt" missing=() tool
  if ! command -v "$PY" >/dev/null 2>&1; then
    echo "tests/run_all.sh: missing: $PY (set PYTHON=/path/to/python)"
    exit 2
  fi
  # Python packages (tests/preflight.py prints the missing ones).
  local out
  if ! out=$("$PY" tests/preflight.py 2>/dev/null); then
    echo "tests/run_all.sh: $PY cannot run tests/preflight.py (need Python >= 3.9; set PYTHON=...)"
    exit 2
  fi
  read -r -a missing <<<"$out"
  # Tools pip installed next to that Python (meson, ninja in a venv that
  # is not activated) count as installed.
  PATH="$("$PY" -c 'import sysconfig; print(sysconfig.get_path("scripts"))'):$PATH"
  for tool in meson ninja; do
    command -v "$tool" >/dev/null 2>&1 || missing+=("$tool")
  done
  if [ "${#missing[@]}" -ne 0 ]; then
    # In a virtual environment (a fresh venv: the README's setting) the
    # Python requirements are installed for the user, said in one line;
    # elsewhere (a system Python) nothing is installed behind their back.
    if [ -z "${AOA3D_NO_INSTALL:-}" ] && [ "${_AOA3D_INSTALLED:-}" != 1 ] &&
       "$PY" -c 'import sys; sys.exit(sys.prefix == sys.base_prefix)' 2>/dev/null; then
      echo "tests/run_all.sh: missing: ${missing[*]}; installing into this venv: $fix"
      if "$PY" -m pip install --quiet -r .ci/requirements.txt >/dev/null 2>&1; then
        _AOA3D_INSTALLED=1
        preflight
        return
      fi
      echo "tests/run_all.sh: installing failed; run: $fix"
      exit 2
    fi
    echo "tests/run_all.sh: missing: ${missing[*]}; install with: $fix"
    exit 2
  fi
}
preflight

step "C core and C tests (meson)"
if [ -f build/native/build.ninja ]; then
  meson setup --reconfigure build/native >/dev/null
else
  meson setup build/native >/dev/null
fi
meson compile -C build/native
meson test -C build/native --print-errorlogs
# The extension's SIMD kernels (pyaoa/simd/) on AArch64 (NEON), cross-built
# and run under qemu-user against the scalar core (~15 s).
bash tests/simd/run_cross.sh 20000

step "pyaoa: pip install ."
"$PY" -m pip install --quiet --no-build-isolation "$ROOT"

step "Python tests (pytest, installed package)"
cd "$(mktemp -d)"
"$PY" -m pytest "$ROOT/tests/python" -q -p no:cacheprovider
cd "$ROOT"

step "Source distribution: metadata, firmware example and install from the sdist"
PYTHON="$PY" bash tests/sdist_check.sh

step "Firmware example under QEMU (Cortex-M4F)"
bash firmware_example/run_qemu.sh
# The per-instruction profile tool: it exits non-zero unless its counts add
# up to the bench's own count for the window.
if command -v arm-none-eabi-gcc >/dev/null && command -v qemu-system-arm >/dev/null; then
  "$PY" firmware_example/profile.py cis_oneshot --k 3 --asm cis_pass_f32 >/dev/null
fi

step "Integration paths: CMake, Make, pkg-config consumers + golden vectors"
bash tests/consumers/run_consumers.sh

step "Documented commands (tests/doc_commands.py), the target matrix among them"
# Every command of the README and docs/, run as typed in a copy of the
# checkout with a fresh venv: the main job, the installs, the quick tier,
# the CMake/Make/pkg-config recipes, and run_matrix.py --readme (golden
# vectors on Cortex-M3/M4F/M7/M33/M55 under QEMU and host gcc + clang,
# and the clang-for-Arm flag sets on the same boards).
"$PY" tests/doc_commands.py

step "Hardening: static analysis, sanitizers + valgrind, bounded fuzzing"
bash tests/hardening.sh

step "all tests passed"
