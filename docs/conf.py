"""Sphinx configuration of the aoa3d / pyaoa documentation site.

Build it (from the root of a checkout, with the ``docs`` extra and
Doxygen installed):

    python -m sphinx -W -n --keep-going -b html docs build/docs

``-W -n``: every warning, and every reference that does not resolve, is
an error (CI builds it so, tests/run_all.sh step 8).  The Python API pages
come from the installed ``pyaoa``'s docstrings (numpydoc); the C API page
from ``include/aoa3d.h`` through Doxygen's XML and Breathe: Doxygen runs
here, into the build tree, at every build.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent

import pyaoa  # noqa: E402  (the installed package: its docstrings)

project = "aoa3d / pyaoa"
author = "the aoa3d authors"
copyright = "2026, the aoa3d authors (MIT licence)"
version = release = pyaoa.__version__

extensions = [
    "myst_parser",
    "numpydoc",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.intersphinx",
    "sphinx.ext.mathjax",
    "breathe",
    "sphinx_gallery.gen_gallery",
]

# The Markdown pages; the study's templates and data are not pages.
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
exclude_patterns = ["templates", "data", "_build", "**/.ipynb_checkpoints",
                    "tutorials/README.rst"]
myst_enable_extensions = ["colon_fence", "dollarmath"]
myst_heading_anchors = 4

html_theme = "pydata_sphinx_theme"
html_title = f"aoa3d / pyaoa {release}"
html_theme_options = {
    "show_toc_level": 2,
    "navigation_with_keys": False,
}
html_static_path: list = []

# numpydoc: the docstrings are validated by tests/python/test_docstrings.py;
# here they are rendered.  No class-member autosummary tables (the result
# classes document their fields as parameters).
numpydoc_show_class_members = False
numpydoc_xref_param_type = False
autodoc_typehints = "none"
autosummary_generate = False

# No network: intersphinx has no inventories to fetch (links to Python and
# NumPy stay plain text).
intersphinx_mapping: dict = {}

# The tutorials: docs/tutorials/*.py, executed at every build (an error in
# one fails the build); their pages, figures, scripts and notebooks are
# generated into docs/auto_tutorials/ (not committed).
sphinx_gallery_conf = {
    "examples_dirs": str(DOCS / "tutorials"),
    "gallery_dirs": str(DOCS / "auto_tutorials"),
    "filename_pattern": r"/plot_",
    "abort_on_example_error": True,
    "only_warn_on_example_error": False,
    "download_all_examples": False,
    "within_subsection_order": "FileNameSortKey",
    "matplotlib_animations": False,
    "image_scrapers": ("matplotlib",),
    "remove_config_comments": True,
    "show_memory": False,
    "line_numbers": False,
    "reference_url": {},
    "backreferences_dir": None,
}

nitpicky = True
# Types from the C library and NumPy that have no page here.
nitpick_ignore = [
    ("c:identifier", name) for name in (
        "size_t", "uint32_t", "uint64_t", "int32_t", "uint8_t", "uint16_t",
        "int64_t", "bool")
] + [
    ("py:class", name) for name in (
        "numpy.ndarray", "ndarray", "array_like", "optional", "numpy.float32",
        "numpy.float64", "numpy.dtype", "ValueError", "TypeError",
        "enum.IntEnum")
] + [
    # the standard library's pages: no intersphinx inventory offline
    ("py:func", "dataclasses.replace"),
]


# --------------------------------------------------------------- Doxygen
DOXY_OUT = Path(os.environ.get("AOA3D_DOXYGEN_OUT",
                               ROOT / "build" / "docs-doxygen"))
breathe_projects = {"aoa3d": str(DOXY_OUT / "xml")}
breathe_default_project = "aoa3d"
breathe_domain_by_extension = {"h": "c"}

DOXYFILE = f"""
PROJECT_NAME      = aoa3d
INPUT             = {ROOT / "include" / "aoa3d.h"}
OUTPUT_DIRECTORY  = {DOXY_OUT}
GENERATE_XML      = YES
GENERATE_HTML     = NO
GENERATE_LATEX    = NO
OPTIMIZE_OUTPUT_FOR_C = YES
EXTRACT_ALL       = YES
ENABLE_PREPROCESSING = YES
MACRO_EXPANSION   = NO
QUIET             = YES
TYPEDEF_HIDES_STRUCT = YES
AUTOLINK_SUPPORT  = NO
WARN_AS_ERROR     = FAIL_ON_WARNINGS
WARN_IF_UNDOCUMENTED = NO
"""


def _run_doxygen(app) -> None:
    exe = shutil.which("doxygen")
    if exe is None:
        raise RuntimeError("the C API page needs Doxygen (Debian: apt-get "
                           "install doxygen)")
    DOXY_OUT.mkdir(parents=True, exist_ok=True)
    subprocess.run([exe, "-"], input=DOXYFILE, text=True, check=True,
                   cwd=DOXY_OUT)


def setup(app):
    app.connect("builder-inited", _run_doxygen)
