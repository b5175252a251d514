"""Golden vectors (tests/golden/*.txt, written by tests/golden/generate.py
from pyaoa.reference): the installed extension and the NumPy reference must
both reproduce every case bit for bit, status included.  The C runner
tests/golden/golden_run.c checks the same cases against the C core (host
test and firmware image).

The files are read by tests/golden/golden_format.py, the one reader and
writer of the format; which call a case makes and which outputs it checks
come from the estimator table (pyaoa/_estimators.py), so a new estimator
needs no code here.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

pyaoa = pytest.importorskip("pyaoa", exc_type=ModuleNotFoundError)
from pyaoa import reference  # noqa: E402

GOLDEN = Path(__file__).resolve().parents[1] / "golden"
sys.path.insert(0, str(GOLDEN))
import golden_format as gf  # noqa: E402
import golden_forms  # noqa: E402

FILES = sorted(p.name for p in GOLDEN.glob("*.txt"))
DTYPE = {"f32": np.float32, "f64": np.float64}
UINT = {"f32": np.uint32, "f64": np.uint64}
UPPER = tuple(np.array(ix) for ix in zip(*gf.UPPER))


def _values(bits, prec):
    return np.array(bits, dtype=UINT[prec]).view(DTYPE[prec])


def run(module, case: gf.Case):
    """The case's call through ``module`` (pyaoa or pyaoa.reference)."""
    est = gf.ESTIMATORS[case.estimator]
    u = _values(case.uav, case.precision).reshape(case.m,
                                                  gf.uav_width(est.name))
    bearings = ((u[:, 3:],) if est.input == "directions"
                else (u[:, 3], u[:, 4]))
    extra = (None if case.extra is None
             else _values(case.extra, case.precision))
    return golden_forms.call(module, est, np.ascontiguousarray(u[:, :3]),
                             tuple(np.ascontiguousarray(b) for b in bearings),
                             case.count, extra)


def _field_bits(f, got, prec, out):
    """The golden line's values of one result field (bit patterns)."""
    if f.shape == (3, 3):
        assert got.shape[-2:] == (3, 3), f"{f.name} shape {got.shape}"
        if got.dtype == DTYPE[prec]:
            b = np.ascontiguousarray(got).view(UINT[prec])
            if not np.array_equal(b, np.swapaxes(b, -1, -2)):
                out.append(f"{f.name}: not bit-symmetric")
        got = got[..., UPPER[0], UPPER[1]]
    return np.ascontiguousarray(got).reshape(-1)


def mismatches(result, case: gf.Case):
    """Descriptions of every difference between a result and the case."""
    prec = case.precision
    out = []
    status = int(np.asarray(result.status).reshape(-1)[0])
    if status != case.status:
        out.append(f"status {status}, expected {case.status}")
    for f in gf.ESTIMATORS[case.estimator].fields:
        got = _field_bits(f, np.asarray(getattr(result, f.name)), prec, out)
        if got.dtype != DTYPE[prec]:
            out.append(f"{f.name}: dtype {got.dtype}")
            continue
        got = [int(b) for b in got.view(UINT[prec])]
        want = case.outputs[f.name]
        if got != want:
            out.append(f"{f.name}: " + " ".join(gf.hex_value(b, prec) for b in got)
                       + " expected " + " ".join(gf.hex_value(b, prec) for b in want))
    return out


def _check(module, path, name, max_m=None):
    failures, n = [], 0
    for case in gf.read(path):
        if not case.known:
            continue  # an estimator the table does not know yet
        if max_m is not None and case.m > max_m:
            continue  # more UAVs than the extension was built for
        n += 1
        diff = mismatches(run(module, case), case)
        if diff:
            failures.append(f"{case.id}: " + "; ".join(diff))
    assert n > 0, f"{path.name}: no case"
    assert not failures, (f"{name}: {len(failures)} of {n} golden cases of "
                          f"{path.name} differ:\n  " + "\n  ".join(failures))


def test_files_found():
    assert len(FILES) >= 6, FILES


@pytest.mark.parametrize("fname", FILES)
def test_golden_reference(fname):
    _check(reference, GOLDEN / fname, "pyaoa.reference")


@pytest.mark.parametrize("fname", FILES)
def test_golden_extension(fname):
    core = pytest.importorskip("pyaoa._core", exc_type=ModuleNotFoundError)
    _check(pyaoa, GOLDEN / fname, "pyaoa (extension)", core.MAX_UAVS)


@pytest.mark.parametrize("fname", FILES)
def test_reader_writer_round_trip(fname):
    """Reading a file and writing it again gives the same bytes: the reader
    loses nothing the writer puts in."""
    path = GOLDEN / fname
    assert gf.file_text(gf.read(path)) == path.read_text(encoding="ascii")


def test_golden_ids_unique():
    ids = [c.id for f in FILES for c in gf.read(GOLDEN / f)]
    assert len(ids) == len(set(ids)), "duplicate case IDs"
    for f in FILES:
        est, prec = f[:-4].rsplit("_", 1)
        for c in gf.read(GOLDEN / f):
            assert (c.estimator, c.precision) == (est, prec), c.id
            assert c.id.startswith(f"{est}_{prec}_"), c.id


@pytest.mark.parametrize("edit, message", [
    (lambda t: t.replace("status 0\n", "", 1), "no status line"),
    (lambda t: t.replace("\nend\n", "\n", 1), "'case' before 'end'"),
    (lambda t: t.replace(" 0x", " 0X", 1), "lowercase hex"),
    (lambda t: t.replace("\nposition ", "\nspeed ", 1), "unknown line 'speed'"),
    (lambda t: t.replace("\nposition ", "\nposition 0x00000000 ", 1),
     "position needs 3 values"),
])
def test_reader_rejects(edit, message):
    text = (GOLDEN / "msd_ls_f32.txt").read_text(encoding="ascii")
    with pytest.raises(gf.FormatError, match=message):
        gf.parse(edit(text), "edited")


def test_reader_keeps_unknown_estimator():
    text = (GOLDEN / "msd_ls_f32.txt").read_text(encoding="ascii")
    cases = gf.parse(text.replace(" msd_ls f32 ", " future f32 ", 1), "edited")
    assert not cases[0].known and cases[1].known
