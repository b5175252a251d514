"""The firmware report's analysis and rendering, without the ARM toolchain:
the saved firmware_example/footprint.json is the input (report.py
--from-json renders from it the same way)."""

import copy
import json
import re
import sys
from pathlib import Path

import pytest

FW = Path(__file__).resolve().parents[2] / "firmware_example"
sys.path.insert(0, str(FW))

import report_analyse as an  # noqa: E402
import report_entries as en  # noqa: E402
import report_render as rd  # noqa: E402


@pytest.fixture
def facts():
    return json.loads((FW / "footprint.json").read_text(encoding="utf-8"))


def _dir_key():
    return next(b.key for b in en.BUDGETS if b.measure == en.Cycles("msd_ls_dir"))


def test_saved_verdicts_are_what_the_analysis_decides(facts):
    targets, comparisons = an.verdicts(facts, facts["estimators_present"])
    assert targets == facts["targets"] and comparisons == facts["comparisons"]
    for key in facts["targets"]:
        if "one-shot" in key or "direction" in key:
            assert f"M={en.BUDGET_M}" in key


def test_direction_budget_not_built_is_null_and_not_met(facts):
    present = [n for n in facts["estimators_present"] if n != "msd_ls_dir"]
    t = an.verdict(next(b for b in en.BUDGETS if b.key == _dir_key()), facts, present)
    assert t["measured"] is None and t["met"] is False
    assert "entry point not present: aoa_msd_ls_dir_f32" in t["note"]


def test_direction_budget_picked_up_when_present(facts):
    budget = next(b for b in en.BUDGETS if b.key == _dir_key())
    present = sorted(set(facts["estimators_present"]) | {"msd_ls_dir"})
    f = copy.deepcopy(facts)
    f["instructions_f32"][str(en.BUDGET_M)].pop("msd_ls_dir", None)
    t = an.verdict(budget, f, present)   # built, but no bench window yet
    assert t["measured"] is None and not t["met"] and "msd_dir_oneshot" in t["note"]
    f["instructions_f32"][str(en.BUDGET_M)]["msd_ls_dir"] = {"one_shot": 999}
    t = an.verdict(budget, f, present)   # counted, but no cycle estimate
    assert t["measured"] is None and not t["met"] and "no cycle estimate" in t["note"]
    row = {"one_shot": 999, "one_shot_cycles": [1400, 1500]}
    f["instructions_f32"][str(en.BUDGET_M)]["msd_ls_dir"] = row
    assert an.verdict(budget, f, present) == {"measured": [1400, 1500], "target": 1500,
                                              "met": True}
    row["one_shot_cycles"] = [1400, 1501]   # met only at the LOW end: not met
    t = an.verdict(budget, f, present)
    assert t["met"] is False and t["note"].startswith("not met at the HIGH end")
    row["one_shot_cycles"] = [1501, 1600]
    t = an.verdict(budget, f, present)
    assert t["met"] is False and t["note"].startswith("not met")
    if "cycle_model" in facts:   # the profile line that says where the cycles go
        assert "vdiv/vsqrt" in t["note"] and "vdiv," in t["note"]


def _window(what, m, k, insns, by_fn):
    return {"what": what, "m": m, "k": k, "stack": 8, "insns": insns, "by_fn": by_fn}


def test_a_new_entry_is_one_row():
    """An estimator with a count (e.g. FDE with 0, 1, 2 exclusions) gets
    its per-count figures from its table row alone."""
    fde = en.Entry("fde", "FDE", "fde_oneshot", "solve_fde", count="E", counts=(0, 1, 2),
                   split_count=1)
    core = {"aoa_fde_f32", "aoa_solve_fde_f32", "fde_step_f32"}
    add = _window("reset_add", 20, 0, 100, {})
    wins = an.Windows([add] + [_window(w, 20, k, 1000 * (k + 1) + n, {"fde_step_f32": 7, "other": 3})
                               for k in (0, 1, 2) for w, n in (("fde_oneshot", 1), ("solve_fde", 0))])
    row = an.entry_row(fde, 20, wins, add, core)
    assert row["one_shot"] == {"0": 1001, "1": 2001, "2": 3001}
    assert row["add_plus_solve"] == {"0": 1100, "1": 2100, "2": 3100}
    assert row["split_at"] == 1 and row["solve_split"] == {"other core": 7, "caller/loop": 3}
    assert an.entry_row(fde, 8, wins, add, core) is None   # no window at M = 8


def test_category():
    core = {"cis_solve_f32", "aoa_cis_f32", "fill_state_f32", "cov_check_f32"}
    assert an.category("cis_solve_f32", core) == "cis loops"
    assert an.category("aoa_cis_f32", core) == "entry body"
    assert an.category("fill_state_f32", core) == "checks+planes"
    assert an.category("cov_check_f32", core) == "other core"
    assert an.category("__aeabi_dmul", core) == "runtime"
    assert an.category("other", core) == "caller/loop"


def test_render_every_placeholder_filled(facts):
    text = rd.report(facts) + rd.readme_section(facts)
    assert "$" not in text.replace("$$", "")
    # every budget of the saved facts appears in the README section
    for key in facts["targets"]:
        assert key in text
    v = facts["instructions_f32"][str(en.BUDGET_M)]["msd_ls"]["one_shot"]
    assert f"| {v} |" in rd.readme_section(facts)


@pytest.mark.parametrize("mnemonic, cls", [
    ("vmul.f32", "fp-arith"), ("vsqrt.f32", "fp-arith"), ("vcvt.f32.s32", "fp-arith"),
    ("vcmpe.f32", "fp-cmp"), ("vmrs", "fp-cmp"), ("vldr", "fp-mem"), ("vldmia", "fp-mem"),
    ("vpush", "fp-mem"), ("vmov.f32", "fp-mov"), ("ldr.w", "mem"), ("push", "mem"),
    ("ble.n", "branch"), ("bl", "branch"), ("cbz", "branch"), ("itt", "branch"),
    ("bic.w", "alu"), ("add.w", "alu"), ("cmp", "alu"), ("bfi", "alu")])
def test_classify(mnemonic, cls):
    assert an.classify(mnemonic) == cls


def test_class_table_counts_every_executed_instruction():
    asm = {0x10: ("f", "vadd.f32", ""), 0x14: ("f", "bne.n", ""), 0x20: ("g", "ldr", "")}
    table = an.class_table({0x10: 20, 0x14: 20, 0x20: 1}, asm)
    assert table == {"f": {"fp-arith": 20, "branch": 20}, "g": {"mem": 1}}


def test_saved_cis_profile_adds_up_and_bound_is_recomputed(facts):
    """The class profile of the CIS window covers the core's share of the
    window (the bench's own call code is the rest), and the saved bound is
    what the analysis computes from the saved profiles."""
    prof = facts["profiles"]["cis_oneshot"]
    insns = facts["instructions_f32"][str(en.BUDGET_M)]["cis"]["one_shot"]["3"]
    core = sum(sum(v.values()) for v in prof.values())
    assert insns - 40 < core <= insns
    msd = facts["instructions_f32"][str(en.BUDGET_M)]["msd_ls"]["one_shot"]
    assert an.cis_arithmetic_bound(facts["profiles"], msd) == facts["cis_arithmetic_bound"]


def test_cis_paragraph_without_profiles(facts):
    """A build without CIS (or MSD-LS) has no profile: the paragraph says
    so instead of failing."""
    f = copy.deepcopy(facts)
    f["profiles"].pop("cis_oneshot")
    f["cis_arithmetic_bound"] = an.cis_arithmetic_bound(f["profiles"], 1)
    assert f["cis_arithmetic_bound"] is None
    assert "not measured" in rd.readme_section(f)


def test_header_state_sizes_are_the_measured_m4f_objects(facts):
    """The header's aoa_state_* size formula (32-bit size_t) gives the sizes
    of the state objects measured in the M4F images (AOA_MAX_UAVS=32)."""
    import re

    header = (FW.parent / "include" / "aoa3d.h").read_text(encoding="utf-8")
    text = " ".join(header.split())
    f32 = re.search(r"float 40 \* AOA_MAX_UAVS \+ (\d+) bytes where size_t is 4", text)
    f64 = re.search(r"double 80 \* AOA_MAX_UAVS \+ (\d+)\.", text)
    assert f32 and f64, "the header no longer states the state sizes"
    n = int(re.search(r"AOA_MAX_UAVS=(\d+)", facts["flags"]).group(1))
    objects = facts["static_ram"]["objects"]
    assert objects["aoa3d_bench:state"] == 40 * n + int(f32.group(1))
    assert objects["aoa3d_golden:work_f64"] == 80 * n + int(f64.group(1))


#: what FreeRTOS's ARM_CM4F port puts on a task's stack when it switches
#: away from a task that used the FPU: the extended exception frame (26
#: words) with 4 bytes of alignment, and r4-r11, r14, s16-s31 (25 words)
FREERTOS_CM4F_CONTEXT = 26 * 4 + 4 + 25 * 4


def _integration_md():
    return (FW.parent / "docs" / "INTEGRATION.md").read_text(encoding="utf-8")


def test_integration_task_stack_table_is_the_measured_stacks(facts):
    """docs/INTEGRATION.md's RTOS task-stack rows are the report's measured
    worst stacks per estimator plus the FreeRTOS CM4F context."""
    import re

    per = facts["stack"]["per_estimator"]
    names = {"MSD-LS": "msd_ls", "MSD-LS from directions": "msd_ls_dir", "CIS": "cis",
             "MSD-WLS": "msd_wls", "FDE": "fde"}
    text = _integration_md()
    assert f"{FREERTOS_CM4F_CONTEXT} bytes" in text
    for title, key in names.items():
        row = re.search(rf"^\| {re.escape(title)} \| (\d+) \| (\d+) \| (\d+) \| (\d+) \|$",
                        text, re.M)
        assert row, f"INTEGRATION.md has no task-stack row for {title}"
        a, a_ctx, b, b_ctx = map(int, row.groups())
        assert (a, b) == (per[f"{key}_f32"], per[f"{key}_f64"]), title
        assert (a_ctx, b_ctx) == (a + FREERTOS_CM4F_CONTEXT, b + FREERTOS_CM4F_CONTEXT), title


def test_integration_state_size_table_follows_the_header():
    """docs/INTEGRATION.md's state-size rows follow the header's formula
    (Cortex-M: 32-bit size_t)."""
    import re

    text = _integration_md()
    rows = re.findall(r"^\| ([\d,]+)(?: \(default\))? \| ([\d,]+) \| ([\d,]+) \|$", text, re.M)
    assert len(rows) >= 3
    for n, f32, f64 in rows:
        n, f32, f64 = (int(x.replace(",", "")) for x in (n, f32, f64))
        assert (f32, f64) == (40 * n + 60, 80 * n + 112), n


def test_selftest_cost_is_measured_and_the_golden_run_calls_it(facts):
    """The boot-time self-test ran on the M4F (the golden image calls both
    precisions) and its cost is in footprint.json, both precisions."""
    assert "golden: self-test f32 AOA_OK, f64 AOA_OK" in facts["golden_run"]["lines"]
    # ... and on the M4F's FPU it fails once the rounding mode is changed
    assert ("golden: self-test f32, FPSCR round toward zero: AOA_ERR_SELFTEST "
            "(caught)") in facts["golden_run"]["lines"]
    assert facts["golden_run"]["exit_status"] == 0
    st = facts["selftest"]
    assert set(st) == {"f32", "f64"}
    for p, s in st.items():
        assert s["instructions"] > 0 and s["stack_static"] >= s["stack_painted"] > 0
        assert s["stack_path"][0] == f"aoa_selftest_sized_{p}"
        assert 0 < s["own_bytes"] < s["linked_bytes"]
        assert f"aoa_selftest_sized_{p}" in s["own"]
    # soft-float double costs more than the FPU's float
    assert st["f64"]["instructions"] > 10 * st["f32"]["instructions"]
    assert "aoa_selftest_f32" in rd.selftest_table(facts)
    bare = dict(facts)
    del bare["selftest"]
    assert "not measured" in rd.selftest_table(bare)  # an older footprint.json


def test_header_states_the_measured_selftest_cost(facts):
    """The header's self-test cost figures are the measured ones (within
    the rounding it writes them with)."""
    import re

    header = (FW.parent / "include" / "aoa3d.h").read_text(encoding="utf-8")
    text = " ".join(re.sub(r"^\s*\* ?", "", line) for line in header.splitlines())
    text = " ".join(text.split())
    m = re.search(r"float about (\d+) instructions .*?, (\d+) bytes of stack .*?"
                  r"(\d+\.\d) kB of its own code and tables; double \(soft-float\) "
                  r"about (\d+) instructions and (\d+) bytes of stack.*?grows by "
                  r"about (\d+\.\d) kB", text)
    assert m, "the header no longer states the self-test's cost"
    f32, f64 = facts["selftest"]["f32"], facts["selftest"]["f64"]

    def near(stated, measured, rel=0.05):
        return abs(float(stated) - measured) <= rel * measured

    assert near(m.group(1), f32["instructions"])
    assert near(m.group(2), f32["stack_static"])
    assert near(float(m.group(3)) * 1000, f32["own_bytes"])
    assert near(m.group(4), f64["instructions"])
    assert near(m.group(5), f64["stack_static"])
    assert near(float(m.group(6)) * 1000, f32["added_to_msd_ls_cis"])
    c = re.search(r"float about \d+ instructions \((\d+) to (\d+) cycles", text)
    assert c and "cycles" in f32, "the header no longer states the cycles"
    assert near(c.group(1), f32["cycles"][0], 0.1) and near(c.group(2), f32["cycles"][1], 0.1)


def test_firmware_example_runs_the_selftest_before_estimating():
    """main.c calls aoa_selftest_f32 before its first aoa_add_f32 and
    refuses (exit 2) on failure; the bench measures both precisions."""
    main = (FW / "main.c").read_text(encoding="utf-8")
    body = main[main.index("int main(void)"):]
    assert body.index("aoa_selftest_f32(") < body.index("on_bearing(")
    assert "return 2;" in body[:body.index("aoa_reset_f32(")]
    bench = (FW / "bench_main.c").read_text(encoding="utf-8")
    for label in an.SELFTEST_WINDOWS.values():
        assert f'WINDOW("{label}"' in bench


RTOS = FW / "rtos"
#: docs/INTEGRATION.md's RTOS rows: the row's first cell and the example's task
RTOS_ROWS = {"`aoa_solve_msd_ls_f32`": "msd_ls_f32", "`aoa_solve_msd_wls_f32`": "msd_wls_f32",
             "`aoa_solve_fde_f32`": "fde_f32", "`aoa_solve_msd_ls_f64`": "msd_ls_f64",
             "`aoa_solve_msd_wls_f64`": "msd_wls_f64", "`aoa_solve_fde_f64`": "fde_f64",
             "the three float calls in one task": "any_f32"}


@pytest.fixture
def rtos():
    return json.loads((RTOS / "stack_measured.json").read_text(encoding="utf-8"))


def test_integration_rtos_table_is_the_measured_freertos_stacks(facts, rtos):
    """docs/INTEGRATION.md's "Measured under FreeRTOS" rows: the report's
    call stack, + the CM4F context (computed), and what the FreeRTOS
    example measured in each build (stack_measured.json, which the
    rtos_cmake / rtos_make consumers check a fresh run against): never
    above the computed figure, at most 8 B under it."""
    per_entry = facts["stack"]["per_entry"]
    text = _integration_md()
    assert rtos["context"] == FREERTOS_CM4F_CONTEXT
    assert set(rtos["calls"]) == set(RTOS_ROWS.values())
    assert set(rtos["builds"]) == {"make", "cmake"}
    for label, task in RTOS_ROWS.items():
        row = re.search(rf"^\| {re.escape(label)} \| (\d+) \| (\d+) \| (\d+) \| (\d+) \|$",
                        text, re.M)
        assert row, f"INTEGRATION.md has no FreeRTOS row for {label}"
        core, computed, make, cmake = map(int, row.groups())
        saved = rtos["calls"][task]
        assert core == per_entry[saved["entry"]]["bytes"] == saved["call"], label
        assert computed == core + FREERTOS_CM4F_CONTEXT, label
        assert (make, cmake) == (rtos["builds"]["make"]["measured"][task],
                                 rtos["builds"]["cmake"]["measured"][task]), label
        assert computed - 8 <= min(make, cmake) and max(make, cmake) <= computed, label
    # the one-task row is the deepest of its three calls
    assert rtos["calls"]["any_f32"] == rtos["calls"]["fde_f32"]


def test_integration_rtos_sizing_figures(facts, rtos):
    """The task frames, result sizes and the worked FDE sizing example of
    INTEGRATION.md are the saved measurement's and the report's."""
    text = " ".join(_integration_md().split())
    make = rtos["builds"]["make"]["task_frames"]
    cmake = rtos["builds"]["cmake"]["task_frames"]
    assert (f"in the Make build {make['msd_ls_f32']} B, {make['fde_f32']} B for FDE"
            in text)
    assert {make[t] - cmake[t] for t in make} == {8} and "8 B less in the CMake build" in text
    sizes = rtos["result_sizes"]
    for name, size in sizes.items():
        assert f"`{name}` {'is ' if name == 'aoa_fde_result_f32' else ''}{size} B" in text, name
    assert f"its own frames ({make['fde_f32']} B" in text
    for prec in ("f32", "f64"):
        computed = (facts["stack"]["per_entry"][f"aoa_solve_fde_sized_{prec}"]["bytes"]
                    + FREERTOS_CM4F_CONTEXT)
        total = computed + make[f"fde_{prec}"] + sizes[f"aoa_fde_result_{prec}"]
        assert f"{computed:,} + " in text and f"= {total:,} B" in text, prec
        # + 25 %, at least 256 B, in KB to one decimal
        sized = round(max(total * 1.25, total + 256) / 1000, 1)
        assert f"= {total:,} B, sized at {sized} KB" in text, prec


def test_vendored_freertos_file_list_is_the_folder():
    """VENDORED.md names exactly the files vendored (and no heap file)."""
    kernel = RTOS / "FreeRTOS-Kernel"
    text = (kernel / "VENDORED.md").read_text(encoding="utf-8")
    listed = set(text.split("```text\n", 1)[1].split("```", 1)[0].split())
    present = {p.relative_to(kernel).as_posix() for p in kernel.rglob("*")
               if p.is_file() and p.name != "VENDORED.md"}
    assert listed == present
    assert not any("heap_" in p for p in present)
    assert re.search(r"Commit: `[0-9a-f]{40}`", text)


def _header_text():
    header = (FW.parent / "include" / "aoa3d.h").read_text(encoding="utf-8")
    text = " ".join(re.sub(r"^\s*\* ?", "", line) for line in header.splitlines())
    return " ".join(text.split())


def _int(s):
    return int(s.replace(",", ""))


def test_tracker_is_measured_with_its_budgets(facts):
    """The tracker's bench windows are in the saved report, the worst case
    over several bearings, and its three budgets are decided from them."""
    trk = facts["tracker"]
    for lab, _ in en.TRACKER_WINDOWS:
        w = trk["windows"]["f32"][lab]
        assert w["n"] >= (1 if lab == "trk_start" else 9)  # the start: one window
        assert w["insns_min"] <= w["insns_max"]
        assert w["cycles_max"][0] <= w["cycles_max"][1]
        assert lab in trk["windows"]["f64"]
    keys = [b.key for b in en.BUDGETS if isinstance(b.measure, en.Track)]
    assert len(keys) == 3
    upd = trk["windows"]["f32"]["trk_update"]["insns_max"]
    assert facts["targets"][keys[0]]["measured"] == upd
    assert facts["targets"][keys[2]]["measured"] == max(
        v["bytes"] for v in trk["stack_static"]["f32"].values())
    # a budget over the measured figure is not met and says where they go
    worse = copy.deepcopy(facts)
    worse["tracker"]["windows"]["f32"]["trk_update"]["insns_max"] = 5000
    b = next(b for b in en.BUDGETS if b.key == keys[0])
    v = an.verdict(b, worse, worse["estimators_present"])
    assert v["met"] is False and v["note"].startswith("not met: track_measure_f32")
    md = rd.readme_section(facts)
    assert "**(f) Tracker**" in md and f"{upd:,}" in md


def test_header_states_the_measured_tracker_cost(facts):
    """The header's tracker figures (instructions, cycles, stack, code) are
    the ones the firmware report measured."""
    text = _header_text()
    m = re.search(r"aoa_track_update_f32 \(predict \+ update, one bearing\) ([\d,]+) "
                  r"instructions, ([\d,]+)-([\d,]+) cycles.*?aoa_track_update_dir_f32 "
                  r"([\d,]+); a gated bearing ([\d,]+); aoa_track_predict_f32 ([\d,]+); "
                  r"aoa_track_start_wls_f32 over 4 bearings ([\d,]+)\)", text)
    assert m, "the header no longer states the tracker's cost"
    w = facts["tracker"]["windows"]["f32"]
    assert _int(m.group(1)) == w["trk_update"]["insns_max"]
    assert [_int(m.group(2)), _int(m.group(3))] == w["trk_update"]["cycles_max"]
    assert _int(m.group(4)) == w["trk_update_dir"]["insns_max"]
    assert _int(m.group(5)) == w["trk_gated"]["insns_max"]
    assert _int(m.group(6)) == w["trk_predict"]["insns_max"]
    assert _int(m.group(7)) == w["trk_start"]["insns_max"]
    st = facts["tracker"]["stack_static"]
    s = re.search(r"aoa_track_update_f32 and _dir_f32 (\d+) bytes .*? predict (\d+), "
                  r"init (\d+), start_wls (\d+); aoa_track_update_f64 (\d+)\.", text)
    assert s, "the header no longer states the tracker's stack"
    assert int(s.group(1)) == st["f32"]["aoa_track_update_f32"]["bytes"] == \
        st["f32"]["aoa_track_update_dir_f32"]["bytes"]
    assert int(s.group(2)) == st["f32"]["aoa_track_predict_f32"]["bytes"]
    assert int(s.group(3)) == st["f32"]["aoa_track_init_f32"]["bytes"]
    assert int(s.group(4)) == st["f32"]["aoa_track_start_wls_f32"]["bytes"]
    assert int(s.group(5)) == st["f64"]["aoa_track_update_f64"]["bytes"]
    c = re.search(r"Code: ([\d,]+) bytes \(f32\) beyond what an MSD-WLS firmware", text)
    assert c and _int(c.group(1)) == facts["tracker"]["code"]["f32"]["beyond_msd_wls"]
