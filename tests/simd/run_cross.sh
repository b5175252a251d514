#!/usr/bin/env bash
# The SIMD batch path's differential test (tests/simd/simd_diff.c) on
# AArch64: cross-compiled (gcc-aarch64-linux-gnu, static) with the NEON
# kernels, run under qemu-user (qemu-aarch64).  ~1 min on 2 cores.
#
#   bash tests/simd/run_cross.sh [cases per form and precision, default 100000]
#
# A missing cross compiler or qemu-aarch64 is a skip with a message, except
# under CI=true (failure).
set -euo pipefail
cd "$(dirname "$0")/../.."
n=${1:-100000}
cc=aarch64-linux-gnu-gcc
if ! command -v "$cc" >/dev/null 2>&1 || ! command -v qemu-aarch64 >/dev/null 2>&1; then
  if [ "${CI:-}" = "true" ]; then
    echo "FAILED: $cc or qemu-aarch64 not found (apt: gcc-aarch64-linux-gnu qemu-user)"
    exit 1
  fi
  echo "SKIPPED: $cc or qemu-aarch64 not found"
  exit 0
fi
out=build/simd-aarch64
mkdir -p "$out"
flags=(-std=c99 -O2 -ffp-contract=off -fno-math-errno -Wall -Wextra -Werror
       -Iinclude -Icsrc -Ipyaoa/simd)
"$cc" "${flags[@]}" -DKERNEL_ISA=neon -c pyaoa/simd/kernels.c -o "$out/kernels.o"
if "$cc" -O2 -ffp-contract=off -S -o - -DKERNEL_ISA=neon "${flags[@]:3}" \
     pyaoa/simd/kernels.c | grep -Eq '^\s+f(n)?m(add|sub|la|ls)'; then
  echo "FAILED: fused multiply-add in the NEON kernels"
  exit 1
fi
"$cc" "${flags[@]}" -static -DAOA_SIMD_HAVE_NEON \
  tests/simd/simd_diff.c pyaoa/simd/dispatch.c "$out/kernels.o" \
  csrc/aoa_f32.c csrc/aoa_f64.c csrc/sincos.c csrc/status.c -lm \
  -o "$out/simd_diff"
qemu-aarch64 "$out/simd_diff" "$n"
