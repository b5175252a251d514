"""Print what tests/run_all.sh needs from Python and does not find.

One line of space-separated names (empty when nothing is missing); run by
the preflight of tests/run_all.sh, which turns it into the one-line
message.  Imports nothing it checks (a broken package cannot raise here).
"""

import importlib.metadata as md
import importlib.util
import re
import sys

# import name -> (distribution name, oldest version that works)
NEEDED = {
    "mesonpy": ("meson-python", "0.18"),
    "Cython": ("Cython", "3.0"),
    "numpy": ("numpy", "1.26"),
    "pytest": ("pytest", None),
    "hypothesis": ("hypothesis", None),
    "mpmath": ("mpmath", None),
    "numpydoc": ("numpydoc", "1.6"),
    "build": ("build", None),
}
OLDEST_PYTHON = (3, 9)


def _release(text):
    """Leading numeric release of a version string, as a tuple of ints."""
    return tuple(int(x) for x in re.findall(r"\d+", text.split("+")[0])[:3])


def missing():
    """Names (with the version wanted, where one is too old) not usable."""
    out = []
    for module, (dist, oldest) in NEEDED.items():
        if importlib.util.find_spec(module) is None:
            out.append(dist)
            continue
        if oldest is None:
            continue
        try:
            have = md.version(dist)
        except md.PackageNotFoundError:
            continue  # importable without metadata (e.g. on PYTHONPATH)
        if _release(have) < _release(oldest):
            out.append(f"{dist}>={oldest}(have {have})")
    return out


if __name__ == "__main__":
    if sys.version_info[:2] < OLDEST_PYTHON:
        sys.exit(1)  # run_all.sh says which Python it needs
    print(" ".join(missing()))
