"""Command line of pyaoa: ``python -m pyaoa COMMAND ...``.

``locate FILE`` (one fix from a CSV of bearings, :mod:`pyaoa.cli_locate`)
and ``selftest`` (the C core's boot-time known-answer test,
:func:`pyaoa.selftest`) are the library's commands.  ``reproduce`` and ``bench`` are the
paper study (``pyaoa_study``, ``study/`` of a source checkout) and the
benchmark harness (``pyaoa_bench``, ``bench/``), outside the wheel: the
rest of the command line goes to their ``cli.main(argv)``, found by
:func:`load_external`.

Exit codes (every command; :data:`EXIT_CODES`, the table of docs/CLI.md):
0 success; 1 an estimation failed (a core status != 0); 2 unusable input
(a file, an argument, a missing part); 3 the output could not be written
(standard output closed or full, a broken pipe); 130 interrupted.  Errors
are one line ``pyaoa: error: ...`` on stderr, never a traceback nor a
usage block (argparse's errors too: :class:`_Parser`).  ``locate`` writes
its output with :func:`write_out`, which turns a write error into exit 3.
The options, the input format and the JSON (``"schema": "pyaoa.locate/1"``)
and CSV outputs of ``locate`` are documented in ``docs/CLI.md``.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Dict, List, Optional

__all__ = ["build_parser", "main", "write_out", "CLIError", "EXIT_CODES",
           "EXIT_ESTIMATION", "EXIT_INPUT", "EXIT_OUTPUT", "EXIT_INTERRUPTED",
           "find_checkout", "load_external"]

#: exit code of a failed estimate (core status != 0)
EXIT_ESTIMATION = 1
#: exit code of an unusable input (file, argument, missing part)
EXIT_INPUT = 2
#: exit code of an output that could not be written: its own code, as the
#: result was computed but is lost (neither 0 nor a failed estimate)
EXIT_OUTPUT = 3
#: exit code of Ctrl-C (128 + SIGINT, as a shell reports it)
EXIT_INTERRUPTED = 130
#: every exit code and its meaning (docs/CLI.md's table, checked by a test)
EXIT_CODES: Dict[int, str] = {
    0: "success",
    EXIT_ESTIMATION: "an estimation failed (a core status != 0)",
    EXIT_INPUT: "unusable input (a file, an argument, a missing part)",
    EXIT_OUTPUT: "the output could not be written (standard output closed "
                 "or full, a broken pipe)",
    EXIT_INTERRUPTED: "interrupted",
}


class CLIError(Exception):
    """An error to report as one line ``pyaoa: error: <message>``."""

    def __init__(self, message: str, code: int = EXIT_INPUT):
        super().__init__(message)
        self.code = code


def _drop_stdout() -> None:
    # After a failed write the unwritten text stays in sys.stdout's buffer,
    # and the interpreter's own flush at exit would fail again ("Exception
    # ignored", exit 120): point fd 1 at the null device instead.
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, sys.stdout.fileno())
        os.close(null)
    except (OSError, ValueError, AttributeError):
        pass


def write_out(text: str) -> None:
    """Write ``text`` to standard output and flush it; CLIError with
    :data:`EXIT_OUTPUT` if it cannot be written (print() would drop it
    silently when stdout is closed, and exit 0)."""
    out = sys.stdout
    if out is None:  # fd 1 was closed when Python started
        raise CLIError("standard output is closed: nothing written",
                       EXIT_OUTPUT)
    try:
        out.write(text)
        out.flush()
    except OSError as e:
        _drop_stdout()
        why = ("broken pipe" if isinstance(e, BrokenPipeError)
               else e.strerror or str(e))
        raise CLIError(f"cannot write standard output: {why}",
                       EXIT_OUTPUT) from None


class _Parser(argparse.ArgumentParser):
    """argparse, with its errors as one line (CLIError, exit 2) instead of a
    usage block and SystemExit, and --help / --version written with
    :func:`write_out` (argparse ignores a write error: exit 0)."""

    def error(self, message: str):  # type: ignore[override]
        raise CLIError(f"{message} (see '{self.prog} --help')")

    def _print_message(self, message: str, file=None) -> None:
        if message and file in (None, sys.stdout):
            write_out(message)
        elif message:
            super()._print_message(message, file)


@dataclass(frozen=True)
class _External:
    """A command whose code lives outside the library."""

    package: str   # import name: pyaoa_study, pyaoa_bench
    folder: str    # its folder in the checkout: study, bench
    what: str      # for the error message
    help: str


_EXTERNAL: Dict[str, _External] = {
    "reproduce": _External(
        "pyaoa_study", "study", "the paper study",
        "rerun the paper's study (figures, claims, docs/REPRODUCTION.md); "
        "from a source checkout"),
    "bench": _External(
        "pyaoa_bench", "bench", "the benchmark harness",
        "benchmark pyaoa against the C core, the NumPy reference, plain "
        "NumPy, the MLE and SciPy; from a source checkout"),
}


def find_checkout(marker: str, cwd: Optional[Path] = None) -> Optional[Path]:
    """The source checkout holding ``marker`` (a relative path):
    ``$AOA3D_CHECKOUT`` if set and it holds it, else the first of ``cwd``
    (default: the current directory) and its parents that does."""
    cands = []
    if os.environ.get("AOA3D_CHECKOUT"):
        cands.append(Path(os.environ["AOA3D_CHECKOUT"]))
    here = (cwd or Path.cwd()).resolve()
    cands += [here, *here.parents]
    for c in cands:
        if (c / marker).is_file():
            return c.resolve()
    return None


def _import_cli(package: str):
    """``package.cli``, or None if ``package`` itself is not importable."""
    try:
        return importlib.import_module(f"{package}.cli")
    except ModuleNotFoundError as e:
        if e.name in (package, f"{package}.cli"):
            return None
        raise


def load_external(command: str) -> Callable[[List[str]], int]:
    """The ``main(argv) -> int`` of an external command: its installed
    package, else the checkout :func:`find_checkout` finds (its ``study/``
    and ``bench/`` go on ``sys.path``); CLIError if it is nowhere."""
    ext = _EXTERNAL[command]
    mod = _import_cli(ext.package)
    if mod is None:
        root = find_checkout(f"{ext.folder}/{ext.package}/__init__.py")
        if root is None:
            raise CLIError(
                f"'{command}' needs {ext.what} (package {ext.package}), which "
                "is not installed here: run it from a source checkout of "
                f"aoa3d (it lives in {ext.folder}/{ext.package}/), or set "
                "AOA3D_CHECKOUT to one")
        for folder in (e.folder for e in _EXTERNAL.values()):  # together
            if str(root / folder) not in sys.path:
                sys.path.insert(0, str(root / folder))
        importlib.invalidate_caches()
        mod = _import_cli(ext.package)
        if mod is None:
            raise CLIError(f"'{command}': {root / ext.folder} holds no "
                           f"importable {ext.package}.cli")
    return mod.main


_SELFTEST_HELP = (
    "run the C core's boot-time self-test: embedded golden cases through "
    "every estimator, every status and output bit compared with the known "
    "answers; exit 0 when this build computes the golden bits, 1 (and the "
    "first mismatching case) when it does not")


def _run_selftest(args: argparse.Namespace) -> int:
    """``selftest``: :func:`pyaoa.selftest` per precision, one line each;
    a mismatch is an :class:`~pyaoa.AOAError` (exit 1, one error line)."""
    import numpy as np

    from ._api import SELFTEST_CASES, selftest

    names = ("float32", "float64") if args.dtype == "both" else (args.dtype,)
    for name in names:
        selftest(np.dtype(name))
        write_out(f"selftest {name}: OK ({len(SELFTEST_CASES)} cases, "
                  "bit-exact)\n")
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argparse parser with every subcommand (external ones listed for
    --help; their own parsers are theirs)."""
    from . import __version__, cli_locate

    parser = _Parser(
        prog="pyaoa",
        description="3-D emitter localisation from multi-UAV "
        "azimuth/elevation bearings (MSD-LS, CIS, MSD-WLS; FDE, fault "
        "detection and exclusion).",
        epilog="Exit codes: " + ", ".join(
            f"{code} {meaning}" for code, meaning in EXIT_CODES.items())
        + ".")
    parser.add_argument("--version", action="version",
                        version=f"pyaoa {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    p = sub.add_parser("locate", help=cli_locate.HELP,
                       description=cli_locate.HELP)
    cli_locate.setup(p)
    p.set_defaults(_run=cli_locate.run)
    p = sub.add_parser("selftest", help=_SELFTEST_HELP,
                       description=_SELFTEST_HELP)
    p.add_argument("--dtype", choices=("float32", "float64", "both"),
                   default="both",
                   help="the precision to test (default: both, float32 first)")
    p.set_defaults(_run=_run_selftest)
    for name, ext in _EXTERNAL.items():  # dispatched before argparse
        sub.add_parser(name, help=ext.help, add_help=False)
    return parser


def _error(message: str) -> None:
    # One line, whatever the message holds; none if stderr is closed
    # (print(file=None) would write it to stdout, into the command's output).
    if sys.stderr is None:
        return
    line = " ".join(str(message).split())
    try:
        print(f"pyaoa: error: {line}", file=sys.stderr, flush=True)
    except OSError:
        pass


def _subparser(parser: argparse.ArgumentParser,
               name: str) -> argparse.ArgumentParser:
    sub = next(a for a in parser._actions
               if isinstance(a, argparse._SubParsersAction))
    return sub.choices[name]


def _dispatch(argv: List[str]) -> int:
    if argv and argv[0] in _EXTERNAL:
        return int(load_external(argv[0])(argv[1:]) or 0)
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    if extra:  # argparse would say it with the top parser's --help
        _subparser(parser, args.command).error(
            f"unrecognized arguments: {' '.join(extra)}")
    code = args._run(args)
    return 0 if code is None else int(code)


def main(argv: Optional[List[str]] = None) -> int:
    """Run the command line; returns the exit code."""
    from ._status import AOAError

    argv = sys.argv[1:] if argv is None else [str(a) for a in argv]
    try:
        code = _dispatch(argv)
        if sys.stdout is not None:
            write_out("")  # what a command left unflushed: an error, not 0
        return code
    except CLIError as e:
        _error(e)
        return e.code
    except AOAError as e:
        _error(e)
        return EXIT_ESTIMATION
    except KeyboardInterrupt:
        _error("interrupted")
        return EXIT_INTERRUPTED
    except BrokenPipeError:  # an external command's print()
        _drop_stdout()
        _error("cannot write standard output: broken pipe")
        return EXIT_OUTPUT
    except SystemExit as e:  # argparse's --help, --version
        if e.code is None or isinstance(e.code, int):
            return int(e.code or 0)
        raise
    except Exception as e:  # never a traceback
        _error(f"internal error: {type(e).__name__}: {e}")
        return EXIT_ESTIMATION
