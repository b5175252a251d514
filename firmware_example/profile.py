#!/usr/bin/env python3
"""Per-instruction profile of one bench window on the Cortex-M4F (QEMU).

    python3 firmware_example/profile.py cis_oneshot [--m 20] [--k 3] [--asm FN ...]

Builds the cross project like report.py, runs the bench image once under
QEMU with the insn_count plugin's profile= option for the chosen window
(a window label of bench_main.c: msd_oneshot, cis_oneshot, wls_oneshot,
fde_oneshot, solve_cis, ...; k is K, P or the exclusions, as in
report.py), and joins the executed count of every instruction with the
disassembly of the bench image.  It prints, per core function, how many
executed instructions fall into each class:

  fp-arith   vadd vsub vmul vdiv vsqrt vneg vabs vcvt ...: the arithmetic
             the pinned operation order asks for (one instruction each;
             under -ffp-contract=off there is no vmla / vfma)
  fp-cmp     vcmp / vcmpe and the vmrs that moves their flags
  fp-mem     vldr vstr vldm vstm vpush vpop
  fp-mov     vmov (register moves, constants, core <-> FP)
  mem        integer loads and stores, push / pop
  branch     b, bl, bx, cbz, cbnz (taken or not) and it
  alu        the rest (address arithmetic, loop counters, integer checks)

and with --asm FN the disassembly of FN with each instruction's count, so
that every instruction a budget still pays for can be named.  The counts
are exact (the same as report.py's, which it checks: the window's total).
"""
import argparse
import os
import re
import subprocess
import sys
from collections import defaultdict

import report_measure as ms

CLASSES = ("fp-arith", "fp-cmp", "fp-mem", "fp-mov", "mem", "branch", "alu")
FP_ARITH = re.compile(r"^v(add|sub|mul|nmul|div|sqrt|neg|abs|cvt|mla|mls|fma|fms)")


def classify(mnemonic):
    m = mnemonic.split(".")[0]
    if FP_ARITH.match(m):
        return "fp-arith"
    if m in ("vcmp", "vcmpe", "vmrs"):
        return "fp-cmp"
    if re.match(r"^v(ldr|str|ldm|stm|push|pop)", m):
        return "fp-mem"
    if m.startswith("vmov"):
        return "fp-mov"
    if re.match(r"^(ldr|str|ldm|stm|push|pop)", m):
        return "mem"
    if re.match(r"^(b|bl|blx|bx|cbz|cbnz|it[te]*)$", m) or \
            re.match(r"^b(eq|ne|cs|cc|hs|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le|al)$", m):
        return "branch"
    return "alu"


def disassembly(path):
    """address -> (function, mnemonic, text) of every instruction."""
    text = ms.run(["arm-none-eabi-objdump", "-d", "--no-show-raw-insn", path])
    head = re.compile(r"^([0-9a-f]+) <([^>]+)>:$")
    ins = re.compile(r"^\s*([0-9a-f]+):\s+(\S+)(.*)$")
    out, fn = {}, None
    for line in text.splitlines():
        h = head.match(line)
        if h:
            fn = h.group(2)
            continue
        i = ins.match(line)
        if i and fn is not None and not i.group(2).startswith("."):
            out[int(i.group(1), 16)] = (fn, i.group(2), (i.group(2) + i.group(3)).strip())
    return out


def window_index(link, what, m, k):
    """Position of the window (what, m, k) in the bench's order."""
    win, _ = ms.bench_windows(link)
    for n, w in enumerate(win):
        if (w["what"], w["m"], w["k"]) == (what, m, k):
            return n, w
    sys.exit(f"profile.py: no window {what} m={m} k={k} "
             f"(labels: {sorted({w['what'] for w in win})})")


def profile(link, index):
    """address -> executed count in window `index`, and the window's total."""
    plugin = os.path.join(ms.BUILD, "insn_count.so")
    ranges = os.path.join(ms.BUILD, "profile_ranges.txt")
    out = os.path.join(ms.BUILD, "profile_counts.txt")
    with open(ranges, "w", encoding="utf-8") as f:
        for n, (a, s) in sorted(link.bench_addr.items(), key=lambda x: x[1]):
            if n in link.core or n.startswith("__aeabi") or n in ("sqrt", "__ieee754_sqrt"):
                f.write(f"{n} {a:x} {a + s:x}\n")
    begin, end = link.bench_addr["bench_begin"][0], link.bench_addr["bench_end"][0]
    cmd = ms.QEMU + ["-kernel", ms.elf("aoa3d_bench"), "-plugin",
                     f"{plugin},begin=0x{begin:x},end=0x{end:x},ranges={ranges},"
                     f"out={out},profile={index}"]
    subprocess.run(cmd, check=True, capture_output=True, timeout=120)
    counts, total = {}, None
    for line in open(out, encoding="utf-8"):
        parts = line.split()
        if parts[0] == "pc":
            counts[int(parts[1], 16)] = int(parts[2])
        elif parts[0] == "window" and int(parts[1]) == index:
            total = int(parts[3])
    return counts, total


def table(counts, asm):
    """function -> class -> executed instructions."""
    by = defaultdict(lambda: defaultdict(int))
    for pc, n in counts.items():
        fn, mnem, _ = asm[pc]
        by[fn][classify(mnem)] += n
    return by


def render(by, wanted_total):
    rows = sorted(by.items(), key=lambda x: -sum(x[1].values()))
    width = max(len(f) for f in by) + 2
    print("function".ljust(width) + "".join(c.rjust(10) for c in CLASSES) + "total".rjust(9))
    sums = defaultdict(int)
    for fn, cl in rows:
        print(fn.ljust(width) + "".join(str(cl[c]).rjust(10) for c in CLASSES)
              + str(sum(cl.values())).rjust(9))
        for c in CLASSES:
            sums[c] += cl[c]
    print("all core".ljust(width) + "".join(str(sums[c]).rjust(10) for c in CLASSES)
          + str(sum(sums.values())).rjust(9))
    print(f"(the window's {wanted_total} instructions minus these are the bench's "
          "own call and marker code, which report.py subtracts as the empty window)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("what", help="window label, e.g. cis_oneshot")
    ap.add_argument("--m", type=int, default=20)
    ap.add_argument("--k", type=int, default=None, help="K / P / exclusions (default: 3 "
                    "for CIS, 1 for MSD-WLS and FDE, else 0)")
    ap.add_argument("--asm", nargs="*", default=[], metavar="FN",
                    help="print these functions' disassembly with counts")
    a = ap.parse_args()
    k = a.k if a.k is not None else (3 if "cis" in a.what else
                                     1 if ("wls" in a.what or "fde" in a.what) else 0)
    ms.build()
    link = ms.Link()
    index, w = window_index(link, a.what, a.m, k)
    counts, total = profile(link, index)
    if total != w["raw"]:
        sys.exit(f"profile.py: the profiled run counted {total}, report.py's {w['raw']}")
    asm = disassembly(ms.elf("aoa3d_bench"))
    print(f"{a.what} M={a.m} k={k}: {w['insns']} instructions (report.py's count)\n")
    render(table(counts, asm), w["raw"])
    for fn in a.asm:
        print(f"\n{fn}:")
        for pc in sorted(p for p, (f, _, _) in asm.items() if f == fn):
            print(f"  {counts.get(pc, 0):6d}  {pc:6x}  {asm[pc][2]}")


if __name__ == "__main__":
    main()
