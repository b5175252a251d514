"""Where a run writes, and the check that it can, before any work starts.

No run writes the committed ``docs/`` unless told to (``--update-docs``,
or ``--out docs``): the *canonical* run (every experiment, the paper's
trial count, the default seed) writes ``build/reproduction`` of the
checkout, and a quick, partial or re-seeded run a scratch directory, so
that it never replaces a canonical run's outputs.  ``--out`` always chooses,
with one exception: a partial run (``--figure X``) refuses, exit 2, a
directory that holds a full run's ``REPRODUCTION.md``, whose data files it
would overwrite (:func:`pyaoa_study.reproduce.full_run_clash`).  An output
directory that cannot be written is bad input too (exit 2).
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Iterable, Optional

__all__ = ["CANONICAL", "SCRATCH", "OUTSIDE", "repo_root", "default_out_dir",
           "check_writable"]

#: directory of the canonical run, inside the repository root
CANONICAL = Path("build") / "reproduction"
#: scratch directory of a non-canonical run, inside the repository root
SCRATCH = Path("build") / "reproduce-scratch"
#: default directory outside a repository (canonical run; scratch runs add
#: ``-scratch``)
OUTSIDE = "aoa-reproduction"


def repo_root(cwd: Path) -> bool:
    """True when ``cwd`` is the repository root (``docs/`` and
    ``pyproject.toml`` in it)."""
    return (cwd / "docs").is_dir() and (cwd / "pyproject.toml").is_file()


def default_out_dir(cwd: Optional[Path] = None, canonical: bool = True) -> Path:
    """The output directory when ``--out`` is not given.

    From the repository root: ``build/reproduction`` for the canonical
    run, else ``build/reproduce-scratch``.  Elsewhere: ``./aoa-reproduction``, or
    ``./aoa-reproduction-scratch`` for a non-canonical run.
    """
    cwd = Path.cwd() if cwd is None else Path(cwd)
    if repo_root(cwd):
        return cwd / (CANONICAL if canonical else SCRATCH)
    return cwd / (OUTSIDE if canonical else OUTSIDE + "-scratch")


def _probe_dir(d: Path) -> Optional[str]:
    """Create ``d`` if needed and write a temporary file into it; the
    reason it fails, or None.  A real write, not ``os.access``: the latter
    says yes to root on a read-only mount."""
    if d.exists() and not d.is_dir():
        return f"{d}: exists and is not a directory"
    try:
        d.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=d):
            pass
    except OSError as e:
        return f"{d}: cannot write there ({e.strerror or e})"
    return None


def check_writable(out: Path, files: Iterable[Path]) -> Optional[str]:
    """Check that every directory of the outputs can be written and that no
    output file is a directory or read-only; returns the first problem as a
    sentence, or None.  Creates the directories (the run would anyway)."""
    out = Path(out)
    files = [Path(f) for f in files]
    for d in [out] + sorted({f.parent for f in files} - {out}):
        why = _probe_dir(d)
        if why:
            return why
    for f in files:
        if f.is_dir():
            return f"{f}: is a directory, the run writes a file there"
        if f.exists() and not os.access(f, os.W_OK):
            return f"{f}: exists and is read-only"
    return None
