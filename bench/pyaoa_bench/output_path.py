"""Checking an output path before a long run starts."""

from __future__ import annotations

from pathlib import Path
from typing import Optional


def output_path_problem(path: str) -> Optional[str]:
    """Why ``path`` cannot be written, or None if it can: checked before
    any work starts (a missing file is created and removed again, so a
    read-only file system or a missing folder shows now, not at the end)."""
    p = Path(path)
    if p.is_dir():
        return f"{path}: is a directory"
    try:
        if p.exists():
            with open(p, "r+b"):
                pass
        else:
            with open(p, "xb"):
                pass
            p.unlink()
    except FileNotFoundError:
        if p.parent.is_dir():  # e.g. /proc: a folder that takes no new file
            return f"{path}: cannot create a file in {p.parent}"
        return f"{path}: no such directory: {p.parent}"
    except NotADirectoryError:
        return f"{path}: {p.parent} is not a directory"
    except OSError as e:
        return f"{path}: cannot write: {e.strerror or e}"
    return None
