"""Misaligned arrays (a view at an odd byte offset, as a packed record or a
network buffer gives) reach the C core copied to natural alignment: the
results are those of aligned copies, bit for bit."""

import numpy as np
import pyaoa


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
        pos = rng.uniform(-50, 50, (4, 6, 3)).astype(dt)
        src = rng.uniform(-10, 10, (4, 1, 3)).astype(dt)
        d = (pos - src).astype(np.float64)
        az = np.arctan2(d[..., 1], d[..., 0]).astype(dt)
        el = np.arctan2(d[..., 2], np.hypot(d[..., 0], d[..., 1])).astype(dt)
        want = pyaoa.msd_wls(pos, az, el, sigma=[0.01, 0.02])
        got = pyaoa.msd_wls(_misaligned(pos), _misaligned(az), _misaligned(el),
                            sigma=_misaligned(np.array([0.01, 0.02], dt)))
        np.testing.assert_array_equal(got.position.view(np.uint8),
                                      want.position.view(np.uint8))
        np.testing.assert_array_equal(got.covariance.view(np.uint8),
                                      want.covariance.view(np.uint8))
