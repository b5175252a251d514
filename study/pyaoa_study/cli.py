"""The ``reproduce`` subcommand: ``python -m pyaoa reproduce [options]``.

:func:`main` takes the arguments after the subcommand's name, parses them
(argparse; ``--help`` included) and runs the study: progress on stderr, one
line per claim verdict on stdout, and the outputs of
:func:`pyaoa_study.reproduce.write_outputs`.  It returns the exit code: 0
done, 1 the study could not run (one line ``pyaoa: error: ...`` on
stderr, never a traceback), 2 bad input: bad options (argparse's
message), or an output directory that cannot be written (``--out`` a
regular file, an unwritable path) or must not be (a partial run into a
directory holding a full run's ``REPRODUCTION.md``), checked before any
experiment runs (one line ``pyaoa: error: --out ...``), 130 interrupted.  ``python -m pyaoa_study`` runs it too.

After writing, the run compares its curves and claims with the committed
results (:mod:`pyaoa_study.compare`; ``--compare-with DIR`` for others) and
prints a verdict per figure and claim and, last, whether the committed
results were reproduced (exit 0 either way: the verdict is the output).
The full default run writes into its own directory
(``build/reproduction`` from the repository root); ``--update-docs``
writes the committed ``docs/`` instead.
"""

from __future__ import annotations

import argparse
import datetime
import sys
import time
from pathlib import Path
from typing import List, Optional

from . import compare as C
from .experiments import DEFAULT_TRIALS
from .figures import FORMATS
from .integrity import INTEGRITY_TRIAL_FACTOR
from .reproduce import (FIGURES, check_outputs, default_out_dir, machine,
                        versions, write_outputs)

__all__ = ["QUICK_TRIALS", "MAX_TRIALS", "build_parser", "main"]

#: trials per point with ``--quick`` (unless ``--trials`` is given)
QUICK_TRIALS = 300
#: upper bound of ``--trials``: 125 times the paper's count; a full run at
#: 10^6 trials holds about 1 GB per array of the M = 40 batch and takes
#: hours, a larger count is a typing error rather than a study
MAX_TRIALS = 10**6

HELP = ("rerun the paper's simulations (Figs. 3-5, noise estimate, MSD-WLS "
        "evidence; integrity, tracking) and write CSVs, figures and REPRODUCTION.md with the "
        "claims table")


class StudyError(Exception):
    """The study cannot run: reported as one line, exit code ``code`` (1:
    the study could not run; 2: bad input, e.g. an output directory it
    cannot or must not write)."""

    def __init__(self, message: str, code: int = 1):
        super().__init__(message)
        self.code = code


def _int_from(lowest: int, highest: Optional[int] = None):
    """argparse type: an integer >= ``lowest`` (and <= ``highest``)."""
    def parse(s: str) -> int:
        try:
            v = int(s)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not an integer: {s!r}") from None
        if v < lowest:
            raise argparse.ArgumentTypeError(f"must be >= {lowest}, got {v}")
        if highest is not None and v > highest:
            raise argparse.ArgumentTypeError(
                f"must be <= {highest:_}, got {v:_}".replace("_", " "))
        return v
    return parse


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The subcommand's options, on ``p``."""
    p.add_argument("--trials", type=_int_from(2, MAX_TRIALS), default=None,
                   metavar="N",
                   help=f"Monte Carlo trials per point, 2 to {MAX_TRIALS}"
                   f" (default {DEFAULT_TRIALS}, the paper's; {QUICK_TRIALS} "
                   "with --quick); the integrity section runs "
                   f"{INTEGRITY_TRIAL_FACTOR} times as many")
    p.add_argument("--figure", choices=FIGURES + ("all",), default="all",
                   help="which experiment to run (default all)")
    p.add_argument("--out", metavar="DIR", default=None,
                   help="output directory (default, from the repository "
                   "root: build/reproduction for the full default run, "
                   "build/reproduce-scratch for a --quick, partial or "
                   "re-seeded one; elsewhere ./aoa-reproduction or "
                   "./aoa-reproduction-scratch). A partial run (--figure "
                   "X) refuses (exit 2) a directory holding a full run's "
                   "REPRODUCTION.md: it would overwrite the data that "
                   "report cites")
    p.add_argument("--update-docs", action="store_true",
                   help="write into the checkout's committed docs/ (its "
                   "REPRODUCTION.md, data/ and figures/) instead of --out; "
                   "only for the full default run (no --quick, --trials "
                   "other than the default, --seed or --figure)")
    p.add_argument("--compare-with", metavar="DIR", default=None,
                   help="the results to compare this run with (a directory "
                   "holding data/*.csv; default: the checkout's committed "
                   "docs/)")
    p.add_argument("--seed", type=_int_from(0), default=1, metavar="S",
                   help="base seed of every experiment's generators "
                   "(default 1)")
    p.add_argument("--quick", action="store_true",
                   help=f"small run ({QUICK_TRIALS} trials per point) to "
                   "check the pipeline; not for conclusions")
    p.add_argument("--scheduler", default="serial", metavar="WHERE",
                   help="where the Monte Carlo chunks run: serial (default, "
                   "this process), processes (a local process pool), "
                   "local-dask[:N] (a Dask LocalCluster of N workers) or "
                   "the address of a Dask scheduler (tcp://host:port); "
                   "the results are the same bits whichever. Dask needs "
                   "the 'dask' extra (dask[distributed])")
    p.add_argument("--workers", type=_int_from(1), default=None, metavar="N",
                   help="workers of --scheduler processes or local-dask "
                   "(default: the usable cores)")
    p.add_argument("--connect-timeout", type=float, default=None,
                   metavar="S", help="seconds to wait for a Dask scheduler "
                   "address before giving up with exit 2 (default 10)")
    p.add_argument("--format", nargs="+", choices=FORMATS, default=["png"],
                   dest="formats", metavar="{" + ",".join(FORMATS) + "}",
                   help="figure file format(s), one or several (default "
                   "png; the report links the first of png, svg)")


class _Parser(argparse.ArgumentParser):
    """argparse with its errors as one line (no usage block), exit 2, as
    every command of the CLI reports them (docs/CLI.md)."""

    def error(self, message: str):  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message} (see "
                  f"'{self.prog} --help')\n")


def build_parser(prog: str = "pyaoa reproduce") -> argparse.ArgumentParser:
    """The argparse parser of the subcommand."""
    p = _Parser(prog=prog, description=HELP, epilog=(
        "'%(prog)s peers --help': the tracker against Stone Soup's EKF and "
        "UKF and an MSD-WLS-window Kalman filter (its own options)"))
    add_arguments(p)
    return p


def _check_core() -> None:
    import pyaoa

    try:
        pyaoa.msd_ls  # noqa: B018 -- raises ImportError without the extension
    except ImportError as e:
        raise StudyError(f"{e}") from None


def _command(args: argparse.Namespace) -> str:
    """The command line that reproduces this run, for the report."""
    cmd = ["python -m pyaoa", "reproduce"]
    if args.trials is not None:
        cmd += ["--trials", str(args.trials)]
    if args.figure != "all":
        cmd += ["--figure", args.figure]
    if args.out:
        cmd += ["--out", args.out]
    if args.update_docs:
        cmd += ["--update-docs"]
    if args.seed != 1:
        cmd += ["--seed", str(args.seed)]
    if args.quick:
        cmd += ["--quick"]
    if args.formats != ["png"]:
        cmd += ["--format", *args.formats]
    if args.scheduler != "serial":
        cmd += ["--scheduler", args.scheduler]
    if args.workers is not None:
        cmd += ["--workers", str(args.workers)]
    return " ".join(cmd)


def _canonical(args: argparse.Namespace) -> bool:
    """The run whose outputs are committed: every experiment, the paper's
    trial count, the default seed."""
    return (not args.quick and args.figure == "all" and args.seed == 1
            and args.trials in (None, DEFAULT_TRIALS))


def _progress_printer(t0: float):
    def progress(msg: str) -> None:
        print(f"[{time.perf_counter() - t0:7.1f} s] {msg}", file=sys.stderr,
              flush=True)
    return progress


def _runner(args: argparse.Namespace):
    """The engine's runner of ``--scheduler`` (Dask imported only for a
    Dask scheduler); an unusable one is bad input (exit 2)."""
    from . import engine

    try:
        return engine.make_runner(args.scheduler, args.workers,
                                  args.connect_timeout or engine.CONNECT_TIMEOUT)
    except engine.SchedulerError as e:
        raise StudyError(f"--scheduler: {e}", code=2) from None


def run(args: argparse.Namespace) -> int:
    """Run the study as ``args`` (from :func:`build_parser`) say."""
    from .reproduce import run_experiments

    _check_core()
    t0 = time.perf_counter()
    progress = _progress_printer(t0)
    trials = args.trials if args.trials is not None else (
        QUICK_TRIALS if args.quick else DEFAULT_TRIALS)
    names = list(FIGURES) if args.figure == "all" else [args.figure]
    formats = list(dict.fromkeys(args.formats))
    if args.update_docs:
        if args.out:
            raise StudyError("--update-docs writes the committed docs/: "
                             "not with --out", code=2)
        if not _canonical(args):
            raise StudyError("--update-docs: only the full default run "
                             "writes the committed results (no --quick, "
                             "--trials, --seed or --figure)", code=2)
        out = C.default_reference()
    else:
        out = (Path(args.out) if args.out
               else default_out_dir(canonical=_canonical(args)))
    why = check_outputs(out, names, formats)  # before minutes of work
    if why:
        raise StudyError(f"--out: {why}", code=2)
    runner = _runner(args)  # a scheduler that cannot be used: exit 2 now
    ref_dir = (Path(args.compare_with) if args.compare_with
               else C.default_reference())
    # read before the run: --update-docs (or --out docs) replaces them
    try:
        reference = C.load_tables(ref_dir / "data")
    except BaseException:
        runner.close()
        raise
    progress(f"reproduce: {', '.join(names)}; {trials} trials per point; "
             f"seed {args.seed}; output {out}; scheduler {runner.name} "
             f"({runner.workers} workers)")
    try:
        res = run_experiments(names, trials, args.seed, progress, runner)
    finally:
        runner.close()
    meta = {"command": _command(args), "seed": args.seed, "trials": trials,
            "quick": bool(args.quick), "figures": names,
            "date": datetime.datetime.now(datetime.timezone.utc)
            .strftime("%Y-%m-%d %H:%M UTC"),
            "machine": machine(), "versions": versions(),
            "scheduler": f"{runner.name} ({runner.workers} worker"
                         f"{'s' if runner.workers != 1 else ''})",
            "wall": time.perf_counter() - t0}
    written = write_outputs(res, out, meta, progress, formats)
    for c in written["claims"]:
        print(f"{C.claim_name(c['claim'])}: {c['verdict']}")
    progress(f"done in {time.perf_counter() - t0:.1f} s; outputs in {out}"
             f" (report: {written['markdown'].name})")
    result = C.compare(C.load_tables(out / "data"), reference, names)
    print(f"comparison with {ref_dir / 'data'} (|d| <= {C.Z_MAX:g} combined "
          "Monte Carlo SE per value; wall-clock times not compared):")
    for line in C.report_lines(result):
        print(line)
    print(C.final_line(result, ref_dir / "data"))
    return 0


def _fail(message, code: int) -> int:
    """Report ``message`` as one line on stderr; returns ``code``."""
    line = " ".join(str(message).split())
    print(f"pyaoa: error: {line}", file=sys.stderr)
    return code


def main(argv: Optional[List[str]] = None) -> int:
    """``pyaoa reproduce`` with ``argv`` (default ``sys.argv[1:]``): the
    arguments after the subcommand's name.  Returns the exit code."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["peers"]:  # the tracker against its peers (its own options)
        from .track_compare import main as peers_main
        try:
            return peers_main(argv[1:])
        except SystemExit as e:  # --help (0) or a bad option (2)
            return e.code if isinstance(e.code, int) else 0
        except KeyboardInterrupt:
            return _fail("interrupted", 130)
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as e:  # --help (0) or a bad option (2)
        return e.code if isinstance(e.code, int) else (0 if e.code is None else 2)
    try:
        return run(args)
    except StudyError as e:
        return _fail(e, e.code)
    except KeyboardInterrupt:
        return _fail("interrupted", 130)
    except Exception as e:  # never a traceback
        return _fail(f"internal error: {type(e).__name__}: {e}", 1)
