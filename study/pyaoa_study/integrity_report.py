"""The integrity section of REPRODUCTION.md: tables, verdicts per target
and the figure, from :func:`pyaoa_study.integrity.integrity`'s data.

A target is *met* if the whole 95 % Monte Carlo interval (+- 1.96 SE) is
inside it, *not met* if the whole interval is outside, *unresolved*
otherwise (the convention of the MSD-WLS section).
"""

from __future__ import annotations

import math
from typing import Dict, List, Optional

from .integrity import INTEGRITY_TRIAL_FACTOR
from .paths import mdrender
from .textfmt import f as _f, pm as _pm

__all__ = ["integrity_facts", "draw_integrity", "row_label", "TARGETS",
           "POINT_WORDS", "METHOD_WORDS"]

#: (point, method, quantity, lower, upper, what): the issue's targets
TARGETS = (
    ("hetero", "MSD-WLS, per-UAV sigma", "gap_db", -math.inf, 0.3,
     "MSD-WLS with per-UAV sigmas within 0.3 dB of its CRLB"),
    ("gps", "MSD-WLS, position_sigma", "gap_db", -math.inf, 0.3,
     "MSD-WLS with position_sigma within 0.3 dB of the CRLB with position "
     "uncertainty"),
    ("gps", "MSD-WLS, position_sigma", "nees_mean", 2.7, 3.3,
     "its mean NEES within 10 % of 3"),
    ("faults 10 %", "FDE", "gap_db", -math.inf, 1.0,
     "FDE, 10 % faulty UAVs: within 1 dB of the clairvoyant CRLB"),
    ("faults 10 %", "FDE", "caught", 0.95, 1.0,
     "FDE, 10 % faulty UAVs: every faulty UAV excluded in >= 95 % of trials"),
    ("no faults", "FDE", "any_excl", 0.0, 0.01,
     "FDE, no faults: trials with any exclusion <= 1 % (pfa = 1e-3)"),
)


def _interval(v, se, lo, hi) -> str:
    a, b = v - 1.96 * se, v + 1.96 * se
    if a >= lo and b <= hi:
        return "met"
    if b < lo or a > hi:
        return "not met"
    return "unresolved"


def _find(rows, point, method) -> Optional[Dict]:
    return next((r for r in rows if r["point"] == point
                 and r["method"] == method), None)


def _se_of(r, q):
    return r[{"gap_db": "gap_se_db", "nees_mean": "nees_se"}.get(q, q + "_se")]


def _fmt(q, v, se):
    return _pm(100 * v, 100 * se, 2) + " %" if q in ("caught", "any_excl") \
        else _pm(v, se, 3 if q == "nees_mean" else 2)


def _targets_table(rows) -> str:
    body = []
    for point, method, q, lo, hi, what in TARGETS:
        r = _find(rows, point, method)
        if r is None:
            continue
        v, se = r[q], _se_of(r, q)
        body.append([what, _fmt(q, v, se), f"**{_interval(v, se, lo, hi)}**"])
    return mdrender.table(["target", "measured (± SE)", "verdict"], body)


def _rows_table(rows) -> str:
    body = []
    for r in rows:
        fde = "caught" in r
        body.append([POINT_WORDS.get(r["point"], r["point"]), r["method"],
                     f"{_pm(r['mse_db'], r['mse_se_db'])} ({_f(r['median_db'])})",
                     _f(r["bound_db"]), _pm(r["gap_db"], r["gap_se_db"]),
                     _pm(r["nees_mean"], r["nees_se"]),
                     _fmt("caught", r["caught"], r["caught_se"]) if fde and r["n_faulty"] else "-",
                     _fmt("any_excl", r["false_excl"], r["false_excl_se"]) if fde else "-",
                     r["untrusted"] if fde else "-", r["n_fail"]])
    return mdrender.table(
        ["case", "method", "MSE dB (median)", "bound dB", "MSE - bound (dB)",
         "mean NEES", "all faulty excluded", "a healthy UAV excluded",
         "untrusted", "failures"], body)


def _detect_table(det) -> str:
    body = [[f"{d['size']:g} ({d['size_sigma']:.1f} sigma)",
             _fmt("caught", d["caught"], d["caught_se"]),
             _fmt("any_excl", d["any_excl"], d["any_excl_se"]),
             _fmt("any_excl", d["false_excl"], d["false_excl_se"]),
             _pm(d["gap_db"], d["gap_se_db"]), d["untrusted"]] for d in det]
    return mdrender.table(
        ["fault size, rad (both angles)", "all faulty excluded",
         "test failed (any exclusion)", "a healthy UAV excluded",
         "FDE MSE - clairvoyant CRLB (dB)", "untrusted"], body)


def _limits_table(lim) -> str:
    def cell(r, tag):
        n = r[f"n_lev_{tag}"]
        return "-" if not n else \
            f"{_fmt('caught', r[f'excl_lev_{tag}'], r[f'excl_lev_{tag}_se'])} ({n})"
    body = [[r["case"], r["size"], _fmt("caught", r["caught"], r["caught_se"]),
             _f(r["faulty_lev_mean"], 2), cell(r, "lt_0p3"), cell(r, "0p3_0p5"),
             cell(r, "ge_0p5")] for r in lim]
    return mdrender.table(
        ["faults", "size, rad", "all faulty excluded", "mean leverage of the "
         "faulty UAVs", "faulty UAVs excluded, leverage < 0.3 (count)",
         "0.3-0.5", ">= 0.5"], body)


def _pct(r, key) -> str:
    return "-" if r is None else f"{100 * r[key]:.1f} %"


def _limits_facts(it) -> Dict:
    """The numbers the reading quotes, from the limits rows (``-`` when a
    case was not run)."""
    lim = it.get("limits") or []

    def case(faulty, angles, size):
        return next((r for r in lim if r["faulty"] == faulty
                     and r["angles"] == angles and r["size"] == size), None)
    rng = "{:g}-{:g}".format(*it["params"]["fault_range"])
    both, one = case("random", "both", "0.2"), case("random", "any", rng)
    az, near = case("random", "az", rng), case("nearest", "both", "0.2")
    near_r, azh = case("nearest", "both", rng), case("nearest_h", "az", rng)
    f10 = _find(it["rows"], "faults 10 %", "FDE")
    return {
        "int_limits_table": _limits_table(lim),
        "int_lim_trials": lim[0]["trials"] if lim else "-",
        "int_lim_02_low": _pct(both, "excl_lev_lt_0p3"),
        "int_lim_02_high": _pct(both, "excl_lev_ge_0p5"),
        "int_lim_02_nearest": _pct(near, "caught"),
        "int_lim_nearest": _pct(near_r, "caught"),
        "int_lim_azh": _pct(azh, "caught"),
        "int_lim_az_low": _pct(az, "excl_lev_lt_0p3"),
        "int_lim_az_high": _pct(az, "excl_lev_ge_0p5"),
        "int_lim_any": _pct(one, "caught"),
        "int_lim_both10": _pct(f10, "caught"),
    }


def integrity_facts(it, figs, figure_facts) -> Dict:
    """The template's integrity facts; ``figure_facts`` is the report's
    figure helper (``_figure_facts``)."""
    p = it["params"]
    return {
        **figure_facts(figs, "integrity", "integrity", "integrity"),
        "int_m": p["m"], "int_trials": p["trials"],
        "int_factor": INTEGRITY_TRIAL_FACTOR,
        "int_sigma2_db": f"{p['sigma2_db']:g}",
        "int_spread": f"{p['spread_decades']:g}",
        "int_gps": f"{p['gps_sigma']:g}", "int_pfa": f"{p['pfa']:g}",
        "int_max_excl": p["max_exclusions"],
        "int_fault_range": "{:g}-{:g}".format(*p["fault_range"]),
        "int_targets_table": _targets_table(it["rows"]),
        "int_caption": (
            f"Integrity, M = {p['m']} UAVs, sigma^2 = {p['sigma2_db']:g} dB "
            f"re 1 rad^2, {p['trials']} trials per point. (a) MSE minus its "
            "bound per case and method (linear dB axis; bars: 95 % "
            "intervals; dotted and dashed lines: the 0.3 and 1 dB targets). "
            "(b) FDE against the size of the fault, 10 % faulty UAVs off in "
            "both angles: trials where every faulty UAV was excluded, where "
            "the test failed (any exclusion), and where a healthy UAV was "
            "excluded; the dotted line is 95 %."),
        "int_rows_table": _rows_table(it["rows"]),
        "int_detect_table": _detect_table(it["detect"]),
        **_limits_facts(it),
    }


#: the figure's words for the points and methods of the integrity rows
#: (their CSV names are the study's internal ones)
POINT_WORDS = {"hetero": "unequal UAV noise", "gps": "UAV position error",
               "no faults": "no faulty UAV"}
METHOD_WORDS = {"MSD-WLS, per-UAV sigma": "MSD-WLS, each UAV's $\\sigma$",
                "MSD-WLS, one common sigma": "MSD-WLS, one common $\\sigma$",
                "MSD-WLS, position_sigma": "MSD-WLS, position error given",
                "MSD-WLS, positions taken as exact":
                    "MSD-WLS, positions taken as exact",
                "MSD-WLS alone": "MSD-WLS, no exclusion",
                "FDE": "FDE (detect and exclude)"}


def row_label(r) -> str:
    """A row of the integrity figure in words: ``case:`` and, on a second
    line, the method."""
    point = POINT_WORDS.get(r["point"], r["point"])
    if point.startswith("faults "):
        point = point[len("faults "):] + " faulty UAVs"
    return f"{point}:\n{METHOD_WORDS.get(r['method'], r['method'])}"


def _gap_panel(ax, rows) -> None:
    y = list(range(len(rows)))
    ax.errorbar([r["gap_db"] for r in rows], y,
                xerr=[1.96 * r["gap_se_db"] for r in rows], fmt="o", ms=3,
                color="k", capsize=1.5, linestyle="none", label="_gap")
    ax.axvline(0.0, color="k", lw=0.8)
    for x, ls in ((0.3, ":"), (1.0, "--")):
        ax.axvline(x, color="tab:gray", ls=ls, lw=0.8)
    ax.set_yticks(y)
    ax.set_yticklabels([row_label(r) for r in rows], fontsize=7,
                       linespacing=1.0)
    ax.invert_yaxis()
    ax.set_xlabel("MSE $-$ bound (dB)")
    ax.grid(True, axis="x", alpha=0.3)


def _detect_panel(ax, det) -> None:
    x = [d["size"] for d in det]
    for key, label, mk, ls in (
            ("caught", "all faulty UAVs\nexcluded", "o", "-"),
            ("any_excl", "test failed\n(any exclusion)", "s", "--"),
            ("false_excl", "a healthy UAV\nexcluded", "x", ":")):
        ax.errorbar(x, [d[key] for d in det],
                    yerr=[1.96 * d[key + "_se"] for d in det], marker=mk,
                    ms=3.5, capsize=1.5, linestyle=ls, label=label,
                    markerfacecolor="none" if mk == "s" else None)
    ax.set_xscale("log")
    ticks = [v for v in x if v in (0.03, 0.05, 0.1, 0.2, 0.3)] or x
    ax.set_xticks(ticks)
    ax.set_xticklabels([f"{v:g}" for v in ticks])
    ax.minorticks_off()
    ax.set_xlabel("fault size (rad)")
    ax.set_ylabel("fraction of trials")
    ax.axhline(0.95, color="tab:gray", ls=":", lw=0.8)
    ax.grid(True, alpha=0.3)
    # beside the panel: inside, it would cover a curve
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), handlelength=1.8,
              labelspacing=0.6, frameon=False)


def draw_integrity(plt, it):
    """(a) gap to the bound per case and method, 95 % intervals, on a
    linear dB axis; (b) detection against the fault size.  A page wide."""
    from .figstyle import PAGE, panel_tag

    fig, (a, b) = plt.subplots(1, 2, figsize=(PAGE, 3.6), layout="constrained",
                               gridspec_kw={"width_ratios": [1.0, 1.0]})
    _gap_panel(a, it["rows"])
    _detect_panel(b, it["detect"])
    panel_tag(a, "a")
    panel_tag(b, "b")
    return fig
