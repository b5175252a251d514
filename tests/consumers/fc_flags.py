#!/usr/bin/env python3
"""The flight-controller flag sets on their real CPUs: the golden vectors
under QEMU, built the way PX4, ArduPilot, Betaflight and INAV build C.

    python3 tests/consumers/fc_flags.py             # every set, both routes,
                                                    # gcc and clang (the long form)
    python3 tests/consumers/fc_flags.py --quick     # the bounded form run_all.sh runs
    python3 tests/consumers/fc_flags.py --doc       # long form + rewrite docs/FLAG_MATRIX.md
    python3 tests/consumers/fc_flags.py --ftz       # only the flush-to-zero run (M4F)
    python3 tests/consumers/fc_flags.py --self-test # planted verdicts: the matrix can fail
    python3 tests/consumers/fc_flags.py --host-flags NAME   # a set's flags less
                                                    # the target options (flag_matrix.sh)

The one place that holds the sets (SETS below): each set's C flags as the
upstream build files give them, in their order, with the repository, the
files and the commit they were read from.  tests/consumers/flag_matrix.sh
takes its PX4, ArduPilot and INAV sets from here (--host-flags).

For every set x {arm-none-eabi-gcc, clang --target=arm-none-eabi} x route:
  copy   the core's five .c files compiled with the set's flags and nothing
         else (a team that copies csrc/ and include/ into its tree); only
         -I include and, where the project needs one, the documented define
         (the row names it: Betaflight's -DAOA_UNDO_FAST_MATH)
  mk     the project's build route: aoa3d.mk included by a Makefile
         (tests/consumers/fc_flags.mk) that compiles $(AOA3D_SRCS) with the
         set's flags, then $(AOA3D_INCLUDES) $(AOA3D_DEFINES) $(AOA3D_CFLAGS)
         as aoa3d.mk says ("after your own flags"); for Betaflight the
         optimisation flags come after them, as its compile rule puts them
  cmake  (GCC, the Cortex-M4 sets) the M4F image consumer
         (tests/consumers/cmake_m4f_image, add_subdirectory) under
         cmake/arm-none-eabi-cortex-m4f.cmake with the set's flags as the
         project-wide CMAKE_C_FLAGS (less --specs=..., link options the
         toolchain file gives) and no build type; the image is linked by
         CMake
the golden image (firmware_example/golden.c and its board code, compiled
with the set's CPU options, -O2 -w: not under test) is linked with
arm-none-eabi-gcc (-nostartfiles, the set's link flags: Betaflight's LTO
-Ofast link) and run on the set's QEMU machine (Cortex-M4: mps2-an386,
Cortex-M7: mps2-an500; an fpv5-sp-d16 build runs there too).  Each row:
REPRODUCED, STOPPED BY #error (only #error directives of csrc/ or
include/), SILENT DIFFERENCE (it built and ran, golden cases differ) or
FOREIGN FAILURE (anything else); and the warnings the core's files
produced under the project's own warning flags (diagnostics located in
csrc/ or include/; under -Werror they are errors and the row is a
FOREIGN FAILURE).  clang rows: the upstream projects build these boards
with GCC only, so clang gets the set less GCC-only options (GCC_ONLY)
plus -Wno-unknown-warning-option -Wno-ignored-optimization-argument
-Qunused-arguments (PX4's own clang branch adds the first and the last)
and newlib's headers (-isystem, as run_matrix.py --clang-arm).

Then the flush-to-zero run: the golden image for the M4F with FPSCR.FZ
set at the start of main (golden.c -DGOLDEN_FLUSH_TO_ZERO), the core at
-O2: how many golden cases reproduce, and whether aoa_selftest_f32 returns
AOA_ERR_SELFTEST (it must: a firmware refuses to arm).

Exit status 0 when no row is a SILENT DIFFERENCE or a FOREIGN FAILURE, no
row produced a warning, every row ends as the set expects, and the FTZ run
is caught by the self-test; 1 otherwise; a missing tool SKIPs (a failure
under CI=true).  Build trees: build/fc-flags/ (FC_FLAGS_BUILD overrides).
"""

import argparse
import concurrent.futures
import os
import re
import shlex
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FW = os.path.join(ROOT, "firmware_example")
BUILD = os.environ.get("FC_FLAGS_BUILD", os.path.join(ROOT, "build", "fc-flags"))
DOC = os.path.join(ROOT, "docs", "FLAG_MATRIX.md")
CORE = ("aoa_f32", "aoa_f64", "sincos", "status", "selftest")
HARNESS = ("golden", "print", "startup", "semihost")
TOOLS = ["arm-none-eabi-gcc", "qemu-system-arm", "make"]
RUN_TIMEOUT = 300

sys.path.insert(0, FW)
import run_matrix as rm  # noqa: E402  (qemu_cmd, core_error_directive)

# ----------------------------------------------------------------------
# where each set came from

PX4 = ("PX4/PX4-Autopilot", "b646f9bfbc5e7a0c4cc32b2a3ae2693391955ef5")
PX4_OLD = ("PX4/PX4-Autopilot", "014b89c74117e57138c8a77c573496e9e2337692")
APM = ("ArduPilot/ardupilot", "1a0541bddf723ccb8732d5b2ee0bd197cae2bf5b")
BF = ("betaflight/betaflight", "301d01abc40c2b4cde45a07d86a9c102948ad1f2")
INAV = ("iNavFlight/inav", "2a97212b10aaf279f9636390ab967f832047ba84")

# the CPU options each upstream file gives, and the QEMU board that runs them
CPU = {
    "m4": ["-mcpu=cortex-m4", "-mthumb", "-march=armv7e-m", "-mfpu=fpv4-sp-d16",
           "-mfloat-abi=hard"],
    "m7dp": ["-mcpu=cortex-m7", "-mthumb", "-mfpu=fpv5-d16", "-mfloat-abi=hard"],
    "m7sp": ["-mcpu=cortex-m7", "-mthumb", "-mfpu=fpv5-sp-d16", "-mfloat-abi=hard"],
}
MACHINE = {"m4": "mps2-an386", "m7dp": "mps2-an500", "m7sp": "mps2-an500"}
CPU_LABEL = {"m4": "Cortex-M4 fpv4-sp-d16", "m7dp": "Cortex-M7 fpv5-d16",
             "m7sp": "Cortex-M7 fpv5-sp-d16"}

# px4_add_common_flags(): the common options, then the GCC branch, then
# the C-only ones, less -include visibility.h (a PX4 header) and the colour
# flags; NuttX builds C as CMAKE_C_STANDARD 11 with extensions (gnu11)
_PX4_COMMON = """-g -fdata-sections -ffunction-sections -fomit-frame-pointer
 -fmerge-all-constants -fno-signed-zeros -fno-trapping-math -freciprocal-math
 -fno-math-errno -fno-strict-aliasing -fvisibility=hidden -Wall -Wextra -Werror
 -Warray-bounds -Wcast-align -Wdisabled-optimization -Wdouble-promotion
 -Wfatal-errors -Wfloat-equal -Wformat-security -Winit-self -Wlogical-op
 -Wpointer-arith -Wshadow -Wuninitialized -Wunknown-pragmas -Wunused-variable
 -Wno-missing-field-initializers -Wno-missing-include-dirs -Wno-unused-parameter
 -fno-builtin-printf -fno-strength-reduce -Wformat=1 -Wunused-but-set-variable
 -Wno-format-truncation -fno-common -Wbad-function-cast -Wnested-externs
 -Wstrict-prototypes""".split()
# the set before PX4 replaced -funsafe-math-optimizations by its subset
_PX4_OLD = [f for f in _PX4_COMMON if f not in (
    "-fmerge-all-constants", "-fno-signed-zeros", "-fno-trapping-math",
    "-freciprocal-math")]
_PX4_OLD.insert(_PX4_OLD.index("-fno-math-errno"), "-funsafe-math-optimizations")
_PX4_FILES = ("cmake/px4_add_common_flags.cmake (the commit named); "
              "platforms/nuttx/cmake/Platform/Generic-arm-none-eabi-gcc-cortex-m7.cmake @ "
              "0f6869e0f5bb (fpv5-d16 with CONFIG_ARCH_DPFPU: FMU-v5), ...-cortex-m4.cmake "
              "@ 59d756d5b029; CMakeLists.txt (CMAKE_BUILD_TYPE MinSizeRel when unset: "
              "-Os -DNDEBUG; a stored version)")

# Board.configure_env (every board's CFLAGS) then chibios.configure_env
# (boards.py), -std=c11 last; CPU_FLAGS from the MCU file through
# chibios_hwdef.py (+ -DARM_MATH_CM4/7; -u_printf_float is a link option);
# --Werror adds ERRORS (else chibios adds the -Wno-error= list)
_APM_BOARD = """-ffunction-sections -fdata-sections -fsigned-char -Wall -Wextra
 -Werror=format -Wpointer-arith -Wcast-align -Wno-missing-field-initializers
 -Wno-unused-parameter -Wno-redundant-decls -Wno-unknown-pragmas -Wno-trigraphs
 -Werror=shadow -Werror=return-type -Werror=unused-result -Werror=unused-variable
 -Werror=narrowing -Werror=attributes -Werror=overflow -Werror=parentheses
 -Werror=format-extra-args -Werror=ignored-qualifiers -Werror=undef
 -DARDUPILOT_BUILD -Wno-format-contains-nul""".split()
_APM_CHIBIOS = """-Wlogical-op -Wframe-larger-than=1300 -fsingle-precision-constant
 -Wno-attributes -fno-exceptions -Wall -Wextra -Wno-sign-compare -Wfloat-equal
 -Wpointer-arith -Wmissing-declarations -Wno-unused-parameter -Werror=array-bounds
 -Wfatal-errors -Werror=uninitialized -Werror=init-self
 -Werror=unused-but-set-variable -Wno-missing-field-initializers -Wno-trigraphs
 -fno-strict-aliasing -fomit-frame-pointer -falign-functions=16 -ffunction-sections
 -fdata-sections -fno-strength-reduce -fno-builtin-printf -fno-builtin-fprintf
 -fno-builtin-vprintf -fno-builtin-vfprintf -fno-builtin-puts -mno-thumb-interwork
 -mthumb --specs=nano.specs --specs=nosys.specs -D__USE_CMSIS
 -Werror=deprecated-declarations -DNDEBUG=1""".split()
_APM_WERROR = ["-Werror", "-Werror=missing-declarations", "-Werror=float-equal",
               "-Werror=undef"]
_APM_NO_WERROR = ["-Wno-error=double-promotion", "-Wno-error=missing-declarations",
                  "-Wno-error=float-equal", "-Wno-error=cpp"]
_APM_FILES = ("Tools/ardupilotwaf/boards.py (Board.configure_env, chibios.configure_env); "
              "libraries/AP_HAL_ChibiOS/hwdef/scripts/chibios_hwdef.py (a stored version; "
              "CPU_FLAGS: the MCU file's, default cortex-m4 fpv4-sp-d16); -Os: the "
              "ChibiOS builds' optimisation level (issue 23's reading; not re-read here)")


def _apm(cpu, cortex, werror):
    flags = _APM_BOARD + CPU[cpu][:1] + [f for f in CPU[cpu] if f.startswith("-mf")] + \
        [f"-DARM_MATH_{cortex}"] + _APM_CHIBIOS
    flags += _APM_WERROR if werror else _APM_NO_WERROR
    return flags + ["-std=c11", "-Os"]


# Makefile: CFLAGS = ARCH_FLAGS ... -std=gnu17 -Wall -Wextra -Werror
# -Wunsafe-loop-optimizations -Wdouble-promotion -Wold-style-definition
# -ffunction-sections -fdata-sections -fno-common -D_GNU_SOURCE ... -pipe;
# the compile rule: $(CFLAGS) $(SRC_CFLAGS_<file>) $(CC_DEFAULT_OPTIMISATION)
_BF_CFLAGS = """-std=gnu17 -Wall -Wextra -Werror -Wunsafe-loop-optimizations
 -Wdouble-promotion -Wold-style-definition -ffunction-sections -fdata-sections
 -fno-common -D_GNU_SOURCE -pipe""".split()
_BF_BASE = "-flto=auto -fuse-linker-plugin -ffast-math -fmerge-all-constants".split()
_BF_LINK = ["-lm", "-nostartfiles", "--specs=nano.specs", "-lc", "-lnosys"]
_BF_FILES = ("Makefile (CFLAGS, OPTIMISATION_BASE, OPTIMISE_DEFAULT -O2, LTO_FLAGS "
             "-Ofast, LD_FLAGS, compile_file); src/platform/STM32/mk/STM32{F4,F7,H7}.mk "
             "(ARCH_FLAGS; H7: OPTIMISE_DEFAULT -Os, LTO_FLAGS at -Os)")


def _bf(cpu, opt, lto_opt):
    arch = [f for f in CPU[cpu] if f != "-march=armv7e-m"] if cpu != "m4" else CPU["m4"]
    return {"cflags": arch + _BF_CFLAGS, "tail": _BF_BASE + [opt],
            "link": _BF_LINK + _BF_BASE + [lto_opt]}


# CMakeLists.txt (C99 with extensions: gnu99), cmake/arm-none-eabi.cmake
# (RelWithDebInfo: -ggdb3 -DNDEBUG), cmake/main.cmake (MAIN_COMPILE_OPTIONS),
# cmake/stm32.cmake (STM32_COMPILE_OPTIONS, WARNINGS_AS_ERRORS: -Werror),
# cmake/cortex-m4f.cmake / cortex-m7.cmake (COMMON_OPTIONS), cmake/stm32f4.cmake
# / stm32f7.cmake (OPTIMIZATION: -O2; F7 flash <= 512K: -Os)
_INAV = """-std=gnu99 -ggdb3 -DNDEBUG -Wall -Wextra -Wunsafe-loop-optimizations
 -Wstrict-prototypes -Werror=switch -ffunction-sections -fdata-sections
 -fno-common -Werror -O2""".split()
_INAV_FILES = ("cmake/cortex-m4f.cmake (the commit named), cmake/cortex-m7.cmake @ "
               "1275317665d7 (fpv5-sp-d16), cmake/stm32f7.cmake @ 065a75b72f31 (-O2 above "
               "512K flash, else -Os); the rest (CMakeLists.txt gnu99, arm-none-eabi.cmake "
               "RelWithDebInfo, main.cmake, stm32.cmake WARNINGS_AS_ERRORS, stm32f4.cmake "
               "-O2): flag_matrix.sh's earlier reading of master (INAV 9.0.1), not re-read")


def _set(name, project, cpu, cflags, origin, files, expect="reproduce", tail=(),
         link=(), define=(), quick=False):
    return {"name": name, "project": project, "cpu": cpu, "cflags": list(cflags),
            "tail": list(tail), "link": list(link), "define": list(define),
            "repo": origin[0], "commit": origin[1], "files": files, "expect": expect,
            "quick": quick}


SETS = [
    _set("px4-fmu-v5", "PX4 main, FMU-v5 (STM32F765)", "m7dp",
         CPU["m7dp"] + _PX4_COMMON + ["-std=gnu11", "-Os", "-DNDEBUG"],
         PX4, _PX4_FILES, quick=True),
    _set("px4-fmu-v4", "PX4 main, FMU-v4 (STM32F427)", "m4",
         CPU["m4"] + _PX4_COMMON + ["-std=gnu11", "-Os", "-DNDEBUG"], PX4, _PX4_FILES),
    _set("px4-old-fmu-v4", "PX4 before the fp subset (-funsafe-math-optimizations)", "m4",
         CPU["m4"] + _PX4_OLD + ["-std=gnu11", "-Os", "-DNDEBUG"], PX4_OLD,
         "cmake/px4_add_common_flags.cmake (its older revision); as px4-fmu-v4 otherwise"),
    _set("ardupilot-f4", "ArduPilot ChibiOS, STM32F4 board (CubeBlack-class)", "m4",
         _apm("m4", "CM4", False), APM, _APM_FILES),
    _set("ardupilot-f7-werror", "ArduPilot ChibiOS, STM32F7 board, --Werror", "m7dp",
         _apm("m7dp", "CM7", True), APM, _APM_FILES),
    _set("ardupilot-h7-werror", "ArduPilot ChibiOS, STM32H7 board, --Werror", "m7dp",
         _apm("m7dp", "CM7", True), APM, _APM_FILES, quick=True),
    _set("betaflight-f4", "Betaflight, STM32F4", "m4", define=["-DAOA_UNDO_FAST_MATH"],
         origin=BF, files=_BF_FILES, quick=True, **_bf("m4", "-O2", "-Ofast")),
    _set("betaflight-f7", "Betaflight, STM32F7", "m7sp", define=["-DAOA_UNDO_FAST_MATH"],
         origin=BF, files=_BF_FILES, **_bf("m7sp", "-O2", "-Ofast")),
    _set("betaflight-h7", "Betaflight, STM32H7 (H743)", "m7sp",
         define=["-DAOA_UNDO_FAST_MATH"], origin=BF, files=_BF_FILES,
         **_bf("m7sp", "-Os", "-Os")),
    _set("inav-f4", "INAV, STM32F4", "m4", CPU["m4"] + ["-fsingle-precision-constant",
         "-Wdouble-promotion"] + _INAV, INAV, _INAV_FILES, quick=True),
    _set("inav-f7", "INAV, STM32F7 (F745/F765)", "m7sp", CPU["m7sp"] +
         ["-fsingle-precision-constant", "-Wdouble-promotion"] + _INAV, INAV, _INAV_FILES),
]
BY_NAME = {s["name"]: s for s in SETS}

# what clang does not take, or the upstream clang branches drop
GCC_ONLY = {"-mno-thumb-interwork", "-flto=auto", "-fuse-linker-plugin",
            "--specs=nano.specs", "--specs=nosys.specs", "-march=armv7e-m"}
CLANG_ADD = ["-Wno-unknown-warning-option", "-Wno-ignored-optimization-argument",
             "-Qunused-arguments"]
COMPILERS = ("gcc", "clang")
ROUTES = ("copy", "mk", "cmake")


def routes(s, compiler):
    """copy and mk everywhere; cmake (the M4F toolchain file,
    cmake/arm-none-eabi-cortex-m4f.cmake, with the set as CMAKE_C_FLAGS)
    for GCC on the Cortex-M4 sets: the toolchain file is the M4F's."""
    return ("copy", "mk") + (("cmake",) if compiler == "gcc" and s["cpu"] == "m4" else ())


def expected(s, compiler):
    """What the row must end as: GCC reproduces every set (Betaflight with
    its define); clang stops at the #error where -ffast-math is on (the
    define opens it to GCC only)."""
    if compiler == "clang" and "-ffast-math" in s["tail"] + s["cflags"]:
        return "STOPPED BY #error"
    return "REPRODUCED"


def host_flags(s):
    """The set's flags less its target options (-m..., --specs), for the
    host flag matrix (tests/consumers/flag_matrix.sh)."""
    return [f for f in s["cflags"] + s["tail"]
            if not f.startswith(("-m", "--specs", "-DARM_MATH"))]


# ----------------------------------------------------------------------
# building and running


def log(msg):
    print(f"fc_flags: {msg}", file=sys.stderr, flush=True)


def run(cmd, **kw):
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=RUN_TIMEOUT, **kw)
    except subprocess.TimeoutExpired:
        return 124, "timeout"
    return p.returncode, p.stdout + p.stderr


def newlib_include():
    rc, libc = run(["arm-none-eabi-gcc", "-print-file-name=libc.a"])
    inc = os.path.join(os.path.dirname(os.path.dirname(os.path.realpath(libc.strip()))),
                       "include")
    return inc if rc == 0 and os.path.isdir(inc) else None


DIAG = re.compile(r"^(.+?):(\d+):\d+: (warning|error): (.*)$")


def core_warnings(log_text):
    """Diagnostics of a warning option ([-W...]) located in csrc/ or include/."""
    found = []
    for line in log_text.splitlines():
        m = DIAG.match(line)
        if not m or not re.search(r"\[-W[^\]]*\]$", m.group(4)):
            continue
        path = os.path.realpath(m.group(1))
        if any(path.startswith(os.path.join(ROOT, d) + os.sep) for d in ("csrc", "include")):
            found.append(os.path.relpath(path, ROOT) + ":" + m.group(2) + ": " + m.group(4))
    return found


def compiler_cmd(s, compiler):
    if compiler == "gcc":
        return ["arm-none-eabi-gcc"], s["cflags"], s["tail"]
    inc = newlib_include()
    drop = lambda fl: [f for f in fl if f not in GCC_ONLY]  # noqa: E731
    return (["clang", "--target=arm-none-eabi", "-isystem", inc or "/nonexistent"],
            drop(s["cflags"]) + CLANG_ADD, drop(s["tail"]))


_HARNESS_LOCK = {}


def harness(s, variant=""):
    """The golden runner and board code for a set's CPU (gcc, -O2 -w)."""
    key = (s["cpu"], variant)
    if key in _HARNESS_LOCK:
        return _HARNESS_LOCK[key]
    hdir = os.path.join(BUILD, "harness", s["cpu"] + variant)
    shutil.rmtree(hdir, ignore_errors=True)
    os.makedirs(hdir)
    golden_dir = os.path.join(BUILD, "selftest-golden") if variant == "tampered" else \
        os.path.join(ROOT, "tests", "golden")
    rc, out = run([sys.executable, os.path.join(ROOT, "tests", "golden", "gen_c_header.py"),
                   "--max-m", "256", "--dir", golden_dir,
                   "-o", os.path.join(hdir, "golden_data.h")])
    if rc != 0:
        raise RuntimeError("gen_c_header.py: " + out)
    objs = []
    for src in HARNESS:
        obj = os.path.join(hdir, src + ".o")
        rc, out = run(["arm-none-eabi-gcc"] + CPU[s["cpu"]] + ["-O2", "-w", "-std=gnu11"] +
                      (["-DGOLDEN_FLUSH_TO_ZERO"] if variant == "ftz" else []) +
                      ["-I" + os.path.join(ROOT, "include"), "-I" + hdir,
                       "-I" + os.path.join(ROOT, "tests", "golden"), "-I" + FW,
                       "-c", os.path.join(FW, src + ".c"), "-o", obj])
        if rc != 0:
            raise RuntimeError(f"harness {src}.c: {out[-1500:]}")
        objs.append(obj)
    _HARNESS_LOCK[key] = objs
    return objs


def build_core(s, compiler, route, bdir):
    """Objects of the core, or (None, log)."""
    cc, cflags, tail = compiler_cmd(s, compiler)
    inc = ["-I" + os.path.join(ROOT, "include")]
    if route == "copy":
        logs, objs, ok = [], [], True
        for src in CORE:
            obj = os.path.join(bdir, src + ".o")
            cmd = cc + cflags + s["define"] + inc + tail + \
                ["-c", os.path.join(ROOT, "csrc", src + ".c"), "-o", obj]
            rc, out = run(cmd)
            logs.append("$ " + shlex.join(cmd) + "\n" + out)
            ok &= rc == 0
            objs.append(obj)
        return (objs if ok else None), "\n".join(logs)
    if route == "cmake":
        return build_cmake_core(s, bdir)
    rc, out = run(["make", "-k", "-j2", "--output-sync=target", "-f", os.path.join(HERE, "fc_flags.mk"),
                   "AOA3D_ROOT=" + ROOT, "OUT=" + bdir, "CC=" + shlex.join(cc),
                   "SET_CFLAGS=" + shlex.join(cflags + s["define"]),
                   "SET_TAIL=" + shlex.join(tail)])
    objs = [os.path.join(bdir, src + ".o") for src in CORE]
    return (objs if rc == 0 else None), out


def build_cmake_core(s, bdir):
    """The cmake route: tests/consumers/cmake_m4f_image (add_subdirectory on
    the repository) under the M4F toolchain file with the set's flags as the
    project-wide CMAKE_C_FLAGS (no build type: the set holds its -O); the
    core library first (its log judges the core), then the image, whose
    ELF comes back as the one 'object' (link_and_run runs it as is)."""
    # --specs=... are link options (ArduPilot's CFLAGS carry them): CMake
    # passes CMAKE_C_FLAGS to the link too, where the toolchain file's
    # nano/nosys specs already stand and a second nano.specs is an error
    flags = " ".join(f for f in s["cflags"] + s["define"] + s["tail"]
                     if not f.startswith("--specs="))
    b = os.path.join(bdir, "cmake")
    rc, out = run(["cmake", "-S", os.path.join(HERE, "cmake_m4f_image"), "-B", b,
                   "-DCMAKE_TOOLCHAIN_FILE=" + os.path.join(ROOT, "cmake",
                                                            "arm-none-eabi-cortex-m4f.cmake"),
                   "-DCMAKE_BUILD_TYPE=", "-DCMAKE_C_FLAGS=" + flags,
                   "-DAOA3D_RUNNER_NO_WARNINGS=ON", "-DCMAKE_VERBOSE_MAKEFILE=ON"])
    if rc != 0:
        return None, "cmake configure failed:\n" + out
    rc, core = run(["cmake", "--build", b, "--target", "aoa3d", "-j2"])
    if rc != 0:
        return None, core
    rc, img = run(["cmake", "--build", b, "--target", "golden_image", "-j2"])
    if rc != 0:
        return None, core + "\nimage build failed (not the core):\n" + img
    return [os.path.join(b, "golden_image.elf")], core


def link_and_run(s, objs, bdir, variant=""):
    if len(objs) == 1 and objs[0].endswith(".elf"):  # the cmake route's image
        rc, out = run(rm.qemu_cmd(MACHINE[s["cpu"]], objs[0]))
        with open(os.path.join(bdir, "qemu.log"), "w", encoding="utf-8") as f:
            f.write(out)
        return rc, out
    elf = os.path.join(bdir, "golden.elf")
    link = s["link"] or ["-lm"]
    rc, out = run(["arm-none-eabi-gcc"] + CPU[s["cpu"]] +
                  ["-nostartfiles", "-T" + os.path.join(FW, "mps2_an386.ld"), "-L" + FW,
                   "-Wl,--gc-sections", "-Wl,-Map=" + os.path.join(bdir, "golden.map")] +
                  objs + harness(s, variant) + link + ["-o", elf])
    if rc != 0:
        return None, "link: " + out[-1500:]
    rc, out = run(rm.qemu_cmd(MACHINE[s["cpu"]], elf))
    with open(os.path.join(bdir, "qemu.log"), "w", encoding="utf-8") as f:
        f.write(out)
    return rc, out


def golden_counts(out):
    m = re.findall(r"^golden: (\d+) passed, (\d+) failed", out, re.M)
    return (int(m[-1][0]), int(m[-1][1])) if m else None


def row(s, compiler, route, variant=""):
    name = f"{s['name']} {compiler} {route}"
    bdir = os.path.join(BUILD, s["name"], compiler, route)
    shutil.rmtree(bdir, ignore_errors=True)
    os.makedirs(bdir)
    lack = [t for t in TOOLS + (["clang"] if compiler == "clang" else []) +
            (["cmake"] if route == "cmake" else []) if not shutil.which(t)]
    base = {"set": s, "compiler": compiler, "route": route, "warnings": [], "golden": "-"}
    if lack:
        ci = os.environ.get("CI") == "true"
        return dict(base, result=("FOREIGN FAILURE" if ci else "SKIPPED"),
                    detail="missing " + ", ".join(lack), ok=not ci)
    objs, blog = build_core(s, compiler, route, bdir)
    with open(os.path.join(bdir, "core.log"), "w", encoding="utf-8") as f:
        f.write(blog)
    base["warnings"] = core_warnings(blog)
    if objs is None:
        where = rm.core_error_directive(blog.replace("\n$ ", "\n"))
        if where:
            result, detail = "STOPPED BY #error", where
        else:
            first = next((l for l in blog.splitlines() if DIAG.match(l) and " error: " in l),
                         blog.strip().splitlines()[-1] if blog.strip() else "no output")
            result, detail = "FOREIGN FAILURE", first.replace(ROOT + "/", "")
    else:
        rc, out = link_and_run(s, objs, bdir, variant)
        counts = golden_counts(out) if rc is not None else None
        if rc is None:
            result, detail = "FOREIGN FAILURE", out
        elif counts is None or counts[0] == 0:
            result, detail = "FOREIGN FAILURE", f"no golden verdict (exit {rc})"
        else:
            base["golden"] = f"{counts[0]}/{sum(counts)}"
            selftest = re.search(r"^golden: self-test f32 (\S+).*?, f64 (\S+)", out, re.M)
            if rc == 0 and counts[1] == 0:
                result, detail = "REPRODUCED", ""
            else:
                result = "SILENT DIFFERENCE"
                detail = f"exit {rc}" + (f", self-test {selftest.group(1)} / "
                                         f"{selftest.group(2)}" if selftest else "")
    want_w = s.get("want_warnings", "none")  # "none" or "some"
    ok = result == s.get("want", expected(s, compiler)) and \
        (len(base["warnings"]) > 0) == (want_w == "some")
    log(f"{name}: {result} {detail} ({len(base['warnings'])} warnings)")
    return dict(base, result=result, detail=detail, ok=ok)


def ftz_run():
    """The M4F golden image with FPSCR.FZ set (core: gcc -O2, the cross
    files' flags)."""
    s = _set("ftz-m4f", "flush-to-zero", "m4", CPU["m4"] + ["-std=c99", "-O2",
             "-ffp-contract=off", "-fno-math-errno"], ("-", "-"), "-")
    bdir = os.path.join(BUILD, "ftz")
    shutil.rmtree(bdir, ignore_errors=True)
    os.makedirs(bdir)
    if [t for t in TOOLS if not shutil.which(t)]:
        return {"ok": os.environ.get("CI") != "true", "text": "SKIPPED (tools missing)"}
    objs, blog = build_core(s, "gcc", "copy", bdir)
    if objs is None:
        return {"ok": False, "text": "core build failed: " + blog[-500:]}
    rc, out = link_and_run(s, objs, bdir, variant="ftz")
    counts = golden_counts(out or "")
    st = re.search(r"^golden: self-test f32 (\S+).*?, f64 (\S+)", out or "", re.M)
    fz = "golden: FPSCR.FZ set" in (out or "")
    if not (counts and st and fz):
        return {"ok": False, "text": f"no verdict (exit {rc}): {(out or '')[-300:]}"}
    failed = list(dict.fromkeys(re.findall(r"^MISMATCH (\S+)", out, re.M)))
    f32_fail = sum(1 for c in failed if "_f32_" in c)
    caught = st.group(1) == "AOA_ERR_SELFTEST"
    text = (f"Cortex-M4F (mps2-an386), FPSCR.FZ = 1: {counts[0]} of {sum(counts)} golden "
            f"cases reproduce ({counts[1]} differ: {f32_fail} float32, "
            f"{counts[1] - f32_fail} float64); aoa_selftest_f32: {st.group(1)}"
            f" ({'caught' if caught else 'MISSED'}), aoa_selftest_f64: {st.group(2)}")
    log(text)
    return {"ok": caught and counts[1] > 0 and st.group(2) == "AOA_OK", "text": text,
            "failed": failed}


def self_test():
    """One planted set per verdict (and one with warnings), each of which
    must be classified as planted: the matrix can fail."""
    plain_m4 = CPU["m4"] + ["-std=c99", "-O2"]
    golden = os.path.join(BUILD, "selftest-golden")
    shutil.rmtree(golden, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "tests", "golden"), golden)
    path = os.path.join(golden, "msd_ls_f32.txt")
    with open(path, encoding="utf-8") as f:
        text = f.read()
    m = re.search(r"^position 0x([0-9a-f]{8})", text, re.M)
    flipped = f"{int(m.group(1), 16) ^ 1:08x}"
    with open(path, "w", encoding="utf-8") as f:
        f.write(text[:m.start(1)] + flipped + text[m.end(1):])
    planted = [
        (dict(_set("selftest-reproduced", "-", "m4", plain_m4, ("-", "-"), "-"),
              want="REPRODUCED"), ""),
        (dict(_set("selftest-warnings", "-", "m4", plain_m4 + ["-Wpadded"], ("-", "-"),
                   "-"), want="REPRODUCED", want_warnings="some"), ""),
        (dict(_set("selftest-error", "-", "m4", plain_m4 + ["-ffast-math"], ("-", "-"),
                   "-"), want="STOPPED BY #error"), ""),
        (dict(_set("selftest-foreign", "-", "m4", plain_m4 + ["-fno-such-flag-aoa3d"],
                   ("-", "-"), "-"), want="FOREIGN FAILURE"), ""),
        (dict(_set("selftest-silent", "-", "m4", plain_m4, ("-", "-"), "-"),
              want="SILENT DIFFERENCE"), "tampered"),
    ]
    fails = 0
    for s, variant in planted:
        r = row(s, "gcc", "copy", variant)
        print(f"{s['name']}: {r['result']} ({r['detail']}), {len(r['warnings'])} "
              f"warning(s); planted: {s['want']}, {s.get('want_warnings', 'none')}")
        fails += not r["ok"]
    print(f"fc_flags --self-test: {len(planted) - fails} passed, {fails} failed")
    return 1 if fails else 0


# ----------------------------------------------------------------------
# output


def matrix_rows(rows):
    out = []
    for r in rows:
        s = r["set"]
        n = len(r["warnings"])
        out.append([s["name"], CPU_LABEL[s["cpu"]] + f" ({MACHINE[s['cpu']]})",
                    r["compiler"], r["route"] + (" + " + " ".join(s["define"])
                                                  if s["define"] else ""),
                    r["result"] + (f" ({r['detail']})" if r["detail"] else ""),
                    r["golden"], str(n)])
    return out


HEADER = ["set", "CPU (QEMU board)", "compiler", "route", "result", "golden", "core warnings"]


def plain(header, rows):
    table = [header] + rows
    width = [max(len(str(r[i])) for r in table) for i in range(len(header))]
    return "\n".join("  ".join(str(c).ljust(w) for c, w in zip(r, width)).rstrip()
                     for r in table)


def md_table(header, rows):
    esc = lambda c: str(c).replace("|", "\\|")  # noqa: E731
    return "\n".join(["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] +
                     ["| " + " | ".join(esc(c) for c in r) + " |" for r in rows])


def provenance_rows(sets):
    return [[s["name"], s["project"], f"{s['repo']} @ {s['commit'][:12]}", s["files"],
             "`" + " ".join(s["cflags"] + s["tail"]) + "`" +
             (f"; link `{' '.join(s['link'])}`" if s["link"] else "")] for s in sets]


def versions():
    v = []
    for tool, arg in (("arm-none-eabi-gcc", "-dumpversion"), ("clang", "--version"),
                      ("qemu-system-arm", "--version")):
        if shutil.which(tool):
            rc, out = run([tool, arg])
            v.append(f"{tool} {out.splitlines()[0].strip()}" if rc == 0 else tool)
    return "; ".join(v)


def doc_text(rows, ftz, seconds):
    return f"""<!-- generated by `python3 tests/consumers/fc_flags.py --doc`; do not edit -->
# The flight-controller flag sets on their CPUs

The core built with the C flags of PX4, ArduPilot, Betaflight and INAV,
read from their build files (provenance below), for each set's CPU, by
arm-none-eabi-gcc and by clang for Arm, through the routes **copy** (the
five `csrc/*.c` compiled with the set's flags and nothing else appended),
**mk** (`aoa3d.mk`'s variables after the set's flags, as it documents)
and, for GCC on the Cortex-M4 sets, **cmake** (the M4F image consumer
under `cmake/arm-none-eabi-cortex-m4f.cmake`, the set as
`CMAKE_C_FLAGS`). Each golden image runs under QEMU. *core warnings*: the
diagnostics the project's own warning flags raise inside `csrc/` or
`include/`. Betaflight's rows carry its documented define,
`-DAOA_UNDO_FAST_MATH` (GCC for Arm only: under clang the `#error`
stops `-ffast-math`, as it must). INAV's `-fsingle-precision-constant`
needs nothing: the core's double constants are `AOA_EXACT_F64` long
double literals the flag cannot shorten. The method, the routes and the
clang adjustments: `tests/consumers/fc_flags.py` (its docstring).

Tools: {versions()}. Measured in {seconds:.0f} s on this machine.

{md_table(HEADER, matrix_rows(rows))}

## Flush-to-zero

{ftz['text']}.

The image variant sets FPSCR.FZ at the start of `main`
(`firmware_example/golden.c`, `-DGOLDEN_FLUSH_TO_ZERO`), as
`crtfastmath.o`'s constructor does when a `-ffast-math` link runs the C
start files. Float64 is soft-float on the M4F: FPSCR does not reach it.

## Where each set came from

{md_table(["set", "project", "repository @ commit", "files", "C flags (in order)"],
          provenance_rows(sorted({r['set']['name']: r['set'] for r in rows}.values(),
                                 key=lambda s: SETS.index(s))))}
"""


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--doc", action="store_true")
    ap.add_argument("--ftz", action="store_true")
    ap.add_argument("--host-flags", metavar="NAME")
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("sets", nargs="*")
    a = ap.parse_args(argv)
    if a.host_flags:
        if a.host_flags not in BY_NAME:
            print(f"fc_flags: unknown set {a.host_flags} (known: {', '.join(BY_NAME)})",
                  file=sys.stderr)
            return 2
        print(" ".join(host_flags(BY_NAME[a.host_flags])))
        return 0
    if a.self_test:
        os.makedirs(BUILD, exist_ok=True)
        return self_test()
    unknown = [n for n in a.sets if n not in BY_NAME]
    if unknown:
        print(f"fc_flags: unknown set(s) {unknown} (known: {', '.join(BY_NAME)})",
              file=sys.stderr)
        return 2
    t0 = time.time()
    os.makedirs(BUILD, exist_ok=True)
    ftz = ftz_run()
    rows = []
    if not a.ftz:
        sets = [BY_NAME[n] for n in a.sets] if a.sets else \
            [s for s in SETS if s["quick"] or not a.quick]
        jobs = [(s, c, r) for s in sets for c in COMPILERS for r in routes(s, c)]
        for s in sets:  # harnesses first (shared, not thread-safe)
            harness(s)
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as ex:
            rows = list(ex.map(lambda j: row(*j), jobs))
    seconds = time.time() - t0
    if rows:
        print(plain(HEADER, matrix_rows(rows)))
        print()
        warned = [w for r in rows for w in r["warnings"]]
        for w in dict.fromkeys(warned):
            print("warning in the core:", w)
    print(ftz["text"])
    if a.doc:
        with open(DOC, "w", encoding="utf-8") as f:
            f.write(doc_text(rows, ftz, seconds))
    bad = [f"{r['set']['name']} {r['compiler']} {r['route']}" for r in rows if not r["ok"]]
    if not ftz["ok"]:
        bad.append("flush-to-zero run")
    print(f"fc_flags: {len(rows)} rows in {seconds:.0f} s; " +
          (f"FAILED: {', '.join(bad)}" if bad else "every row as expected, 0 warnings"))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
