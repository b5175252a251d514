"""The Python-facing shape of results and statuses: the ``Status`` IntEnum,
results that unpack and convert, NumPy scalars for a single case, and the
docstrings' Examples (doctest, against the installed package)."""

import copy
import dataclasses
import doctest
import pickle
import re

import numpy as np
import pytest

import pyaoa
import pyaoa._api
import pyaoa._frames
import pyaoa._status
import pyaoa._status_table
import pyaoa.reference
from pyaoa import Status

POS = np.array([[100., 0, 50], [0, 100, 50], [-100, 0, 80]])
AZ = np.arctan2(POS[:, 1], POS[:, 0])
EL = np.arctan2(POS[:, 2], np.hypot(POS[:, 0], POS[:, 1]))

ESTIMATORS = {  # name -> (call, the fields in unpacking order)
    "msd_ls": (lambda m, *a, **k: m.msd_ls(*a, **k),
               ["position", "status"]),
    "cis": (lambda m, *a, **k: m.cis(*a, **k),
            ["position", "status", "radius", "sigma2_paper", "sigma2"]),
    "msd_wls": (lambda m, *a, **k: m.msd_wls(*a, sigma=0.01, **k),
                ["position", "status", "covariance", "sigma2"]),
}


def test_status_members_equal_the_c_codes_and_the_int_constants():
    assert [m.name for m in Status] == [n[4:] for n in pyaoa.STATUS_NAMES.values()]
    for m in Status:
        assert m == getattr(pyaoa, m.name) and type(getattr(pyaoa, m.name)) is int
        assert pyaoa.STATUS_NAMES[m] == pyaoa.status_name(m) == "AOA_" + m.name
        assert Status(int(m)) is m and isinstance(m, int)
    assert Status.OK == 0 and Status.ERR_RANGE == -5 and Status.ERR_SIGMA == -10


def test_status_matches_the_c_core_names():
    # the compiled core's aoa_status_name, not the Python table, names them
    for m in Status:
        assert pyaoa._core.status_name(int(m)) == "AOA_" + m.name


@pytest.mark.parametrize("code", [int(m) for m in Status if m] + [-99, 7])
def test_aoaerror_status_is_the_member_and_survives_pickle(code):
    e = pyaoa.AOAError(code, (1,), "why")
    if code in pyaoa.STATUS_NAMES:
        assert type(e.status) is Status and e.status == code
    else:  # a code outside the table stays a plain int, no second error
        assert type(e.status) is int and e.name == "AOA_ERR_UNKNOWN"
    for back in (pickle.loads(pickle.dumps(e)), copy.deepcopy(e)):
        assert type(back.status) is type(e.status) and back.status == code
        assert str(back) == str(e)


def test_raised_error_carries_the_member():
    with pytest.raises(pyaoa.AOAError) as ei:
        pyaoa.msd_ls(POS, AZ + 10.0, EL)
    assert ei.value.status is Status.ERR_RANGE


@pytest.mark.parametrize("mod", [pyaoa, pyaoa.reference], ids=["core", "reference"])
@pytest.mark.parametrize("name", list(ESTIMATORS))
def test_results_unpack_and_convert_in_field_order(mod, name):
    call, fields = ESTIMATORS[name]
    r = call(mod, POS, AZ, EL)
    assert r._fields == tuple(fields) and len(r) == len(fields)
    values = list(r)  # unpacking is iteration
    assert len(values) == len(fields)
    for f, v in zip(fields, values):
        assert v is getattr(r, f)
    d = r._asdict()
    assert list(d) == fields and all(d[f] is getattr(r, f) for f in fields)
    position, status, *rest = r
    assert position is r.position and status is r.status


@pytest.mark.parametrize("mod", [pyaoa, pyaoa.reference], ids=["core", "reference"])
@pytest.mark.parametrize("dtype", [np.float32, np.float64])
@pytest.mark.parametrize("name", list(ESTIMATORS))
def test_single_case_scalars_batch_arrays(mod, name, dtype):
    call, fields = ESTIMATORS[name]
    one = call(mod, POS.astype(dtype), AZ.astype(dtype), EL.astype(dtype))
    batch = call(mod, POS.astype(dtype), np.stack([AZ, AZ]).astype(dtype),
                 EL.astype(dtype))
    for f in fields:
        v, b = getattr(one, f), getattr(batch, f)
        want = np.int32 if f == "status" else dtype
        assert b.dtype == want and isinstance(b, np.ndarray), f
        if b.ndim == 1:  # a per-case scalar field
            assert type(v) is want, (f, type(v))
        else:
            assert isinstance(v, np.ndarray) and v.shape == b.shape[1:], f
    assert one.ok and Status(int(one.status)) is Status.OK


def test_results_with_scalars_pickle_and_copy():
    r = pyaoa.cis(POS, AZ, EL)
    for back in (pickle.loads(pickle.dumps(r)), copy.copy(r), copy.deepcopy(r)):
        assert type(back) is type(r)
        for a, b in zip(r, back):
            assert type(a) is type(b) and np.array_equal(a, b)


ALL_FIELDS = dict(ESTIMATORS, fde=(
    lambda m, *a, **k: m.fde(*a, sigma=0.01, max_exclusions=1, **k),
    ["position", "status", "covariance", "statistic", "threshold",
     "excluded", "n_excluded"]))


def _results(mod, name, dtype):
    """Results of ``name``: a single case, and a batch of two whose second
    case fails (NaN outputs, status != 0)."""
    call, _ = ALL_FIELDS[name]
    pos, az, el = (x.astype(dtype) for x in (POS, AZ, EL))
    one = call(mod, pos, az, el)
    batch = call(mod, pos, np.stack([az, az + dtype(10)]), el, on_error="nan")
    assert not batch.ok[1]
    return one, batch


@pytest.mark.parametrize("mod", [pyaoa, pyaoa.reference], ids=["core", "reference"])
@pytest.mark.parametrize("name", list(ALL_FIELDS))
def test_results_index_and_slice_like_a_named_tuple(mod, name):
    _, fields = ALL_FIELDS[name]
    for r in _results(mod, name, np.float64):
        assert not isinstance(r, tuple) and len(r) == len(fields)
        for i, f in enumerate(fields):
            assert r[i] is getattr(r, f) and r[i - len(fields)] is r[i]
        tail = r[1:]
        assert type(tail) is tuple and len(tail) == len(fields) - 1
        assert all(a is getattr(r, f) for a, f in zip(tail, fields[1:]))
        assert [id(v) for v in reversed(r)] == [
            id(getattr(r, f)) for f in reversed(fields)]
        with pytest.raises(IndexError):
            r[len(fields)]
        with pytest.raises(TypeError):
            r["position"]
        with pytest.raises(TypeError, match="unhashable"):
            hash(r)
        for missing in ("index", "count", "_replace"):
            assert not hasattr(r, missing)


@pytest.mark.parametrize("mod", [pyaoa, pyaoa.reference], ids=["core", "reference"])
@pytest.mark.parametrize("dtype", [np.float32, np.float64])
@pytest.mark.parametrize("name", list(ALL_FIELDS))
def test_results_compare_as_a_bool_and_survive_round_trips(mod, name, dtype):
    one, batch = _results(mod, name, dtype)
    for r in (one, batch):
        for back in (pickle.loads(pickle.dumps(r)), copy.copy(r),
                     copy.deepcopy(r)):
            eq = back == r  # NaN of the failed case equal to NaN
            assert eq is True and (back != r) is False
        assert (r == tuple(r)) is False and (r != tuple(r)) is True
        assert (r == None) is False  # noqa: E711 (the operator is tested)
    assert (one == batch) is False
    # one field differing in a value, a dtype or a shape: not equal
    f = batch._fields[0]
    v = getattr(batch, f).copy()
    v[0, 0] = np.nextafter(v[0, 0], np.inf)
    assert (dataclasses.replace(batch, **{f: v}) == batch) is False
    assert (dataclasses.replace(batch, **{f: v.astype(np.float16)}) == batch) is False
    assert (dataclasses.replace(batch, **{f: getattr(batch, f)[:1]}) == batch) is False
    # -0.0 equals 0.0, as in the values' own ==
    z = getattr(batch, f).copy()
    z[0] = 0.0
    assert dataclasses.replace(batch, **{f: z}) == dataclasses.replace(
        batch, **{f: -z})


@pytest.mark.parametrize("name", list(ALL_FIELDS))
def test_results_repr_names_the_class_and_every_field(name):
    _, fields = ALL_FIELDS[name]
    for r in _results(pyaoa, name, np.float64):
        text = repr(r)
        assert text.startswith(type(r).__name__ + "(position=")
        pos = [text.index(f"{f}=") for f in fields]
        assert pos == sorted(pos)


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
@pytest.mark.parametrize("name", list(ALL_FIELDS))
def test_core_and_reference_results_are_equal(name, dtype):
    # the bit-exact pair, compared with the results' own == (a bool)
    for a, b in zip(_results(pyaoa, name, dtype),
                    _results(pyaoa.reference, name, dtype)):
        assert (a == b) is True


def test_empty_batch_stays_arrays():
    r = pyaoa.msd_ls(POS, np.empty((0, 3)), EL)
    assert r.status.shape == (0,) and r.position.shape == (0, 3)


@pytest.mark.parametrize("mod", [pyaoa._api, pyaoa._status_table, pyaoa._status,
                                 pyaoa._frames, pyaoa._tracking],
                         ids=lambda m: m.__name__)
def test_docstring_examples(mod):
    # The Examples of the estimators and of Status, run against the
    # installed package (doctest's own output check: exact text).
    res = doctest.testmod(mod, optionflags=doctest.ELLIPSIS, verbose=False)
    assert res.failed == 0
    if mod is not pyaoa._status:  # its Status doc is tested with the class
        assert res.attempted >= 3


@pytest.mark.parametrize("fn", [pyaoa.msd_ls, pyaoa.cis, pyaoa.msd_wls,
                                pyaoa.fde], ids=lambda f: f.__name__)
def test_estimator_docstrings_have_numpy_sections(fn):
    doc = fn.__doc__
    for section in ("Parameters", "Returns", "Raises", "See Also",
                    "References", "Examples"):
        assert f"\n    {section}\n    {'-' * len(section)}\n" in doc, section
    assert "Low-Complexity Three-Dimensional" in doc and "doi:10.3390/drones7050318" in doc
    assert not re.search(r"\{[a-z_]+\}", doc), "a template placeholder is left"
    if fn is pyaoa.msd_wls:
        assert "standard deviation, radians" in doc
