"""The rare-event section of REPRODUCTION.md, from
:func:`pyaoa_study.rare.rare`'s rows: the table and a verdict per (M, pfa).

Verdict: *below pfa* (conservative: fewer false alarms than asked) if the
whole Clopper-Pearson 95 % interval is below pfa, *above pfa* if it is
all above; otherwise *at pfa* if the interval lies within [pfa / 2,
2 pfa], *not resolved* if it is wider (too few trials for that pfa).
"""

from __future__ import annotations

from typing import Dict, List

from .paths import mdrender
from .rare import RARE_TRIAL_FACTOR

__all__ = ["rare_facts", "verdict"]


def verdict(row: Dict) -> str:
    """at pfa / below pfa / above pfa (see the module docstring)."""
    if row["ci_hi"] < row["pfa"]:
        return "below pfa"
    if row["ci_lo"] > row["pfa"]:
        return "above pfa"
    if row["ratio_lo"] >= 0.5 and row["ratio_hi"] <= 2.0:
        return "at pfa"
    return "not resolved"


def _g(v: float) -> str:
    return f"{v:.3g}"


def _table(rows: List[Dict]) -> str:
    body = [[r["m"], 2 * r["m"] - 3, _g(r["pfa"]), f"{r['trials']:,}",
             r["alarms"], _g(r["rate"]),
             f"[{_g(r['ci_lo'])}, {_g(r['ci_hi'])}]",
             f"{r['ratio']:.2f} [{r['ratio_lo']:.2f}, {r['ratio_hi']:.2f}]",
             r["untrusted"], r["other_fail"], f"**{verdict(r)}**"]
            for r in rows]
    return mdrender.table(
        ["M", "dof", "pfa", "trials", "false alarms", "rate",
         "95 % interval", "rate / pfa [95 %]", "untrusted", "other failures",
         "verdict"], body)


def _reading(rows: List[Dict]) -> str:
    by = {}
    for r in rows:
        by.setdefault(verdict(r), []).append(f"M = {r['m']} at {_g(r['pfa'])}")
    parts = [f"{v}: {', '.join(by[v])}" for v in (
        "at pfa", "below pfa", "above pfa", "not resolved") if v in by]
    return ("**Reading.** Verdict per M and pfa (below: the whole 95 % "
            "interval under pfa, the test is conservative; above: the whole "
            "interval over it, more false alarms than asked; at pfa: the "
            "interval holds pfa and lies within [pfa / 2, 2 pfa]; not "
            "resolved: it holds pfa but is wider, too few trials): "
            + "; ".join(parts) + ".")


def rare_facts(rr: Dict, _figs=None) -> Dict:
    """The ``rare_*`` facts of the template."""
    p = rr["params"]
    return {"rare_table": _table(rr["rows"]),
            "rare_reading": _reading(rr["rows"]),
            "rare_trials": f"{p['trials']:,}", "rare_factor": RARE_TRIAL_FACTOR,
            "rare_chunk": f"{p['chunk']:,}",
            "rare_sigma2_db": f"{p['sigma2_db']:g}",
            "rare_max_excl": p["max_exclusions"]}
