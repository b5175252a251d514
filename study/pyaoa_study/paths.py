"""Where the study finds the repository's shared document renderer.

``docs/mdrender.py`` (the one markdown-table and template renderer of the
project) and the templates under ``docs/templates/`` live in the checkout,
beside this package: ``<repo>/study/pyaoa_study/`` here, ``<repo>/docs``
there.  An installed copy of the study finds the checkout through the
environment variable ``AOA3D_CHECKOUT``.
"""

from __future__ import annotations

import importlib.util
import os
from pathlib import Path

__all__ = ["DOCS", "mdrender"]


def _docs_dir() -> Path:
    here = Path(__file__).resolve().parents[2] / "docs"
    candidates = [here]
    if os.environ.get("AOA3D_CHECKOUT"):
        candidates.insert(0, Path(os.environ["AOA3D_CHECKOUT"]) / "docs")
    for d in candidates:
        if (d / "mdrender.py").is_file():
            return d
    raise ImportError(
        "pyaoa_study needs docs/mdrender.py of the aoa3d checkout; looked in "
        + ", ".join(str(d) for d in candidates)
        + " (set AOA3D_CHECKOUT to the repository root)")


def _load_mdrender(docs: Path):
    spec = importlib.util.spec_from_file_location("mdrender", docs / "mdrender.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


DOCS = _docs_dir()
mdrender = _load_mdrender(DOCS)
