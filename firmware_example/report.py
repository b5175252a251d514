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
writes firmware_example/footprint.json and prints markdown tables.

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
TARGETS = {"msd_insns_m20": 3000, "cis_k3_insns_m20": 5000,
           "core_code_bytes": 4096, "stack_bytes": 256}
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
        "msd_ls": [f"aoa_msd_ls_{prec}", f"aoa_solve_msd_{prec}"],
        "cis": [f"aoa_cis_{prec}", f"aoa_solve_cis_{prec}"],
        "incremental": [f"aoa_reset_{prec}", f"aoa_add_{prec}"],
    }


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
    aoa_solve_msd_P) counts as msd_ls, only from CIS's (aoa_cis_P,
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
        for c in calls.get(f, ()):
            d, ch = depth(c, path + (f,))
            if fr + d > best:
                best, chain = fr + d, [f] + ch
        for c in tails.get(f, ()):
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


def main():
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
            if t in "bBdD" and n in ("estimator", "st32", "st64", "state", "work", "work64"):
                ram["objects"][f"{img}:{n}"] = s
    core_static = sum(s for img in IMAGES for a, s, t, n in allsyms[img]
                      if t in "bBdD" and n in core)
    ram["core_own_data_bss"] = core_static
    heap = sorted({n for img in IMAGES for a, s, t, n in allsyms[img] if n in HEAP_SYMBOLS})

    # (c) stack
    roots = [f"aoa_{e}_{p}" for p in ("f32", "f64")
             for e in ("msd_ls", "solve_msd", "cis", "solve_cis", "add", "reset", "sincos")]
    roots = [r for r in roots if r in sizes]
    stack, estimated = stack_depths(frames, prologue, calls, tails, roots, core)
    stack_est = {}
    for prec in ("f32", "f64"):
        for est, ents in entry_groups(prec).items():
            if est == "incremental":
                continue
            ents = ents + [f"aoa_add_{prec}", f"aoa_reset_{prec}"]
            stack_est[f"{est}_{prec}"] = max(stack[e]["bytes"] for e in ents if e in stack)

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
        sol = get("solve_msd", m)
        sc = one["by_fn"].get("aoa_sincos_f32", 0)
        row = {
            "msd_oneshot": one["insns"],
            "msd_oneshot_split": split(one["by_fn"]),
            "sincos_per_call": sc / (2 * m),
            "reset_plus_adds": add["insns"],
            "add_per_uav": (add["insns"] - add["by_fn"].get("aoa_reset_f32", 0)) / m,
            "add_split": split(add["by_fn"]),
            "solve_msd_split": split(sol["by_fn"]),
            "solve_cis_split_k3": split(get("solve_cis", m, 3)["by_fn"]),
            "solve_msd": sol["insns"],
            "msd_incremental_total": add["insns"] + sol["insns"],
            "solve_cis": {k: get("solve_cis", m, k)["insns"] for k in K_LIST},
            "cis_oneshot": {k: get("cis_oneshot", m, k)["insns"] for k in K_LIST},
            "stack_measured": {"msd_oneshot": one["stack"], "reset_add": add["stack"],
                               "solve_msd": sol["stack"],
                               "solve_cis": max(get("solve_cis", m, k)["stack"] for k in K_LIST),
                               "cis_oneshot": max(get("cis_oneshot", m, k)["stack"] for k in K_LIST)},
        }
        insns[m] = row
    f64 = {w["what"]: {"m": w["m"], "k": w["k"], "insns": w["insns"], "stack": w["stack"],
                       "by_fn": w["by_fn"]}
           for w in win if w["what"].endswith("_f64")}

    m20 = insns[20]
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
        "bench_window_overhead": overhead,
        "targets": {k: {"measured": v, "target": t, "met": v <= t} for k, (v, t) in targets.items()},
    }
    with open(os.path.join(HERE, "footprint.json"), "w", encoding="utf-8") as f:
        json.dump(result, f, indent=2, sort_keys=False)
        f.write("\n")
    print_markdown(result)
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
    p("\naoa3d_example = the flight-controller use (f32: reset/add, solve_msd, solve_cis, "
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
    p("| M | MSD-LS one-shot | reset + M adds | solve_msd | add+solve | CIS solve K=1 | K=3 | K=5 | "
      "CIS one-shot K=1 | K=3 | K=5 |")
    p("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for m, v in r["instructions_f32"].items():
        p(f"| {m} | {v['msd_oneshot']} | {v['reset_plus_adds']} | {v['solve_msd']} | "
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
                              ("solve_msd", v["solve_msd_split"], v["solve_msd"])):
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
    p("## Targets\n")
    p("| target | measured | limit | met |")
    p("|---|---:|---:|:---:|")
    for k, v in r["targets"].items():
        p(f"| {k} | {v['measured']} | {v['target']} | {'yes' if v['met'] else 'NO'} |")
    p("| no heap (malloc not linked) | " + ("none" if not r["heap_symbols_linked"] else
                                          ",".join(r["heap_symbols_linked"])) +
      f" | - | {'yes' if not r['heap_symbols_linked'] else 'NO'} |")


if __name__ == "__main__":
    sys.exit(main())
