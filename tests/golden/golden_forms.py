"""How a golden case is called: :func:`call` runs one case of any golden
estimator through pyaoa or pyaoa.reference (the generator computes the
files with it, tests/python/test_golden.py checks them with it), and the
forms beyond the estimator table (``FORMS`` of golden_format.py: MSD-WLS
with per-UAV sigmas and FDE, from angles and from direction vectors)
take their per-UAV inputs from the case's extra line.

A case's per-UAV sigmas come from its extra line by one fixed pattern of
powers of two (exact in both precisions, so C derives the same bits):
UAV i gets ``sigma_az W[i % 4]``, ``sigma_el W[(i + 1) % 4]`` and position
sigma ``s W[(i + 2) % 4]`` with ``W = (1, 2, 0.5, 4)``; a position sigma of
0 in the extra line means none (NULL).  The C side is the adapters
``call_msd_wls_uav`` / ``call_fde`` (and their ``_dir`` twins) of
golden_run.template.c.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

import golden_format as gf

W = (1.0, 2.0, 0.5, 4.0)


def uav_noise(extra, m: int):
    """(uav_sigma (m, 2), position_sigma (m,) or None) from an extra line's
    first three values, in its dtype."""
    t = extra.dtype.type
    i = np.arange(m)
    w = np.array(W, extra.dtype)
    sig = np.stack([extra[0] * w[i % 4], extra[1] * w[(i + 1) % 4]], -1)
    ps = None if extra[2] == t(0) else extra[2] * w[(i + 2) % 4]
    return sig, ps


def excluded_index(excluded, width: int, dtype):
    """Indices of the excluded UAVs, ascending, padded with -1."""
    out = np.full(width, -1.0, dtype)
    idx = np.flatnonzero(excluded)[:width]
    out[:idx.size] = idx
    return out


def call(module, est, pos, bearings, count: int, extra):
    """One case of golden estimator ``est`` (an entry of
    ``golden_format.ESTIMATORS``: pos (M, 3); bearings (az, el) of (M,)
    each, or (dirs,) of (M, 3) for a direction form; ``extra`` its
    optional line or None) through ``module`` (pyaoa or pyaoa.reference);
    a result with its fields, batch of one.  The generator and the test
    both call through here."""
    if est.name in gf.FRAMES:
        return _call_frames(module, est.name, bearings, extra)
    args, kw = [pos[None]], {"on_error": "nan"}
    if est.input == "directions":  # the base estimator with directions=
        kw["directions"] = bearings[0][None]
    else:
        args += [b[None] for b in bearings]
    if est.name in gf.FORMS:
        return _call_form(module, est.name, pos, args, kw, count, extra)
    if est.base is not None:
        est = gf.ESTIMATORS[est.base]
    if est.count is not None:
        kw[est.count.name] = count
    if est.extra is not None:
        kw[est.extra.name] = None if extra is None else extra[None]
    return getattr(module, est.name)(*args, **kw)


def _call_form(module, name: str, pos, args, kw, count: int, extra):
    """:func:`call` for a form beyond the table (per-UAV MSD-WLS, FDE),
    with the batched bearing arguments ``args``, ``kw`` that call built."""
    m = pos.shape[0]
    if name.startswith("msd_wls_uav"):
        if extra is None:
            return module.msd_wls(*args, passes=count, **kw)
        sig, ps = uav_noise(extra, m)
        return module.msd_wls(*args, passes=count, uav_sigma=sig[None],
                              position_sigma=None if ps is None else ps[None],
                              **kw)
    sig, ps = uav_noise(extra, m)
    with np.errstate(invalid="ignore"):
        e = int(extra[4]) if np.isfinite(extra[4]) and extra[4] >= 0 else 10 ** 6
    r = module.fde(*args, uav_sigma=sig[None],
                   position_sigma=None if ps is None else ps[None],
                   max_exclusions=e, pfa=extra[3], passes=count, **kw)
    t = pos.dtype
    return SimpleNamespace(
        position=r.position, covariance=r.covariance, status=r.status,
        statistic=r.statistic, threshold=r.threshold,
        n_excluded=r.n_excluded.astype(t),
        excluded_index=excluded_index(r.excluded[0], gf.FDE_MAX_EXCLUSIONS,
                                      t)[None])


def _call_frames(module, name: str, bearings, extra):
    """A frames case (golden_format.FRAMES): the one UAV line's bearing
    turned into ENU by the extra line's q and (if its flag is set) mount."""
    q, mount = extra[0:4], (extra[4:8] if extra[8] != 0 else None)
    if name == "body_to_enu":
        r = module.body_to_enu(q, bearings[0][0], mount=mount, on_error="nan")
    else:
        r = module.body_azel_to_enu(q, bearings[0][0], bearings[1][0],
                                    mount=mount, on_error="nan")
    return SimpleNamespace(direction=r.direction[None],
                           status=np.asarray(r.status)[None])
