"""Did this run reproduce the committed results?  Every curve and claim of
a run, compared with a reference run's CSVs (by default the committed
``docs/data/``) within Monte Carlo error.

A point of a curve is a value with its Monte Carlo standard error (the
study's :func:`pyaoa_study.stats.batch_se`, which widens the error of
heavy-tailed figures such as conventional LS's MSE).  The difference d of
the two runs' values agrees if ``|d| <= Z_MAX * SE_d``, SE_d the combined
standard error ``sqrt(SE_run^2 + SE_ref^2)``: two independent runs (another
seed) agree at 4 SE except with probability about 6e-5 per Gaussian point,
so over the ~1100 values of a full run a re-seeded run is flagged once in
about 15 (fewer: the values of a curve are correlated); the default run
uses the committed seed, and a rerun with it on another machine (the last
digits differ) agrees by far.  A count (the MLE's runs at its iteration cap, failures) is
compared as a rate k/n with its binomial error (variance k(n - k)/n, at
least 1/2, so that 0 against 3 of 8000 agrees and 0 against 30 does not).
Values without an error (the trial count, a bin's edges) must be equal;
non-finite values must be the same (NaN against NaN agrees).

A claim agrees if its verdict is the committed one and every ``a ± b``
its "measured" text quotes agrees (with half a unit of the last printed
digit for each value's rounding); a verdict that flips while its values
agree is reported as such (a point at the edge of its criterion).

Wall-clock times (``timings.csv``) are not compared.  A figure whose trial
count differs from the reference's (a ``--quick`` run against the committed
8000 trials) is *not compared*: small runs carry biases (10 log10 of a
mean of few heavy-tailed errors) that their own error bars do not cover.
"""

from __future__ import annotations

import csv
import math
import re
from pathlib import Path
from typing import Callable, Dict, List, Optional, Sequence, Tuple

from .claims import CLAIM_TEXT

__all__ = ["Z_MAX", "CURVES", "CLAIM_FIGURES", "FIGURE_NAMES", "load_tables",
           "compare_figure", "compare_claims", "compare", "final_line"]

#: agreement: |difference| <= Z_MAX combined standard errors
Z_MAX = 4.0

#: a value's error: the name of its SE column, COUNT (a count of trials,
#: binomial error on the row's ``trials``), or None (must be equal)
COUNT = "<count>"

#: the figure of each experiment, in words, for the verdict lines
FIGURE_NAMES = {
    "fig3": "Fig. 3, MSE vs noise level",
    "fig4": "Fig. 4, MSE vs number of UAVs",
    "fig5": "Fig. 5, CIS convergence",
    "noise": "noise-level estimates",
    "wls": "MSD-WLS efficiency and NEES",
    "integrity": "integrity: per-UAV noise, UAV position error, FDE",
    "tracking": "tracking a moving emitter: RMSE vs PCRLB, NEES",
    "rare": "rare events: FDE's false-alarm rate at pfa 1e-4 to 1e-6",
}

_SWEEP = [("mse_db", "mse_se_db"), ("flagged", COUNT),
          ("n_fail", COUNT), ("trials", None)]
_INT = [("mse_db", "mse_se_db"), ("gap_db", "gap_se_db"),
        ("nees_mean", "nees_se"), ("caught", "caught_se"),
        ("false_excl", "false_excl_se"), ("any_excl", "any_excl_se"),
        ("n_fail", COUNT), ("trials", None)]

#: experiment -> [(CSV file, key columns, [(value column, error)])]
#: (medians and percentiles have no standard error in the CSVs: not
#: compared; the past-pole counts are rates of Fig. 3's trials)
CURVES: Dict[str, List[Tuple[str, Tuple[str, ...], List]]] = {
    "fig3": [("fig3.csv", ("sigma2_db", "method"), _SWEEP),
             ("fig3_past_pole.csv", ("sigma2_db",),
              [("past_pole_trials", "<count of fig3>")])],
    "fig4": [("fig4.csv", ("m", "method"), _SWEEP)],
    "fig5": [("fig5.csv", ("sigma2_db", "init", "k"),
              [("mse_db", "mse_se_db"), ("n_fail", COUNT), ("trials", None)]),
             ("fig5_summary.csv", ("sigma2_db",),
              [("slope_initial_db", "slope_initial_se_db"),
               ("random_gap_db", "random_gap_se_db"),
               ("ls_gain_db", "ls_gain_se_db")])],
    "noise": [("noise.csv", ("sweep", "sigma2_db", "m", "estimator"),
               [("mean_ratio", "mean_ratio_se"), ("n_fail", COUNT),
                ("trials", None)])],
    "wls": [("wls.csv", ("sigma2_db", "passes", "sigma_mode"),
             [("mse_db", "mse_se_db"), ("gap_db", "gap_se_db"),
              ("nees_mean", "nees_se"), ("nees_frac_q95", "nees_frac_q95_se"),
              ("n_fail", COUNT), ("trials", None)])],
    "integrity": [("integrity.csv", ("point", "method"), _INT),
                  ("integrity_detection.csv", ("size",), _INT),
                  ("integrity_limits.csv", ("case",),
                   [("caught", "caught_se"),
                    ("excl_lev_lt_0p3", "excl_lev_lt_0p3_se"),
                    ("excl_lev_0p3_0p5", "excl_lev_0p3_0p5_se"),
                    ("excl_lev_ge_0p5", "excl_lev_ge_0p5_se"),
                    ("trials", None)])],
    "tracking": [("tracking.csv", ("case", "tracker", "t_lo"),
                  [("pos_rmse", "pos_rmse_se"), ("vel_rmse", "vel_rmse_se"),
                   ("nees_mean", "nees_se"), ("trials", None)]),
                 ("tracking_summary.csv", ("case", "tracker"),
                  [("pos_ratio", "pos_ratio_se"), ("vel_ratio", "vel_ratio_se"),
                   ("nees_mean", "nees_mean_se"),
                   ("final_mse_db", "final_mse_db_se"),
                   ("vs_wls_db", "vs_wls_db_se"), ("gated", "gated_se"),
                   ("vs_clean_db", "vs_clean_db_se"), ("n_fail", COUNT),
                   ("trials", None)])],
    "rare": [("rare.csv", ("m", "pfa"), [("alarms", COUNT), ("trials", None)])],
}

#: claim -> the experiments its measurements come from
CLAIM_FIGURES = {"C1": ("fig3",), "C2": ("fig3",), "C3": ("fig3",),
                 "C4": ("fig3",), "C5": ("fig5",), "C6": ("fig5",),
                 "C7": ("noise",)}

Tables = Dict[str, List[Dict[str, str]]]


def load_tables(data_dir: Path) -> Tables:
    """Every CSV of ``data_dir`` as rows of strings (``{}`` if missing)."""
    out: Tables = {}
    d = Path(data_dir)
    if not d.is_dir():
        return out
    for f in sorted(d.glob("*.csv")):
        with open(f, newline="", encoding="utf-8") as fh:
            out[f.name] = list(csv.DictReader(fh))
    return out


def _num(s: Optional[str]) -> Optional[float]:
    if s is None or s == "":
        return None
    try:
        return float(s)
    except ValueError:
        return None


class _Diff:
    """One compared value: d, its allowed interval, |d| in SE."""

    def __init__(self, where: str, new: float, ref: float, se: float):
        self.where, self.new, self.ref, self.se = where, new, ref, se
        self.d = new - ref
        self.z = 0.0 if self.d == 0 else (abs(self.d) / se if se > 0
                                           else math.inf)

    @property
    def ok(self) -> bool:
        return self.z <= Z_MAX

    def text(self) -> str:
        lim = Z_MAX * self.se
        return (f"{self.where}: {self.new:.6g} vs {self.ref:.6g}, "
                f"d = {self.d:+.3g}, allowed +-{lim:.3g} ({Z_MAX:g} SE): "
                f"{self.z:.1f} SE")


def _rate(k: float, n: float) -> Tuple[float, float]:
    """A count k of n trials as a rate and its binomial SE."""
    var = max(k * (n - k) / n if n > 0 else k, 0.5)
    return k / n, math.sqrt(var) / n


def _value_diffs(name, keys, specs, new_rows, ref_rows, problems,
                 trials_of=None) -> List[_Diff]:
    """The compared values of one CSV; unmatched points and unequal
    values without an error go to ``problems``."""
    def key(r):
        return tuple(r.get(k, "") for k in keys)
    new = {key(r): r for r in new_rows}
    ref = {key(r): r for r in ref_rows}
    for k in ref.keys() - new.keys():
        problems.append(f"{name} {_fmt_key(keys, k)}: in the committed "
                        "results, not in this run")
    for k in new.keys() - ref.keys():
        problems.append(f"{name} {_fmt_key(keys, k)}: in this run, not in "
                        "the committed results")
    diffs = []
    for k in [k for k in ref if k in new]:
        a, b = new[k], ref[k]
        for col, err in specs:
            where = f"{name} {col} [{_fmt_key(keys, k)}]"
            va, vb = a.get(col), b.get(col)
            if va in (None, "") and vb in (None, ""):
                continue
            xa, xb = _num(va), _num(vb)
            if xa is None or xb is None:
                problems.append(f"{where}: {va!r} vs {vb!r} committed")
                continue
            if not (math.isfinite(xa) and math.isfinite(xb)):
                if not (xa == xb or (math.isnan(xa) and math.isnan(xb))):
                    problems.append(f"{where}: {va} vs {vb} committed")
                continue
            if err is None:
                if xa != xb:
                    problems.append(f"{where}: {va} vs {vb} committed "
                                    "(must be equal)")
                continue
            if err in (COUNT, "<count of fig3>"):
                na = _num(a.get("trials")) if err == COUNT else trials_of[0]
                nb = _num(b.get("trials")) if err == COUNT else trials_of[1]
                if not na or not nb:
                    continue
                (ra, sa), (rb, sb) = _rate(xa, na), _rate(xb, nb)
                diffs.append(_Diff(where + " (rate)", ra, rb,
                                   math.hypot(sa, sb)))
                continue
            sa, sb = _num(a.get(err)), _num(b.get(err))
            if sa is None or sb is None or not (math.isfinite(sa)
                                                and math.isfinite(sb)):
                if xa != xb:
                    problems.append(f"{where}: {va} vs {vb} committed, no "
                                    "finite standard error")
                continue
            diffs.append(_Diff(where, xa, xb, math.hypot(sa, sb)))
    return diffs


def _fmt_key(keys, k) -> str:
    return ", ".join(f"{c}={v}" for c, v in zip(keys, k))


def _trials(rows) -> Optional[str]:
    return rows[0].get("trials") if rows else None


def compare_figure(exp: str, new: Tables, ref: Tables) -> Dict:
    """Compare one experiment's curves; ``{"exp", "status", "line",
    "details"}``, status ``reproduced``, ``not reproduced`` or
    ``not compared``."""
    label = f"{exp} ({FIGURE_NAMES.get(exp, exp)})"
    files = CURVES[exp]
    first = files[0][0]
    if first not in ref:
        return {"exp": exp, "status": "not compared", "details": [],
                "line": f"{label}: not compared: no {first} in the "
                        "committed results"}
    tn, tr = _trials(new.get(first, [])), _trials(ref[first])
    if tn != tr:
        return {"exp": exp, "status": "not compared", "details": [],
                "line": f"{label}: not compared: {tn} trials per point, "
                        f"the committed results {tr}"}
    problems: List[str] = []
    diffs: List[_Diff] = []
    t3 = (_num(_trials(new.get("fig3.csv", []))),
          _num(_trials(ref.get("fig3.csv", []))))
    for name, keys, specs in files:
        if name not in ref and name not in new:
            continue
        diffs += _value_diffs(name, keys, specs, new.get(name, []),
                              ref.get(name, []), problems, t3)
    bad = [d for d in diffs if not d.ok]
    worst = max(diffs, key=lambda d: d.z, default=None)
    n = len(diffs)
    if not bad and not problems and diffs and all(d.d == 0 for d in diffs):
        return {"exp": exp, "status": "reproduced", "details": [],
                "line": f"{label}: reproduced: {n} values, every one equal "
                        "to the committed one"}
    if not bad and not problems:
        w = (f"largest: {worst.text()}" if worst
             else "no value with an error")
        return {"exp": exp, "status": "reproduced", "details": [],
                "line": f"{label}: reproduced: {n} values within "
                        f"{Z_MAX:g} SE ({w})"}
    details = [d.text() for d in sorted(bad, key=lambda d: -d.z)] + problems
    return {"exp": exp, "status": "not reproduced", "details": details,
            "line": f"{label}: NOT reproduced: {len(bad)} of {n} values "
                    f"beyond {Z_MAX:g} SE"
                    + (f", {len(problems)} other differences" if problems
                       else "")
                    + (f"; worst: {worst.text()}" if bad else
                       f"; first: {problems[0]}")}


_PM = re.compile(r"(-?\d+(?:\.(\d+))?) ± (\d+(?:\.\d+)?)")


def _quoted(text: str) -> Dict[str, Tuple[float, float, float]]:
    """The ``a ± b`` of a claim's measured text, by their context (the
    words before each since the last ``;`` or sentence end, e.g. ``MLE
    minus CRLB: -30 dB:``): context -> (a, b, rounding unit)."""
    out: Dict[str, Tuple[float, float, float]] = {}
    for m in _PM.finditer(text):
        start = max(text.rfind(";", 0, m.start()),
                    text.rfind(". ", 0, m.start()))
        key = text[start + 1:m.start()].strip()
        while key in out:
            key += "'"
        out[key] = (float(m.group(1)), float(m.group(3)),
                    10.0 ** -len(m.group(2) or ""))
    return out


def claim_name(c: str) -> str:
    """``C5 (CIS converges from any initial value, ...)``: the claim in
    words."""
    text = CLAIM_TEXT.get(c, "").rstrip(".")
    return f"{c} ({text})" if text else c


def compare_claims(new: Tables, ref: Tables, figs: Dict[str, str]) -> List[Dict]:
    """One verdict per claim of this run; ``figs``: experiment -> its
    figure's status (a claim whose experiments were not compared is not
    compared either)."""
    ref_c = {r["claim"]: r for r in ref.get("claims.csv", [])}
    out = []
    for r in new.get("claims.csv", []):
        c, name = r["claim"], claim_name(r["claim"])
        if r["verdict"] == "not measured":
            out.append({"claim": c, "status": "not compared",
                        "line": f"{name}: not measured in this run"})
            continue
        deps = [figs.get(e, "not compared") for e in CLAIM_FIGURES.get(c, ())]
        if c not in ref_c or "not compared" in deps:
            out.append({"claim": c, "status": "not compared",
                        "line": f"{name}: not compared: its experiments "
                                f"were not compared"})
            continue
        b = ref_c[c]
        qa, qb = _quoted(r["measured"]), _quoted(b["measured"])
        same = r["verdict"] == b["verdict"]
        common = [k for k in qa if k in qb]
        # the rounding of each printed value, half a unit, is allowed too
        ds = [_Diff(k, qa[k][0], qb[k][0], math.hypot(qa[k][1], qb[k][1])
                    + 0.5 * (qa[k][2] + qb[k][2]) / Z_MAX) for k in common]
        worst = max(ds, key=lambda d: d.z, default=None)
        values_ok = all(d.ok for d in ds)
        vals = (f"{len(ds)} quoted values a ± SE, largest |d| "
                f"{worst.z:.1f} SE" + ("" if worst.ok else
                                       f" (at {worst.where!r})")
                if worst else "no quoted value a ± SE in common")
        if same and values_ok:
            status, head = "reproduced", f"reproduced: {r['verdict']!r} as committed"
        elif same:
            status, head = "not reproduced", (
                f"NOT reproduced: {r['verdict']!r} as committed, but its "
                f"values differ beyond {Z_MAX:g} SE")
        else:
            status, head = "not reproduced", (
                f"NOT reproduced: {r['verdict']!r}, committed "
                f"{b['verdict']!r}" + (" (its values agree: a point at the "
                                       "edge of its criterion)" if values_ok
                                       else ""))
        out.append({"claim": c, "status": status, "line": f"{name}: {head}; {vals}"})
    return out


def compare(new: Tables, ref: Tables, names: Sequence[str]) -> Dict:
    """Every figure of ``names`` (besides timing) and every claim;
    ``{"figures": [...], "claims": [...], "reproduced": True/False/None}``
    (None: nothing could be compared)."""
    figs = [compare_figure(e, new, ref) for e in CURVES if e in names]
    status = {f["exp"]: f["status"] for f in figs}
    claims = compare_claims(new, ref, status)
    st = [x["status"] for x in figs + claims]
    done = [s for s in st if s != "not compared"]
    rep = None if not done else all(s == "reproduced" for s in done)
    return {"figures": figs, "claims": claims, "reproduced": rep,
            "partial": rep is not None and len(done) < len(st)}


def final_line(result: Dict, ref_dir: Path) -> str:
    """The run's last line: were the committed results reproduced?"""
    figs, claims = result["figures"], result["claims"]
    if result["reproduced"] is None:
        return (f"Committed results ({ref_dir}): not compared (different "
                "trial counts or nothing in common; see above)")
    nf = sum(f["status"] == "reproduced" for f in figs)
    nc = sum(c["status"] == "reproduced" for c in claims)
    if result["reproduced"]:
        part = " (the rest not compared)" if result["partial"] else ""
        return (f"Committed results ({ref_dir}) REPRODUCED within Monte "
                f"Carlo error ({Z_MAX:g} SE): {nf} figures, {nc} claims"
                + part)
    off = [f["exp"] for f in figs if f["status"] == "not reproduced"] + \
        [c["claim"] for c in claims if c["status"] == "not reproduced"]
    return (f"Committed results ({ref_dir}) NOT reproduced: "
            f"{', '.join(off)} differ beyond Monte Carlo error (see above)")


def report_lines(result: Dict, details: int = 5) -> List[str]:
    """The verdict lines, each figure's first ``details`` differences
    indented under it."""
    lines = []
    for f in result["figures"]:
        lines.append(f["line"])
        lines += ["    " + d for d in f["details"][:details]]
        if len(f["details"]) > details:
            lines.append(f"    ... and {len(f['details']) - details} more")
    lines += [c["line"] for c in result["claims"]]
    return lines


def default_reference() -> Path:
    """The committed results: ``docs/`` of the checkout the study is from."""
    from .paths import DOCS
    return DOCS
