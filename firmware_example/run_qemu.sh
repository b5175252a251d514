#!/usr/bin/env bash
# Build the aoa3d firmware example for Cortex-M4F and run it under QEMU
# (mps2-an386): first the flight-controller demo (main.c), then the golden
# vector check (golden.c).  Exit status: the golden run's, or the demo's if
# that failed (0 = everything passed).
#
#   bash firmware_example/run_qemu.sh
#
# Environment:
#   FW_BUILD_DIR  build directory (default: <repo>/build/firmware)
#   GOLDEN_DIR    golden files directory (default: <repo>/tests/golden)
#   QEMU_TIMEOUT  seconds per QEMU run (default 120)
#   CI=true       missing tools are an error (exit 1) instead of SKIPPED
set -u

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
build="${FW_BUILD_DIR:-$root/build/firmware}"
timeout_s="${QEMU_TIMEOUT:-120}"

missing=()
for tool in arm-none-eabi-gcc qemu-system-arm meson ninja python3 timeout; do
    command -v "$tool" >/dev/null 2>&1 || missing+=("$tool")
done
if [ "${#missing[@]}" -ne 0 ]; then
    if [ "${CI:-}" = "true" ]; then
        echo "ERROR: missing tools: ${missing[*]} (CI=true: this is a failure)"
        exit 1
    fi
    echo "SKIPPED: firmware example needs ${missing[*]} (not installed)"
    exit 0
fi

set -e
if [ ! -f "$build/build.ninja" ]; then
    meson setup --cross-file "$here/cross/cortex-m4f.ini" \
        -Dgolden_dir="${GOLDEN_DIR:-}" "$build" "$here"
else
    meson configure "$build" -Dgolden_dir="${GOLDEN_DIR:-}"
fi
ninja -C "$build"
set +e

# Semihosting output goes to QEMU's stderr; show it on stdout.
run() {
    local image="$1" rc
    echo "=== qemu-system-arm -M mps2-an386 $(basename "$image")"
    timeout "$timeout_s" qemu-system-arm -M mps2-an386 -nographic \
        -monitor none -serial none \
        -semihosting-config enable=on,target=native \
        -kernel "$image" 2>&1
    rc=$?
    if [ "$rc" -eq 124 ]; then
        echo "=== TIMEOUT after ${timeout_s}s (lock-up? fault without semihosting?)"
    fi
    echo "=== exit status $rc"
    return "$rc"
}

run "$build/aoa3d_example.elf"; rc_demo=$?
run "$build/aoa3d_golden.elf"; rc_golden=$?

if [ "$rc_golden" -ne 0 ]; then
    exit "$rc_golden"
fi
exit "$rc_demo"
