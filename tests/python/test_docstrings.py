"""numpydoc's validation on every public docstring of pyaoa and
pyaoa.reference, and their Examples run as doctests (against the
installed package)."""

import doctest
import enum
import inspect

import pytest

import pyaoa
import pyaoa.reference

validate = pytest.importorskip("numpydoc.validate").validate

# Checks left out, for every object: ES01 (an extended summary) and SA01
# (a See Also section) are not required of a short function or class.
IGNORED = {"ES01", "SA01"}


def _public():
    """(dotted path, object) of every public function and class."""
    for mod in (pyaoa, pyaoa.reference):
        for name in mod.__all__:
            obj = getattr(mod, name)
            if inspect.isclass(obj) or callable(obj):
                yield f"{mod.__name__}.{name}", obj


PUBLIC = dict(_public())


def _ignored(obj):
    out = set(IGNORED)
    if inspect.isclass(obj) and issubclass(obj, enum.Enum):
        out.add("PR01")  # Enum's functional-API constructor arguments
    if type(obj).__name__ == "cython_function_or_method":
        out.add("GL02")  # Cython strips a docstring's closing newline
    return out


def test_every_public_name_is_checked():
    assert {"pyaoa.msd_ls", "pyaoa.fde", "pyaoa.selftest", "pyaoa.AOAError",
            "pyaoa.WLSResult", "pyaoa.status_name", "pyaoa.reference.msd_wls",
            "pyaoa.reference.sincos"} <= set(PUBLIC)


@pytest.mark.parametrize("path", sorted(PUBLIC))
def test_numpydoc_validation(path):
    errors = [f"{code}: {msg}" for code, msg in validate(path)["errors"]
              if code not in _ignored(PUBLIC[path])]
    assert errors == [], path


def _modules_with_examples():
    mods = {inspect.getmodule(obj) for obj in PUBLIC.values()}
    return sorted((m for m in mods if m is not None), key=lambda m: m.__name__)


@pytest.mark.parametrize("mod", _modules_with_examples(),
                         ids=lambda m: m.__name__)
def test_examples_run(mod):
    res = doctest.testmod(mod, optionflags=doctest.ELLIPSIS, verbose=False)
    assert res.failed == 0 and res.attempted >= 1, mod.__name__


def test_api_page_lists_every_public_name():
    """docs/api/python.md documents every name of ``pyaoa.__all__`` and
    ``pyaoa.reference.__all__`` (a new public function needs its entry)."""
    import re
    from pathlib import Path

    page = Path(__file__).resolve().parents[2] / "docs" / "api" / "python.md"
    if not page.is_file():
        pytest.skip("not a source checkout")
    text = page.read_text(encoding="utf-8")
    documented = {}
    module = "pyaoa"
    for line in text.splitlines():
        m = re.match(r"\.\. (?:currentmodule|py:module|automodule):: (\S+)", line)
        if m:
            module = m.group(1)
            continue
        m = re.match(r"\.\. (?:autofunction|autoclass|autoexception|data):: (\w+)", line)
        if m:
            documented.setdefault(module, set()).add(m.group(1))
    codes = {n for n in pyaoa.__all__ if n == "OK" or n.startswith("ERR_")}
    want = {"pyaoa": set(pyaoa.__all__) - {"__version__"} - codes,
            "pyaoa.reference": set(pyaoa.reference.__all__)
            - {"MAX_UAVS", "MIN_UAVS", "MAX_ITERATIONS", "MAX_PASSES"}}
    missing = {mod: sorted(names - documented.get(mod, set()))
               for mod, names in want.items()}
    assert missing == {"pyaoa": [], "pyaoa.reference": []}
    assert "OK" in documented["pyaoa"]  # the codes, as one entry
