"""The tracker (``csrc/track.template.c``), operation for operation, on N
independent tracks at once: each track's fields are (N,) arrays (``x``
(6, N), ``cov`` (21, N), the packed upper triangle), every statement of
the C code one element-wise NumPy operation, each call's status per track
(``fail`` keeps the first fault, in C's order of checks) and the track
written back only where the call returned ``AOA_OK`` (C works on a copy).

The configuration (q, vel_sigma, pfa, max_dt) is one set of scalars for
every track, as :func:`pyaoa.track` takes it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

from .. import _status as st
from .._docs import docfiller
from .._args import ArrayLike
from .._track import TrackResult, finish_track, prepare_track
from ._fde import fde_log
from ._planes import _dir_angles, fail
from ._precision import Prec, absval, finite, normal_ok, prec_of
from ._sincos import sincos_line
from ._wls import _cov_check, msd_wls

# csrc/track.template.c tri36: (r, c) -> index in the packed triangle
_TRI = np.zeros((6, 6), int)
_k = 0
for _r in range(6):
    for _c in range(_r, 6):
        _TRI[_r, _c] = _TRI[_c, _r] = _k
        _k += 1
#: sym9 of msd_wls.template.c: (r, c) of a 3x3 -> index in xx xy xz yy yz zz
_SYM9 = (0, 1, 2, 1, 3, 4, 2, 4, 5)


@dataclass(frozen=True)
class Tracks:
    """N tracks: the fields of ``aoa_track_*`` (``started``: magic set)."""

    started: np.ndarray
    t: np.ndarray
    x: np.ndarray     # (6, N)
    cov: np.ndarray   # (21, N)

    def where(self, ok, new: "Tracks") -> "Tracks":
        """``new`` where ``ok``, else self (the C commit of the copy)."""
        return Tracks(np.where(ok, new.started, self.started),
                      np.where(ok, new.t, self.t),
                      np.where(ok, new.x, self.x),
                      np.where(ok, new.cov, self.cov))


@dataclass(frozen=True)
class Config:
    """The checked configuration: q, max_dt and the gate threshold (T
    scalars), vel_sigma^2, and the configuration's status (a scalar)."""

    q: object
    max_dt: object
    gate: object
    v2: object
    code: int


def square_ok(p: Prec, x):
    """C square_ok: (ok, x * x)."""
    sq = x * x
    return (x > p.ZERO) & (sq >= p.NORMAL_MIN) & finite(sq), sq


def pos_sigma_ok(p: Prec, ps):
    """C pos_sigma_ok: 0 or a valid sigma."""
    return np.where(ps > p.ZERO, square_ok(p, ps)[0], ps >= p.ZERO)


def track_log(p: Prec, x):
    """C track_log for one scalar normal 0 < x < 1: x = m 2^e (exact:
    frexp, as C reads the bit pattern), m in [sqrt(1/2), sqrt(2)), then
    e ln 2 + fde_log(m)."""
    t = p.t
    fm, fe = np.frexp(t(x))
    m, e = t(fm) * t(2.0), int(fe) - 1  # m in [1, 2), exact
    if not m < t(1.41421356237309504):
        m, e = m * t(0.5), e + 1
    return t(e) * t(0.69314718055994531) + fde_log(p, m)


def config(p: Prec, q, vel_sigma, pfa, max_dt) -> Config:
    """C track_config_ok on T scalars."""
    with np.errstate(all="ignore"):
        return _config(p, q, vel_sigma, pfa, max_dt)


def _config(p: Prec, q, vel_sigma, pfa, max_dt) -> Config:
    t = p.t
    ok_v, v2 = square_ok(p, vel_sigma)
    gate = t(np.inf)
    if not ok_v:
        code = st.ERR_SIGMA
    elif not (finite(q) and q >= p.ZERO and finite(max_dt)
              and max_dt > p.ZERO):
        code = st.ERR_CONFIG
    elif pfa == p.ZERO:
        code = st.OK
    elif not (pfa >= p.NORMAL_MIN and pfa < p.ONE):
        code = st.ERR_PFA
    else:
        code = st.OK
        gate = t(-2.0) * track_log(p, pfa)
    return Config(q, max_dt, gate, v2, code)


def pk(cov, r, c):
    return cov[_TRI[r, c]]


def track_pd(p: Prec, cov):
    """C track_pd: the status per track (OK, OVERFLOW, DEGENERATE,
    ILL_CONDITIONED): the correlation matrix minus 128 u I factored
    L D L^T, every pivot > 0."""
    n = cov.shape[1]
    status = np.zeros(n, np.int32)
    status = fail(status, st.ERR_OVERFLOW, ~np.all(finite(cov), axis=0))
    for j in range(6):
        status = fail(status, st.ERR_DEGENERATE, ~(pk(cov, j, j) >= p.NORMAL_MIN))
    u = p.t(2.0 ** -24) if p.t is np.float32 else p.t(2.0 ** -53)
    g = p.ONE - p.t(128.0) * u
    s = [np.sqrt(pk(cov, j, j)) for j in range(6)]
    a = [[None] * 6 for _ in range(6)]
    lo = [[None] * 6 for _ in range(6)]
    for j in range(6):
        d = np.full(n, g, p.t)
        for k in range(j):
            d = d - a[j][k] * lo[j][k]
        status = fail(status, st.ERR_ILL_CONDITIONED, ~(d > p.ZERO))
        idv = p.ONE / d
        for i in range(j + 1, 6):
            v = (pk(cov, i, j) / s[i]) / s[j]
            for k in range(j):
                v = v - a[i][k] * lo[j][k]
            a[i][j] = v
            lo[i][j] = v * idv
    return status


def track_init(p: Prec, cfg: Config, t0, pos, cov6, status=None):
    """C aoa_track_init on N tracks (pos (3, N), cov6 (6, N), t0 (N,));
    ``status`` the callers' earlier faults.  Returns (status, Tracks)."""
    n = t0.shape[0]
    if status is None:
        status = np.zeros(n, np.int32)
    nonfinite = ~(finite(t0) & np.all(finite(pos), axis=0)
                  & np.all(finite(cov6), axis=0))
    status = fail(status, st.ERR_NONFINITE, nonfinite)
    status = fail(status, cfg.code)
    status = fail(status, _cov_check(p, tuple(cov6)))
    zero = np.zeros(n, p.t)
    x = np.stack([pos[0], pos[1], pos[2], zero, zero, zero])
    cov = np.zeros((21, n), p.t)
    for r in range(6):
        for c in range(r, 6):
            v = zero
            if c < 3:
                v = cov6[_SYM9[3 * r + c]]
            elif r == c:
                v = np.full(n, cfg.v2, p.t)
            cov[_TRI[r, c]] = v
    status = fail(status, track_pd(p, cov))
    tr = Tracks(status == st.OK, t0.copy(), x, cov)
    return status, tr


def _advance(p: Prec, cfg: Config, tr: Tracks, t, status):
    """C track_advance on copies: (status, advanced tracks)."""
    dt = t - tr.t
    status = fail(status, st.ERR_TIME, dt < p.ZERO)
    status = fail(status, st.ERR_GAP, ~(dt <= cfg.max_dt))
    dt2 = dt * dt
    dt3 = dt2 * dt
    qd1 = cfg.q * dt
    qd2 = (cfg.q * dt2) * p.HALF
    qd3 = (cfg.q * dt3) / p.THREE
    o = tr.cov
    x = tr.x.copy()
    for k in range(3):
        x[k] = x[k] + dt * x[k + 3]
    cov = np.empty_like(o)
    for r in range(6):
        for c in range(r, 6):
            if c < 3:
                v = pk(o, r, c) + dt * (pk(o, r, c + 3) + pk(o, c, r + 3))
                v = v + dt2 * pk(o, r + 3, c + 3)
                if r == c:
                    v = v + qd3
            elif r < 3:
                v = pk(o, r, c) + dt * pk(o, r + 3, c)
                if r + 3 == c:
                    v = v + qd2
            else:
                v = pk(o, r, c)
                if r == c:
                    v = v + qd1
            cov[_TRI[r, c]] = v
    return status, Tracks(tr.started, t, x, cov)


def predict(p: Prec, cfg: Config, tr: Tracks, t):
    """C aoa_track_predict: (status, tracks)."""
    with np.errstate(all="ignore"):
        status = np.where(tr.started, st.OK, st.ERR_STATE).astype(np.int32)
        status = fail(status, st.ERR_NONFINITE, ~finite(t))
        status, w = _advance(p, cfg, tr, t, status)
        status = fail(status, st.ERR_OVERFLOW,
                      ~np.all(finite(w.x[:3]), axis=0))
        status = fail(status, track_pd(p, w.cov))
    return status, tr.where(status == st.OK, w)


def _measure(p: Prec, w: Tracks, s, b, va, ve, p2, gate, status):
    """C track_measure: (status, updated tracks, nis)."""
    sa, ca, se, ce = b
    a0, a1 = sa, -ca
    e0, e1, e2 = se * ca, se * sa, -ce
    dx, dy, dz = w.x[0] - s[0], w.x[1] - s[1], w.x[2] - s[2]
    h2 = dx * dx + dy * dy
    d2 = h2 + dz * dz
    floor2 = p.MIN_COS2 * d2
    h2 = np.where(h2 < floor2, floor2, h2)
    qa = va * h2
    qe = ve * d2
    qa = qa + p2
    qe = qe + p2
    status = fail(status, st.ERR_OVERFLOW, ~finite(qa - qe))
    status = fail(status, st.ERR_DEGENERATE, ~(d2 > p.ZERO))
    ea = a0 * dx + a1 * dy
    ee = (e0 * dx + e1 * dy) + e2 * dz
    c = w.cov
    pha = [pk(c, i, 0) * a0 + pk(c, i, 1) * a1 for i in range(6)]
    phe = [(pk(c, i, 0) * e0 + pk(c, i, 1) * e1) + pk(c, i, 2) * e2
           for i in range(6)]
    s00 = (a0 * pha[0] + a1 * pha[1]) + qa
    s01 = a0 * phe[0] + a1 * phe[1]
    s11 = ((e0 * phe[0] + e1 * phe[1]) + e2 * phe[2]) + qe
    status = fail(status, st.ERR_ILL_CONDITIONED, ~(s00 > p.ZERO))
    lg = s01 / s00
    d1 = s11 - lg * s01
    status = fail(status, st.ERR_ILL_CONDITIONED, ~(d1 > p.ZERO))
    u = ee - lg * ea
    g = (ea * ea) / s00 + (u * u) / d1
    status = fail(status, st.ERR_OVERFLOW, ~finite(g))
    nis_ok = status == st.OK
    status = fail(status, st.ERR_GATED, g > gate)
    i00 = p.ONE / s00 + (lg * lg) / d1
    i01 = -(lg / d1)
    i11 = p.ONE / d1
    k0 = [pha[i] * i00 + phe[i] * i01 for i in range(6)]
    k1 = [pha[i] * i01 + phe[i] * i11 for i in range(6)]
    bm = [[pk(c, i, j) - (k0[i] * pha[j] + k1[i] * phe[j]) for j in range(6)]
          for i in range(6)]
    ba = [bm[i][0] * a0 + bm[i][1] * a1 for i in range(6)]
    be = [(bm[i][0] * e0 + bm[i][1] * e1) + bm[i][2] * e2 for i in range(6)]
    x = w.x.copy()
    for i in range(6):
        x[i] = x[i] - (k0[i] * ea + k1[i] * ee)
    status = fail(status, st.ERR_OVERFLOW, ~np.all(finite(x), axis=0))
    cov = np.empty_like(c)
    for i in range(6):
        for j in range(i, 6):
            cov[_TRI[i, j]] = ((bm[i][j] - (k0[j] * ba[i] + k1[j] * be[i]))
                               + ((k0[i] * qa) * k0[j]
                                  + (k1[i] * qe) * k1[j]))
    status = fail(status, track_pd(p, cov))
    return status, Tracks(w.started, w.t, x, cov), np.where(nis_ok, g, p.NAN)


def bearing_angles(p: Prec, pos, az, el):
    """C make_bearing (origin = pos): ((sa, ca, se, ce), status)."""
    nonfinite = ~(np.all(finite(pos), axis=0) & finite(az) & finite(el))
    bad = (absval(az) > p.ANGLE_LIMIT) | (absval(el) > p.ANGLE_LIMIT)
    sa, ca, neg = sincos_line(p, az)
    se, ce, _ = sincos_line(p, el)
    ce = np.where(neg, -ce, ce)
    code = np.where(nonfinite, st.ERR_NONFINITE,
                    np.where(bad, st.ERR_RANGE, st.OK)).astype(np.int32)
    return (sa, ca, se, ce), code


def bearing_dir(p: Prec, pos, v):
    """C make_bearing_dir (origin = pos) and dir_angles."""
    nonfinite = ~(np.all(finite(pos), axis=0) & np.all(finite(v), axis=0))
    n2 = (v[0] * v[0] + v[1] * v[1]) + v[2] * v[2]
    n = np.sqrt(n2)
    d = (v[0] / n, v[1] / n, v[2] / n)
    code = np.where(nonfinite, st.ERR_NONFINITE,
                    np.where(~normal_ok(p, n2), st.ERR_DIRECTION,
                             st.OK)).astype(np.int32)
    return _dir_angles(p, *d), code


def update(p: Prec, cfg: Config, tr: Tracks, t, pos, b, code, sigma, psig):
    """C aoa_track_update / _dir on N tracks: t (N,), pos (3, N), the
    bearing ``b`` and its status ``code`` (bearing_angles / bearing_dir),
    sigma (2, N), psig (N,).  Returns (status, tracks, nis)."""
    with np.errstate(all="ignore"):
        status = np.where(tr.started, st.OK, st.ERR_STATE).astype(np.int32)
        status = fail(status, code)
        status = fail(status, st.ERR_NONFINITE, ~finite(t))
        ok_a, va = square_ok(p, sigma[0])
        ok_e, ve = square_ok(p, sigma[1])
        status = fail(status, st.ERR_SIGMA,
                      ~(ok_a & ok_e & pos_sigma_ok(p, psig)))
        p2 = psig * psig
        status, w = _advance(p, cfg, tr, t, status)
        status, w, nis = _measure(p, w, pos, b, va, ve, p2, cfg.gate,
                                  status)
        nis = np.where((status == st.OK) | (status == st.ERR_GATED), nis,
                       p.NAN)
    return status, tr.where(status == st.OK, w), nis


def _rows(p: Prec, tr: Tracks):
    """A track's state (N, 6) and packed covariance (N, 21), NaN where it
    was never started."""
    s = tr.started
    return (np.where(s, tr.x, p.NAN).T, np.where(s, tr.cov, p.NAN).T,
            np.where(s, tr.t, p.NAN))


@docfiller
def track(times: ArrayLike, positions: ArrayLike,
          azimuth: Optional[ArrayLike] = None,
          elevation: Optional[ArrayLike] = None, *,
          directions: Optional[ArrayLike] = None, sigma: ArrayLike,
          position_sigma: ArrayLike = 0.0, q: float, vel_sigma: float,
          max_dt: float, pfa: float = 0.0, start: int = 4,
          init: Optional[Tuple[ArrayLike, ArrayLike, ArrayLike]] = None,
          passes: int = 2, on_error: str = "raise") -> TrackResult:
    """The tracker in NumPy, bit for bit as the C core's ``aoa_track_*``.

    :func:`pyaoa.track`'s arguments and result, computed by ``aoa_track_*``
    repeated in NumPy on every track at once.

    Parameters
    ----------
{track_params}

    Returns
    -------
    TrackResult
        As :func:`pyaoa.track`.

    See Also
    --------
    pyaoa.track : The C core through the extension.

    {ref_notes}

    Examples
    --------
    >>> import numpy as np, pyaoa, pyaoa.reference
    >>> t = np.arange(12) * 0.2
    >>> uav = np.stack([600 * np.cos(t + np.arange(12) % 3 * 2.1),
    ...                 600 * np.sin(t + np.arange(12) % 3 * 2.1), 100 + 0 * t], -1)
    >>> d = np.stack([5 * t, 0 * t, 0 * t], -1) - uav        # emitter at 5 m/s
    >>> az = np.arctan2(d[:, 1], d[:, 0]) + 0.003
    >>> el = np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1]))
    >>> kw = dict(sigma=0.003, q=0.1, vel_sigma=10.0, max_dt=1.0)
    >>> pyaoa.reference.track(t, uav, az, el, **kw) == pyaoa.track(t, uav, az, el, **kw)
    True
    """
    ti = prepare_track(times, positions, azimuth, elevation,
                       directions=directions, sigma=sigma,
                       position_sigma=position_sigma, q=q,
                       vel_sigma=vel_sigma, max_dt=max_dt, pfa=pfa,
                       start=start, init=init, passes=passes,
                       on_error=on_error)
    pre = ti.pre
    p = prec_of(pre.dtype)
    n, m = pre.n, pre.m
    cfg = config(p, *ti.cfg)
    x_out = np.full((n, m, 6), p.NAN, p.t)
    c_out = np.full((n, m, 21), p.NAN, p.t)
    t_out = np.full((n, m), p.NAN, p.t)
    s_out = np.zeros((n, m), np.int32)
    nis_out = np.full((n, m), p.NAN, p.t)
    with np.errstate(all="ignore"):
        if ti.init is not None:
            ipos, icov, it0 = ti.init
            status, tr = track_init(p, cfg, it0, ipos.T, icov.T)
            first = 0
            start_status = status
        else:
            k = ti.start
            sig = ti.sig
            if pre.dirs is not None:
                r = msd_wls(pre.pos[:, :k], passes=ti.passes, sigma=sig,
                            directions=pre.dirs[:, :k], on_error="nan")
            else:
                r = msd_wls(pre.pos[:, :k], pre.az[:, :k], pre.el[:, :k],
                            passes=ti.passes, sigma=sig, on_error="nan")
            cv = r.covariance.reshape(n, 3, 3)
            cov6 = np.stack([cv[:, 0, 0], cv[:, 0, 1], cv[:, 0, 2],
                             cv[:, 1, 1], cv[:, 1, 2], cv[:, 2, 2]])
            status0 = np.asarray(r.status, np.int32).reshape(n)
            status, tr = track_init(p, cfg, ti.times[:, k - 1],
                              r.position.reshape(n, 3).T, cov6, status0)
            s_out[:, :k] = status[:, None]
            start_status = status
            xr, cr, trow = _rows(p, tr)
            x_out[:, k - 1], c_out[:, k - 1], t_out[:, k - 1] = xr, cr, trow
            first = k
    sig = ti.sig.T
    for k in range(first, m):
        pos = pre.pos[:, k].T
        if pre.dirs is not None:
            with np.errstate(all="ignore"):
                b, code = bearing_dir(p, pos, pre.dirs[:, k].T)
        else:
            with np.errstate(all="ignore"):
                b, code = bearing_angles(p, pos, pre.az[:, k], pre.el[:, k])
        status, tr, nis = update(p, cfg, tr, ti.times[:, k], pos, b, code,
                                 sig, ti.psig[:, k])
        s_out[:, k] = status
        nis_out[:, k] = nis
        x_out[:, k], c_out[:, k], t_out[:, k] = _rows(p, tr)
    # a track whose start failed: every bearing carries the start's status
    bad = start_status != st.OK
    s_out[bad] = start_status[bad][:, None]
    nis_out[bad] = p.NAN
    return finish_track(ti, x_out, c_out, s_out, nis_out, t_out)
