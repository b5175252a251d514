"""Command line of pyaoa: ``python -m pyaoa SUBCOMMAND ...``.

Subcommands live in a registry, so that a new one can be added from its own
module with one line::

    # pyaoa/mycommand.py
    from .cli import add_subcommand

    def setup(parser):            # add arguments to the subparser
        parser.add_argument("--trials", type=int, default=1000)

    def run(args):                # return an exit code (None means 0)
        ...

    add_subcommand("reproduce", "reproduce the paper's figures", setup, run)

and its name added to ``_SUBCOMMAND_MODULES`` below (imported when the
parser is built) and to the install list in ``pyaoa/meson.build``.

Errors: a subcommand raises :class:`CLIError` (or :class:`pyaoa.AOAError`);
:func:`main` prints exactly one line ``pyaoa: error: ...`` to stderr and
returns the exit code (2 for unusable input files, 1 for failed estimates),
never a traceback.
"""

from __future__ import annotations

import argparse
import csv
import importlib
import math
import sys
from dataclasses import dataclass
from typing import Callable, Dict, List, Optional

__all__ = ["add_subcommand", "build_parser", "main", "CLIError",
           "EXIT_ESTIMATION", "EXIT_INPUT", "read_measurements"]

#: exit code of a failed estimate (core status != 0)
EXIT_ESTIMATION = 1
#: exit code of an unusable input (missing file, malformed CSV)
EXIT_INPUT = 2


class CLIError(Exception):
    """An error to report as one line ``pyaoa: error: <message>``."""

    def __init__(self, message: str, code: int = EXIT_INPUT):
        super().__init__(message)
        self.code = code


@dataclass(frozen=True)
class _Subcommand:
    name: str
    help: str
    setup: Callable[[argparse.ArgumentParser], None]
    run: Callable[[argparse.Namespace], Optional[int]]


_REGISTRY: Dict[str, _Subcommand] = {}


def add_subcommand(name: str, help: str,
                   setup_fn: Callable[[argparse.ArgumentParser], None],
                   run_fn: Callable[[argparse.Namespace], Optional[int]]) -> None:
    """Register subcommand ``name``.

    ``setup_fn(parser)`` adds its arguments to the argparse subparser;
    ``run_fn(args)`` runs it and returns an exit code (``None`` = 0).
    Registering the same name twice replaces the earlier entry.
    """
    _REGISTRY[name] = _Subcommand(name, help, setup_fn, run_fn)


# Modules that register more subcommands when imported; listed explicitly so
# that what the CLI offers is visible here, and imported only when the
# parser is built (``locate`` does not pay for them).
_SUBCOMMAND_MODULES = ("reproduce", "cli_bench")


def _load_plugins() -> None:
    pkg = __package__ or "pyaoa"
    for name in _SUBCOMMAND_MODULES:
        importlib.import_module(f"{pkg}.{name}")


def build_parser() -> argparse.ArgumentParser:
    """The argparse parser with every registered subcommand."""
    _load_plugins()
    from . import __version__

    parser = argparse.ArgumentParser(
        prog="pyaoa",
        description="3-D emitter localisation from multi-UAV "
        "azimuth/elevation bearings (MSD-LS, CIS, MSD-WLS).",
    )
    parser.add_argument("--version", action="version",
                        version=f"pyaoa {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for cmd in _REGISTRY.values():
        p = sub.add_parser(cmd.name, help=cmd.help, description=cmd.help)
        cmd.setup(p)
        p.set_defaults(_run=cmd.run)
    return parser


def _error(message: str) -> None:
    # One line, whatever the message holds.
    line = " ".join(str(message).split())
    print(f"pyaoa: error: {line}", file=sys.stderr)


def main(argv: Optional[List[str]] = None) -> int:
    """Run the command line; returns the exit code."""
    from ._status import AOAError

    try:
        parser = build_parser()
        args = parser.parse_args(argv)
        code = args._run(args)
        return 0 if code is None else int(code)
    except CLIError as e:
        _error(e)
        return e.code
    except AOAError as e:
        _error(e)
        return EXIT_ESTIMATION
    except KeyboardInterrupt:
        _error("interrupted")
        return 130
    except BrokenPipeError:
        return 0
    except Exception as e:  # never a traceback
        _error(f"internal error: {type(e).__name__}: {e}")
        return EXIT_ESTIMATION


# --------------------------------------------------------------------------
# locate

#: required CSV columns; a header may also say az / el
COLUMNS = ("x", "y", "z", "azimuth", "elevation")
_ALIASES = {"az": "azimuth", "el": "elevation"}


def read_measurements(path: str):
    """Read one set of measurements from a CSV file.

    Header row ``x,y,z,azimuth,elevation`` (any order, case-insensitive,
    extra columns ignored), then one row per UAV; blank lines and lines
    starting with ``#`` are skipped.  Returns ``(positions (M, 3),
    azimuth (M,), elevation (M,))`` as float64 lists-of-floats arrays.
    Raises :class:`CLIError` (exit code 2) for any problem with the file.
    """
    import numpy as np

    try:
        with open(path, "r", encoding="utf-8-sig", newline="") as f:
            text = f.read()
    except FileNotFoundError:
        raise CLIError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise CLIError(f"{path}: is a directory") from None
    except PermissionError:
        raise CLIError(f"{path}: permission denied") from None
    except UnicodeDecodeError:
        raise CLIError(f"{path}: not a text (UTF-8) file") from None
    except OSError as e:
        raise CLIError(f"{path}: cannot read: {e.strerror or e}") from None

    lines = [(i, ln) for i, ln in enumerate(text.splitlines(), start=1)
             if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        raise CLIError(f"{path}: empty file (expected a header row "
                       f"{','.join(COLUMNS)})")

    def fields(ln: str) -> List[str]:
        return [c.strip() for c in next(csv.reader([ln]))]

    hline, header = lines[0][0], fields(lines[0][1])
    names = [_ALIASES.get(h.lower(), h.lower()) for h in header]
    col = {}
    for j, name in enumerate(names):
        if name in COLUMNS:
            if name in col:
                raise CLIError(f"{path}:{hline}: duplicate column {name!r}")
            col[name] = j
    missing = [c for c in COLUMNS if c not in col]
    if missing:
        raise CLIError(
            f"{path}:{hline}: missing column(s) {', '.join(missing)} in "
            f"header (need {','.join(COLUMNS)}; got {','.join(header)})")

    rows = []
    for lineno, ln in lines[1:]:
        vals = fields(ln)
        if len(vals) != len(header):
            raise CLIError(f"{path}:{lineno}: expected {len(header)} fields "
                           f"like the header, got {len(vals)}")
        row = []
        for c in COLUMNS:
            s = vals[col[c]]
            try:
                v = float(s)
            except ValueError:
                raise CLIError(f"{path}:{lineno}: column {c}: not a number: "
                               f"{s!r}") from None
            row.append(v)
        rows.append(row)

    if len(rows) < 2:
        raise CLIError(f"{path}: too few rows: {len(rows)} UAV(s), need at "
                       "least 2")
    a = np.array(rows, dtype=np.float64)
    return a[:, 0:3], a[:, 3], a[:, 4]


def _nonneg_int(s: str) -> int:
    try:
        v = int(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {s!r}") from None
    if v < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {v}")
    return v


def _setup_locate(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", metavar="FILE",
                   help="CSV with header x,y,z,azimuth,elevation, one row "
                   "per UAV ('#' comment lines allowed)")
    p.add_argument("--degrees", action="store_true",
                   help="angles in the file are in degrees (default radians)")
    p.add_argument("--iterations", "-k", type=_nonneg_int, default=3,
                   metavar="K", help="CIS iterations (default 3)")
    p.add_argument("--passes", "-p", type=_nonneg_int, default=1,
                   metavar="P", help="MSD-WLS reweighting passes (default 1)")
    p.add_argument("--dtype", choices=("float32", "float64"),
                   default="float64", help="working precision (default "
                   "float64)")


def _fmt(v: float, width: int = 14) -> str:
    return f"{v:{width}.6f}" if math.isfinite(v) else f"{v!s:>{width}}"


def _run_locate(args: argparse.Namespace) -> int:
    import numpy as np

    from ._api import cis, msd_ls, msd_wls
    from ._status import AOAError

    pos, az, el = read_measurements(args.file)
    if args.degrees:
        az, el = np.deg2rad(az), np.deg2rad(el)
    dt = np.dtype(args.dtype)
    pos, az, el = pos.astype(dt), az.astype(dt), el.astype(dt)

    try:
        m = msd_ls(pos, az, el)
    except AOAError as e:
        raise CLIError(f"MSD-LS: {e}", EXIT_ESTIMATION) from None
    try:
        c = cis(pos, az, el, iterations=args.iterations)
    except AOAError as e:
        raise CLIError(f"CIS: {e}", EXIT_ESTIMATION) from None
    try:
        w = msd_wls(pos, az, el, passes=args.passes)
    except AOAError as e:
        raise CLIError(f"MSD-WLS: {e}", EXIT_ESTIMATION) from None

    unit = "degrees" if args.degrees else "radians"
    out = [
        f"{args.file}: {pos.shape[0]} UAVs, angles in {unit}, {dt.name}",
        "",
        f"{'estimator':<16}{'x':>14}{'y':>14}{'z':>14}",
    ]
    for label, p in (("MSD-LS", m.position),
                     (f"CIS (K={args.iterations})", c.position),
                     (f"MSD-WLS (P={args.passes})", w.position)):
        out.append(f"{label:<16}" + "".join(_fmt(float(v)) for v in p))
    sd = np.sqrt(np.clip(np.diag(w.covariance), 0, None))
    out.append(f"{'  1-sigma':<16}" + "".join(_fmt(float(v)) for v in sd)
               + "   (MSD-WLS covariance)")
    out += [
        "",
        f"CIS radius r = {float(c.radius):.6g} (mean distance to the "
        f"{2 * pos.shape[0]} bearing planes)",
        "",
        f"{'noise estimate':<26}{'sigma^2 (rad^2)':>16}{'sigma (deg)':>13}",
    ]
    for label, s2 in (("CIS sigma2 (consistent)", c.sigma2),
                      ("CIS sigma2_paper (paper)", c.sigma2_paper),
                      ("MSD-WLS sigma2", w.sigma2)):
        s2 = float(s2)
        sd = math.degrees(math.sqrt(s2)) if s2 >= 0 else float("nan")
        out.append(f"{label:<26}{s2:>16.6g}{sd:>13.4f}")
    print("\n".join(out))
    return 0


add_subcommand("locate", "locate one emitter from a CSV of UAV bearings "
               "(MSD-LS, CIS and MSD-WLS)", _setup_locate, _run_locate)
