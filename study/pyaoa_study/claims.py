"""The claims table C1-C7: the paper's statements, the criteria by which the
measurements decide them, and the verdicts.

The criteria are fixed here, printed in REPRODUCTION.md, and never adjusted
toward the paper's numbers.  Each ``_cN`` function reads the experiment
results, decides the verdict from its flags, and states what it measured
(+- one Monte Carlo standard error) in one line for the table.
"""

from __future__ import annotations

import math
from typing import Dict, List

from .stats import paired_db_diff
from .textfmt import lvl as _lvl, pm as _pm

__all__ = ["CLAIM_CRITERIA", "CLAIM_TEXT", "PAPER_RANGE", "evaluate_claims",
           "paper_levels", "paired", "verdict"]

PAPER_RANGE = (-30.0, 0.0)  # the paper's Fig. 3 noise range, dB
C1_TARGET, C1_TOL = 8.0, 2.0  # "about 8 dB": 8 +- 2 dB
C2_TOL = 1.0  # "approach the CRLB": MSE at most 1 dB above the bound
C3_TOL = 1.0  # "about the same / similar": within 1 dB
C4_TOL = 0.5  # "almost identical to the CRLB": within 0.5 dB
C5_RATE, C5_RATE_TOL = 16.5, 4.0  # "about 16.5 dB per iteration"
C5_CONV_TOL = 0.5  # converged: random start within 0.5 dB of LS start
C6_K, C6_TOL = 3, 0.1  # "two or three iterations are enough"
C7_TOL, C7_MAX_DB = 0.10, -10.0  # mean ratio within 10 %, sigma^2 <= -10 dB

CLAIM_CRITERIA = {
    "C1": f"gain of MSD-LS and of CIS (K=3) over conventional LS within "
          f"{C1_TARGET:g} +- {C1_TOL:g} dB at every Fig. 3 level in "
          f"[{PAPER_RANGE[0]:g}, {PAPER_RANGE[1]:g}] dB: holds if at all, "
          "partly if at some (method, level) points",
    "C2": f"MSE of MSD-LS and of CIS (K=3) at most {C2_TOL:g} dB above the "
          "mean CRLB trace at every level in the paper's range (being below "
          "the bound counts as approaching it): holds / partly / does not",
    "C3": f"|CIS K=3 - MSD-LS|, |MSD-LS - BR-PLE| and |CIS K=3 - BR-PLE| all "
          f"<= {C3_TOL:g} dB at every level: holds / partly / does not",
    "C4": f"|MLE - CRLB| <= {C4_TOL:g} dB at every level: holds / partly / "
          "does not",
    "C5": f"(i) from the random start, CIS at the last K within "
          f"{C5_CONV_TOL:g} dB of CIS from the LS start, and (ii) initial "
          f"rate MSE_dB(K=0) - MSE_dB(K=1) within {C5_RATE:g} +- "
          f"{C5_RATE_TOL:g} dB/iteration, at every Fig. 5 level: holds if "
          "both, partly if some, does not if neither",
    "C6": f"from the MSD-LS start, CIS within {C6_TOL:g} dB of its last-K "
          f"MSE after at most {C6_K} iterations, at every Fig. 5 level",
    "C7": f"the paper's estimator (eq. sigma2, CIS K=3): mean ratio to the "
          f"true sigma^2 within 1 +- {C7_TOL:g} at every level <= "
          f"{C7_MAX_DB:g} dB: holds; partly if only the consistent estimator "
          "from the same residuals is; does not hold if neither",
}

CLAIM_TEXT = {
    "C1": "MSD-LS and CIS are about 8 dB better than conventional LS.",
    "C2": "Both approach the CRLB at all noise levels shown.",
    "C3": "CIS and MSD-LS perform about the same; both are similar to BR-PLE.",
    "C4": "MLE is almost identical to the CRLB.",
    "C5": "CIS converges from any initial value, at about 16.5 dB per "
          "iteration.",
    "C6": "With an LS initial value, two or three CIS iterations are enough.",
    "C7": "CIS estimates the angle-noise level along with the position.",
}

_NAN = float("nan")


def verdict(flags: List[bool]) -> str:
    """holds (all flags), partly (some), does not hold (none)."""
    if not flags:
        return "not measured"
    if all(flags):
        return "holds"
    if any(flags):
        return "partly"
    return "does not hold"


def _where(items) -> str:
    return " (at: " + ", ".join(items) + " dB)" if items else ""


def _show_levels(levels):
    shown = [s for s in levels if s in (-30.0, -20.0, -10.0, 0.0)]
    return shown or list(levels)


def paper_levels(f3) -> List[float]:
    """The Fig. 3 levels inside the paper's noise range."""
    return [s for s in f3["params"]["sigma2_db"]
            if PAPER_RANGE[0] <= s <= PAPER_RANGE[1]]


def paired(f3, s, a, b):
    """Paired MSE difference (dB) a - b at Fig. 3 level s, with its SE."""
    err = f3["errors"]
    if (s, a) not in err or (s, b) not in err:
        return _NAN, _NAN
    return paired_db_diff(err[(s, a)], err[(s, b)])


def _claim(cid, measured, flags, extra_verdict=None) -> Dict:
    return {"claim": cid, "statement": CLAIM_TEXT[cid],
            "measured": measured, "criterion": CLAIM_CRITERIA[cid],
            "verdict": extra_verdict or verdict(flags)}


def _missing(cid, what) -> Dict:
    return {"claim": cid, "statement": CLAIM_TEXT[cid],
            "measured": f"not measured in this run (needs --figure {what})",
            "criterion": CLAIM_CRITERIA[cid], "verdict": "not measured"}


def _pairwise(f3, pairs, test, nd, name):
    """Paired differences at each paper level for each (a, b) pair: the
    flags ``test(g)``, the text per pair, and where the test held."""
    lv = paper_levels(f3)
    show = _show_levels(lv)
    flags, parts, where = [], [], []
    for a, b in pairs:
        cells = []
        for s in lv:
            g, se = paired(f3, s, a, b)
            flags.append(test(g))
            if flags[-1]:
                where.append(f"{name(a, b)} {_lvl(s)}")
            if s in show:
                cells.append(f"{_lvl(s)} dB: {_pm(g, se, nd)}")
        parts.append("; ".join(cells))
    return flags, parts, where


def _c1(f3) -> Dict:
    meths = ("MSD-LS", "CIS K=3")
    flags, parts, where = _pairwise(
        f3, [("LS", m) for m in meths], lambda g: abs(g - C1_TARGET) <= C1_TOL,
        1, lambda _a, b: b)
    text = [f"{m} gain over LS: {p}" for m, p in zip(meths, parts)]
    text.append(f"within {C1_TARGET:g} ± {C1_TOL:g} dB at {sum(flags)}/"
                f"{len(flags)} (method, level) points" + _where(where))
    return _claim("C1", ". ".join(text), flags)


def _c2(f3) -> Dict:
    meths = ("MSD-LS", "CIS K=3")
    flags, parts, where = _pairwise(
        f3, [(m, "CRLB") for m in meths], lambda g: g <= C2_TOL, 2,
        lambda a, _b: a)
    text = [f"{m} minus CRLB: {p}" for m, p in zip(meths, parts)]
    text.append(f"at most {C2_TOL:g} dB above at {sum(flags)}/{len(flags)} "
                "points" + _where(where))
    return _claim("C2", ". ".join(text), flags)


def _c3(f3) -> Dict:
    pairs = (("CIS K=3", "MSD-LS"), ("MSD-LS", "BR-PLE"), ("CIS K=3", "BR-PLE"))
    flags, parts, where = _pairwise(
        f3, pairs, lambda g: abs(g) <= C3_TOL, 2, lambda a, b: f"{a} vs {b}")
    text = [f"{a} minus {b}: {p}" for (a, b), p in zip(pairs, parts)]
    text.append(f"within {C3_TOL:g} dB at {sum(flags)}/{len(flags)} "
                "(pair, level) points" + _where(where))
    return _claim("C3", ". ".join(text), flags)


def _c4(f3) -> Dict:
    lv = paper_levels(f3)
    show = _show_levels(lv)
    flags, cells, where = [], [], []
    for s in lv:
        g, se = paired(f3, s, "MLE", "CRLB")
        flags.append(abs(g) <= C4_TOL)
        if not flags[-1]:
            where.append(f"{_lvl(s)} ({_pm(g, se)})")
        if s in show:
            cells.append(f"{_lvl(s)} dB: {_pm(g, se)}")
    return _claim("C4", "MLE minus CRLB: " + "; ".join(cells)
                  + f". Within {C4_TOL:g} dB at {sum(flags)}/{len(flags)} "
                  "levels" + (f" (not at {', '.join(where)} dB)" if where else ""),
                  flags)


def _per_level(summ, fmt) -> str:
    return "; ".join(f"{_lvl(s['sigma2_db'])} dB: {fmt(s)}" for s in summ)


def _c5(f5) -> Dict:
    summ = f5["summary"]
    klast = f5["params"]["iterations"]
    conv = [abs(s["random_gap_db"]) <= C5_CONV_TOL for s in summ]
    rate = [abs(s["slope_initial_db"] - C5_RATE) <= C5_RATE_TOL for s in summ]
    txt = ("initial rate (random start): "
           + _per_level(summ, lambda s: _pm(s["slope_initial_db"],
                                            s["slope_initial_se_db"]))
           + f" dB/iteration. After K = {klast}, random start minus LS start: "
           + _per_level(summ, lambda s: (
               f"{_pm(s['random_gap_db'], s['random_gap_se_db'])} dB "
               f"({100 * s['converged_fraction']:.1f} % of trials at the "
               "same point)")))
    return _claim("C5", txt, conv + rate)


def k_needed(k, klast) -> str:
    """An iteration count, or ``>K`` when the criterion was never met."""
    return f"{k}" if k is not None else f">{klast}"


def _c6(f5) -> Dict:
    summ = f5["summary"]
    klast = f5["params"]["iterations"]
    flags = [s["ls_k_within_0p1"] is not None and s["ls_k_within_0p1"] <= C6_K
             for s in summ]
    txt = (f"iterations needed (MSD-LS start) to stay within {C6_TOL:g} dB of "
           f"K = {klast}: "
           + _per_level(summ, lambda s: k_needed(s["ls_k_within_0p1"], klast))
           + ". But iterating makes CIS worse than its start: K = 0 "
           f"(= MSD-LS) minus K = {klast}: "
           + _per_level(summ, lambda s: _pm(s["ls_gain_db"], s["ls_gain_se_db"]))
           + " dB")
    if any(s.get("convls_k_within_0p1") is not None
           or math.isfinite(s.get("convls_klast_db", _NAN)) for s in summ):
        txt += (". From the conventional-LS start (the paper's text): "
                + _per_level(summ, lambda s: k_needed(
                    s.get("convls_k_within_0p1"), klast)) + " iterations")
    return _claim("C6", txt, flags)


def _ratio_range(rs) -> str:
    lo = min(rs, key=lambda r: r["mean_ratio"])
    hi = max(rs, key=lambda r: r["mean_ratio"])
    return (f"{_pm(lo['mean_ratio'], lo['mean_ratio_se'], 3)} .. "
            f"{_pm(hi['mean_ratio'], hi['mean_ratio_se'], 3)}")


def _c7(nz) -> Dict:
    sel = [r for r in nz["rows"] if r["sweep"] == "sigma2"
           and r["sigma2_db"] <= C7_MAX_DB]
    paper = [r for r in sel if r["estimator"] == "CIS sigma2_paper"]
    cons = [r for r in sel if r["estimator"] == "CIS sigma2"]
    pf = [abs(r["mean_ratio"] - 1) <= C7_TOL for r in paper]
    cf = [abs(r["mean_ratio"] - 1) <= C7_TOL for r in cons]
    txt = (f"mean estimate / true sigma^2 over sigma^2 <= {C7_MAX_DB:g} dB "
           f"(M = {nz['params']['m']}): paper's eq. sigma2 "
           f"{_ratio_range(paper)}; consistent estimator "
           f"{_ratio_range(cons)}") if paper and cons else "no data"
    if pf and all(pf):
        v = "holds"
    elif cf and all(cf):
        v = "partly"
    else:
        v = "does not hold"
    if pf and not all(pf):
        txt += " (the printed formula does not estimate sigma^2)"
    return _claim("C7", txt, pf, v if paper else "not measured")


def evaluate_claims(res: Dict) -> List[Dict]:
    """The claims table: one dict per claim C1..C7 with ``claim``,
    ``statement``, ``measured`` (text, +- one Monte Carlo standard error),
    ``criterion`` and ``verdict`` (holds / partly / does not hold / not
    measured), computed from the experiment results."""
    needs = (("fig3", (("C1", _c1), ("C2", _c2), ("C3", _c3), ("C4", _c4))),
             ("fig5", (("C5", _c5), ("C6", _c6))),
             ("noise", (("C7", _c7),)))
    rows = []
    for exp, claims in needs:
        r = res.get(exp)
        rows += [_missing(cid, exp) if r is None else fn(r)
                 for cid, fn in claims]
    return rows
