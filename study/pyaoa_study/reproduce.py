"""Run the study and write its outputs: CSVs, figures and REPRODUCTION.md.

:func:`run_experiments` runs the experiments of
:mod:`pyaoa_study.experiments` (Fig. 3, Fig. 4, Fig. 5, the noise estimate,
the MSD-WLS evidence, timing), :mod:`pyaoa_study.integrity` and
:mod:`pyaoa_study.tracking` and
:mod:`pyaoa_study.rare` (FDE's false-alarm rate at small pfa), their
chunks through a runner of :mod:`pyaoa_study.engine` (serial, a process
pool, Dask: the same bits); :func:`write_outputs` writes into ``DIR``:

* ``DIR/data/*.csv``: every number behind every figure and table.  All
  but ``timings.csv`` are a function of the seed and the trial count
  alone (a rerun rewrites them byte for byte); ``timings.csv`` holds every
  wall-clock measurement of the run;
* ``DIR/figures/*.{png,svg,pdf}``: the figures in the formats asked for,
  when matplotlib is importable (the ``plot`` extra); otherwise one line
  on the progress stream and a note in the report;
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

import numpy as np

from . import experiments as E
from . import engine, figures, report
from .claims import evaluate_claims
from .integrity import INTEGRITY_TRIAL_FACTOR, integrity
from .tracking import tracking
from .outdir import check_writable, default_out_dir
from .rare import RARE_TRIAL_FACTOR, rare

__all__ = ["FIGURES", "TIMINGS_CSV", "run_experiments", "write_outputs",
           "default_out_dir", "planned_files", "check_outputs", "full_run_clash",
           "timings_rows", "versions", "machine"]

#: the one data file that changes from run to run: wall-clock times
TIMINGS_CSV = "timings.csv"

#: experiment names accepted by ``--figure`` (besides ``all``)
FIGURES = ("fig3", "fig4", "fig5", "noise", "wls", "integrity", "tracking",
           "rare", "timing")


def _noop(_msg: str) -> None:
    return None


def _trials_of(name: str, trials: int) -> int:
    """An experiment's trials per point: the timing batch is capped, the
    integrity section takes INTEGRITY_TRIAL_FACTOR times (at most 10**6);
    the tracking section takes them as they are and runs trials //
    TRACKING_TRIAL_DIVISOR independent runs per case
    (:func:`pyaoa_study.tracking.n_runs`)."""
    if name == "timing":
        return min(trials, E.TIMING_TRIALS)
    if name == "integrity":
        return min(trials * INTEGRITY_TRIAL_FACTOR, 10**6)
    if name == "rare":
        return trials * RARE_TRIAL_FACTOR
    return trials


def run_experiments(names: Sequence[str], trials: int, seed: int,
                    progress=None, runner=None) -> Dict:
    """Run the named experiments, their chunks through ``runner``
    (:mod:`pyaoa_study.engine`; default serial, in this process); returns
    ``{name: result}`` plus ``"_seconds": {name: wall seconds}``."""
    if runner is not None:
        with engine.using(runner):
            return run_experiments(names, trials, seed, progress)
    progress = progress or _noop
    experiments = {"fig3": E.fig3, "fig4": E.fig4, "fig5": E.fig5,
                   "noise": E.noise, "wls": E.wls, "integrity": integrity,
                   "tracking": tracking, "rare": rare, "timing": E.timing}
    out, secs = {}, {}
    for name in FIGURES:
        if name in names:
            n = _trials_of(name, trials)
            t = time.perf_counter()
            out[name] = experiments[name](trials=n, seed=seed,
                                          progress=progress)
            secs[name] = time.perf_counter() - t
    out["_seconds"] = secs
    return out


# --------------------------------------------------------------------------
# CSV

def _csv_value(v):
    """A cell: "" for None, a float's shortest round-trip digits (a NumPy
    float's too: its own repr would write ``np.float64(...)``), a NumPy
    integer as a plain int."""
    if v is None:
        return ""
    if isinstance(v, (float, np.floating)):
        v = float(v)
        return repr(v) if math.isfinite(v) else str(v)
    if isinstance(v, np.integer):
        return int(v)
    return v


def write_csv(path: Path, rows: List[Dict]) -> None:
    """rows (dicts) to a CSV: the columns of every row, in first-seen
    order; nothing written for no rows."""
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
_CSV = (("fig3.csv", "fig3", "rows"), ("fig3_past_pole.csv", "fig3", "past_pole"),
        ("fig4.csv", "fig4", "rows"), ("fig5.csv", "fig5", "rows"),
        ("fig5_summary.csv", "fig5", "summary"), ("noise.csv", "noise", "rows"),
        ("wls.csv", "wls", "rows"), ("wls_nees_hist.csv", "wls", "hist"),
        ("integrity.csv", "integrity", "rows"),
        ("integrity_detection.csv", "integrity", "detect"),
        ("integrity_limits.csv", "integrity", "limits"),
        ("tracking.csv", "tracking", "rows"),
        ("tracking_summary.csv", "tracking", "summary"),
        ("tracking_targets.csv", "tracking", "targets"),
        ("rare.csv", "rare", "rows"))

#: sweep key of the experiments whose results carry ``"timings"`` rows
_TIMED = (("fig3", "sigma2_db"), ("fig4", "m"))


def timings_rows(res: Dict) -> List[Dict]:
    """Every wall-clock measurement of a run, one row each: the batch of
    each method at each Fig. 3 / Fig. 4 point, the timing experiment
    (with the MSE of its batch), and each experiment's total."""
    rows = []
    for exp, key in _TIMED:
        for t in (res.get(exp) or {}).get("timings", []):
            rows.append({"experiment": exp, "sweep": key, "point": t[key],
                         "method": t["method"], "trials": t["trials"],
                         "seconds": t["seconds"],
                         "seconds_per_1000": 1000.0 * t["seconds"] / t["trials"]})
    if res.get("timing"):
        tm = res["timing"]
        rows += [{"experiment": "timing", "sweep": "sigma2_db",
                  "point": tm["params"]["sigma2_db"], **r} for r in tm["rows"]]
    rows += [{"experiment": exp, "method": "(whole experiment)", "seconds": v}
             for exp, v in res.get("_seconds", {}).items()]
    return rows


def _csv_tables(res: Dict, claims: List[Dict]) -> Dict[str, List[Dict]]:
    t = {name: res[exp][key] for name, exp, key in _CSV if exp in res}
    t["claims.csv"] = claims
    t[TIMINGS_CSV] = timings_rows(res)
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

def report_name(names: Sequence[str]) -> str:
    """REPRODUCTION.md for a full run; a partial run (``--figure X``) gets
    its own file, so that it never replaces the full report."""
    if set(names) >= set(FIGURES):
        return "REPRODUCTION.md"
    return "REPRODUCTION-" + "-".join(names) + ".md"


def planned_files(out: Path, names: Sequence[str],
                  formats: Sequence[str] = ("png",)) -> List[Path]:
    """Every file a run of the experiments ``names`` writes into ``out``."""
    out = Path(out)
    data = [out / "data" / n for n, exp, _ in _CSV if exp in names]
    data += [out / "data" / "claims.csv", out / "data" / TIMINGS_CSV]
    figs = [out / "figures" / f for f in figures.file_names(names, formats)
            if figures.available()]
    return data + figs + [out / report_name(names)]


def full_run_clash(out: Path, names: Sequence[str],
                   formats: Sequence[str] = ("png",)) -> Optional[str]:
    """Why a partial run (not every experiment) must not write into
    ``out``: the directory holds a full run's ``REPRODUCTION.md``, whose
    data the partial run's files (its experiments' CSVs and figures,
    ``claims.csv``, ``timings.csv``) would replace; or None.

    A partial run writes its own report (``REPRODUCTION-<names>.md``) but
    the same data file names, so into a full run's directory it would leave
    the full report citing numbers it did not measure (C5-C7 "not
    measured" in ``claims.csv`` after ``--figure fig3``): refused, before
    any work."""
    out = Path(out)
    full = out / report_name(FIGURES)
    if report_name(names) == full.name or not full.is_file():
        return None
    hit = [f for f in planned_files(out, names, formats)
           if f.exists() and f.name != report_name(names)]
    what = ", ".join(str(f.relative_to(out)) for f in hit) or "its data"
    return (f"{out} holds a full run ({full.name}); a partial run "
            f"(--figure {' '.join(names)}) would overwrite the files that "
            f"report cites ({what}): give another --out, or run every "
            "experiment")


def check_outputs(out: Path, names: Sequence[str],
                  formats: Sequence[str] = ("png",)) -> Optional[str]:
    """Why the outputs of a run cannot or must not be written into ``out``
    (a sentence), or None; run it before the experiments, not after minutes
    of work.  Must not: :func:`full_run_clash`."""
    files = planned_files(out, names, formats)
    if Path(out).is_dir():
        why = full_run_clash(out, names, formats)
        if why:
            return why
    return check_writable(out, files)


def write_outputs(res: Dict, out: Path, meta: Dict, progress=None,
                  formats: Sequence[str] = ("png",)) -> Dict[str, object]:
    """Write CSVs, figures (in ``formats``) and the report into ``out``;
    returns ``{"claims", "csv": [names], "figures": [names] or None,
    "markdown"}``."""
    progress = progress or _noop
    out = Path(out)
    data = out / "data"
    data.mkdir(parents=True, exist_ok=True)
    claims = evaluate_claims(res)
    tables = _csv_tables(res, claims)
    for name, rows in tables.items():
        write_csv(data / name, rows)
    progress(f"wrote {len(tables)} CSV files into {data}")
    figs = figures.write_figures(res, out / "figures", formats)
    progress("figures: " + (f"{len(figs)} files ({', '.join(formats)}) into "
                            f"{out / 'figures'}" if figs is not None else
                            figures.MISSING))
    md = report.render(res, claims, meta, figs)
    path = out / report_name(meta.get("figures", list(FIGURES)))
    path.write_text(md, encoding="utf-8")
    progress(f"wrote {path}")
    return {"claims": claims, "csv": sorted(tables), "figures": figs,
            "markdown": path}
