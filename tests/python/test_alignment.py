"""Misaligned arrays (a view at an odd byte offset, as a packed record or a
network buffer gives) reach the C core copied to natural alignment (the
header's contract: a misaligned pointer is undefined behaviour, a fault on
some cores), and the results are those of aligned copies, bit for bit."""

import numpy as np
import pytest

import pyaoa
from pyaoa import _args, _core


def _misaligned(a):
    """A C-contiguous, misaligned view holding the values of a."""
    a = np.ascontiguousarray(a)
    buf = np.zeros(a.nbytes + 1, dtype=np.uint8)
    v = np.frombuffer(buf.data, dtype=a.dtype, count=a.size, offset=1).reshape(a.shape)
    v[...] = a
    assert not v.flags.aligned and v.flags.c_contiguous
    return v


def test_misaligned_inputs_give_the_aligned_bits():
    rng = np.random.default_rng(7)
    for dt in (np.float32, np.float64):
        pos = np.ascontiguousarray(rng.uniform(-50, 50, (4, 6, 3)).astype(dt))
        src = rng.uniform(-10, 10, (4, 1, 3)).astype(dt)
        d = (pos - src).astype(np.float64)
        az = np.arctan2(d[..., 1], d[..., 0]).astype(dt)
        el = np.arctan2(d[..., 2], np.hypot(d[..., 0], d[..., 1])).astype(dt)
        want = pyaoa.msd_wls(pos, az, el, sigma=[0.01, 0.02])
        got = pyaoa.msd_wls(_misaligned(pos), _misaligned(az), _misaligned(el),
                            sigma=_misaligned(np.array([0.01, 0.02], dt)))
        assert np.asarray(got.position).tobytes() == np.asarray(want.position).tobytes()
        assert np.asarray(got.covariance).tobytes() == np.asarray(want.covariance).tobytes()


def test_arrays_handed_to_the_core_are_aligned():
    for dt in (np.float32, np.float64):
        pos = _misaligned(np.ones((2, 3, 3), dt))
        ang = _misaligned(np.full((2, 3), 0.5, dt))
        pre = _args.prepare(pos, ang, ang)
        assert pre.pos.flags.aligned and pre.az.flags.aligned and pre.el.flags.aligned
        sig = _args.prepare_sigma(pre, _misaligned(np.array([0.1, 0.2], dt)))
        assert all(a.flags.aligned for a in (sig if isinstance(sig, tuple) else (sig,))
                   if isinstance(a, np.ndarray))


def test_misaligned_directions_give_the_aligned_bits():
    rng = np.random.default_rng(11)
    for dt in (np.float32, np.float64):
        pos = rng.uniform(-50, 50, (3, 5, 3)).astype(dt)
        dirs = (pos - rng.uniform(-10, 10, (3, 1, 3))).astype(dt)
        for est in (pyaoa.msd_ls, pyaoa.cis, pyaoa.msd_wls):
            want = est(pos, directions=dirs)
            got = est(_misaligned(pos), directions=_misaligned(dirs))
            assert np.asarray(got.position).tobytes() == np.asarray(want.position).tobytes()
        pre = _args.prepare(_misaligned(pos), directions=_misaligned(dirs))
        assert pre.pos.flags.aligned and pre.dirs.flags.aligned


def test_fast_path_declines_misaligned_arrays():
    """_core.estimate's fast path takes the caller's arrays only when they
    are C-contiguous and aligned (else None: the caller prepares them), and
    its checked path refuses a misaligned array instead of handing it on."""
    for dt in (np.float32, np.float64):
        pos = np.ones((2, 3, 3), dt)
        ang = np.full((2, 3), 0.5, dt)
        assert _core.estimate("msd_ls", pos, ang, ang) is not None
        assert _core.estimate("msd_ls", _misaligned(pos), ang, ang) is None
        assert _core.estimate("msd_ls", pos, _misaligned(ang), ang) is None
        assert _core.estimate("msd_ls_dir", _misaligned(pos), pos, pos) is None
        assert _core.estimate("msd_ls_dir", pos, _misaligned(pos), pos) is None
        with pytest.raises(ValueError, match="aligned"):
            _core.estimate("msd_ls", pos, _misaligned(ang), ang, batch=(2,))
        with pytest.raises(ValueError, match="aligned"):
            _core.solve("cis_dir", pos, _misaligned(pos), pos, 5)
