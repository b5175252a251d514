#!/usr/bin/env python3
"""Convert the golden vector files (tests/golden/*.txt) into a C header.

Run at build time by meson (custom_target in meson.build); the header is
never edited or committed.  It holds, per precision, every case with
m <= --max-m as raw IEEE-754 bit patterns (uint32_t for f32, uint64_t for
f64): the inputs and the expected status and outputs.  golden.c runs them
through the core on the target and compares bit for bit.

Input format (line based, '#' starts a comment):
    case <id> <estimator> <precision> <m> <iterations> <has_init>
    uav <x> <y> <z> <az> <el>          (m lines)
    init <x> <y> <z>                   (cis: only when has_init is 1)
    sigma <sigma_az> <sigma_el>        (msd_wls: only when has_init is 1)
    status <int>
    position <x> <y> <z>
    radius <v> / sigma2_paper <v> / sigma2 <v>   (cis only)
    covariance <xx> <xy> <xz> <yy> <yz> <zz> / sigma2 <v>   (msd_wls only)
    end
For msd_wls the last two case fields are <passes> <has_sigma>.
Values are 0x + 8 (f32) or 16 (f64) hex digits.  Estimators other than
msd_ls, cis and msd_wls are skipped with a note; so are cases with more
UAVs than the image's AOA_MAX_UAVS.
"""
import argparse
import os
import sys

KNOWN = ("msd_ls", "cis", "msd_wls")
DIGITS = {"f32": 8, "f64": 16}
CIS_SCALARS = ("radius", "sigma2_paper", "sigma2")
ESTIMATOR_ENUM = {"msd_ls": "GOLDEN_MSD_LS", "cis": "GOLDEN_CIS",
                  "msd_wls": "GOLDEN_MSD_WLS"}
# values per keyed line, and the estimators that may have it
LINES = {"uav": (5, KNOWN), "init": (3, ("msd_ls", "cis")),
         "sigma": (2, ("msd_wls",)), "position": (3, KNOWN),
         "radius": (1, ("cis",)), "sigma2_paper": (1, ("cis",)),
         "sigma2": (1, ("cis", "msd_wls")), "covariance": (6, ("msd_wls",))}


class FormatError(Exception):
    pass


def parse_value(tok, prec, where):
    if not tok.startswith("0x") or len(tok) != 2 + DIGITS[prec]:
        raise FormatError(f"{where}: expected 0x + {DIGITS[prec]} hex digits, got {tok!r}")
    return int(tok, 16)


def parse_file(path):
    """Yield dicts, one per case, in file order."""
    case = None
    with open(path, encoding="utf-8") as f:
        for lineno, raw in enumerate(f, 1):
            line = raw.split("#", 1)[0].strip()
            if not line:
                continue
            where = f"{os.path.basename(path)}:{lineno}"
            tok = line.split()
            key, args = tok[0], tok[1:]
            if key == "case":
                if case is not None:
                    raise FormatError(f"{where}: 'case' before 'end'")
                if len(args) != 6:
                    raise FormatError(f"{where}: case needs 6 fields")
                case = {
                    "id": args[0], "estimator": args[1], "precision": args[2],
                    "m": int(args[3]), "iterations": int(args[4]),
                    "has_init": int(args[5]), "uav": [], "where": where,
                    "file": os.path.basename(path),
                }
                if case["precision"] not in DIGITS:
                    raise FormatError(f"{where}: unknown precision {args[2]!r}")
                continue
            if case is None:
                raise FormatError(f"{where}: {key!r} outside a case")
            if key == "end":
                yield case
                case = None
                continue
            if case["estimator"] not in KNOWN:
                continue  # unknown estimator: its extra lines are not ours to check
            prec = case["precision"]
            if key == "status":
                case["status"] = int(args[0])
            elif key in LINES and case["estimator"] in LINES[key][1]:
                want = LINES[key][0]
                if len(args) != want:
                    raise FormatError(f"{where}: {key} needs {want} values")
                vals = [parse_value(a, prec, where) for a in args]
                if key == "uav":
                    case["uav"].append(vals)
                else:
                    case[key] = vals
            else:
                raise FormatError(f"{where}: unknown line {key!r}")
    if case is not None:
        raise FormatError(f"{path}: missing 'end' after case {case['id']}")


def check_case(c):
    w = f"{c['where']} ({c['id']})"
    if len(c["uav"]) != c["m"]:
        raise FormatError(f"{w}: m = {c['m']} but {len(c['uav'])} uav lines")
    opt = "sigma" if c["estimator"] == "msd_wls" else "init"
    if c["has_init"] not in (0, 1) or (c["has_init"] == 1) != (opt in c):
        raise FormatError(f"{w}: has_init/has_sigma and {opt} line disagree")
    need = ["status", "position"] + {"cis": list(CIS_SCALARS),
                                     "msd_wls": ["covariance", "sigma2"]}.get(
                                         c["estimator"], [])
    for k in need:
        if k not in c:
            raise FormatError(f"{w}: missing {k!r}")
    if not 0 <= c["iterations"] < 2**32:
        raise FormatError(f"{w}: iterations out of range")


def c_string(s):
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def emit(cases, prec, out):
    bits = 32 if prec == "f32" else 64
    width = DIGITS[prec]
    suffix = "u" if bits == 32 else "ull"
    h = lambda v: f"0x{v:0{width}x}{suffix}"  # noqa: E731
    uav_rows, rows = [], []
    for c in cases:
        first = len(uav_rows)
        uav_rows.extend(c["uav"])
        init = c.get("init", [0, 0, 0])
        unused = 0  # fields another estimator's cases do not have
        scal = [c[k][0] if k in c else unused for k in CIS_SCALARS]
        sigma = c.get("sigma", [unused] * 2)
        cov = c.get("covariance", [unused] * 6)
        est = ESTIMATOR_ENUM[c["estimator"]]
        rows.append(
            f"    {{{c_string(c['id'])}, {est}, {c['has_init']}u, {c['m']}u, "
            f"{c['iterations']}u, {first}u, {c['status']},\n"
            f"     {{{', '.join(h(v) for v in init)}}},\n"
            f"     {{{', '.join(h(v) for v in c['position'])}}},\n"
            f"     {', '.join(h(v) for v in scal)},\n"
            f"     {{{', '.join(h(v) for v in sigma)}}},\n"
            f"     {{{', '.join(h(v) for v in cov)}}}}},"
        )
    if not uav_rows:
        uav_rows = [[0] * 5]  # C has no empty arrays; never read
    if not rows:
        rows = ['    {"", GOLDEN_MSD_LS, 0u, 0u, 0u, 0u, 0, {0}, {0}, 0, 0, 0, '
                '{0}, {0}},']
    out.append(f"static const uint{bits}_t golden_uav_{prec}[][5] = {{")
    out.extend("    {" + ", ".join(h(v) for v in r) + "}," for r in uav_rows)
    out.append("};\n")
    out.append(f"static const golden_case_{prec} golden_cases_{prec}[] = {{")
    out.extend(rows)
    out.append("};")
    out.append(f"#define GOLDEN_N_{prec.upper()} {len(cases)}u\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max-m", type=int, required=True, help="AOA_MAX_UAVS of the image")
    ap.add_argument("--dir", help="directory of *.txt golden files")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("files", nargs="*")
    a = ap.parse_args(argv)

    files = list(a.files)
    if a.dir and os.path.isdir(a.dir):
        files += sorted(os.path.join(a.dir, n) for n in os.listdir(a.dir) if n.endswith(".txt"))
    files = sorted(set(files), key=files.index)

    kept = {"f32": [], "f64": []}
    skipped_m, skipped_est, notes = 0, 0, []
    for path in files:
        for c in parse_file(path):
            if c["estimator"] not in KNOWN:
                skipped_est += 1
                notes.append(f"skipped {c['id']}: unknown estimator {c['estimator']!r}")
                continue
            check_case(c)
            if c["m"] > a.max_m:
                skipped_m += 1
                continue
            kept[c["precision"]].append(c)

    out = [
        "/* GENERATED by firmware_example/gen_golden_header.py at build time.",
        " * Do not edit or commit.  Sources:",
    ]
    out += [f" *   {os.path.basename(p)}" for p in files] or [" *   (none found)"]
    out += [f" * {n}" for n in notes]
    out += [
        " */",
        "#ifndef GOLDEN_DATA_H",
        "#define GOLDEN_DATA_H\n",
        '#include "golden.h"\n',
        f"#define GOLDEN_MAX_M {a.max_m}u",
        f"#define GOLDEN_FILES {len(files)}u",
        f"#define GOLDEN_SKIPPED_M {skipped_m}u        /* cases with m > GOLDEN_MAX_M */",
        f"#define GOLDEN_SKIPPED_ESTIMATOR {skipped_est}u /* unknown estimators */",
    ]
    for est in KNOWN:
        n = sum(1 for p in kept for c in kept[p] if c["estimator"] == est)
        out.append(f"#define GOLDEN_N_{est.upper()} {n}u /* f32 + f64 cases */")
    out += [
        "",
    ]
    for prec in ("f32", "f64"):
        emit(kept[prec], prec, out)
    out.append("#endif /* GOLDEN_DATA_H */")
    text = "\n".join(out) + "\n"

    # Rewrite only on change, so an unchanged golden set does not rebuild.
    try:
        with open(a.output, encoding="utf-8") as f:
            same = f.read() == text
    except OSError:
        same = False
    if not same:
        with open(a.output, "w", encoding="utf-8") as f:
            f.write(text)
    for n in notes:
        print(f"gen_golden_header: note: {n}", file=sys.stderr)
    per_est = ", ".join(
        f"{sum(1 for p in kept for c in kept[p] if c['estimator'] == e)} {e}"
        for e in KNOWN)
    print(f"gen_golden_header: {len(files)} file(s), {len(kept['f32'])} f32 + "
          f"{len(kept['f64'])} f64 cases embedded ({per_est}), {skipped_m} with "
          f"m > {a.max_m} and {skipped_est} of unknown estimators skipped",
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except FormatError as e:
        print(f"gen_golden_header: error: {e}", file=sys.stderr)
        sys.exit(1)
