#!/usr/bin/env python3
"""Check the FreeRTOS example's run (rtos_main.c under QEMU) and its task
stacks against the static bound and the saved measurement.

    python3 firmware_example/rtos/rtos_stacks.py LOG --su RTOS_MAIN_SU --build make --check
    python3 firmware_example/rtos/rtos_stacks.py LOG --su RTOS_MAIN_SU --build make --write

LOG is the image's output (QEMU's semihosting; a ctest -V log too: lines
may carry a prefix), RTOS_MAIN_SU the -fstack-usage file of rtos_main.c
(the solver tasks' own frames).  For each solver task the static bound is

    8 (the two words above the initial frame: tasks.c aligns the top
      down to 8 bytes and the port starts one word below; the stacks are
      8-byte aligned arrays of an even number of words)
    + solver_main's frame + the call's wrapper frame (rtos_main.su)
    + the call's worst-case stack (firmware_example/footprint.json,
      stack.per_entry: the firmware report's, -O2)
    + 208 (FreeRTOS ARM_CM4F context with the FPU frame: the hardware's
      extended frame 26 words + 4 bytes of alignment, and the port's
      r4-r11, r14, s16-s31: 25 words)

and the measured stack (given - high-water mark) must lie in
[bound - 16, bound]: never above the bound, and at most 16 bytes below
it (4 of them the frame's alignment pad, which the hardware pushes only
when the stack pointer is not 8-byte aligned at the preemption; the
recorded run is within 8): the preemptions came within a few bytes of
the call's deepest point.  Every
task's verdict must be "ok".  What a call needs of a task's stack,
measured, is the used stack less the task's own frames (they differ
between builds: CMake and Make give this example's own code other
flags).  --check: the call stacks, the task frames and the result sizes
equal the recorded run, firmware_example/rtos/stack_measured.json (what
docs/INTEGRATION.md shows; tests/python/test_firmware_report.py checks
the two agree and that its measured figures lie in the same window), for
the build named by --build make|cmake.  The measured figures themselves
are sampled: whenever the code's timing changes, the ticks land on other
instructions and a figure moves by a few bytes inside the window (a note,
not a failure).  --write: record the build's figures there (the other
build's are kept).  Exit status 0 when every check passed.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
SAVED = HERE / "stack_measured.json"
FOOTPRINT = HERE.parent / "footprint.json"

#: FreeRTOS ARM_CM4F: extended exception frame (26 words) + 4 bytes of
#: alignment + the port's r4-r11, r14, s16-s31 (25 words)
CM4F_CONTEXT = 26 * 4 + 4 + 25 * 4
#: the bytes above the initial frame of an 8-byte aligned stack of an even
#: number of words: tasks.c rounds &stack[N - 1] down to 8 bytes (one word)
#: and pxPortInitialiseStack starts one word below that
PORT_TOP = 8
#: how far under its bound a solver task's measured stack may stay (the
#: recorded run: 8 at most; the sampled figures move by a few bytes when
#: the code's timing changes)
SLACK = 16
#: the core entry each solver task calls, by task
ENTRY = {
    "msd_ls_f32": "aoa_solve_msd_ls_f32", "msd_wls_f32": "aoa_solve_msd_wls_f32",
    "fde_f32": "aoa_solve_fde_sized_f32", "msd_ls_f64": "aoa_solve_msd_ls_f64",
    "msd_wls_f64": "aoa_solve_msd_wls_f64", "fde_f64": "aoa_solve_fde_sized_f64",
}
#: the integrator's task: all three float calls, through solve_any_f32
ANY = {"any_f32": ("msd_ls_f32", "msd_wls_f32", "fde_f32")}

TASK = re.compile(
    r"rtos: task (?P<name>\S+) \((?P<call>[^)]*)\): stack given (?P<given>\d+) B, "
    r"high-water mark (?P<free>\d+) B free, used (?P<used>\d+) B"
    r"(?:; deepest preempted sample (?P<sample>\d+) B; (?P<cases>\d+) cases, "
    r"(?P<solves>\d+) solves, (?P<mismatches>\d+) mismatches, preempted inside the "
    r"call (?P<preempted>\d+) times \((?P<fpu>\d+) with the FPU frame\))?: (?P<verdict>\w+)")
SIZES = re.compile(r"rtos: sizeof (.*) B$")
SUMMARY = re.compile(r"rtos: (\d+) tasks ok, (\d+) failed")


def parse(text):
    tasks, sizes, summary = {}, {}, None
    for line in text.splitlines():
        m = TASK.search(line)
        if m:
            d = {k: (int(v) if v is not None and v.isdigit() else v)
                 for k, v in m.groupdict().items()}
            tasks[d.pop("name")] = d
        m = SIZES.search(line)
        if m:
            for part in m.group(1).split(", "):
                name, value = part.rsplit(" ", 1)
                sizes[name] = int(value)
        m = SUMMARY.search(line)
        if m:
            summary = (int(m.group(1)), int(m.group(2)))
    return tasks, sizes, summary


def su_frames(path):
    """{function: bytes} of a gcc -fstack-usage file."""
    out = {}
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        parts = line.split("\t")
        if len(parts) >= 2:
            out[parts[0].rsplit(":", 1)[-1]] = int(parts[1])
    return out


def analyse(tasks, frames, per_entry):
    """{task: {given, used, bound, ...}} and the list of failed checks."""
    rows, errors = {}, []
    for name, t in tasks.items():
        if t["verdict"] != "ok":
            errors.append(f"task {name}: verdict {t['verdict']}")
        row = {"given": t["given"], "used": t["used"]}
        if name in ENTRY or name in ANY:
            # the deepest of the task's calls (its wrapper's frame + the
            # call's stack); the integrator's task adds its dispatch frame
            calls = [(frames[f"solve_{c}"] + per_entry[ENTRY[c]]["bytes"],
                      frames[f"solve_{c}"], ENTRY[c]) for c in ANY.get(name, (name,))]
            _, wrapper, entry = max(calls)
            call = per_entry[entry]["bytes"]
            own = PORT_TOP + frames["solver_main"] + wrapper
            if name in ANY:
                own += frames[f"solve_{name}"]
            bound = own + call + CM4F_CONTEXT
            row.update(call=call, task_frames=own, bound=bound,
                       sample=t["sample"], preempted=t["fpu"], entry=entry,
                       measured=t["used"] - own)
            if not bound - SLACK <= t["used"] <= bound:
                errors.append(f"task {name}: used {t['used']} B outside [bound - {SLACK}, "
                              f"bound] = [{bound - SLACK}, {bound}] (bound: "
                              f"{own} task + {call} call + {CM4F_CONTEXT} context)")
        rows[name] = row
    missing = sorted((set(ENTRY) | set(ANY)) - set(tasks))
    if missing:
        errors.append(f"no line for task(s) {', '.join(missing)}")
    return rows, errors


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("log", type=Path)
    ap.add_argument("--su", type=Path, required=True, help="rtos_main.c's .su file")
    ap.add_argument("--footprint", type=Path, default=FOOTPRINT)
    ap.add_argument("--saved", type=Path, default=SAVED)
    ap.add_argument("--build", choices=("make", "cmake"), required=True,
                    help="which build made the image (its task frames are saved apart)")
    mode = ap.add_mutually_exclusive_group()
    mode.add_argument("--check", action="store_true", help="compare with --saved")
    mode.add_argument("--write", action="store_true", help="write --saved")
    a = ap.parse_args(argv)

    tasks, sizes, summary = parse(a.log.read_text(encoding="utf-8", errors="replace"))
    errors = []
    if summary is None:
        errors.append("no 'rtos: N tasks ok, M failed' line (the run did not finish)")
    elif summary[1] != 0:
        errors.append(f"{summary[1]} task(s) failed")
    per_entry = json.loads(a.footprint.read_text(encoding="utf-8"))["stack"]["per_entry"]
    rows, more = analyse(tasks, su_frames(a.su), per_entry)
    errors += more
    print(f"{'task':<12} {'given':>6} {'used':>6} {'bound':>6}  (task + call + context)"
          "  call's need, measured (used - task)")
    for name, r in rows.items():
        if "bound" in r:
            print(f"{name:<12} {r['given']:>6} {r['used']:>6} {r['bound']:>6}  "
                  f"({r['task_frames']} + {r['call']} + {CM4F_CONTEXT})  {r['measured']}")
        else:
            print(f"{name:<12} {r['given']:>6} {r['used']:>6}")
    this = {"measured": {n: r["measured"] for n, r in rows.items() if "bound" in r},
            "task_frames": {n: r["task_frames"] for n, r in rows.items() if "bound" in r}}
    saved = json.loads(a.saved.read_text(encoding="utf-8")) if a.saved.exists() else {}
    facts = {"context": CM4F_CONTEXT, "result_sizes": sizes,
             "calls": {n: {k: r[k] for k in ("entry", "call")}
                       for n, r in rows.items() if "bound" in r},
             "builds": dict(saved.get("builds", {}))}
    facts["builds"][a.build] = this
    if a.write:
        if errors:
            print(f"rtos_stacks: not writing {a.saved.name}: the run failed its checks")
        else:
            a.saved.write_text(json.dumps(facts, indent=1, sort_keys=True) + "\n",
                               encoding="utf-8")
            print(f"rtos_stacks: wrote {a.saved}")
    if a.check:
        differ = []
        for key in ("context", "result_sizes", "calls"):
            if saved.get(key) != facts[key]:
                differ.append(f"{key}: {facts[key]}, saved {saved.get(key)}")
        old = saved.get("builds", {}).get(a.build, {})
        if old.get("task_frames") != this["task_frames"]:
            differ.append(f"{a.build} build: task frames {this['task_frames']}, saved "
                          f"{old.get('task_frames')}")
        if set(old.get("measured", {})) != set(this["measured"]):
            differ.append(f"{a.build} build: tasks {sorted(this['measured'])}, saved "
                          f"{sorted(old.get('measured', {}))}")
        if differ:
            errors += differ + [f"the run differs from {a.saved.name}: re-measure with "
                                "--write (both builds) and update docs/INTEGRATION.md"]
        # The sampled figures move by a few bytes whenever the code's timing
        # changes (the ticks land on other instructions); the window above
        # is the check, a difference from the recorded run only a note.
        for name, v in sorted(this["measured"].items()):
            w = old.get("measured", {}).get(name)
            if w is not None and w != v:
                print(f"rtos_stacks: note: {a.build} build, task {name}: measured {v} B, "
                      f"the recorded run {w} B (both within the window)")
    for e in errors:
        print(f"rtos_stacks: FAIL: {e}")
    if not errors:
        print(f"rtos_stacks: {len(rows)} tasks ok, every solver within {SLACK} B under its bound"
              + (", call stacks and task frames as recorded" if a.check else ""))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
