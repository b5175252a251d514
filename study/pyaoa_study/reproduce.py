"""Run the study and write its outputs: CSVs, figures and REPRODUCTION.md.

:func:`run_experiments` runs the experiments of
:mod:`pyaoa_study.experiments` (Fig. 3, Fig. 4, Fig. 5, the noise estimate,
the MSD-WLS evidence, timing); :func:`write_outputs` writes into ``DIR``:

* ``DIR/data/*.csv``: every number behind every figure and table;
* ``DIR/figures/*.png``: the figures, when matplotlib is importable (an
  optional extra); otherwise a note in the report;
* ``DIR/REPRODUCTION.md``: how it was produced, the figures, and the claims
  table C1-C7 with verdicts computed from the measurements by the criteria
  stated in it (:func:`pyaoa_study.claims.evaluate_claims`), rendered from
  ``docs/templates/REPRODUCTION.md.in``.  Never edit it by hand: rerun.
"""

from __future__ import annotations

import csv
import math
import os
import platform
import time
from pathlib import Path
from typing import Dict, List, Optional, Sequence

from . import experiments as E
from . import figures, report
from .claims import evaluate_claims

__all__ = ["FIGURES", "run_experiments", "write_outputs", "default_out_dir",
           "versions", "machine"]

#: experiment names accepted by ``--figure`` (besides ``all``)
FIGURES = ("fig3", "fig4", "fig5", "noise", "wls", "timing")


def _noop(_msg: str) -> None:
    return None


def run_experiments(names: Sequence[str], trials: int, seed: int,
                    progress=None) -> Dict:
    """Run the named experiments; returns ``{name: result}`` plus
    ``"_seconds": {name: wall seconds}``."""
    progress = progress or _noop
    experiments = {"fig3": E.fig3, "fig4": E.fig4, "fig5": E.fig5,
                   "noise": E.noise, "wls": E.wls, "timing": E.timing}
    out, secs = {}, {}
    for name in FIGURES:
        if name in names:
            n = min(trials, E.TIMING_TRIALS) if name == "timing" else trials
            t = time.perf_counter()
            out[name] = experiments[name](trials=n, seed=seed,
                                          progress=progress)
            secs[name] = time.perf_counter() - t
    out["_seconds"] = secs
    return out


# --------------------------------------------------------------------------
# CSV

def _csv_value(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else str(v)
    return v


def _write_csv(path: Path, rows: List[Dict]) -> None:
    if not rows:
        return
    cols = list(rows[0].keys())
    for r in rows:
        cols += [k for k in r if k not in cols]
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=cols, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: _csv_value(r.get(k)) for k in cols})


#: CSV file -> (experiment, key of its rows in the experiment's result)
_CSV = (("fig3.csv", "fig3", "rows"), ("fig3_clipping.csv", "fig3", "clip"),
        ("fig4.csv", "fig4", "rows"), ("fig5.csv", "fig5", "rows"),
        ("fig5_summary.csv", "fig5", "summary"), ("noise.csv", "noise", "rows"),
        ("wls.csv", "wls", "rows"), ("wls_nees_hist.csv", "wls", "hist"),
        ("timing.csv", "timing", "rows"))


def _csv_tables(res: Dict, claims: List[Dict]) -> Dict[str, List[Dict]]:
    t = {name: res[exp][key] for name, exp, key in _CSV if exp in res}
    t["claims.csv"] = claims
    return t


# --------------------------------------------------------------------------
# provenance

def versions() -> Dict[str, str]:
    """Versions of Python, NumPy, pyaoa and the optional packages."""
    import numpy

    import pyaoa
    v = {"python": platform.python_version(), "numpy": numpy.__version__,
         "pyaoa": getattr(pyaoa, "__version__", "unknown")}
    for name, missing in (("scipy", "not installed (not needed)"),
                          ("matplotlib", "not installed (figures skipped)")):
        try:
            v[name] = __import__(name).__version__
        except ImportError:
            v[name] = missing
    return v


def machine() -> str:
    """OS, CPU model and usable cores, for the report's provenance."""
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    try:
        n = len(os.sched_getaffinity(0))
    except AttributeError:
        n = os.cpu_count()
    return (f"{platform.system()} {platform.release()} {platform.machine()}, "
            f"{cpu}, {n} usable cores")


# --------------------------------------------------------------------------
# outputs

def default_out_dir(cwd: Optional[Path] = None) -> Path:
    """``docs`` inside the repository root (a ``docs/`` directory and a
    ``pyproject.toml`` in ``cwd``), else ``./aoa-reproduction``."""
    cwd = Path.cwd() if cwd is None else Path(cwd)
    if (cwd / "docs").is_dir() and (cwd / "pyproject.toml").is_file():
        return cwd / "docs"
    return cwd / "aoa-reproduction"


def report_name(names: Sequence[str]) -> str:
    """REPRODUCTION.md for a full run; a partial run (``--figure X``) gets
    its own file, so that it never replaces the full report."""
    if set(names) >= set(FIGURES):
        return "REPRODUCTION.md"
    return "REPRODUCTION-" + "-".join(names) + ".md"


def write_outputs(res: Dict, out: Path, meta: Dict,
                  progress=None) -> Dict[str, object]:
    """Write CSVs, figures and the report into ``out``; returns
    ``{"claims", "csv": [names], "figures": [names] or None, "markdown"}``."""
    progress = progress or _noop
    out = Path(out)
    data = out / "data"
    data.mkdir(parents=True, exist_ok=True)
    claims = evaluate_claims(res)
    tables = _csv_tables(res, claims)
    for name, rows in tables.items():
        _write_csv(data / name, rows)
    progress(f"wrote {len(tables)} CSV files into {data}")
    figs = figures.write_figures(res, out / "figures")
    progress("figures: " + (f"{len(figs)} PNG files into {out / 'figures'}"
                            if figs is not None else
                            "skipped (matplotlib not importable)"))
    md = report.render(res, claims, meta, figs)
    path = out / report_name(meta.get("figures", list(FIGURES)))
    path.write_text(md, encoding="utf-8")
    progress(f"wrote {path}")
    return {"claims": claims, "csv": sorted(tables), "figures": figs,
            "markdown": path}
