"""How close the batch path comes to the floating-point units' limit
(issue 27): the FP instructions one solve executes, counted by callgrind,
against the issue rates of this machine's units, measured.

* Counts: ``bench/fpunits/fp_driver.c`` (one batch of ``aoa_simd_*`` on
  synthetic cases of the bench's geometry) built as the wheel builds the
  extension (``-O3 -ffp-contract=off -fno-math-errno``; the kernels with
  ``-mavx2 -mno-fma``), run under ``valgrind --tool=callgrind
  --dump-instr=yes --toggle-collect=aoa_simd_*``; each executed
  instruction's address is looked up in ``objdump -d`` of the driver and
  classed by its mnemonic: add (add, sub, min, max), mul, div, sqrt, each
  at its width (scalar ``sd``/``ss``, 128-bit, 256-bit).  Counts are per
  solve (the batch's total over its cases), the kernels' lanes included.
* Rates: ``bench/fpunits/fp_rates.c`` measures the clock (a chain of
  dependent integer adds) and the reciprocal throughput of each class and
  width (cycles per instruction, 12 independent chains).
* Limit: the cycles a solve needs on the busiest unit: the add pipes
  (sum of count x cycles per instruction over the add class), the
  multiply pipes, the divider (div and sqrt share it).  Compares,
  conversions, blends and logic also take FP pipes and are left out, so
  the limit is a lower bound and the fraction ``limit / measured`` at
  most 1.

x86-64 with AVX2, gcc or clang, valgrind and objdump; otherwise
:func:`profile_all` says why it did nothing.  A run takes about 30 s.

    PYTHONPATH=bench python -m pyaoa_bench.fpunits      # from the checkout
"""

from __future__ import annotations

import os
import platform
import re
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import Dict, List, Optional, Tuple

from .core import CHECKOUT
from .settings import K_CIS, P_WLS

#: what the driver runs, in the bench's (estimator, form) words
FORMS = {("msd_ls", "angles"): "msd_ls", ("msd_ls", "directions"): "msd_ls_dir",
         (f"cis K={K_CIS}", "angles"): "cis",
         (f"msd_wls P={P_WLS}", "angles"): "msd_wls"}
#: cases per profiled batch (a multiple of 8: every case in a SIMD block)
N_CASES = 256
M_UAVS = 20

_CORE = ["csrc/aoa_f32.c", "csrc/aoa_f64.c", "csrc/sincos.c", "csrc/status.c"]
_FLAGS = ["-O3", "-ffp-contract=off", "-fno-math-errno", "-std=c99",
          "-DAOA_MAX_UAVS=256", "-no-pie"]
_RATE_FLAGS = ["-O2", "-mavx2", "-mno-fma", "-fno-math-errno",
               "-fno-tree-vectorize", "-std=c11"]
_MNEMONIC = re.compile(r"^v?(add|sub|min|max|mul|div|sqrt)(sd|ss|pd|ps)$")
_CLASS = {"add": "add", "sub": "add", "min": "add", "max": "add",
          "mul": "mul", "div": "div", "sqrt": "sqrt"}
#: which unit a class occupies
UNITS = {"add": ("add",), "mul": ("mul",), "divider": ("div", "sqrt")}


def why_not() -> Optional[str]:
    """None if this machine can profile; else the reason."""
    if platform.machine() not in ("x86_64", "AMD64"):
        return f"not x86-64 ({platform.machine()})"
    for tool in ("valgrind", "objdump"):
        if shutil.which(tool) is None:
            return f"{tool} not found"
    try:
        flags = Path("/proc/cpuinfo").read_text().split("flags", 2)[1]
    except (OSError, IndexError):
        return "cannot read /proc/cpuinfo"
    if " avx2" not in flags.split("\n", 1)[0]:
        return "the CPU has no AVX2"
    return None


def _cc() -> str:
    return os.environ.get("CC") or "cc"


def _run(cmd: List[str], timeout: float = 600) -> str:
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd[:3])} ...: "
                           + " ".join((r.stderr or r.stdout).split())[:400])
    return r.stdout


def build(src: Path, out: Path) -> Tuple[Path, Path, str]:
    """(driver, rates, the driver's compile command as shown)."""
    cc, simd = _cc(), src / "pyaoa" / "simd"
    inc = [f"-I{src / 'include'}", f"-I{simd}", f"-I{src / 'csrc'}"]
    kobj = out / "kernels_avx2.o"
    _run([cc, *_FLAGS, "-mavx2", "-mno-fma", "-DKERNEL_ISA=avx2", *inc,
          "-c", str(simd / "kernels.c"), "-o", str(kobj)])
    drv = out / "fp_driver"
    _run([cc, *_FLAGS, "-DAOA_SIMD_HAVE_AVX2", *inc,
          *[str(src / s) for s in _CORE], str(simd / "dispatch.c"),
          str(src / "bench" / "fpunits" / "fp_driver.c"), str(kobj), "-lm",
          "-o", str(drv)])
    rates = out / "fp_rates"
    _run([cc, *_RATE_FLAGS, str(src / "bench" / "fpunits" / "fp_rates.c"),
          "-o", str(rates)])
    shown = (f"{cc} {' '.join(_FLAGS)} (kernels.c: -mavx2 -mno-fma "
             "-DKERNEL_ISA=avx2) " + " ".join(_CORE)
             + " pyaoa/simd/dispatch.c bench/fpunits/fp_driver.c")
    return drv, rates, shown


def measure_rates(rates: Path) -> Tuple[float, Dict[Tuple[str, str], float]]:
    """(clock GHz, {(class, width): cycles per instruction})."""
    ghz, rt = float("nan"), {}
    for line in _run([str(rates)]).splitlines():
        f = line.split()
        if f[0] == "clock_ghz":
            ghz = float(f[1])
        elif f[0] == "rate":
            rt[(f[1], f[2])] = float(f[3])
    return ghz, rt


def _disassembly(exe: Path) -> Dict[int, Tuple[str, str]]:
    """address -> (mnemonic, operands) of every instruction of ``exe``."""
    out = {}
    for line in _run(["objdump", "-d", "--no-show-raw-insn", str(exe)],
                     timeout=120).splitlines():
        m = re.match(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$", line)
        if m:
            out[int(m.group(1), 16)] = (m.group(2), m.group(3))
    return out


def parse_callgrind(text: str) -> Dict[int, int]:
    """Self cost (Ir) per instruction address of a callgrind file written
    with ``--dump-instr=yes --dump-line=no --compress-pos=no``; the cost
    line after a ``calls=`` line is the call's inclusive cost and is
    skipped (its instructions are counted where they are)."""
    cost: Dict[int, int] = {}
    skip = False
    for line in text.splitlines():
        if line.startswith("calls="):
            skip = True
            continue
        if not line or not line[0].isdigit():
            continue
        if skip:
            skip = False
            continue
        f = line.split()
        if len(f) >= 2:
            a = int(f[0], 16) if f[0].startswith("0x") else int(f[0])
            cost[a] = cost.get(a, 0) + int(f[1])
    return cost


def width(mnemonic: str, operands: str) -> str:
    """``sd``, ``ss``, ``pd``, ``ps``, ``pd256`` or ``ps256``."""
    w = mnemonic[-2:]
    return w + "256" if w in ("pd", "ps") and "%ymm" in operands else w


def classify(cost: Dict[int, int],
             dis: Dict[int, Tuple[str, str]]) -> Tuple[Dict[Tuple[str, str], int], int]:
    """({(class, width): executed instructions}, all executed instructions)."""
    counts: Dict[Tuple[str, str], int] = {}
    total = 0
    for addr, n in cost.items():
        total += n
        ins = dis.get(addr)
        if ins is None:
            continue
        m = _MNEMONIC.match(ins[0])
        if m:
            key = (_CLASS[m.group(1)], width(ins[0], ins[1]))
            counts[key] = counts.get(key, 0) + n
    return counts, total


def lanes(w: str, dtype: str) -> int:
    """Values one instruction of width ``w`` computes."""
    return {"sd": 1, "ss": 1, "pd": 2, "ps": 4, "pd256": 4,
            "ps256": 8}[w] if dtype in ("float64", "float32") else 1


def limit_cycles(counts: Dict[Tuple[str, str], float],
                 rt: Dict[Tuple[str, str], float]) -> Tuple[float, str]:
    """(cycles on the busiest unit, its name) for per-solve ``counts``."""
    busy = {u: sum(n * rt[(c, w)] for (c, w), n in counts.items()
                   if c in classes) for u, classes in UNITS.items()}
    unit = max(busy, key=busy.get)
    return busy[unit], unit


def profile(drv: Path, dis, form: str, dtype: str, path: str,
            work: Path) -> dict:
    """One callgrind run: per-solve FP instruction counts of one form."""
    out = work / f"cg.{form}.{dtype}.{path}"
    sfx = "f64" if dtype == "float64" else "f32"
    _run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
          "--dump-instr=yes", "--dump-line=no", "--compress-pos=no",
          "--compress-strings=no", "--toggle-collect=aoa_simd_*",
          str(drv), form, sfx, path, str(N_CASES), str(M_UAVS)])
    stdout = _run([str(drv), form, sfx, path, str(N_CASES), str(M_UAVS)])
    solved = int(stdout.split("solved")[1].split()[0])
    counts, total = classify(parse_callgrind(out.read_text()), dis)
    return dict(counts={k: v / N_CASES for k, v in counts.items()},
                instructions=total / N_CASES, solved=solved)


def profile_all(src: Optional[Path] = None, log=lambda s: None) -> dict:
    """Every form and dtype, scalar and SIMD: ``{"rows": [...], "clock_ghz",
    "rates", "command"}``, or ``{"skipped": reason}``."""
    reason = why_not()
    if reason:
        return {"skipped": reason}
    src = Path(src or CHECKOUT)
    with tempfile.TemporaryDirectory(prefix="aoa-fpunits-") as tmp:
        work = Path(tmp)
        try:
            drv, rates, shown = build(src, work)
        except (OSError, RuntimeError, subprocess.SubprocessError) as e:
            return {"skipped": f"building the profile driver failed: {e}"}
        log("fpunits: measuring the FP units' rates")
        ghz, rt = measure_rates(rates)
        dis = _disassembly(drv)
        rows = []
        for (est, form), name in FORMS.items():
            for dtype in ("float64", "float32"):
                row = dict(estimator=est, form=form, dtype=dtype, m=M_UAVS)
                for path in ("scalar", "simd"):
                    log(f"fpunits: callgrind {name} {dtype} {path}")
                    p = profile(drv, dis, name, dtype, path, work)
                    cyc, unit = limit_cycles(p["counts"], rt)
                    fp = sum(n * lanes(w, dtype)
                             for (_, w), n in p["counts"].items())
                    row[path] = dict(fp_ops=fp, instructions=p["instructions"],
                                     limit_cycles=cyc, unit=unit,
                                     solved=p["solved"])
                if row["simd"]["solved"] < N_CASES // 2:
                    raise RuntimeError(f"{name} {dtype}: the kernels solved "
                                       f"{row['simd']['solved']} of {N_CASES}")
                rows.append(row)
    return dict(rows=rows, clock_ghz=ghz,
                rates={f"{c} {w}": v for (c, w), v in rt.items()},
                command=shown, cases=N_CASES)


def join(fp: dict, simd_rows: List[dict]) -> List[dict]:
    """The fraction of the limit each measured SIMD row reaches: per
    (estimator, form, dtype, kind), the limit in ns (cycles / clock) over
    the measured ns, for the scalar core and the SIMD path."""
    if "rows" not in fp:
        return []
    ghz, out = fp["clock_ghz"], []
    for r in simd_rows:
        p = next((x for x in fp["rows"] if (x["estimator"], x["form"],
                  x["dtype"]) == (r["estimator"], r["form"], r["dtype"])),
                 None)
        if p is None or r["m"] != p["m"]:
            continue
        lim_s = p["scalar"]["limit_cycles"] / ghz
        lim_v = p["simd"]["limit_cycles"] / ghz
        out.append(dict(estimator=r["estimator"], form=r["form"],
                        dtype=r["dtype"], kind=r["kind"],
                        fp_ops=p["scalar"]["fp_ops"],
                        simd_fp_ops=p["simd"]["fp_ops"],
                        scalar_limit_ns=lim_s, simd_limit_ns=lim_v,
                        scalar_unit=p["scalar"]["unit"],
                        simd_unit=p["simd"]["unit"],
                        scalar_fraction=lim_s / r["scalar_ns"],
                        simd_fraction=lim_v / r["simd_ns"]))
    return out


def main() -> None:
    """Print the counts, the rates and the limits."""
    import sys

    fp = profile_all(log=lambda s: print(s, file=sys.stderr))
    if "skipped" in fp:
        print("skipped:", fp["skipped"])
        return
    print(f"clock {fp['clock_ghz']:.3f} GHz (measured); cycles per "
          "instruction: " + ", ".join(f"{k} {v:g}"
                                      for k, v in fp["rates"].items()))
    for r in fp["rows"]:
        s, v = r["scalar"], r["simd"]
        print(f"{r['estimator']} {r['form']} {r['dtype']} M={r['m']}: "
              f"scalar {s['fp_ops']:.0f} FP ops, {s['instructions']:.0f} "
              f"instructions, limit {s['limit_cycles']:.0f} cycles "
              f"({s['unit']}); SIMD {v['fp_ops']:.0f} FP ops, "
              f"{v['instructions']:.0f} instructions, limit "
              f"{v['limit_cycles']:.0f} cycles ({v['unit']})")


if __name__ == "__main__":
    main()
