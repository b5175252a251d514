"""Analysis of the measurements: code attribution, stack depths, instruction
tables and the budgets' verdicts.

Input: a :class:`report_measure.Link` and the bench windows; output: plain
dicts of figures (the facts that footprint.json holds and the renderer
formats).  The estimators and budgets come from report_entries.py.
"""

import re
from collections import defaultdict

import cycle_model as cm
from report_entries import BUDGET_M, BUDGETS, COMPARISONS, ENTRIES, ENTRY, INCREMENTAL, \
    M_LIST, PRECISIONS, TRACKER_SYMBOLS, TRACKER_WINDOWS, Code, Cycles, Insns, Ratio, \
    Stack, Track


def present_entries(core):
    """The estimators whose float32 one-shot entry point the core defines."""
    return [e for e in ENTRIES if e.oneshot("f32") in core]


def reachable(roots, calls, tails):
    seen, todo = set(), list(roots)
    while todo:
        f = todo.pop()
        if f in seen:
            continue
        seen.add(f)
        todo += list(calls.get(f, ())) + list(tails.get(f, ()))
    return seen


def span_bytes(spans, names):
    """Bytes of the union of the names' address ranges (libgcc has aliases
    and overlapping symbols: __aeabi_dmul = __muldf3, dsub runs into adddf3)."""
    total, hi = 0, -1
    for lo, top in sorted(spans[n] for n in names):
        if top > hi:
            total += top - max(lo, hi)
            hi = top
    return total


# ------------------------------------------------------------------ code --

def _incremental(prec):
    return [f"aoa_{x}_{prec}" for x in INCREMENTAL]


def _base_split(link, base, prec):
    """Split the functions the base estimators (MSD-LS, CIS) and add/reset
    reach: a function reached from one base estimator only (not from
    add/reset) is that estimator's, the rest shared.  Static helpers that
    -O2 inlined have no symbol: their bytes are in the caller."""
    reach = {e.name: reachable(e.symbols(prec), link.calls, link.tails) for e in base}
    inc = reachable(_incremental(prec), link.calls, link.tails)
    fns = {e.name: {} for e in base}
    fns["shared"] = {}
    runtime = {}
    for name in sorted(set().union(inc, *reach.values())):
        if name not in link.sizes:
            continue
        if name not in link.core:
            runtime[name] = link.sizes[name]
            continue
        owners = [n for n, r in reach.items() if name in r]
        group = owners[0] if len(owners) == 1 and name not in inc else "shared"
        fns[group][name] = link.sizes[name]
    return fns, runtime


def _image(link, entries, prec):
    """(core functions, runtime functions) a firmware calling only these
    estimators (and add/reset) links."""
    roots = _incremental(prec) + [s for e in entries for s in e.symbols(prec)]
    reach = reachable(roots, link.calls, link.tails)
    core = {n: link.sizes[n] for n in sorted(reach) if n in link.sizes and n in link.core}
    rt = {n: link.sizes[n] for n in sorted(reach) if n in link.sizes and n not in link.core}
    return core, rt


def _apart(link, entry, prec, base_fns):
    """An estimator outside the MSD-LS/CIS split: the functions it adds to
    what MSD-LS + CIS + add/reset link ("only"), and its whole image."""
    image, rt = _image(link, [entry], prec)
    only = {n: s for n, s in image.items() if n not in base_fns}
    return {"functions_only": only, "functions_image": image, "runtime_functions": rt,
            "bytes": {"only": sum(only.values()), "image": sum(image.values()),
                      "runtime_image": span_bytes(link.spans, rt)}}


def code_sizes(link, present):
    """Core code bytes per estimator and precision (nm sizes after
    --gc-sections), and the images of estimator sets the budgets use."""
    res = {}
    base = [e for e in present if e.base]
    for prec in PRECISIONS:
        fns, runtime = _base_split(link, base, prec)
        tot = {g: sum(v.values()) for g, v in fns.items()}
        b = dict(tot)
        for e in base:
            b[f"{e.name}_image"] = tot[e.name] + tot["shared"]
        b["+".join(e.name for e in base)] = sum(tot.values())
        b["runtime"] = span_bytes(link.spans, runtime)
        base_fns = {n for v in fns.values() for n in v}
        apart = {e.name: _apart(link, e, prec, base_fns) for e in present if not e.base}
        every, every_rt = _image(link, present, prec)
        res[prec] = {"functions": fns, "runtime_functions": runtime, "bytes": b,
                     "estimators": apart,
                     "all_estimators": {"bytes": sum(every.values()),
                                        "runtime": span_bytes(link.spans, every_rt)}}
    res["common"] = {"aoa_status_name": link.sizes.get("aoa_status_name", 0)}
    return res


# ----------------------------------------------------------------- stack --

def stack_depths(link, roots):
    """Worst-case depth: frame + deepest bl callee; a tail branch (b.w)
    reuses the caller's frame.  No recursion in the core: a cycle is an
    error.  Returns ({root: {bytes, path}}, functions whose frame came
    from the disassembly because they have no .su)."""
    memo, est = {}, set()

    def depth(f, path=()):
        if f in path:
            raise RuntimeError("recursion: " + " -> ".join(path + (f,)))
        if f in memo:
            return memo[f]
        if f in link.frames:
            fr = link.frames[f]
        else:
            fr = link.prologue.get(f, 0)
            if f not in link.core:
                est.add(f)
        best, chain = fr, [f]
        for c in sorted(link.calls.get(f, ())):  # sorted: the same path every run
            d, ch = depth(c, path + (f,))
            if fr + d > best:
                best, chain = fr + d, [f] + ch
        for c in sorted(link.tails.get(f, ())):
            d, ch = depth(c, path + (f,))
            if d > best:
                best, chain = d, [f + " (tail)"] + ch
        memo[f] = (best, chain)
        return memo[f]

    out = {r: {"bytes": depth(r)[0], "path": depth(r)[1]} for r in roots}
    return out, sorted(est)


def stack_facts(link, present):
    roots = [s for p in PRECISIONS
             for s in [x for e in present for x in e.symbols(p)]
             + [f"aoa_{x}_{p}" for x in INCREMENTAL + ("sincos",)]]
    per_entry, estimated = stack_depths(link, [r for r in roots if r in link.sizes])
    per_est = {}
    for p in PRECISIONS:
        for e in present:
            ents = [s for s in list(e.symbols(p)) + _incremental(p) if s in per_entry]
            per_est[f"{e.name}_{p}"] = max(per_entry[s]["bytes"] for s in ents)
    return {"per_entry": per_entry, "per_estimator": per_est,
            "frames_from_disassembly": estimated,
            "dynamic_frames": sorted(link.dynamic & set(link.core)),
            "core_indirect_calls": sorted(f for f in link.indirect if f in link.core)}


# ---------------------------------------------------------- instructions --

_CATEGORY = {
    "aoa_sincos": "sincos",
    **{b: "checks+planes" for b in ("sweep", "sweep_in", "sweep_dir", "make_bearing",
                                    "make_bearing_dir", "store_planes", "fill_state",
                                    "fill_state_in", "fill_state_dir")},
    **{b: "accumulate" for b in ("sums_add", "sums_zero")},
    **{b: "solve 3x3" for b in ("invert", "symv", "to_world", "msd_core", "frob2", "nan3")},
    **{b: "cis loops" for b in ("cis_solve", "cis_pass", "cis_plane", "cis_update",
                                "cis_finish")},
    **{b: "wls passes" for b in ("wls_solve", "wls_iterate", "wls_step", "wls_run",
                                 "plane_scales", "scale_normals", "weighted_normal",
                                 "ls_sandwich", "wls_variances", "wls_checks")},
    **{b: "fde" for b in ("fde_solve", "fde_run", "fde_refit", "fde_downdate",
                          "fde_exclude", "fde_reduction", "fde_threshold", "fde_tail")},
}


def category(fn, core):
    """Where an instruction of a window ran: a named part of the core, an
    entry point's own body, another core function, the runtime (libgcc,
    libm), or the caller (the bench: call, loop)."""
    base = re.sub(r"_f(32|64)$", "", fn)
    if base in _CATEGORY:
        return _CATEGORY[base]
    if fn == "other":
        return "caller/loop"
    if fn not in core:
        return "runtime"
    return "entry body" if base.startswith("aoa_") else "other core"


def split(by_fn, core):
    out = defaultdict(int)
    for fn, n in by_fn.items():
        out[category(fn, core)] += n
    return dict(out)


# ------------------------------------------------ instruction classes --

CLASSES = ("fp-arith", "fp-cmp", "fp-mem", "fp-mov", "mem", "branch", "alu")
_FP_ARITH = re.compile(r"^v(add|sub|mul|nmul|div|sqrt|neg|abs|cvt|mla|mls|fma|fms)")
_BRANCH = re.compile(r"^(b|bl|blx|bx|cbz|cbnz|it[te]*|"
                     r"b(eq|ne|cs|cc|hs|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le|al))$")
# The windows profile.py and the report break down by class: CIS K = 3
# (the missed budget) and MSD-LS, the part of it that meets its own.
PROFILED = (("cis_oneshot", BUDGET_M, 3), ("msd_oneshot", BUDGET_M, 0))


def classify(mnemonic):
    """The class of one Thumb-2 / FPv4 mnemonic (see profile.py)."""
    m = mnemonic.split(".")[0]
    if _FP_ARITH.match(m):
        return "fp-arith"
    if m in ("vcmp", "vcmpe", "vmrs"):
        return "fp-cmp"
    if re.match(r"^v(ldr|str|ldm|stm|push|pop)", m):
        return "fp-mem"
    if m.startswith("vmov"):
        return "fp-mov"
    if re.match(r"^(ldr|str|ldm|stm|push|pop)", m):
        return "mem"
    return "branch" if _BRANCH.match(m) else "alu"


def class_table(counts, asm):
    """function -> class -> executed instructions, from a profile
    (address -> count) and the disassembly (address -> (fn, mnemonic, text))."""
    by = defaultdict(lambda: defaultdict(int))
    for pc, n in counts.items():
        fn, mnem, _ = asm[pc]
        by[fn][classify(mnem)] += n
    return {fn: dict(v) for fn, v in by.items()}


def _class_sum(table, cls):
    return sum(v.get(cls, 0) for v in table.values())


def cis_arithmetic_bound(profiles, msd_total):
    """How far the floating-point work alone takes CIS K = 3: MSD-LS's own
    one-shot (msd_total instructions, within its budget) plus the FP
    arithmetic and compares CIS executes beyond MSD-LS's, before any load,
    store, branch or loop counter of its own.  None unless both were
    measured."""
    if msd_total is None or not {"cis_oneshot", "msd_oneshot"} <= profiles.keys():
        return None
    cis, msd = profiles["cis_oneshot"], profiles["msd_oneshot"]
    fp = _class_sum(cis, "fp-arith") - _class_sum(msd, "fp-arith")
    cmp = _class_sum(cis, "fp-cmp") - _class_sum(msd, "fp-cmp")
    return {"msd_ls": msd_total, "added_fp_arith": fp, "added_fp_cmp": cmp,
            "bound": msd_total + fp + cmp,
            "cis_fp_arith": _class_sum(cis, "fp-arith"), "cis_fp_cmp": _class_sum(cis, "fp-cmp")}


# ---------------------------------------------------------------- cycles --

def window_key(what, k):
    """The key of a window's cycle breakdown in the facts (at M = BUDGET_M)."""
    return f"{what} k={k}"


def window_cycles(win, profiles, asm):
    """Estimated cycles of every window from its whole profile (profile_all:
    the bench's code and the markers included), less the empty window's, as
    its instruction count is less the marker overhead: w["cycles"] =
    [LOW, HIGH].  Returns the facts of the estimate: the model (source,
    refill, assumptions, table), the markers' cycles, every executed
    mnemonic (each one has a cost: cycle_model raises on any other) and,
    per float32 window at M = BUDGET_M, the cycles by group with the
    executed vdiv and vsqrt."""
    empty = next(cm.cycles(p, asm) for w, (_, p) in zip(win, profiles) if w["what"] == "empty")
    groups, mnems = {}, set()
    for w, (_, prof) in zip(win, profiles):
        lo, hi = cm.cycles(prof, asm)
        w["cycles"] = [lo - empty[0], hi - empty[1]]
        mnems.update(cm.mnemonics(prof, asm))
        if (w["m"] == BUDGET_M or w["what"].startswith("trk_")) and \
                not w["what"].endswith("_f64"):
            g = cm.by_group(prof, asm)
            g.update(cm.executed_of(prof, asm, ("vdiv", "vsqrt")))
            groups[window_key(w["what"], w["k"])] = g
    return {"source": cm.SOURCE, "refill_p": list(cm.P), "assumptions": list(cm.ASSUMPTIONS),
            "table": [list(r) for r in cm.table_rows()], "marker_cycles": empty,
            "mnemonics": sorted(mnems), f"groups_m{BUDGET_M}": groups}


def where_cycles_go(groups, top=3):
    """The profile line of a window's cycles: its largest groups (by the
    interval's midpoint) with their share, vdiv/vsqrt with their count."""
    parts = {k: v for k, v in groups.items() if isinstance(v, list)}
    total = sum(lo + hi for lo, hi in parts.values()) / 2
    out = []
    for g, (lo, hi) in sorted(parts.items(), key=lambda x: -(x[1][0] + x[1][1]))[:top]:
        span = f"{lo:,}" if lo == hi else f"{lo:,}-{hi:,}"
        what = f"{g} {span} ({100 * (lo + hi) / 2 / total:.0f}%"
        if g == "vdiv/vsqrt":
            what += f": {groups.get('vdiv', 0)} vdiv, {groups.get('vsqrt', 0)} vsqrt"
        out.append(what + ")")
    return "cycles go to " + ", ".join(out)


class Windows:
    """The bench windows by (label, m, k)."""

    def __init__(self, win):
        self.win = {(w["what"], w["m"], w["k"]): w for w in win}

    def get(self, what, m, k=0):
        return self.win.get((what, m, k))

    def labels(self):
        return {w[0] for w in self.win}


def _per_count(entry, fn):
    """fn(k) for every count of the entry: a plain value for an estimator
    without a count, else {str(k): value}."""
    if not entry.count:
        return fn(entry.counts[0])
    return {str(k): fn(k) for k in entry.counts}


def entry_row(entry, m, wins, add, core):
    """One estimator's instructions at M = m, or None without its windows."""
    one = {k: wins.get(entry.oneshot_window, m, k) for k in entry.counts}
    if any(w is None for w in one.values()):
        return None
    row = {"one_shot": _per_count(entry, lambda k: one[k]["insns"]),
           "one_shot_split": split(one[entry.split_count]["by_fn"], core)}
    if entry.count:
        row["split_at"] = entry.split_count
    cyc = all("cycles" in w for w in one.values())
    if cyc:
        row["one_shot_cycles"] = _per_count(entry, lambda k: one[k]["cycles"])
    sol = {k: wins.get(entry.solve_window, m, k) for k in entry.counts}
    if entry.solve_window and all(w is not None for w in sol.values()):
        row["solve"] = _per_count(entry, lambda k: sol[k]["insns"])
        row["add_plus_solve"] = _per_count(entry, lambda k: add["insns"] + sol[k]["insns"])
        row["solve_split"] = split(sol[entry.split_count]["by_fn"], core)
        if cyc and "cycles" in add and all("cycles" in w for w in sol.values()):
            row["solve_cycles"] = _per_count(entry, lambda k: sol[k]["cycles"])
            row["add_plus_solve_cycles"] = _per_count(
                entry, lambda k: [a + b for a, b in zip(add["cycles"], sol[k]["cycles"])])
    return row


def instruction_row(m, wins, present, core):
    """Every figure of one M: the incremental adds, each estimator's
    windows, sincos per call, the painted stack of every window label."""
    add = wins.get("reset_add", m)
    row = {"reset_plus_adds": add["insns"],
           "add_per_uav": (add["insns"] - add["by_fn"].get("aoa_init_f32", 0)) / m,
           "add_split": split(add["by_fn"], core)}
    if "cycles" in add:
        row["reset_plus_adds_cycles"] = add["cycles"]
    sc = wins.get("sincos", 8)  # 8 calls of the public aoa_sincos_f32
    if sc is not None:
        row["sincos_per_call"] = sc["insns"] / 8
    for e in present:
        r = entry_row(e, m, wins, add, core)
        if r is not None:
            row[e.name] = r
    row["stack_measured"] = {
        lab: max(w["stack"] for (what, mm, _), w in wins.win.items() if what == lab and mm == m)
        for lab in sorted(wins.labels(), key=_label_order)
        if lab != "empty" and not lab.endswith("_f64") and not lab.startswith("trk_")
        and any(what == lab and mm == m for (what, mm, _) in wins.win)}
    return row


def _label_order(lab):
    order = ["reset_add"] + [x for e in ENTRIES for x in (e.oneshot_window, e.solve_window) if x]
    return (order.index(lab) if lab in order else len(order), lab)


def instruction_facts(win, present, core):
    wins = Windows(win)
    f32 = {str(m): instruction_row(m, wins, present, core) for m in M_LIST}
    f64 = {w["what"]: {"m": w["m"], "k": w["k"], "insns": w["insns"], "stack": w["stack"],
                       "by_fn": w["by_fn"], **({"cycles": w["cycles"]} if "cycles" in w else {})}
           for w in win if w["what"].endswith("_f64") and not w["what"].startswith("trk_")
           and w["what"] not in SELFTEST_WINDOWS.values()}  # "selftest" in the facts
    return f32, f64


# --------------------------------------------------------------- budgets --

def _insns(facts, q):
    """(value, None) or (None, why not); a Cycles measure: ([LOW, HIGH], None)."""
    e = ENTRY[q.entry]
    row = facts["instructions_f32"][str(BUDGET_M)].get(q.entry)
    if row is None:
        return None, f"no bench window '{e.oneshot_window}' at M={BUDGET_M}"
    form = q.form + ("_cycles" if isinstance(q, Cycles) else "")
    if form not in row:
        if q.form in row:
            return None, f"no cycle estimate of '{e.oneshot_window}' at M={BUDGET_M}"
        return None, f"no bench window '{e.solve_window}' at M={BUDGET_M}"
    v = row[form]
    return (v[str(q.count)] if e.count else v), None


def measure(facts, q):
    """(measured, detail or note) of one budget's measure, from the facts."""
    if isinstance(q, (Insns, Cycles)):
        return _insns(facts, q)
    if isinstance(q, Ratio):
        (a, why_a), (b, why_b) = _insns(facts, q.num), _insns(facts, q.den)
        if a is None or b is None:
            return None, why_a or why_b
        return round(a / b, 3), f"{a} / {b}"
    if isinstance(q, Code):
        if q.source == "map":
            return facts["static_ram"]["images"]["aoa3d_example"]["core_from_map"].get(
                "text+rodata", 0), "aoa3d_example"
        v = facts["code_bytes"][q.prec]["bytes"]["+".join(q.entries)]
        return v + (facts["code_bytes"]["common"]["aoa_status_name"] if q.status_name else 0), None
    if isinstance(q, Track):
        trk = facts.get("tracker")
        if not trk or not trk["windows"].get("f32"):
            return None, "no tracker bench windows"
        if q.kind == "stack":
            return max(v["bytes"] for v in trk["stack_static"]["f32"].values()), None
        w = trk["windows"]["f32"].get(q.window)
        return (None, f"no bench window '{q.window}'") if w is None else (w["insns_max"], None)
    if isinstance(q, Stack):
        per = facts["stack"]["per_estimator"]
        return max(per[f"{e}_{q.prec}"] for e in q.entries), None
    raise TypeError(f"unknown measure {q!r}")


def verdict(budget, facts, present):
    """{measured, target, met[, detail | note]}: an estimator that is not
    built is measured null and not met, never skipped."""
    out = {"measured": None, "target": budget.limit, "met": False}
    absent = [n for n in budget.measure.needs if n not in present]
    if absent:
        out["note"] = "entry point not present: " + ", ".join(
            ENTRY[n].oneshot("f32") for n in absent)
        return out
    value, detail = measure(facts, budget.measure)
    out["measured"] = value
    if value is None:
        out["note"] = detail
        return out
    if isinstance(budget.measure, Cycles):
        out["met"] = value[1] <= budget.limit   # the HIGH end
        if not out["met"]:
            q = budget.measure
            win = ENTRY[q.entry].oneshot_window if q.form == "one_shot" else \
                ENTRY[q.entry].solve_window
            groups = facts.get("cycle_model", {}).get(f"groups_m{BUDGET_M}", {}).get(
                window_key(win, q.count))
            out["note"] = ("not met" if value[0] > budget.limit else
                           "not met at the HIGH end (LOW within)") + (
                f": {where_cycles_go(groups)}" if groups else "")
        return out
    out["met"] = value <= budget.limit
    if isinstance(budget.measure, Track) and not out["met"]:
        out["note"] = tracker_note(facts, budget.measure)
    if detail and isinstance(budget.measure, Ratio):
        out["detail"] = detail
    return out


def verdicts(facts, present_names):
    """The budgets and the further comparisons, each keyed by its name."""
    return ({b.key: verdict(b, facts, present_names) for b in BUDGETS},
            {b.key: verdict(b, facts, present_names) for b in COMPARISONS})


# ------------------------------------------------------------- self-test --

#: bench labels of the self-test windows (one whole call each, m=0 k=0)
SELFTEST_WINDOWS = {"f32": "selftest", "f64": "selftest_f64"}


def selftest_facts(link, win):
    """The boot-time self-test's cost per precision (aoa_selftest_sized_<p>):
    executed instructions of one call (its bench window) and its estimated
    cycles [LOW, HIGH] when the window has them, stack (static
    bound over the call graph, and painted), its own bytes (its functions
    and known-answer tables: the core symbols named *selftest*), the core
    code it links in all (every estimator it checks), and what it adds to
    an image of MSD-LS + CIS + add/reset.  {} when the core has none."""
    wins = Windows(win)
    base_entries = [e for e in ENTRIES if e.base]
    out = {}
    for p in PRECISIONS:
        sym = f"aoa_selftest_sized_{p}"
        w = wins.get(SELFTEST_WINDOWS[p], 0, 0)
        if sym not in link.core or sym not in link.sizes or w is None:
            continue
        own = {n: s for n, s in sorted(link.sizes.items())
               if n in link.core and "selftest" in n and n.endswith("_" + p)}
        reach = reachable([sym], link.calls, link.tails)
        linked = {n: link.sizes[n] for n in sorted(reach)
                  if n in link.sizes and n in link.core}
        linked.update(own)
        base, _ = _image(link, base_entries, p)
        runtime = {n for n in reach if n in link.sizes and n not in link.core}
        depth, _ = stack_depths(link, [sym])
        out[p] = {"instructions": w["insns"], "stack_static": depth[sym]["bytes"],
                  "stack_path": depth[sym]["path"], "stack_painted": w["stack"],
                  "own_bytes": sum(own.values()), "own": own,
                  "linked_bytes": sum(linked.values()),
                  "added_to_msd_ls_cis": sum(s for n, s in linked.items() if n not in base),
                  "runtime_bytes": span_bytes(link.spans, runtime)}
        if "cycles" in w:  # the cycle model's [LOW, HIGH] (window_cycles)
            out[p]["cycles"] = w["cycles"]
    return out


# --------------------------------------------------------------- tracker --

def tracker_facts(link, win):
    """The tracker's cost (aoa_track_*): per bench window label and
    precision the worst instruction count over its bearings (and the
    bearing it was, the best, the count of bearings), the worst estimated
    cycles [max LOW, max HIGH], the largest painted stack; the static
    stack of every entry point; the code it links.  {} without its
    windows."""
    out = {"windows": {}, "stack_static": {}, "code": {}}
    for p in PRECISIONS:
        sfx = "" if p == "f32" else "_f64"
        for lab, _ in TRACKER_WINDOWS:
            ws = [w for w in win if w["what"] == lab + sfx]
            if not ws:
                continue
            worst = max(ws, key=lambda w: w["insns"])
            row = {"n": len(ws), "m": worst["m"], "worst_k": worst["k"],
                   "insns_max": worst["insns"], "insns_min": min(w["insns"] for w in ws),
                   "stack_painted": max(w["stack"] for w in ws), "by_fn": worst["by_fn"]}
            if all("cycles" in w for w in ws):
                row["cycles_max"] = [max(w["cycles"][0] for w in ws),
                                     max(w["cycles"][1] for w in ws)]
            out["windows"].setdefault(p, {})[lab] = row
        syms = [f"aoa_track_{x}_{p}" for x in TRACKER_SYMBOLS]
        syms = [x for x in syms if x in link.sizes]
        if not syms:
            continue
        depth, _ = stack_depths(link, syms)
        out["stack_static"][p] = depth
        reach = reachable(syms + _incremental(p), link.calls, link.tails)
        core = {n: link.sizes[n] for n in sorted(reach) if n in link.sizes and n in link.core}
        runtime = {n for n in reach if n in link.sizes and n not in link.core}
        upd = [x for x in syms if "start_wls" not in x]
        ureach = reachable(upd, link.calls, link.tails)
        ucore = {n: link.sizes[n] for n in sorted(ureach)
                 if n in link.sizes and n in link.core}
        wls, _ = _image(link, [ENTRY["msd_wls"]], p) if "msd_wls" in ENTRY else ({}, None)
        base, _ = _image(link, [e for e in ENTRIES if e.base], p)
        out["code"][p] = {
            "image": sum(core.values()),
            "runtime_image": span_bytes(link.spans, runtime),
            "update_only": sum(ucore.values()),
            "beyond_msd_wls": sum(s for n, s in core.items() if n not in wls),
            "beyond_msd_ls_cis": sum(s for n, s in core.items() if n not in base),
            "functions_own": {n: s for n, s in core.items() if n not in wls},
            "functions_update": ucore}
    return out if out["windows"] else {}


def tracker_floor(table):
    """FP arithmetic and compares of a class profile (the pinned operation
    order: none can go without changing the numbers)."""
    return _class_sum(table, "fp-arith") + _class_sum(table, "fp-cmp")


def tracker_note(facts, q):
    """Why a tracker budget is not met: where the instructions go."""
    trk = facts.get("tracker") or {}
    if q.kind == "stack":
        st = trk.get("stack_static", {}).get("f32", {})
        worst = max(st.items(), key=lambda kv: kv[1]["bytes"])
        return "not met: " + " > ".join(worst[1]["path"])
    prof = (facts.get("profiles") or {}).get(q.window)
    if not prof:
        return "not met"
    tot = {fn: sum(v.values()) for fn, v in prof.items()}
    top = sorted(tot.items(), key=lambda kv: -kv[1])[:3]
    return ("not met: " + ", ".join(f"{fn} {n:,}" for fn, n in top) +
            f"; its FP arithmetic and compares alone (the pinned operation order) "
            f"{tracker_floor(prof):,}")
