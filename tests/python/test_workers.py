"""``workers=``: a large batch spread over threads gives the bits, statuses
and errors of ``workers=1``; small batches stay on the calling thread;
bad ``workers`` values are refused (Ctrl-C of a threaded batch: in
test_reliability.py).
Also the single-case fast path (``pyaoa._core.estimate`` on the caller's own
arrays) against the general one.

Run against the installed package, from outside the repository::

    cd /tmp && python -m pytest /path/to/tests/python/test_workers.py -q
"""

from __future__ import annotations

import dataclasses
import os
import sys
import threading

import numpy as np
import pytest

import pyaoa
from pyaoa import AOAError, _args, _core

SRC = np.array([12.0, -7.0, 3.0])
N, M = 6000, 12  # MSD-LS: about 6 thread-starting units of work


def batch(dt=np.float64, n=N, m=M, seed=0):
    """n noisy cases of m UAVs around SRC, C-contiguous of dtype dt."""
    rng = np.random.default_rng(seed)
    pos = SRC + rng.uniform(-100, 100, (n, m, 3))
    d = pos - SRC
    az = np.arctan2(d[..., 1], d[..., 0]) + rng.normal(0, 1e-3, (n, m))
    el = np.arctan2(d[..., 2], np.hypot(d[..., 0], d[..., 1]))
    return tuple(np.ascontiguousarray(x, dt) for x in (pos, az, el))


def same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def same_result(a, b):
    assert type(a) is type(b)
    for f in dataclasses.fields(a):
        assert same_bits(getattr(a, f.name), getattr(b, f.name)), f.name


CALLS = {
    "msd_ls": lambda p, a, e, **kw: pyaoa.msd_ls(p, a, e, **kw),
    "cis": lambda p, a, e, **kw: pyaoa.cis(p, a, e, 4, **kw),
    "cis_init": lambda p, a, e, **kw: pyaoa.cis(
        p, a, e, 2, init=np.zeros(3, p.dtype), **kw),
    "msd_wls": lambda p, a, e, **kw: pyaoa.msd_wls(p, a, e, 2, **kw),
    "msd_wls_sigma": lambda p, a, e, **kw: pyaoa.msd_wls(
        p, a, e, 1, sigma=[1e-3, 2e-3], **kw),
}


class CountingThread(threading.Thread):
    started = 0

    def start(self):
        type(self).started += 1
        super().start()


@pytest.fixture
def count_threads(monkeypatch):
    CountingThread.started = 0
    monkeypatch.setattr(_core._threading, "Thread", CountingThread)
    return CountingThread


# ---------------------------------------------------------------- bits

@pytest.mark.parametrize("dt", [np.float32, np.float64])
@pytest.mark.parametrize("call", sorted(CALLS))
def test_threads_give_the_bits_of_one_thread(call, dt, count_threads):
    pos, az, el = batch(dt)
    az[17, 3] = np.nan            # failures in the first and the last chunk
    el[N - 5, 0] = 4 * np.pi
    one = CALLS[call](pos, az, el, on_error="nan")
    assert count_threads.started == 0
    for workers in (2, 3, -1):
        many = CALLS[call](pos, az, el, on_error="nan", workers=workers)
        same_result(one, many)
    assert count_threads.started >= 1 + 2  # 2 and 3 workers really ran
    assert one.status[17] == pyaoa.ERR_NONFINITE
    assert one.status[N - 5] == pyaoa.ERR_RANGE
    assert (one.status == 0).mean() > 0.99  # (float32 WLS: a few fail)


def test_batch_shape_kept_with_threads():
    pos, az, el = batch()
    shape = (3, N // 3)
    pos, az, el = (x.reshape(shape + x.shape[1:]) for x in (pos, az, el))
    one = pyaoa.msd_wls(pos, az, el)
    two = pyaoa.msd_wls(pos, az, el, workers=2)
    assert two.position.shape == shape + (3,)
    assert two.covariance.shape == shape + (3, 3)
    same_result(one, two)


def test_records_of_solve_do_not_depend_on_workers():
    pos, az, el = batch()
    for name, count in (("msd_ls", 0), ("cis", 3), ("msd_wls", 1)):
        assert _core.plan_threads(name, N, M, count, 2) == 2
        r1, s1 = _core.solve(name, pos, az, el, count)
        r2, s2 = _core.solve(name, pos, az, el, count, None, 2)
        assert r1.tobytes() == r2.tobytes() and same_bits(s1, s2)


@pytest.mark.parametrize("where", [(5,), (N - 1,), (200, N - 1)])
def test_error_names_the_first_failing_case(where):
    pos, az, el = batch()
    for i in where:
        az[i, 1] = np.inf
    for workers in (1, 2):
        with pytest.raises(AOAError) as ei:
            pyaoa.msd_ls(pos, az, el, workers=workers)
        assert ei.value.status == pyaoa.ERR_NONFINITE
        assert ei.value.index == (where[0],)


# ---------------------------------------------------------------- planning

def test_small_batches_stay_on_the_calling_thread(count_threads):
    pos, az, el = batch(n=20)
    for fn in (pyaoa.msd_ls, pyaoa.cis, pyaoa.msd_wls):
        fn(pos, az, el, workers=2)
        fn(pos[0], az[0], el[0], workers=-1)
    assert count_threads.started == 0
    assert _core.plan_threads("msd_ls", 1, 20, 0, 64) == 1
    assert _core.plan_threads("msd_ls", 100, 20, 0, 64) == 1


def test_threads_grow_with_work_up_to_workers():
    assert _core.plan_threads("msd_ls", 100_000, 20, 0, 2) == 2
    assert _core.plan_threads("msd_ls", 100_000, 20, 0, 1) == 1
    assert _core.plan_threads("cis", 3, 256, 1000, 8) == 3   # one case each
    many = _core.plan_threads("msd_ls", 100_000, 20, 0, 10 ** 6)
    assert 8 < many < 100_000  # bounded by the work, not by workers


# ---------------------------------------------------------------- validation

def test_workers_minus_one_is_every_cpu():
    want = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") \
        else os.cpu_count()
    assert _args.check_workers(-1) == want >= 1
    assert _args.check_workers(np.int64(3)) == 3
    assert _args.check_workers(2 ** 80) == sys.maxsize


@pytest.mark.parametrize("bad", [0, -2, -100, np.int32(0)])
def test_workers_out_of_range(bad):
    pos, az, el = batch(n=2)
    for fn in (pyaoa.msd_ls, pyaoa.cis, pyaoa.msd_wls):
        with pytest.raises(ValueError, match="workers must be >= 1"):
            fn(pos, az, el, workers=bad)
    with pytest.raises(ValueError, match="workers must be >= 1"):
        pyaoa.cis(pos, az, el, init=[0, 0, 0], workers=bad)  # general path


@pytest.mark.parametrize("bad", [1.0, 2.5, "2", True, None, [2]])
def test_workers_not_an_int(bad):
    pos, az, el = batch(n=2)
    for fn in (pyaoa.msd_ls, pyaoa.cis, pyaoa.msd_wls):
        with pytest.raises(TypeError, match="workers must be an int"):
            fn(pos, az, el, workers=bad)
    with pytest.raises(TypeError, match="workers must be an int"):
        pyaoa.msd_ls(pos.tolist(), az, el, workers=bad)  # general path


# Ctrl-C of a threaded batch: test_reliability.py runs its Ctrl-C tests
# (latency, no thread left, work memory freed) with workers=1 and 2.


# ---------------------------------------------------------------- fast path

def test_fast_path_takes_only_arrays_usable_as_they_are():
    pos, az, el = batch(n=3)
    est = _core.estimate
    assert est("msd_ls", pos, az, el) is not None
    assert est("msd_ls", pos[0], az[0], el[0]) is not None  # one case
    f32 = [x.astype(np.float32) for x in (pos, az, el)]
    assert est("msd_ls", *f32) is not None
    swapped = az.astype(az.dtype.newbyteorder())
    for args in ((pos.tolist(), az, el),                     # not arrays
                 (pos, az.astype(np.float32), el),           # mixed dtypes
                 (pos, az[:, ::-1], el),                     # not contiguous
                 (pos, swapped, el),                         # byte order
                 (pos, np.ma.masked_array(az), el),          # subclass
                 (pos[:1], az, el),                          # broadcasting
                 (pos.astype(np.int64), az, el)):            # integers
        assert est("msd_ls", *args) is None
    assert est("cis", pos, az, el, 3, np.zeros((3, 3))) is None  # extra


def test_fast_path_result_is_the_general_paths():
    pos, az, el = batch(n=4)
    fast = pyaoa.cis(pos, az, el, 3)
    general = pyaoa.cis(pos.tolist(), az.tolist(), el.tolist(), 3)
    same_result(fast, general)
    one = pyaoa.msd_wls(pos[2], az[2], el[2])
    assert one.position.shape == (3,) and one.status.shape == ()
    assert one.covariance.shape == (3, 3)
    same_result(one, pyaoa.msd_wls(pos[2], az[2].tolist(), el[2]))
    # a real frozen dataclass instance, equal to one built by __init__
    with pytest.raises(dataclasses.FrozenInstanceError):
        one.position = None
    rebuilt = type(one)(**{f.name: getattr(one, f.name)
                           for f in dataclasses.fields(one)})
    same_result(one, rebuilt)
    assert vars(one).keys() == vars(rebuilt).keys()
