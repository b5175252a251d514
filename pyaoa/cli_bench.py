"""``python -m pyaoa bench``: the speed benchmark (logic in :mod:`pyaoa.bench`)."""

from __future__ import annotations

import argparse
import shlex
import sys

from .cli import CLIError, add_subcommand


def _setup(p: argparse.ArgumentParser) -> None:
    p.add_argument("--quick", action="store_true",
                   help="tiny run (a few seconds): M = 4, 20, 64, batches "
                   "1, 100, 1000, short timings; for smoke tests, not figures")
    p.add_argument("--json", metavar="FILE",
                   help="also write every measurement to FILE (JSON)")
    p.add_argument("--markdown", metavar="FILE",
                   help="also write the report to FILE (Markdown, e.g. "
                   "docs/BENCHMARKS.md)")
    p.add_argument("--src", metavar="DIR",
                   help="source checkout with csrc/, include/ and bench/ to "
                   "build the C benchmark from (default: $AOA3D_SOURCE_DIR, "
                   "else the current directory or a parent)")
    p.add_argument("--core-bench", metavar="PATH",
                   help="prebuilt bench_core executable (e.g. the meson "
                   "target bench/bench_core) instead of compiling one")
    p.add_argument("--no-c", action="store_true",
                   help="skip the C core measurements")
    p.add_argument("--quiet", action="store_true",
                   help="no progress lines on stderr")


def _run(args: argparse.Namespace) -> int:
    from . import bench

    cfg = bench.quick_config() if args.quick else bench.default_config()
    command = "python -m pyaoa " + " ".join(
        shlex.quote(a) for a in sys.argv[1:]) if sys.argv[1:2] == ["bench"] \
        else "python -m pyaoa bench" + (" --quick" if args.quick else "")
    res = bench.run_benchmark(cfg, src=args.src, core_bench=args.core_bench,
                              use_c=not args.no_c, command=command,
                              verbose=not args.quiet)
    text = bench.render_markdown(res)
    print(text)
    for path, write in ((args.json, lambda p: bench.write_json(res, p)),
                        (args.markdown, lambda p: _write_text(p, text))):
        if path:
            try:
                write(path)
            except OSError as e:
                raise CLIError(f"{path}: cannot write: {e.strerror or e}")
    return 0


def _write_text(path: str, text: str) -> None:
    with open(path, "w", encoding="utf-8") as f:
        f.write(text + "\n")


add_subcommand("bench", "benchmark pyaoa against the C core, the NumPy "
               "reference, plain NumPy, the MLE and SciPy (solves per "
               "second)", _setup, _run)
