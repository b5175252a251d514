#!/usr/bin/env python3
"""Footprint report of the aoa3d core on a Cortex-M4F (QEMU mps2-an386).

    python3 firmware_example/report.py [--readme]

Builds the cross project (build/firmware, like run_qemu.sh), then measures
  (a) code bytes of the core per estimator and precision (arm-none-eabi-nm
      --size-sort -S on the linked images, after --gc-sections);
  (b) static RAM (.data + .bss) of the state objects and of the images;
  (c) worst-case stack depth per entry point and estimator (-fstack-usage
      frames over the call graph of the linked image; objdump bl/b targets);
  (d) instructions executed per call, counted exactly under QEMU with the
      TCG plugin qemu_plugin/insn_count.c (run twice, must be identical),
      for every estimator of report_entries.ENTRIES the core defines, and
      beside them the Cortex-M4 cycles per call, an interval LOW-HIGH
      estimated from one more run's per-instruction profile of every window
      (executed and taken counts) and the table of cycle_model.py;
  (e) the budgets of report_entries.BUDGETS (measured, target, met; an
      estimator that is not built is measured null, not met);
  (f) the boot-time self-test's cost (aoa_selftest_f32 / _f64: its bench
      windows, stack, own bytes and the code it links);
  (g) the tracker's cost (aoa_track_*: its bench windows "trk_*", the
      worst case over their bearings; stack; the code it links);
writes firmware_example/footprint.json and prints the markdown report
(docs/templates/firmware_report.md.in).  With --readme it also rewrites the
"Measured" section of firmware_example/README.md (between its BEGIN/END
report.py markers; docs/templates/firmware_readme_section.md.in) from the
same figures, with the golden image's summary lines from a QEMU run: the
README's numbers are never typed by hand.

    python3 firmware_example/report.py --from-json [--readme]

renders from the saved footprint.json without building or measuring.

Modules: report_measure.py (tools and their output), report_analyse.py
(attribution, stack, instruction tables, verdicts), report_entries.py (the
estimator and budget tables), report_render.py (facts -> templates).
Environment: FW_BUILD_DIR (default <repo>/build/firmware).
"""
import json
import os
import sys

import report_analyse as an
import report_measure as ms
import report_render as rd

FOOTPRINT = os.path.join(ms.HERE, "footprint.json")


def profiles(link, win, prof_all, asm, extra=()):
    """Executed instructions by class and function of the windows in
    report_analyse.PROFILED and extra (their core instructions: the
    plugin's ranges), from profile_all's run."""
    out = {}
    for what, m, k in tuple(an.PROFILED) + tuple(extra):
        index = next((i for i, w in enumerate(win)
                      if (w["what"], w["m"], w["k"]) == (what, m, k)), None)
        if index is None:  # that estimator is not built
            continue
        raw, prof = prof_all[index]
        if raw != win[index]["raw"]:
            sys.exit(f"report.py: the profile of {what} counted {raw}, "
                     f"the bench {win[index]['raw']}")
        counts = {pc: n for pc, (n, _) in prof.items() if ms.in_ranges(link, asm[pc][0])}
        out[what] = an.class_table(counts, asm)
    return out


def measure_all():
    """Every figure of the report, as the dict footprint.json holds."""
    ms.build()
    link = ms.Link()
    present = an.present_entries(link.core)
    win, overhead = ms.bench_windows(link)
    prof_all = ms.profile_all(link)
    if [raw for raw, _ in prof_all] != [w["raw"] for w in win]:
        sys.exit("report.py: the profiled run counted other windows than the bench's")
    asm = ms.disassembly(ms.elf("aoa3d_bench"))
    cycle_facts = an.window_cycles(win, prof_all, asm)
    f32, f64 = an.instruction_facts(win, present, link.core)
    facts = dict(ms.versions())
    facts.update({
        "estimators_present": [e.name for e in present],
        "code_bytes": an.code_sizes(link, present),
        "static_ram": ms.static_ram(link),
        "heap_symbols_linked": ms.heap_symbols(link),
        "stack": an.stack_facts(link, present),
        "instructions_f32": f32,
        "instructions_f64_m20": f64,
        "bench_window_overhead": overhead,
        "cycle_model": cycle_facts,
    })
    facts["tracker"] = an.tracker_facts(link, win)
    worst = [(lab, w["m"], w["worst_k"]) for lab, w in
             facts["tracker"].get("windows", {}).get("f32", {}).items()
             if lab in ("trk_update", "trk_update_dir")]
    facts["profiles"] = profiles(link, win, prof_all, asm, worst)
    facts["cis_arithmetic_bound"] = an.cis_arithmetic_bound(
        facts["profiles"], next((w["insns"] for w in win if w["what"] == "msd_oneshot"
                                 and w["m"] == an.BUDGET_M), None))
    facts["targets"], facts["comparisons"] = an.verdicts(facts, facts["estimators_present"])
    facts["golden_run"] = ms.golden_run()
    facts["selftest"] = an.selftest_facts(link, win)
    return facts


def main(argv=None):
    args = sys.argv[1:] if argv is None else argv
    if any(a not in ("--readme", "--from-json") for a in args):
        sys.exit("usage: report.py [--from-json] [--readme]")
    if "--from-json" in args:
        with open(FOOTPRINT, encoding="utf-8") as f:
            facts = json.load(f)
    else:
        facts = measure_all()
        with open(FOOTPRINT, "w", encoding="utf-8") as f:
            json.dump(facts, f, indent=2, sort_keys=False)
            f.write("\n")
    print(rd.report(facts), end="")
    if "--readme" in args:
        rd.update_readme(facts)
    return 0


if __name__ == "__main__":
    sys.exit(main())
