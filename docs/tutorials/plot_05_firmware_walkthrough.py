"""
A firmware walk-through: the C core in a Make project
=====================================================

What a flight-controller integration looks like, end to end, on the host:
a Makefile that includes the library's ``aoa3d.mk``, a C file that runs
the boot self-test, feeds bearings one at a time into a caller-owned
state and solves MSD-WLS, and a check that the C program printed the very
bits that :func:`pyaoa.msd_wls` computes.  The documentation build
compiles and runs this C code (with the host's ``cc`` and ``make``; where
``arm-none-eabi-gcc`` is installed it also compiles it for a Cortex-M4F
and prints the code size).
"""

import os
import shutil
import struct
import subprocess
import tempfile
from pathlib import Path

import numpy as np

import pyaoa


def checkout_root():
    """The source checkout this page is built from (it holds aoa3d.mk)."""
    here = Path(globals().get("__file__", os.getcwd())).resolve()
    for d in (here, *here.parents, Path.cwd(), *Path.cwd().parents):
        if (d / "aoa3d.mk").is_file() and (d / "include" / "aoa3d.h").is_file():
            return d
    raise SystemExit("run this from a source checkout of aoa3d")


ROOT = checkout_root()
work = Path(tempfile.mkdtemp(prefix="aoa3d-walkthrough-"))

# %%
# The firmware's own code
# -----------------------
# The state is a static struct the firmware owns (no heap); the capacity
# ``AOA_MAX_UAVS`` comes from ``aoa3d.mk``'s ``AOA3D_MAX_UAVS``.  The
# self-test runs once at boot: a build that does not compute the golden
# bits (a compiler flag, flush-to-zero) must not arm.  Every call returns
# a status; ``aoa_add_f32`` rejects a bad bearing and leaves the state
# unchanged.
C_SOURCE = r"""
#include <stdio.h>
#include <string.h>
#include "aoa3d.h"

static aoa_state_f32 est;           /* the estimate's state: static memory */

static void print_bits(const char *name, const float *v, int n)
{
    printf("%s", name);
    for (int i = 0; i < n; ++i) {
        unsigned u;
        memcpy(&u, &v[i], sizeof u);
        printf(" %08x", u);
    }
    printf("\n");
}

int main(void)
{
    static const float pos[4][3] = {{500.f, 0.f, 100.f}, {0.f, 400.f, 150.f},
                                    {-300.f, -200.f, 80.f}, {200.f, -400.f, 120.f}};
    static const float az[4] = {-0.0398f, 1.5981f, -2.5254f, -1.1450f};
    static const float el[4] = {0.1923f, 0.3634f, 0.1958f, 0.2435f};
    const float sigma[2] = {0.003f, 0.003f}; /* rad */
    aoa_msd_wls_result_f32 fix;
    aoa_status st = aoa_selftest_f32(&est, NULL);   /* at boot */
    if (st != AOA_OK) {
        printf("self-test: %s: do not arm\n", aoa_status_name(st));
        return 1;
    }
    aoa_reset_f32(&est);                             /* a new round */
    for (int i = 0; i < 4; ++i) {                    /* as bearings arrive */
        st = aoa_add_f32(&est, pos[i], az[i], el[i]);
        if (st != AOA_OK) printf("bearing %d rejected: %s\n", i, aoa_status_name(st));
    }
    st = aoa_solve_msd_wls_f32(&est, 1u, sigma, &fix);
    printf("status %s\n", aoa_status_name(st));
    print_bits("position", fix.position, 3);
    print_bits("covariance", fix.covariance, 6);
    return st == AOA_OK ? 0 : 1;
}
"""
(work / "main.c").write_text(C_SOURCE)

# %%
# The Makefile
# ------------
# ``aoa3d.mk`` gives the sources, the include path, the capacity define,
# the two flags the core needs (``-ffp-contract=off -fno-math-errno``,
# after the project's own) and ``-lm``.  A flight stack's Makefile does
# the same with its own compiler and CPU flags.
MAKEFILE = f"""\
AOA3D_MAX_UAVS := 32
include {ROOT}/aoa3d.mk
CFLAGS ?= -std=c99 -O2 -Wall -Wextra -Werror
OBJS := main.o $(notdir $(AOA3D_SRCS:.c=.o))
vpath %.c $(sort $(dir $(AOA3D_SRCS)))
walk: $(OBJS)
\t$(CC) -o $@ $^ $(AOA3D_LDLIBS)
%.o: %.c
\t$(CC) $(CFLAGS) $(AOA3D_CFLAGS) $(AOA3D_INCLUDES) $(AOA3D_DEFINES) -c $< -o $@
"""
(work / "Makefile").write_text(MAKEFILE)
build = subprocess.run(["make", "-s", "-C", str(work), "walk"], capture_output=True, text=True)
print(build.stdout + build.stderr or "built with no warning")
assert build.returncode == 0
run = subprocess.run([str(work / "walk")], capture_output=True, text=True)
print(run.stdout)
assert run.returncode == 0

# %%
# The same bits in Python
# -----------------------
# The C program printed its floats as bit patterns; pyaoa, given the same
# float32 inputs, runs the same core, and the NumPy reference repeats its
# arithmetic operation for operation.
pos = np.array([[500, 0, 100], [0, 400, 150], [-300, -200, 80], [200, -400, 120]], np.float32)
az = np.array([-0.0398, 1.5981, -2.5254, -1.1450], np.float32)
el = np.array([0.1923, 0.3634, 0.1958, 0.2435], np.float32)
fix = pyaoa.msd_wls(pos, az, el, sigma=0.003)
ref = pyaoa.reference.msd_wls(pos, az, el, sigma=0.003)


def bits(v):
    return " ".join(f"{struct.unpack('<I', struct.pack('<f', x))[0]:08x}" for x in v)


upper = fix.covariance[np.triu_indices(3)]      # xx xy xz yy yz zz, as C stores it
lines = dict(line.split(" ", 1) for line in run.stdout.splitlines())
print("C      position", lines["position"])
print("pyaoa  position", bits(fix.position))
print("ref    position", bits(ref.position))
assert lines["position"] == bits(fix.position) == bits(ref.position)
assert lines["covariance"] == bits(upper)
print("every bit equal:", True, "; the fix:", fix.position, "(the bearings were made "
      "for an emitter at (10, 20, 5), each off by about 1 mrad)")

# %%
# For the flight controller
# -------------------------
# The same C file, compiled for a Cortex-M4F with the flags a PX4 or
# ArduPilot board uses for its CPU; the size of the code this adds is what
# the firmware report measures in detail (with the cycles per call).
if shutil.which("arm-none-eabi-gcc"):
    cross = ["arm-none-eabi-gcc", "-std=c99", "-O2", "-mcpu=cortex-m4", "-mthumb",
             "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard", "-ffunction-sections",
             "-ffp-contract=off", "-fno-math-errno", f"-I{ROOT}/include",
             "-DAOA_MAX_UAVS=32", "-c", str(ROOT / "csrc" / "aoa_f32.c"),
             "-o", str(work / "aoa_f32_m4.o")]
    subprocess.run(cross, check=True)
    size = subprocess.run(["arm-none-eabi-size", str(work / "aoa_f32_m4.o")],
                          capture_output=True, text=True, check=True).stdout
    print(" ".join(cross[:9]), "...")
    print(size)
else:
    print("arm-none-eabi-gcc is not installed here: the Cortex-M4F step is skipped")
shutil.rmtree(work)
