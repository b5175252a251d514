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
