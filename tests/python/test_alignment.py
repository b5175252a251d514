"""Misaligned arrays (a view at an odd byte offset, as a packed record or a
network buffer gives) reach the C core copied to natural alignment (the
header's contract: a misaligned pointer is undefined behaviour, a fault on
some cores), and the results are those of aligned copies, bit for bit."""

import numpy as np
import pyaoa
from pyaoa import _args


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
