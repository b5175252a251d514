#!/usr/bin/env python3
"""Write csrc/selftest_vectors.h, the known answers of the boot-time
self-test (aoa_selftest_f32 / aoa_selftest_f64), from the golden vectors.

    python3 tests/golden/gen_selftest.py           # rewrite the header
    python3 tests/golden/gen_selftest.py --check   # exit 1 if it is out of date

The cases are a handful of golden cases (CASES below: small M, status 0,
one per estimator form, the same case numbers in both precisions), taken
from tests/golden/*.txt by golden_format.py (standard library only, no
build).  The golden files themselves are computed from pyaoa.reference by
generate.py and checked against it and against the C core by the golden
tests, so the self-test's expected bits are the reference's.

Inputs are written as exact hexadecimal floating constants (float: the
``f`` suffix; double: AOA_EXACT_F64, which no compiler flag can shorten),
expected outputs as IEEE-754 bit patterns (compared as integers by the
self-test: a NaN or a -0 differs).  The per-UAV sigmas of the per-UAV
MSD-WLS and FDE cases are derived here from the case's extra line by
golden_forms.py's pattern (powers of two: exact), so the C side only
reads tables.  The header is committed (a firmware build needs no
Python); tests/python/test_selftest.py runs --check.
"""

from __future__ import annotations

import struct
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import golden_format as gf  # noqa: E402

ROOT = HERE.parents[1]
OUTPUT = ROOT / "csrc" / "selftest_vectors.h"
PRECISIONS = ("f32", "f64")
W = (1.0, 2.0, 0.5, 4.0)  # golden_forms.W: per-UAV sigma pattern

# (kind, golden file stem, case number).  The kind names the C call
# (selftest.template.c); the order is the order of the checks.
CASES = (
    ("MSD_LS", "msd_ls", 1),            # aoa_msd_ls_*, M=4
    ("MSD_LS_DIR", "msd_ls_dir", 1),    # aoa_msd_ls_dir_*, M=4
    ("CIS", "cis", 1),                  # aoa_cis_*, M=4, K=1, with init
    ("MSD_WLS", "msd_wls", 1),          # aoa_msd_wls_*, M=4, P=1, sigma
    ("MSD_WLS_UAV_DIR", "msd_wls_uav_dir", 1),  # M=5, P=2, per-UAV + position sigmas
    ("FDE", "fde", 7),                  # aoa_fde_*, M=6, one UAV excluded
    # subnormal elevations in a z = 0 plane, M=5: the estimate's z is
    # subnormal, so flush-to-zero (FPSCR.FZ, crtfastmath.o) gives 0 here
    # (none of the cases above sees it: fc_flags.py --ftz measured AOA_OK)
    ("MSD_LS", "msd_ls", 39),
    # the same from direction vectors with subnormal z components, M=5:
    # GCC's MVE vectorisation on the Cortex-M55 (before the guard turned
    # it off) gave other bits here while the cases above passed
    ("MSD_LS_DIR", "msd_ls_dir", 46),
)
KINDS = tuple(dict.fromkeys(k for k, _, _ in CASES))


def _value(bits: int, prec: str) -> float:
    return gf.to_float(bits, prec)


def _bits(x: float, prec: str) -> int:
    fmt, ufmt = ("<f", "<I") if prec == "f32" else ("<d", "<Q")
    return struct.unpack(ufmt, struct.pack(fmt, x))[0]


def hex_literal(bits: int, prec: str) -> str:
    """An exact C constant of the value: a hexadecimal floating constant
    (float with f; double through AOA_EXACT_F64), the sign outside."""
    x = _value(bits, prec)
    if x != x or x in (float("inf"), float("-inf")):
        raise ValueError("the self-test's inputs are finite")
    sign = "-" if bits >> (31 if prec == "f32" else 63) else ""
    h = abs(x).hex()  # exact: a Python float holds a float32 exactly
    mant, exp = h.split("p")
    h = (mant.rstrip("0").rstrip(".") if "." in mant else mant) + "p" + exp
    return f"{sign}{h}f" if prec == "f32" else f"{sign}AOA_EXACT_F64({h})"


def load_case(stem: str, prec: str, number: int) -> gf.Case:
    want = f"{stem}_{prec}_{number:03d}"
    for c in gf.read(HERE / f"{stem}_{prec}.txt"):
        if c.id == want:
            if c.status != 0:
                raise SystemExit(f"gen_selftest: {want} has status {c.status}")
            return c
    raise SystemExit(f"gen_selftest: no case {want} in {stem}_{prec}.txt")


# The input tables, by role, so that C reads each with its own type
# (const T (*)[3] for positions and directions, const T (*)[2] for the
# per-UAV sigmas, const T * for the rest): no casts between them.
TABLES = ("pos", "dir", "ang", "sig", "val")


def case_inputs(kind: str, c: gf.Case) -> dict:
    """Bit patterns of the inputs by table: "pos" and "dir" rows of 3,
    "sig" rows of 2 (sigma_az, sigma_el per UAV), "ang" az[m] then el[m],
    "val" the kind's other inputs (CIS: init; MSD-WLS: sigma; per-UAV
    MSD-WLS: the position sigmas; FDE: pfa)."""
    p = c.precision
    t = {name: [] for name in TABLES}
    t["pos"] = [u[:3] for u in c.uav]
    if gf.uav_width(c.estimator) == gf.DIR_UAV_WIDTH:
        t["dir"] = [u[3:6] for u in c.uav]
    else:
        t["ang"] = [u[3] for u in c.uav] + [u[4] for u in c.uav]
    if kind == "CIS":
        if not c.has_extra:
            raise SystemExit(f"gen_selftest: {c.id}: the CIS case needs init")
        t["val"] = list(c.extra)                   # init x y z
    elif kind == "MSD_WLS":
        if not c.has_extra:
            raise SystemExit(f"gen_selftest: {c.id}: the MSD-WLS case needs sigma")
        t["val"] = list(c.extra)                   # sigma_az sigma_el
    elif kind in ("MSD_WLS_UAV_DIR", "FDE"):
        s_az, s_el, s_pos = (_value(b, p) for b in c.extra[:3])
        # the C call passes position sigmas for MSD_WLS_UAV_DIR and NULL
        # for FDE (both paths covered): the cases must agree
        if (s_pos != 0.0) != (kind == "MSD_WLS_UAV_DIR"):
            raise SystemExit(f"gen_selftest: {c.id}: position sigmas are "
                             f"{'' if kind == 'FDE' else 'not '}expected")
        t["sig"] = [[_bits(s_az * W[i % 4], p), _bits(s_el * W[(i + 1) % 4], p)]
                    for i in range(c.m)]
        if s_pos != 0.0:                           # position sigmas (m)
            t["val"] = [_bits(s_pos * W[(i + 2) % 4], p) for i in range(c.m)]
        if kind == "FDE":
            t["val"] = [c.extra[3]]                # pfa
    return t


def case_outputs(kind: str, c: gf.Case):
    """(bit patterns of the float outputs in the result struct's order,
    n_excluded, mask of the excluded UAVs)."""
    est = gf.ESTIMATORS[c.estimator]
    floats, n_excl, mask = [], 0, 0
    for name in est.field_names:
        vals = c.outputs[name]
        if name == "n_excluded":
            n_excl = int(_value(vals[0], c.precision))
        elif name == "excluded_index":
            for v in vals:
                i = _value(v, c.precision)
                if i >= 0:
                    mask |= 1 << int(i)
        else:
            floats += vals
    return floats, n_excl, mask


def max_exclusions(kind: str, c: gf.Case) -> int:
    return int(_value(c.extra[4], c.precision)) if kind == "FDE" else 0


def precision_lines(prec: str) -> list:
    bits = 32 if prec == "f32" else 64
    suffix = "u" if bits == 32 else "ull"
    t = "float" if prec == "f32" else "double"
    lines = {name: [] for name in TABLES}
    n = {name: 0 for name in TABLES + ("out",)}  # entries so far
    outs, rows = [], []
    for kind, stem, number in CASES:
        c = load_case(stem, prec, number)
        tab = case_inputs(kind, c)
        o_vals, n_excl, mask = case_outputs(kind, c)
        first = dict(n)
        for name in TABLES:
            if not tab[name]:
                continue
            lines[name].append(f"    /* {c.id}: {c.comment} */")
            if name in ("pos", "dir", "sig"):
                lines[name] += ["    {" + ", ".join(hex_literal(v, prec) for v in r) + "},"
                                for r in tab[name]]
            else:
                v = tab[name]
                lines[name] += ["    " + ", ".join(hex_literal(x, prec) for x in v[k:k + 3]) + ","
                                for k in range(0, len(v), 3)]
            n[name] += len(tab[name])
        rows.append(f"    {{AOA_SELFTEST_{kind}, {c.m}u, {c.count}u, "
                    f"{max_exclusions(kind, c)}u, "
                    + "".join(f"{first[name]}u, " for name in TABLES) +
                    f"{first['out']}u, {len(o_vals)}u, {n_excl}u, 0x{mask:x}u}}, /* {c.id} */")
        outs.append(f"    /* {c.id} */")
        outs += ["    " + ", ".join(f"{gf.hex_value(v, prec)}{suffix}"
                                   for v in o_vals[k:k + 4]) + ","
                 for k in range(0, len(o_vals), 4)]
        n["out"] += len(o_vals)
    dims = {"pos": "[3]", "dir": "[3]", "sig": "[2]", "ang": "", "val": ""}
    out = []
    for name in TABLES:
        out += [f"static const {t} aoa_selftest_{name}_{prec}[{n[name]}]{dims[name]} = {{"]
        out += lines[name] + ["};"]
    out += [f"static const uint{bits}_t aoa_selftest_out_{prec}[{n['out']}] = {{"]
    out += outs + ["};",
                   f"static const aoa_selftest_case aoa_selftest_cases_{prec}"
                   f"[AOA_SELFTEST_N_CASES] = {{"] + rows + ["};", ""]
    return out


def header_text() -> str:
    out = ["/* SPDX-License-Identifier: MIT */",
           "/* Known answers of the boot-time self-test (selftest.template.c).",
           " * GENERATED by tests/golden/gen_selftest.py from the golden vectors",
           " * (tests/golden/<estimator>_<p>.txt, computed by pyaoa.reference): do",
           " * not edit; run the script after regenerating the golden files (the",
           " * tests run it with --check).  Inputs: exact hexadecimal constants;",
           " * outputs: the IEEE-754 bit patterns of the result's floats, in",
           " * struct order. */",
           "#ifndef AOA_SELFTEST_VECTORS_H",
           "#define AOA_SELFTEST_VECTORS_H", "",
           "#include <stdint.h>", "", '#include "aoa3d.h"', "",
           "enum aoa_selftest_kind {"]
    out += [f"    AOA_SELFTEST_{k} = {i}," for i, k in enumerate(KINDS)]
    out += ["    AOA_SELFTEST_N_KINDS", "};", "",
            f"#define AOA_SELFTEST_N_CASES {len(CASES)}u", "",
            "typedef struct aoa_selftest_case {",
            "    uint8_t kind;           /* enum aoa_selftest_kind */",
            "    uint8_t m;              /* UAVs */",
            "    uint8_t count;          /* K (CIS), P (MSD-WLS, FDE), else 0 */",
            "    uint8_t max_exclusions; /* FDE, else 0 */",
            "    /* first entry of the case in aoa_selftest_<table>_<p>: */",
            "    uint16_t pos;           /* UAV positions [m][3] */",
            "    uint16_t dir;           /* direction vectors [m][3] */",
            "    uint16_t ang;           /* az[m] then el[m] */",
            "    uint16_t sig;           /* per-UAV {sigma_az, sigma_el} [m][2] */",
            "    uint16_t val;           /* init, sigma, position sigmas or pfa */",
            "    uint16_t out;           /* expected output bit patterns */",
            "    uint8_t n_out;          /* float outputs */",
            "    uint8_t n_excluded;     /* FDE: UAVs excluded */",
            "    uint32_t excluded;      /* FDE: bit i set: UAV i excluded */",
            "} aoa_selftest_case;", ""]
    for prec in PRECISIONS:
        out += precision_lines(prec)
    out.append("#endif /* AOA_SELFTEST_VECTORS_H */")
    return "\n".join(out) + "\n"


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv not in ([], ["--check"]):
        print("usage: gen_selftest.py [--check]", file=sys.stderr)
        return 2
    text = header_text()
    same = OUTPUT.exists() and OUTPUT.read_text(encoding="utf-8") == text
    if argv:
        if not same:
            print(f"gen_selftest: {OUTPUT.relative_to(ROOT)} is out of date "
                  "(run python3 tests/golden/gen_selftest.py)", file=sys.stderr)
            return 1
        print(f"gen_selftest: {OUTPUT.relative_to(ROOT)} is up to date")
        return 0
    if not same:
        OUTPUT.write_text(text, encoding="utf-8")
        print(f"wrote {OUTPUT.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
