"""Rendering of the project's generated documents: one helper for all.

Every generated document (docs/REPRODUCTION.md from the study,
docs/BENCHMARKS.md from the benchmark harness, the firmware report's
section of firmware_example/README.md) is a dict of measured facts poured
into a template file under docs/templates/.  The code that measures and the
code that decides a verdict build the dict; this module only formats.

Templates use :class:`string.Template` syntax: ``$name`` or ``${name}``;
``$$`` is a literal dollar sign.  A missing key is an error (a document never
silently loses a figure).

The producers import this file by path (it needs nothing but the standard
library, so it works from a plain checkout without pyaoa installed)::

    sys.path.insert(0, str(ROOT / "docs"))
    import mdrender
"""

from __future__ import annotations

import string
from pathlib import Path
from typing import Any, Mapping, Optional, Sequence

TEMPLATES = Path(__file__).resolve().parent / "templates"


def _cell(value: Any) -> str:
    """One table cell: pipes escaped, newlines folded."""
    return str(value).replace("|", "\\|").replace("\n", " ")


def table(header: Sequence[Any], rows: Sequence[Sequence[Any]],
          align: Optional[str] = None) -> str:
    """A GitHub-markdown table.

    ``align`` has one letter per column: ``l`` (left), ``r`` (right) or
    ``c`` (centre); default all left.  Cells are converted with ``str``;
    format numbers before passing them.
    """
    n = len(header)
    align = align or "l" * n
    if len(align) != n:
        raise ValueError(f"align has {len(align)} letters for {n} columns")
    for r in rows:
        if len(r) != n:
            raise ValueError(f"row {list(r)!r} has {len(r)} cells, header {n}")
    sep = {"l": "---", "r": "---:", "c": ":---:"}
    out = ["| " + " | ".join(_cell(h) for h in header) + " |",
           "|" + "|".join(sep[a] for a in align) + "|"]
    out += ["| " + " | ".join(_cell(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def render_text(template: str, facts: Mapping[str, Any]) -> str:
    """Fill ``template`` (string.Template syntax) from ``facts``."""
    return string.Template(template).substitute(facts)


def render(name: str, facts: Mapping[str, Any],
           templates: Path = TEMPLATES) -> str:
    """Fill the template file ``templates/name`` from ``facts``."""
    return render_text((templates / name).read_text(encoding="utf-8"), facts)
