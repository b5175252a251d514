#!/usr/bin/env python3
"""Footprint report of the aoa3d core on a Cortex-M4F (QEMU mps2-an386).

    python3 firmware_example/report.py

Builds the cross project (build/firmware, like run_qemu.sh), then measures
  (a) code bytes of the core per estimator and precision (arm-none-eabi-nm
      --size-sort -S on the linked images, after --gc-sections);
  (b) static RAM (.data + .bss) of the state objects and of the images;
  (c) worst-case stack depth per entry point and estimator (-fstack-usage
      frames over the call graph of the linked image; objdump bl/b targets);
  (d) instructions executed per call, counted exactly under QEMU with the
      TCG plugin qemu_plugin/insn_count.c (run twice, must be identical);
  (e) MSD-WLS (float32): instructions of aoa_msd_wls_f32 (one-shot) and
      aoa_solve_msd_wls_f32 (filled state) for P = 0, 1, 2, sigma NULL, code
      bytes and stack of the WLS functions, and the cost ratio
      MSD-WLS P=1 / MSD-LS at M = 20 (target <= 2);
writes firmware_example/footprint.json and prints markdown tables.

    python3 firmware_example/report.py --readme

also rewrites the "Measured" section of firmware_example/README.md (between
its BEGIN/END report.py markers) from the same figures, with the golden
image's summary lines from a QEMU run: the README's numbers are never typed
by hand.

Environment: FW_BUILD_DIR (default <repo>/build/firmware).
"""
import json
import os
import re
import shutil
import subprocess
import sys
from collections import defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BUILD = os.environ.get("FW_BUILD_DIR", os.path.join(ROOT, "build", "firmware"))
CORE_LIB = os.path.join(BUILD, "subprojects", "aoa3d", "csrc", "libaoa3d.a")
IMAGES = ["aoa3d_example", "aoa3d_golden", "aoa3d_bench"]
QEMU = ["qemu-system-arm", "-M", "mps2-an386", "-nographic", "-monitor", "none",
        "-serial", "none", "-semihosting-config", "enable=on,target=native"]
M_LIST = [4, 8, 20, 32]
K_LIST = [1, 3, 5]
P_LIST = [0, 1, 2]  # MSD-WLS passes in the bench
TARGETS = {"msd_insns_m20": 3000, "cis_k3_insns_m20": 5000,
           "core_code_bytes": 4096, "stack_bytes": 256,
           "wls_p1_over_msd_m20": 2.0}
HEAP_SYMBOLS = {"malloc", "_malloc_r", "free", "_free_r", "calloc", "_calloc_r",
                "realloc", "_realloc_r", "_sbrk", "_sbrk_r", "__malloc_av_"}


def run(cmd, **kw):
    return subprocess.run(cmd, check=True, capture_output=True, text=True, **kw).stdout


def elf(name):
    return os.path.join(BUILD, name + ".elf")


def build():
    for tool in ("arm-none-eabi-gcc", "qemu-system-arm", "meson", "ninja"):
        if shutil.which(tool) is None:
            sys.exit(f"report.py: {tool} not found")
    if not os.path.exists(os.path.join(BUILD, "build.ninja")):
        subprocess.run(["meson", "setup", "--cross-file",
                        os.path.join(HERE, "cross", "cortex-m4f.ini"), BUILD, HERE],
                       check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["ninja", "-C", BUILD], check=True, stdout=subprocess.DEVNULL)


# --------------------------------------------------------------- symbols --

def nm(path):
    """[(addr, size, type, name)] of defined symbols with a size."""
    out = []
    for line in run(["arm-none-eabi-nm", "--size-sort", "-S", "--defined-only", path]).splitlines():
        parts = line.split()
        if len(parts) == 4:
            out.append((int(parts[0], 16), int(parts[1], 16), parts[2], parts[3]))
    return out


def core_symbols():
    """name -> type for everything the core library defines (statics too)."""
    syms = {}
    for line in run(["arm-none-eabi-nm", "--defined-only", CORE_LIB]).splitlines():
        parts = line.split()
        if len(parts) == 3 and not parts[2].startswith("$"):
            syms[parts[2]] = parts[1]
    return syms


def objdump_graph(path):
    """Call graph of a linked image from its disassembly.

    Returns (calls, tails, falls, asm_frame, indirect): bl targets, other branches
    to another function's entry (tail calls) and fall-through into the
    next symbol (libgcc's __aeabi_dsub runs into __adddf3), an upper bound
    of each function's own stack use from its instructions (every push /
    stmdb sp! / vpush / str ..[sp, #-n]! / sub sp added up: used only for
    functions without a .su file, i.e. libgcc and newlib), and functions
    with an indirect call."""
    text = run(["arm-none-eabi-objdump", "-d", "--no-show-raw-insn", path])
    head = re.compile(r"^([0-9a-f]+) <([^>]+)>:$")
    br = re.compile(r"^\s*[0-9a-f]+:\s+(b[a-z.]*)\s+[0-9a-f]+ <([^>+]+)(\+0x[0-9a-f]+)?>")
    calls, tails, frame, indirect = defaultdict(set), defaultdict(set), defaultdict(int), set()
    order, last = [], {}
    cur = None
    for line in text.splitlines():
        m = head.match(line)
        if m:
            cur = m.group(2)
            order.append(cur)
            continue
        if cur is None or not re.match(r"^\s*[0-9a-f]+:", line):
            continue
        ins = line.split(":", 1)[1].strip()
        if ins.startswith(".") or ins == "nop":  # literal pools, padding
            continue
        last[cur] = ins
        if re.match(r"blx\s+r", ins) or re.match(r"bx\s+r(?!14|lr)", ins):
            indirect.add(cur)
        m = br.match(line)
        if m:
            mnem, target, off = m.group(1), m.group(2), m.group(3)
            if target != cur and off is None:
                (calls if mnem.startswith("bl") else tails)[cur].add(target)
            continue
        mm = re.match(r"(push(?:\.w)?|stmdb(?:\.w)?\s+sp!,)\s*\{([^}]*)\}", ins)
        if mm:
            frame[cur] += 4 * len(mm.group(2).split(","))
        mm = re.match(r"vpush\s*\{d(\d+)(?:-d(\d+))?\}", ins)
        if mm:
            lo = int(mm.group(1))
            frame[cur] += 8 * ((int(mm.group(2)) if mm.group(2) else lo) - lo + 1)
        mm = re.match(r"str[a-z.]*\s+\w+,\s*\[sp,\s*#-(\d+)\]!", ins)
        if mm:
            frame[cur] += int(mm.group(1))
        mm = re.match(r"sub(?:\.w)?\s+sp,\s*(?:sp,\s*)?#(\d+)", ins)
        if mm:
            frame[cur] += int(mm.group(1))
    ends = re.compile(r"^(b(\.[nw])?\s|bx\s|pop(\.w)?\s.*pc|ldm.*pc|ldr(\.w)?\s+pc|udf|bkpt)")
    falls = {}
    for a, b in zip(order, order[1:]):
        if a in last and not ends.match(last[a]):
            falls[a] = b  # runs into the next function (asm only: see main)
    return calls, tails, falls, dict(frame), indirect


def su_frames():
    """Function -> frame bytes from every .su file in the build (max if a
    static name occurs in several files)."""
    frames, dynamic = {}, set()
    for dirpath, _, files in os.walk(BUILD):
        for f in files:
            if not f.endswith(".su"):
                continue
            for line in open(os.path.join(dirpath, f), encoding="utf-8"):
                loc, size, kind = line.rstrip("\n").split("\t")
                name = loc.rsplit(":", 1)[1]
                frames[name] = max(frames.get(name, 0), int(size))
                if "dynamic" in kind:
                    dynamic.add(name)
    return frames, dynamic


# ------------------------------------------------------------ estimators --

def entry_groups(prec):
    return {
        "msd_ls": [f"aoa_msd_ls_{prec}", f"aoa_solve_msd_ls_{prec}"],
        "cis": [f"aoa_cis_{prec}", f"aoa_solve_cis_{prec}"],
        "incremental": [f"aoa_reset_{prec}", f"aoa_add_{prec}"],
    }


def wls_entries(prec):
    return [f"aoa_msd_wls_{prec}", f"aoa_solve_msd_wls_{prec}"]


def reachable(roots, calls, tails):
    seen, todo = set(), list(roots)
    while todo:
        f = todo.pop()
        if f in seen:
            continue
        seen.add(f)
        todo += list(calls.get(f, ())) + list(tails.get(f, ()))
    return seen


def code_sizes(sizes, spans_of, core, calls, tails):
    """Attribute every linked core function (and the runtime it pulls in).

    A function reached only from the MSD-LS entry points (aoa_msd_ls_P,
    aoa_solve_msd_ls_P) counts as msd_ls, only from CIS's (aoa_cis_P,
    aoa_solve_cis_P) as cis; the rest (sincos, add/reset, which both
    estimators' incremental use needs, and helpers both reach) as shared.
    Static helpers that -O2 inlined have no symbol: their bytes are in the
    caller.  Non-core functions reached (libgcc soft-float, newlib sqrt)
    are listed as runtime (bytes: the union of their address ranges, since
    libgcc has aliases and overlapping symbols)."""
    res = {}
    for prec in ("f32", "f64"):
        groups = entry_groups(prec)
        reach = {g: reachable(r, calls, tails) for g, r in groups.items()}
        fns = defaultdict(dict)
        runtime = {}
        for name in sorted(reach["msd_ls"] | reach["cis"] | reach["incremental"]):
            if name not in sizes:
                continue
            if name not in core:
                runtime[name] = sizes[name]
                continue
            in_m, in_c = name in reach["msd_ls"], name in reach["cis"]
            in_i = name in reach["incremental"]
            if in_m and not in_c and not in_i:
                fns["msd_ls"][name] = sizes[name]
            elif in_c and not in_m and not in_i:
                fns["cis"][name] = sizes[name]
            else:
                fns["shared"][name] = sizes[name]
        tot = {k: sum(v.values()) for k, v in fns.items()}
        spans = sorted(spans_of[n] for n in runtime)
        rt, hi = 0, -1
        for lo, top in spans:  # union: __aeabi_dmul = __muldf3, dsub > adddf3
            if top > hi:
                rt += top - max(lo, hi)
                hi = top
        for k in ("msd_ls", "cis", "shared"):
            tot.setdefault(k, 0)
        # MSD-WLS, kept apart so that the MSD-LS / CIS / shared split above
        # means what it meant before WLS existed: "wls_only" = core
        # functions reached from no MSD-LS, CIS or add/reset entry point;
        # "wls_image" = every core function a firmware calling only
        # aoa_msd_wls_P / aoa_solve_msd_wls_P (+ add/reset) links.
        w_reach = reachable(wls_entries(prec) + groups["incremental"], calls, tails)
        old = reach["msd_ls"] | reach["cis"] | reach["incremental"]
        w_all = {n: sizes[n] for n in sorted(w_reach) if n in sizes and n in core}
        w_only = {n: s for n, s in w_all.items() if n not in old}
        w_rt = {n: sizes[n] for n in sorted(w_reach) if n in sizes and n not in core}

        def span_bytes(names):
            spans = sorted(spans_of[n] for n in names)
            total, top_ = 0, -1
            for lo, top in spans:
                if top > top_:
                    total += top - max(lo, top_)
                    top_ = top
            return total

        res[prec] = {
            "functions": {k: dict(v) for k, v in fns.items()},
            "runtime_functions": runtime,
            "bytes": {
                "msd_ls": tot["msd_ls"], "cis": tot["cis"], "shared": tot["shared"],
                "msd_ls_image": tot["msd_ls"] + tot["shared"],
                "cis_image": tot["cis"] + tot["shared"],
                "both": tot["msd_ls"] + tot["cis"] + tot["shared"],
                "runtime": rt,
            },
            "msd_wls": {
                "functions_wls_only": w_only,
                "functions_wls_image": w_all,
                "runtime_functions": w_rt,
                "bytes": {
                    "wls_only": sum(w_only.values()),
                    "wls_image": sum(w_all.values()),
                    "all_three": tot["msd_ls"] + tot["cis"] + tot["shared"]
                                 + sum(w_only.values()),
                    "runtime_wls_image": span_bytes(w_rt),
                    "runtime_all_three": span_bytes(set(runtime) | set(w_rt)),
                },
            },
        }
    res["common"] = {"aoa_status_name": sizes.get("aoa_status_name", 0)}
    return res


def stack_depths(frames, prologue, calls, tails, roots, core_names):
    """Worst-case depth: frame + deepest bl callee; a tail branch (b.w)
    reuses the caller's frame.  No recursion in the core: a cycle is an
    error."""
    memo, est = {}, set()

    def depth(f, path=()):
        if f in path:
            raise RuntimeError("recursion: " + " -> ".join(path + (f,)))
        if f in memo:
            return memo[f]
        if f in frames:
            fr = frames[f]
        else:
            fr = prologue.get(f, 0)
            if f not in core_names:
                est.add(f)
        best, chain = fr, [f]
        for c in sorted(calls.get(f, ())):  # sorted: the same path every run
            d, ch = depth(c, path + (f,))
            if fr + d > best:
                best, chain = fr + d, [f] + ch
        for c in sorted(tails.get(f, ())):
            d, ch = depth(c, path + (f,))
            if d > best:
                best, chain = d, [f + " (tail)"] + ch
        memo[f] = (best, chain)
        return memo[f]

    out = {r: {"bytes": depth(r)[0], "path": depth(r)[1]} for r in roots}
    return out, sorted(est)


# ---------------------------------------------------------- instructions --

def run_bench(plugin, ranges_path, out_path, begin, end):
    cmd = QEMU + ["-kernel", elf("aoa3d_bench"), "-plugin",
                  f"{plugin},begin=0x{begin:x},end=0x{end:x},ranges={ranges_path},out={out_path}"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    if p.returncode != 0:
        sys.exit(f"report.py: bench failed ({p.returncode}):\n{p.stdout}{p.stderr}")
    labels = [l.split() for l in (p.stdout + p.stderr).splitlines() if l.startswith("window ")]
    with open(out_path, encoding="utf-8") as f:
        counts = f.read()
    return labels, counts


def category(fn):
    """Where an instruction of a window ran, for the MSD-LS/CIS split."""
    base = re.sub(r"_f(32|64)$", "", fn)
    if base == "aoa_sincos":
        return "sincos"
    if base == "make_uav":
        return "checks+planes"
    if base == "accumulate":
        return "accumulate"
    if base in ("invert", "symv", "to_world", "msd_core", "frob2", "nan3"):
        return "solve 3x3"
    if base in ("cis_step", "cis_finish", "abs_residuals", "dist2", "sign"):
        return "cis loops"
    if base in ("plane_scales", "weighted_normal", "weighted_rss", "sym_full",
                "ls_sandwich", "wls_nan", "wls_variances", "wls_run"):
        return "wls passes"
    if base.startswith("aoa_"):
        return "entry body"
    if fn == "other":
        return "caller/loop"
    return "runtime"


def split(by_fn):
    out = defaultdict(int)
    for fn, n in by_fn.items():
        out[category(fn)] += n
    return dict(out)


def parse_counts(labels, counts):
    rows = [l.split() for l in counts.splitlines() if l.startswith("window ")]
    done = [l for l in counts.splitlines() if l.startswith("done")]
    if not done or " errors 0 " not in done[0] + " ":
        sys.exit(f"report.py: plugin reported errors: {done}")
    if len(rows) != len(labels):
        sys.exit(f"report.py: {len(rows)} counted windows but {len(labels)} labels")
    res = []
    for lab, row in zip(labels, rows):
        kv = dict(x.split("=") for x in lab[2:])
        by = {k: int(v) for k, v in (x.split("=") for x in row[4:])}
        res.append({"what": lab[1], "m": int(kv["m"]), "k": int(kv["k"]),
                    "stack": int(kv["stack"]), "raw": int(row[3]), "by_fn": by})
    return res


# ------------------------------------------------------------------ main --

def map_core_bytes(map_path):
    """Bytes the core's objects contribute to an image, by output kind,
    from the linker map (kept input sections only; string literals and
    other unnamed .rodata included, which nm does not show)."""
    out = defaultdict(int)
    text = open(map_path, encoding="utf-8").read()
    text = text.split("Linker script and memory map", 1)[-1]
    pat = re.compile(r"^ (\.(?:text|rodata|data|bss)[^\s]*)\s*\n?\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S+)",
                     re.M)
    for sec, _, size, obj in pat.findall(text):
        if "libaoa3d.a" in obj:
            kind = sec.split(".")[1]
            out["text+rodata" if kind in ("text", "rodata") else "data+bss"] += int(size, 16)
    return dict(out)


def section_sizes(path):
    out = {}
    for line in run(["arm-none-eabi-size", "-A", path]).splitlines():
        parts = line.split()
        if len(parts) >= 2 and parts[0].startswith(".") and parts[1].isdigit():
            out[parts[0]] = int(parts[1])
    return out


def golden_run():
    """Run the golden image under QEMU; its 'golden:' lines and exit status."""
    p = subprocess.run(QEMU + ["-kernel", elf("aoa3d_golden")], capture_output=True,
                       text=True, timeout=300)
    lines = [l for l in (p.stdout + p.stderr).splitlines() if l.startswith("golden:")]
    return {"lines": lines, "exit_status": p.returncode}


def main(argv=None):
    args = sys.argv[1:] if argv is None else argv
    if any(a not in ("--readme",) for a in args):
        sys.exit("usage: report.py [--readme]")
    build()
    core = core_symbols()
    sizes, addr, allsyms, spans_of = {}, {}, {}, {}
    calls, tails, prologue, indirect = defaultdict(set), defaultdict(set), {}, set()
    falls = {}
    frames, dynamic = su_frames()
    for img in IMAGES:
        for a, s, t, n in nm(elf(img)):
            allsyms.setdefault(img, []).append((a, s, t, n))
            if t in "tTwW":
                sizes[n] = s
                if img == "aoa3d_golden" or n not in spans_of:
                    spans_of[n] = (a & ~1, (a & ~1) + s)
                if img == "aoa3d_bench":
                    addr[n] = (a & ~1, s)
        c, tl, fl, pr, ind = objdump_graph(elf(img))
        falls.update(fl)
        for k, v in c.items():
            calls[k] |= v
        for k, v in tl.items():
            tails[k] |= v
        for k, v in pr.items():
            prologue[k] = max(prologue.get(k, 0), v)
        indirect |= ind
    # Fall-through edges only for code without a .su (hand-written asm in
    # libgcc); compiled C functions always end in a return or branch.
    for a, b in falls.items():
        if a not in frames:
            tails[a].add(b)
    core_ind = sorted(f for f in indirect if f in core)

    # (a) code
    code = code_sizes(sizes, spans_of, core, calls, tails)

    # (b) static RAM
    ram = {"images": {}, "objects": {}}
    for img in IMAGES:
        sec = section_sizes(elf(img))
        ram["images"][img] = {"text": sec.get(".text", 0), "data": sec.get(".data", 0),
                              "bss": sec.get(".bss", 0), "stack_reserved": sec.get(".stack", 0),
                              "core_from_map": map_core_bytes(os.path.join(BUILD, img + ".map"))}
        for a, s, t, n in allsyms[img]:
            if t in "bBdD" and n in ("estimator", "work_f32", "work_f64", "state", "work", "work64"):
                ram["objects"][f"{img}:{n}"] = s
    core_static = sum(s for img in IMAGES for a, s, t, n in allsyms[img]
                      if t in "bBdD" and n in core)
    ram["core_own_data_bss"] = core_static
    heap = sorted({n for img in IMAGES for a, s, t, n in allsyms[img] if n in HEAP_SYMBOLS})

    # (c) stack
    roots = [f"aoa_{e}_{p}" for p in ("f32", "f64")
             for e in ("msd_ls", "solve_msd_ls", "cis", "solve_cis", "msd_wls", "solve_msd_wls",
                       "add", "reset", "sincos")]
    roots = [r for r in roots if r in sizes]
    stack, estimated = stack_depths(frames, prologue, calls, tails, roots, core)
    stack_est = {}
    for prec in ("f32", "f64"):
        for est, ents in entry_groups(prec).items():
            if est == "incremental":
                continue
            ents = ents + [f"aoa_add_{prec}", f"aoa_reset_{prec}"]
            stack_est[f"{est}_{prec}"] = max(stack[e]["bytes"] for e in ents if e in stack)
        ents = wls_entries(prec) + [f"aoa_add_{prec}", f"aoa_reset_{prec}"]
        if any(e in stack for e in ents):
            stack_est[f"msd_wls_{prec}"] = max(stack[e]["bytes"] for e in ents if e in stack)

    # (d) instructions: plugin, ranges = every core function in the bench
    plugin = os.path.join(BUILD, "insn_count.so")
    ranges_path = os.path.join(BUILD, "bench_ranges.txt")
    with open(ranges_path, "w", encoding="utf-8") as f:
        for n, (a, s) in sorted(addr.items(), key=lambda x: x[1]):
            if n in core or n.startswith("__aeabi") or n in ("sqrt", "__ieee754_sqrt"):
                f.write(f"{n} {a:x} {a + s:x}\n")
    begin, end = addr["bench_begin"][0], addr["bench_end"][0]
    runs = [run_bench(plugin, ranges_path, os.path.join(BUILD, f"bench_counts_{i}.txt"),
                      begin, end) for i in (1, 2)]
    if runs[0] != runs[1]:
        sys.exit("report.py: instruction counts differ between two runs")
    win = parse_counts(*runs[0])
    overhead = next(w["raw"] for w in win if w["what"] == "empty")
    for w in win:
        w["insns"] = w["raw"] - overhead

    def get(what, m, k=0):
        return next(w for w in win if w["what"] == what and w["m"] == m and w["k"] == k)

    insns = {}
    for m in M_LIST:
        one = get("msd_oneshot", m)
        add = get("reset_add", m)
        sol = get("solve_msd_ls", m)
        sc = one["by_fn"].get("aoa_sincos_f32", 0)
        row = {
            "msd_oneshot": one["insns"],
            "msd_oneshot_split": split(one["by_fn"]),
            "sincos_per_call": sc / (2 * m),
            "reset_plus_adds": add["insns"],
            "add_per_uav": (add["insns"] - add["by_fn"].get("aoa_reset_f32", 0)) / m,
            "add_split": split(add["by_fn"]),
            "solve_msd_ls_split": split(sol["by_fn"]),
            "solve_cis_split_k3": split(get("solve_cis", m, 3)["by_fn"]),
            "solve_msd_ls": sol["insns"],
            "msd_incremental_total": add["insns"] + sol["insns"],
            "solve_cis": {k: get("solve_cis", m, k)["insns"] for k in K_LIST},
            "cis_oneshot": {k: get("cis_oneshot", m, k)["insns"] for k in K_LIST},
            "wls_oneshot": {p: get("wls_oneshot", m, p)["insns"] for p in P_LIST},
            "solve_msd_wls": {p: get("solve_msd_wls", m, p)["insns"] for p in P_LIST},
            "wls_incremental_total": {p: add["insns"] + get("solve_msd_wls", m, p)["insns"]
                                      for p in P_LIST},
            "solve_msd_wls_split_p1": split(get("solve_msd_wls", m, 1)["by_fn"]),
            "wls_oneshot_split_p1": split(get("wls_oneshot", m, 1)["by_fn"]),
            "stack_measured": {"msd_oneshot": one["stack"], "reset_add": add["stack"],
                               "solve_msd_ls": sol["stack"],
                               "solve_cis": max(get("solve_cis", m, k)["stack"] for k in K_LIST),
                               "cis_oneshot": max(get("cis_oneshot", m, k)["stack"] for k in K_LIST),
                               "solve_msd_wls": max(get("solve_msd_wls", m, p)["stack"] for p in P_LIST),
                               "wls_oneshot": max(get("wls_oneshot", m, p)["stack"]
                                                  for p in P_LIST)},
        }
        insns[m] = row
    f64 = {w["what"]: {"m": w["m"], "k": w["k"], "insns": w["insns"], "stack": w["stack"],
                       "by_fn": w["by_fn"]}
           for w in win if w["what"].endswith("_f64")}

    m20 = insns[20]
    # MSD-WLS P=1 against MSD-LS at M = 20, float32 (target <= 2x)
    wls_ratio = {
        "m": 20, "passes": 1,
        "one_shot": {"msd_wls": m20["wls_oneshot"][1], "msd_ls": m20["msd_oneshot"],
                     "ratio": round(m20["wls_oneshot"][1] / m20["msd_oneshot"], 3)},
        "solve_only": {"msd_wls": m20["solve_msd_wls"][1], "msd_ls": m20["solve_msd_ls"],
                       "ratio": round(m20["solve_msd_wls"][1] / m20["solve_msd_ls"], 3)},
        "add_plus_solve": {"msd_wls": m20["wls_incremental_total"][1],
                           "msd_ls": m20["msd_incremental_total"],
                           "ratio": round(m20["wls_incremental_total"][1]
                                          / m20["msd_incremental_total"], 3)},
        "target": TARGETS["wls_p1_over_msd_m20"],
    }
    targets = {
        "MSD-LS M=20 f32 one-shot insns (incl. sincos)": (m20["msd_oneshot"], TARGETS["msd_insns_m20"]),
        "MSD-LS M=20 f32 add+solve insns (incl. sincos)": (m20["msd_incremental_total"], TARGETS["msd_insns_m20"]),
        "CIS K=3 M=20 f32 solve insns (state filled)": (m20["solve_cis"][3], TARGETS["cis_k3_insns_m20"]),
        "CIS K=3 M=20 f32 one-shot insns (incl. adds)": (m20["cis_oneshot"][3], TARGETS["cis_k3_insns_m20"]),
        "core code f32, both estimators + aoa_status_name (bytes)": (
            code["f32"]["bytes"]["both"] + code["common"]["aoa_status_name"], TARGETS["core_code_bytes"]),
        "core .text+.rodata in the flight-controller image (map)": (
            ram["images"]["aoa3d_example"]["core_from_map"].get("text+rodata", 0), TARGETS["core_code_bytes"]),
        "core code f64, both estimators, without runtime (bytes)": (code["f64"]["bytes"]["both"], TARGETS["core_code_bytes"]),
        "worst-case stack f32, static (bytes)": (max(stack_est["msd_ls_f32"], stack_est["cis_f32"]), TARGETS["stack_bytes"]),
        "worst-case stack f64, static (bytes)": (max(stack_est["msd_ls_f64"], stack_est["cis_f64"]), TARGETS["stack_bytes"]),
        "MSD-WLS P=1 / MSD-LS, M=20 f32, one-shot (ratio of insns)": (
            wls_ratio["one_shot"]["ratio"], TARGETS["wls_p1_over_msd_m20"]),
        "MSD-WLS P=1 / MSD-LS, M=20 f32, solve only (ratio of insns)": (
            wls_ratio["solve_only"]["ratio"], TARGETS["wls_p1_over_msd_m20"]),
        "MSD-WLS worst-case stack f32, static (bytes)": (stack_est["msd_wls_f32"], TARGETS["stack_bytes"]),
    }
    result = {
        "toolchain": run(["arm-none-eabi-gcc", "--version"]).splitlines()[0],
        "qemu": run(["qemu-system-arm", "--version"]).splitlines()[0],
        "flags": "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -O2 "
                 "-ffp-contract=off -ffunction-sections -fdata-sections, --gc-sections; AOA_MAX_UAVS=32",
        "code_bytes": code,
        "static_ram": ram,
        "heap_symbols_linked": heap,
        "stack": {"per_entry": stack, "per_estimator": stack_est,
                  "frames_from_disassembly": estimated,
                  "dynamic_frames": sorted(dynamic & set(core)),
                  "core_indirect_calls": core_ind},
        "instructions_f32": {str(m): v for m, v in insns.items()},
        "instructions_f64_m20": f64,
        "msd_wls": {
            "note": "float32, sigma NULL; 'solve' = aoa_solve_msd_wls_f32 on a filled state, "
                    "'one_shot' = aoa_msd_wls_f32 incl. reset + M adds; keys are P",
            "instructions_f32": {str(m): {"one_shot": v["wls_oneshot"], "solve": v["solve_msd_wls"],
                                          "add_plus_solve": v["wls_incremental_total"]}
                                 for m, v in insns.items()},
            "code_bytes": {p: code[p]["msd_wls"]["bytes"] for p in ("f32", "f64")},
            "stack_bytes": {e: stack[e]["bytes"] for p in ("f32", "f64")
                            for e in wls_entries(p) if e in stack},
            "ratio_p1_over_msd_ls_m20": wls_ratio,
        },
        "bench_window_overhead": overhead,
        "targets": {k: {"measured": v, "target": t, "met": v <= t} for k, (v, t) in targets.items()},
        "golden_run": golden_run(),
    }
    with open(os.path.join(HERE, "footprint.json"), "w", encoding="utf-8") as f:
        json.dump(result, f, indent=2, sort_keys=False)
        f.write("\n")
    print_markdown(result)
    if "--readme" in args:
        update_readme(result)
    return 0


def print_markdown(r):
    p = print
    c = r["code_bytes"]
    p(f"# aoa3d footprint on Cortex-M4F ({r['toolchain']}; {r['qemu']})\n")
    p(f"Flags: {r['flags']}\n")
    p("## (a) Core code bytes (.text, after --gc-sections)\n")
    p("| precision | MSD-LS only | CIS only | shared | MSD-LS image | CIS image | both | + runtime (libgcc/libm) |")
    p("|---|---:|---:|---:|---:|---:|---:|---:|")
    for prec in ("f32", "f64"):
        b = c[prec]["bytes"]
        p(f"| {prec} | {b['msd_ls']} | {b['cis']} | {b['shared']} | {b['msd_ls_image']} | "
          f"{b['cis_image']} | {b['both']} | {b['runtime']} |")
    p(f"\naoa_status_name (either precision): {c['common']['aoa_status_name']} bytes.\n")
    for prec in ("f32", "f64"):
        for grp, fns in c[prec]["functions"].items():
            p(f"- {prec} {grp}: " + ", ".join(f"{n} {s}" for n, s in sorted(fns.items(), key=lambda x: -x[1])))
        rt = c[prec]["runtime_functions"]
        if rt:
            p(f"- {prec} runtime: " + ", ".join(f"{n} {s}" for n, s in sorted(rt.items(), key=lambda x: -x[1])))
    ram = r["static_ram"]
    p("\n## (b) Static RAM\n")
    p("| image | .text (+rodata) | .data | .bss | stack reserved | core's share of .text (map) |")
    p("|---|---:|---:|---:|---:|---:|")
    for img, v in ram["images"].items():
        p(f"| {img} | {v['text']} | {v['data']} | {v['bss']} | {v['stack_reserved']} | "
          f"{v['core_from_map'].get('text+rodata', 0)} |")
    p("\naoa3d_example = the flight-controller use (f32: reset/add, solve_msd_ls, solve_cis, "
      "status names); aoa3d_golden = both precisions, all entry points, the golden tables; "
      ".data in golden/bench is newlib's errno/impure data pulled in by the f64 sqrt().")
    p("\nState objects: " + ", ".join(f"{k} {v} B" for k, v in ram["objects"].items()))
    p(f"\nCore's own .data+.bss: {ram['core_own_data_bss']} B.  Heap symbols linked: "
      f"{r['heap_symbols_linked'] or 'none (no malloc/free/_sbrk)'}.\n")
    s = r["stack"]
    p("## (c) Worst-case stack (static: .su frames over the linked call graph)\n")
    p("| entry point | bytes | deepest path |")
    p("|---|---:|---|")
    for e, v in s["per_entry"].items():
        p(f"| {e} | {v['bytes']} | {' > '.join(v['path'])} |")
    p("\nPer estimator (entry points incl. add/reset): " +
      ", ".join(f"{k} {v} B" for k, v in s["per_estimator"].items()))
    if s["frames_from_disassembly"]:
        p("\nFrames without a .su (libgcc/newlib), upper bound from every push/sub sp "
          "in the body: " +
          ", ".join(s["frames_from_disassembly"]))
    p("\n## (d) Instructions executed per call, float32 (exact, QEMU TCG plugin)\n")
    p("| M | MSD-LS one-shot | reset + M adds | solve_msd_ls | add+solve | CIS solve K=1 | K=3 | K=5 | "
      "CIS one-shot K=1 | K=3 | K=5 |")
    p("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for m, v in r["instructions_f32"].items():
        p(f"| {m} | {v['msd_oneshot']} | {v['reset_plus_adds']} | {v['solve_msd_ls']} | "
          f"{v['msd_incremental_total']} | " +
          " | ".join(str(v["solve_cis"][k]) for k in K_LIST) + " | " +
          " | ".join(str(v["cis_oneshot"][k]) for k in K_LIST) + " |")
    cats = ["sincos", "checks+planes", "accumulate", "solve 3x3", "entry body", "caller/loop"]
    p("\nMSD-LS split by function (instructions; caller/loop includes the one\n"
      "call and, for the adds, the bench's callback loop):\n")
    p("| M | form | " + " | ".join(cats) + " | total |")
    p("|---:|---|" + "---:|" * (len(cats) + 1))
    for m, v in r["instructions_f32"].items():
        for form, sp, tot in (("one-shot", v["msd_oneshot_split"], v["msd_oneshot"]),
                              ("reset+adds", v["add_split"], v["reset_plus_adds"]),
                              ("solve_msd_ls", v["solve_msd_ls_split"], v["solve_msd_ls"])):
            cells = [str(sp.get(c, 0) - (r["bench_window_overhead"] if c == "caller/loop" else 0))
                     for c in cats]
            p(f"| {m} | {form} | " + " | ".join(cells) + f" | {tot} |")
    v = r["instructions_f32"]["20"]
    p(f"\nsincos: {v['sincos_per_call']:.1f} instructions per call (2 calls per UAV); "
      f"one add: {v['add_per_uav']:.1f} instructions per UAV incl. its 2 sincos.")
    p("CIS solve K=3, M=20 by function: " + ", ".join(
        f"{k} {n}" for k, n in v["solve_cis_split_k3"].items()))
    p("\nMeasured stack (painted, bytes below the caller's SP), f32: " + ", ".join(
        f"{k} {v}" for k, v in r["instructions_f32"]["32"]["stack_measured"].items()))
    if r["instructions_f64_m20"]:
        p("\nfloat64 (soft-float) at M=20 for scale: " + ", ".join(
            f"{k} K={v['k']}: {v['insns']} insns, stack {v['stack']} B"
            for k, v in r["instructions_f64_m20"].items()))
    p(f"\n(Counts exclude the {r['bench_window_overhead']}-instruction marker overhead; "
      "two runs gave identical counts.)\n")
    print_wls(r)
    p("## Targets\n")
    p("| target | measured | limit | met |")
    p("|---|---:|---:|:---:|")
    for k, v in r["targets"].items():
        p(f"| {k} | {v['measured']} | {v['target']} | {'yes' if v['met'] else 'NO'} |")
    p("| no heap (malloc not linked) | " + ("none" if not r["heap_symbols_linked"] else
                                          ",".join(r["heap_symbols_linked"])) +
      f" | - | {'yes' if not r['heap_symbols_linked'] else 'NO'} |")


def print_wls(r):
    p = print
    w = r["msd_wls"]
    p("## (e) MSD-WLS, float32 (sigma NULL)\n")
    p("Instructions per call: `aoa_solve_msd_wls_f32` on a filled state (\"solve\"), "
      "`aoa_msd_wls_f32` incl. reset + M adds (\"one-shot\"):\n")
    p("| M | solve P=0 | P=1 | P=2 | one-shot P=0 | P=1 | P=2 | add+solve P=1 | "
      "MSD-LS one-shot | solve_msd_ls |")
    p("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for m, v in r["instructions_f32"].items():
        p(f"| {m} | " + " | ".join(str(v["solve_msd_wls"][k]) for k in P_LIST) + " | " +
          " | ".join(str(v["wls_oneshot"][k]) for k in P_LIST) +
          f" | {v['wls_incremental_total'][1]} | {v['msd_oneshot']} | {v['solve_msd_ls']} |")
    q = w["ratio_p1_over_msd_ls_m20"]
    p(f"\n**Ratio MSD-WLS P=1 / MSD-LS at M={q['m']}** (target <= {q['target']:g}x): "
      f"one-shot {q['one_shot']['msd_wls']} / {q['one_shot']['msd_ls']} = "
      f"**{q['one_shot']['ratio']:.2f}x**; solve only {q['solve_only']['msd_wls']} / "
      f"{q['solve_only']['msd_ls']} = **{q['solve_only']['ratio']:.2f}x**; add+solve "
      f"{q['add_plus_solve']['msd_wls']} / {q['add_plus_solve']['msd_ls']} = "
      f"{q['add_plus_solve']['ratio']:.2f}x.")
    v = r["instructions_f32"]["20"]
    p("solve_msd_wls P=1, M=20 by function: " + ", ".join(
        f"{k} {n}" for k, n in v["solve_msd_wls_split_p1"].items()))
    c = r["code_bytes"]
    p("\n| precision | WLS-only code | WLS image (+add/reset/sincos/3x3) | "
      "all three estimators | + runtime (WLS image) |")
    p("|---|---:|---:|---:|---:|")
    for prec in ("f32", "f64"):
        b = c[prec]["msd_wls"]["bytes"]
        p(f"| {prec} | {b['wls_only']} | {b['wls_image']} | {b['all_three']} | "
          f"{b['runtime_wls_image']} |")
    for prec in ("f32", "f64"):
        fns = c[prec]["msd_wls"]["functions_wls_only"]
        p(f"- {prec} WLS-only: " + ", ".join(
            f"{n} {s}" for n, s in sorted(fns.items(), key=lambda x: -x[1])))
    s = r["stack"]["per_entry"]
    p("\nStack (static): " + ", ".join(f"{e} {b} B" for e, b in w["stack_bytes"].items()) +
      "; measured (painted, f32, M=32): " + ", ".join(
          f"{k} {r['instructions_f32']['32']['stack_measured'][k]} B"
          for k in ("solve_msd_wls", "wls_oneshot")))
    p("Deepest paths: " + "; ".join(
        f"{e}: {' > '.join(s[e]['path'])}" for e in w["stack_bytes"]) + "\n")


README = os.path.join(HERE, "README.md")
README_BEGIN = "<!-- BEGIN measured: generated by `python3 firmware_example/report.py --readme`; do not edit -->"
README_END = "<!-- END measured -->"


def readme_section(r):
    """The README's "Measured" section, every figure from the report."""
    L = []
    a = L.append
    gcc = re.search(r"\(\d+:([^)-]+)", r["toolchain"])
    qv = re.search(r"version ([\d.]+)", r["qemu"])
    a(f"## Measured (gcc {gcc.group(1) if gcc else r['toolchain']}, QEMU "
      f"{qv.group(1) if qv else r['qemu']}, AOA_MAX_UAVS = 32)\n")
    g = r["golden_run"]
    a("Golden run: " + " / ".join(f"`{l}`" for l in g["lines"]) +
      f" (QEMU exit status {g['exit_status']}).\n")
    c = r["code_bytes"]
    a("**(a) Core code bytes** (.text incl. literal pools, after --gc-sections):\n")
    a("| precision | MSD-LS only | CIS only | shared | MSD-LS image | CIS image | both | "
      "+ runtime (libgcc/libm) |")
    a("|---|---:|---:|---:|---:|---:|---:|---:|")
    for prec in ("f32", "f64"):
        b = c[prec]["bytes"]
        a(f"| {prec} | {b['msd_ls']} | {b['cis']} | {b['shared']} | {b['msd_ls_image']} | "
          f"{b['cis_image']} | {b['both']} | {b['runtime']} |")
    fc = r["static_ram"]["images"]["aoa3d_example"]["core_from_map"].get("text+rodata", 0)
    f32 = c["f32"]["functions"]

    def names(d):
        return ", ".join(f"{re.sub(r'^aoa_|_f32$', '', n)} {v}"
                         for n, v in sorted(d.items(), key=lambda x: -x[1]))
    a(f"\nplus `aoa_status_name` {c['common']['aoa_status_name']} bytes (+ its strings). "
      f"The flight-controller image (`aoa3d_example`: incremental f32 MSD-LS + CIS + "
      f"status names) holds {fc} bytes of core .text+.rodata (linker map). f32 "
      f"functions: {names(f32.get('shared', {}))}; {names(f32.get('msd_ls', {}))}; "
      f"{names(f32.get('cis', {}))} (static helpers inlined into their callers have no "
      "symbol of their own). MSD-WLS: see (e).\n")
    ram = r["static_ram"]
    obj = ram["objects"]
    ex = ram["images"]["aoa3d_example"]
    a(f"**(b) Static RAM:** `aoa_state_f32` = {obj.get('aoa3d_golden:work_f32')} B, "
      f"`aoa_state_f64` = {obj.get('aoa3d_golden:work_f64')} B (at 32 UAVs). The core itself "
      f"has {ram['core_own_data_bss']} B of .data/.bss and links no heap "
      f"({'no malloc/free/_sbrk in any image' if not r['heap_symbols_linked'] else 'LINKED: ' + ', '.join(r['heap_symbols_linked'])}). "
      f"Images: `aoa3d_example` .data {ex['data']}, .bss {ex['bss']} (= the state); the "
      f"f64 images also get {ram['images']['aoa3d_golden']['data']}-"
      f"{ram['images']['aoa3d_bench']['data']} B .data of newlib (errno via `sqrt`).\n")
    pe = r["stack"]["per_entry"]
    meas = r["instructions_f32"]["32"]["stack_measured"]
    a("**(c) Worst-case stack** (static bound: .su frames over the linked call graph; "
      "\"painted\" = the bench's measurement, f32, largest over its windows):\n")
    a("| entry point | f32 | f32 painted | f64 (incl. libgcc soft-float) |")
    a("|---|---:|---:|---:|")
    for label, ents, mk in (("aoa_msd_ls", ["msd_ls"], "msd_oneshot"),
                            ("aoa_solve_msd_ls", ["solve_msd_ls"], "solve_msd_ls"),
                            ("aoa_cis / aoa_solve_cis", ["cis", "solve_cis"], "cis_oneshot"),
                            ("aoa_msd_wls / aoa_solve_msd_wls", ["msd_wls", "solve_msd_wls"], "wls_oneshot"),
                            ("aoa_add", ["add"], "reset_add"),
                            ("aoa_reset", ["reset"], None)):
        v32 = max(pe[f"aoa_{e}_f32"]["bytes"] for e in ents)
        v64 = max(pe[f"aoa_{e}_f64"]["bytes"] for e in ents)
        a(f"| {label} | {v32} | {meas[mk] if mk else '-'} | {v64} |")
    ins = r["instructions_f32"]
    a("\n**(d) Executed instructions per call, float32:**\n")
    a("| M | MSD-LS one-shot | reset + M adds | solve_msd_ls | add+solve | CIS solve K=1 | K=3 | "
      "K=5 | CIS one-shot K=1 | K=3 | K=5 |")
    a("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for m, v in ins.items():
        a(f"| {m} | {v['msd_oneshot']} | {v['reset_plus_adds']} | {v['solve_msd_ls']} | "
          f"{v['msd_incremental_total']} | " +
          " | ".join(str(v["solve_cis"][k]) for k in K_LIST) + " | " +
          " | ".join(str(v["cis_oneshot"][k]) for k in K_LIST) + " |")
    v = ins["20"]
    sp = v["msd_oneshot_split"]
    ov = r["bench_window_overhead"]
    it = (v["solve_cis"][5] - v["solve_cis"][1]) / (4 * 20)
    rest = (v["solve_cis"][1] - it * 20) / 20
    a(f"\n(\"CIS solve\" = `aoa_solve_cis_f32` on a filled state; \"one-shot\" includes "
      f"the M adds.) MSD-LS split at M = 20, one-shot: sincos {sp.get('sincos', 0)} "
      f"({v['sincos_per_call']:.1f} per call, 2 per UAV), checks + plane normals/offsets "
      f"(`make_uav`) {sp.get('checks+planes', 0)}, accumulation {sp.get('accumulate', 0)}, "
      f"3x3 inverse + product {sp.get('solve 3x3', 0)}, entry body {sp.get('entry body', 0)}, "
      f"call {sp.get('caller/loop', 0) - ov}. Per UAV that is "
      f"~{(v['msd_oneshot'] - sp.get('solve 3x3', 0)) / 20:.0f} instructions, "
      f"{100 * sp.get('sincos', 0) / (v['msd_oneshot'] - sp.get('solve 3x3', 0)):.0f} % "
      f"of it sincos. An `aoa_add_f32` costs {v['add_per_uav']:.0f} instructions per UAV; "
      f"`aoa_solve_msd_ls_f32` is {v['solve_msd_ls']}, independent of M. CIS iterations cost "
      f"~{it:.0f} instructions per UAV each; the rest of `aoa_solve_cis_f32` ~{rest:.0f} "
      "per UAV.")
    f64 = r["instructions_f64_m20"]
    if f64:
        a("float64 (soft-float) at M = 20, for scale: " + ", ".join(
            f"{k.replace('_oneshot_f64', '')} one-shot" + (f" K={x['k']}" if k.startswith("cis")
                                                          else f" P={x['k']}" if k.startswith("wls")
                                                          else "") + f" {x['insns']:,}"
            for k, x in f64.items()) + " instructions.")
    w = r["msd_wls"]
    q = w["ratio_p1_over_msd_ls_m20"]
    a("\n**(e) MSD-WLS, float32** (sigma NULL; \"solve\" = `aoa_solve_msd_wls_f32` on a filled "
      "state, \"one-shot\" = `aoa_msd_wls_f32` incl. reset + M adds):\n")
    a("| M | solve P=0 | P=1 | P=2 | one-shot P=0 | P=1 | P=2 | add+solve P=1 |")
    a("|---:|---:|---:|---:|---:|---:|---:|---:|")
    for m, x in ins.items():
        a(f"| {m} | " + " | ".join(str(x["solve_msd_wls"][k]) for k in P_LIST) + " | " +
          " | ".join(str(x["wls_oneshot"][k]) for k in P_LIST) +
          f" | {x['wls_incremental_total'][1]} |")
    a(f"\nRatio MSD-WLS P=1 / MSD-LS at M = {q['m']}: one-shot "
      f"{q['one_shot']['msd_wls']} / {q['one_shot']['msd_ls']} = **{q['one_shot']['ratio']:.2f}x**; "
      f"solve only {q['solve_only']['msd_wls']} / {q['solve_only']['msd_ls']} = "
      f"**{q['solve_only']['ratio']:.2f}x**; add + solve {q['add_plus_solve']['msd_wls']} / "
      f"{q['add_plus_solve']['msd_ls']} = {q['add_plus_solve']['ratio']:.2f}x (target <= "
      f"{q['target']:g}x). `aoa_solve_msd_ls` only solves the 3x3 system the adds accumulated, "
      "while every WLS pass re-weights all 2M planes at the new estimate, so the solve-only "
      "cost is O(M) per pass. P = 0 costs more than P = 1: it adds the O(M) sandwich "
      "covariance of the unweighted MSD-LS point.\n")
    a("| precision | WLS-only code | WLS image (+ add/reset, sincos, 3x3) | all three "
      "estimators | + runtime (WLS image) | stack msd_wls / solve_msd_wls |")
    a("|---|---:|---:|---:|---:|---:|")
    for prec in ("f32", "f64"):
        b = c[prec]["msd_wls"]["bytes"]
        a(f"| {prec} | {b['wls_only']} | {b['wls_image']} | {b['all_three']} | "
          f"{b['runtime_wls_image']} | {pe[f'aoa_msd_wls_{prec}']['bytes']} / "
          f"{pe[f'aoa_solve_msd_wls_{prec}']['bytes']} |")
    a("\nWLS-only functions: " + "; ".join(
        f"{prec} " + ", ".join(f"{n} {sz}" for n, sz in sorted(
            c[prec]["msd_wls"]["functions_wls_only"].items(), key=lambda x: -x[1]))
        for prec in ("f32", "f64")) + ".\n")
    a("**Targets:**\n")
    a("| target | measured | limit | met |")
    a("|---|---:|---:|:---:|")
    for k, t in r["targets"].items():
        a(f"| {k} | {t['measured']} | {t['target']} | {'yes' if t['met'] else 'no'} |")
    a("| no heap | " + ("none linked" if not r["heap_symbols_linked"] else
                        ", ".join(r["heap_symbols_linked"])) +
      f" | - | {'yes' if not r['heap_symbols_linked'] else 'no'} |")
    a("\nCounts are instructions, not cycles: on a real M4F the FP ops take about "
      "1 cycle, loads 2, `vdiv`/`vsqrt` 14, and flash wait states add more.")
    return "\n".join(L) + "\n"


def update_readme(r):
    text = open(README, encoding="utf-8").read()
    if README_BEGIN not in text or README_END not in text:
        sys.exit(f"report.py: {README} has no BEGIN/END measured markers")
    head, rest = text.split(README_BEGIN, 1)
    _, tail = rest.split(README_END, 1)
    new = head + README_BEGIN + "\n" + readme_section(r) + README_END + tail
    if new != text:
        with open(README, "w", encoding="utf-8") as f:
            f.write(new)
    print(f"report.py: {os.path.relpath(README, ROOT)} "
          f"{'updated' if new != text else 'unchanged'}", file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main())
