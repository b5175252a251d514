#!/usr/bin/env python3
"""Generate the golden vectors of tests/golden/ from pyaoa.reference.

    python tests/golden/generate.py            # rewrites the files
    python tests/golden/generate.py --check    # exit 1 if a file would change

Uses the pure-NumPy reference only (never the extension), loaded from this
source tree; the cases are deterministic (fixed seed, fixed list).  The
format is described in tests/golden/README.md.

The inputs' transcendentals (sin, cos, atan2, hypot, pow) are computed with
mpmath and correctly rounded (``_cr``), never with NumPy's or libm's: those
differ in the last bit between machines (NumPy's SIMD loops differ with and
without AVX-512), and the golden files must be a function of this source
alone.  For the same reason 3-vector norms are summed in a fixed order
(``_norm3``), not by np.linalg.norm's BLAS dot.
"""

from __future__ import annotations

import argparse
import math
import sys
import zlib
import types
from pathlib import Path

import mpmath
import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]

# Import pyaoa.reference from this tree without running pyaoa/__init__.py
# (which loads the compiled extension): a bare package object whose
# __path__ is the source directory.
if "pyaoa" not in sys.modules:
    _pkg = types.ModuleType("pyaoa")
    _pkg.__path__ = [str(ROOT / "pyaoa")]
    sys.modules["pyaoa"] = _pkg
from pyaoa import reference  # noqa: E402
from pyaoa import _status as st  # noqa: E402

sys.path.insert(0, str(HERE))
import golden_format as gf  # noqa: E402
import golden_forms  # noqa: E402
import golden_track  # noqa: E402

SEED = 20240611
PRECISIONS = {"f32": np.float32, "f64": np.float64}
UINT = {"f32": np.uint32, "f64": np.uint64}


# ----------------------------------------------------------------------
# cases: described in float64, cast to the precision of each file


class Spec:
    """One case before rounding to a precision."""

    def __init__(self, desc, pos, az, el, iterations=0, extra=None,
                 expect=None):
        self.desc = desc
        self.pos = np.asarray(pos, np.float64).reshape(-1, 3)
        self.az = np.asarray(az, np.float64).reshape(-1)
        self.el = np.asarray(el, np.float64).reshape(-1)
        self.iterations = int(iterations)
        # the estimator's optional input (cis: init, msd_wls: sigma) or None
        self.extra = None if extra is None else np.asarray(extra, np.float64)
        self.expect = expect  # status the case is meant to produce, if fixed
        self.dirs = None  # (m, 3) direction vectors (direction estimators)
        self.dir_tweak = None  # dir_tweak(dirs, type): after rounding
        # tweak(pos, az, el, extra, fmax): edits after rounding to a precision
        # (values relative to the precision's largest finite number)
        self.tweak = None


# ----------------------------------------------------------------------
# machine-independent transcendentals for the inputs: NumPy's np.sin,
# np.cos, np.arctan2, np.hypot (and libm's) are not correctly rounded and
# their last bit depends on the CPU's SIMD path, so the golden inputs use
# these instead (mpmath computes in exact integer arithmetic, Python's or
# gmpy's: the same on every machine)


def _cr(fn, *args, t=np.float64):
    """fn(*args) correctly rounded to the float type t (a normal number or
    zero), fn an mpmath function of the exact values of the float
    arguments.  Evaluated at a working precision well above t's, then
    accepted only if the result widened by 2^-(prec-8) relative either way
    rounds to the same float (so an mpmath error below that cannot change
    the rounding); else retried at a higher precision."""
    fi = np.finfo(t)
    bits = fi.nmant + 1
    for prec in (bits + 64, 2 * bits + 128, 8 * bits + 512):
        with mpmath.workprec(prec):
            v = fn(*(mpmath.mpf(float(a)) for a in args))
            lo, hi = (v * (1 + s * mpmath.ldexp(1, 8 - prec)) for s in (-1, 1))
        with mpmath.workprec(bits):  # round to nearest, ties to even
            r, rlo, rhi = float(+v), float(+lo), float(+hi)
        if r == rlo == rhi:
            if r != 0 and not fi.tiny <= abs(r) <= fi.max:
                raise ArithmeticError(f"{fn.__name__}{args}: out of range")
            return r
    raise ArithmeticError(f"{fn.__name__}{args}: rounding undecided")


def _nonfinite(name, *args):
    """A NaN argument, propagated; an infinite one is refused (sin(inf)
    etc. give a NaN whose sign bit varies by machine)."""
    if any(math.isinf(a) for a in args):
        raise ValueError(f"{name}{args}: infinite argument")
    return next(a for a in args if math.isnan(a))


def _sin1(x):
    x = float(x)
    if not math.isfinite(x):
        return _nonfinite("sin", x)
    return x if x == 0 else _cr(mpmath.sin, x)  # sin(+-0) = +-0


def _cos1(x):
    x = float(x)
    return _cr(mpmath.cos, x) if math.isfinite(x) else _nonfinite("cos", x)


def _atan2_1(y, x):
    y, x = float(y), float(x)
    if not (math.isfinite(y) and math.isfinite(x)):
        return _nonfinite("atan2", y, x)
    if y == 0:  # IEEE: +-0 toward +x (or +0), +-pi toward -x (or -0)
        return math.copysign(0.0 if math.copysign(1, x) > 0 else math.pi, y)
    return _cr(mpmath.atan2, y, x)


def _hypot1(x, y):
    x, y = float(x), float(y)
    if not (math.isfinite(x) and math.isfinite(y)):
        return _nonfinite("hypot", x, y)
    return _cr(lambda a, b: mpmath.sqrt(a * a + b * b), x, y)


_sin = np.vectorize(_sin1, otypes=[np.float64])
_cos = np.vectorize(_cos1, otypes=[np.float64])
_atan2 = np.vectorize(_atan2_1, otypes=[np.float64])
_hypot = np.vectorize(_hypot1, otypes=[np.float64])


def _norm3(v):
    """|v| of a 3-vector in a fixed order (np.linalg.norm goes through the
    BLAS dot, whose kernel may vary with the CPU)."""
    return np.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])


def _angles(pos, src, rng, sigma):
    d = pos - src
    az = _atan2(d[:, 1], d[:, 0]) + sigma * rng.standard_normal(len(d))
    el = (_atan2(d[:, 2], _hypot(d[:, 0], d[:, 1]))
          + sigma * rng.standard_normal(len(d)))
    return np.pi - np.mod(np.pi - az, 2 * np.pi), np.clip(el, -np.pi / 2, np.pi / 2)


def _cube(rng, m, sigma, src=None, offset=0.0):
    """The paper's geometry: m UAVs uniform in a 50 m cube around the source."""
    src = rng.uniform(-20, 20, 3) + offset if src is None else np.asarray(src)
    pos = src + rng.uniform(-25, 25, (m, 3))
    return (pos, *_angles(pos, src, rng, sigma)), src


def _specs(rng, estimator):
    """The case list of one estimator (the same list for f32 and f64)."""
    cis = estimator == "cis"
    wls = estimator == "msd_wls"
    db = {"-40 dB": 0.01, "-20 dB": 0.1, "0 dB": 1.0}
    k_cycle = [0, 1, 2, 3, 5, 10, 3, 4]
    p_cycle = [0, 1, 2, 1, 3, 2]
    specs = []

    def add(desc, geom, src=None, k=None, with_init=False, expect=None):
        cycle = p_cycle if wls else k_cycle
        k = cycle[len(specs) % len(cycle)] if k is None else k
        init = None
        if cis and with_init:
            init = src + rng.normal(0.0, 5.0, 3)
        if wls and with_init:  # msd_wls: "with_init" cases pass sigmas
            init = np.array([0.01, 0.02])
        specs.append(Spec(desc, *geom, iterations=k if (cis or wls) else 0,
                          extra=init, expect=expect))

    _geometry_cases(rng, add, db)
    _angle_edge_cases(rng, add, specs, cis)
    _error_cases(rng, add, specs, cis, wls)
    return specs


def _geometry_cases(rng, add, db):
    """Cases of _specs: the paper's cube, M = 2 and 32, far-away sources,
    nearly collinear UAVs and large coordinates."""
    # the paper's cube, several M and noise levels
    for m, lvl in [(3, "-40 dB"), (4, "-20 dB"), (5, "0 dB"), (6, "-40 dB"),
                   (8, "-20 dB"), (10, "-40 dB"), (12, "0 dB"), (5, "-20 dB"),
                   (7, "-20 dB"), (20, "-40 dB")]:
        g, src = _cube(rng, m, db[lvl])
        add(f"paper cube, M={m}, sigma^2 = {lvl}", g, src,
            with_init=m in (4, 8))
    g, src = _cube(rng, 6, 0.0)
    add("paper cube, M=6, no noise", g, src)
    # M = 2 (the fewest) and M = 32
    for lvl in ("-40 dB", "-20 dB", "0 dB"):
        g, src = _cube(rng, 2, db[lvl])
        add(f"M=2, sigma^2 = {lvl}", g, src, with_init=lvl == "-20 dB")
    for lvl in ("-40 dB", "-20 dB"):
        g, src = _cube(rng, 32, db[lvl])
        add(f"M=32, sigma^2 = {lvl}", g, src, with_init=lvl == "-40 dB")
    # far-away sources
    for dist, m in [(1e3, 4), (1e4, 6), (1e5, 8), (3e3, 16)]:
        pos = rng.uniform(-25, 25, (m, 3))
        u = rng.standard_normal(3)
        src = pos.mean(0) + dist * u / _norm3(u)
        add(f"far-away source, {dist:g} from the cube, M={m}",
            (pos, *_angles(pos, src, rng, 0.001)), src, with_init=dist == 1e4)
    # nearly collinear UAVs, source near the line
    for jitter, m in [(1.0, 4), (0.1, 5), (0.01, 6), (1e-3, 4)]:
        p0, d = rng.uniform(-50, 50, 3), rng.standard_normal(3)
        d /= _norm3(d)
        pos = p0 + np.outer(rng.uniform(-40, 40, m), d)
        pos += jitter * rng.standard_normal((m, 3))
        src = p0 + 5.0 * d + rng.normal(0.0, 2.0, 3)
        add(f"nearly collinear, jitter {jitter:g}, M={m}",
            (pos, *_angles(pos, src, rng, 0.001)), src)
    # large absolute coordinates (UTM-like offsets)
    for off in (1e5, 3e6):
        g, src = _cube(rng, 5, 0.01, offset=off)
        add(f"cube at offset {off:g}", g, src, with_init=off == 1e5)


def _angle_edge_cases(rng, add, specs, cis):
    """Cases of _specs: vertical, opposite and past-the-pole bearings,
    signed zeros; for CIS the largest K and a far start point."""
    # edge values of the angles
    g, src = _cube(rng, 4, 0.01)
    pos, az, el = g
    el = el.copy()
    el[0], el[1] = np.pi / 2, -np.pi / 2
    add("vertical bearings (el = +-pi/2)", (pos, az, el), src)
    g, src = _cube(rng, 5, 0.01)
    pos, az, el = g
    az = az + np.pi  # opposite bearing, unwrapped into (0, 2 pi]
    add("opposite bearings (az + pi, -el), azimuth in (0, 2 pi]",
        (pos, az, -el), src)
    g, src = _cube(rng, 6, 0.01)
    pos, az, el = g
    fold = np.arange(6) % 2 == 0  # every other UAV past the pole
    add("elevations past the pole: (az -+ pi, +-pi - el) for UAVs 0, 2, 4",
        (pos, np.where(fold, np.where(az > 0, az - np.pi, az + np.pi), az),
         np.where(fold, np.where(el >= 0, np.pi, -np.pi) - el, el)), src)
    pos = np.array([[0.0, -0.0, 0.0], [-0.0, 40.0, -0.0], [30.0, 0.0, -0.0],
                    [-0.0, -0.0, 25.0]])
    src = np.array([10.0, 10.0, 10.0])
    _, el = _angles(pos, src, rng, 0.0)
    add("signed zeros in positions and angles, azimuths on multiples of pi/4",
        (pos, np.array([-np.pi / 4 * 3, -0.0, np.pi * 2, 0.0]),
         np.where(np.arange(4) == 1, -0.0, el)), src, k=3)
    if cis:
        g, src = _cube(rng, 3, 0.1)
        add("K = 1000 (the largest)", g, src, k=1000)
        g, src = _cube(rng, 6, 0.01)
        add("init far from the source", g, src, k=10, with_init=True)
        specs[-1].extra = src + np.array([500.0, -300.0, 200.0])


def _error_cases(rng, add, specs, cis, wls):
    """Cases of _specs that fail, each with the status it must give."""
    def bad(desc, expect, mutate, m=4, k=3, with_init=False):
        g, src = _cube(rng, m, 0.01)
        pos, az, el = (x.copy() for x in g)
        add(desc, (pos, az, el), src, k=k, with_init=with_init, expect=expect)
        mutate(specs[-1])

    def set_(field, idx, value):
        def f(s):
            getattr(s, field)[idx] = value
        return f

    bad("NaN azimuth (UAV 2)", st.ERR_NONFINITE, set_("az", 2, np.nan))
    bad("infinite position (UAV 1)", st.ERR_NONFINITE, set_("pos", (1, 2), np.inf))
    bad("azimuth beyond 2 pi", st.ERR_RANGE, set_("az", 0, 6.2832))
    bad("elevation beyond 2 pi", st.ERR_RANGE, set_("el", 3, -6.2832))
    bad("first failing UAV decides: RANGE at UAV 1 before NaN at UAV 2",
        st.ERR_RANGE,
        lambda s: (set_("az", 1, -7.0)(s), set_("el", 2, np.nan)(s)))
    def coincident(s):
        s.pos[:] = s.pos[0]
        s.az[:] = s.az[0]
        s.el[:] = s.el[0]

    bad("coincident UAVs with the same bearing", st.ERR_ILL_CONDITIONED,
        coincident, m=3)
    pos = np.array([[0.0, 0.0, 0.0], [10.0, 10.0, 10.0], [20.0, 20.0, 20.0]])
    src = np.array([-10.0, -10.0, -10.0])
    add("UAVs collinear with the source", (pos, *_angles(pos, src, rng, 0.0)),
        src, expect=st.ERR_ILL_CONDITIONED)
    bad("one UAV only", st.ERR_TOO_FEW, lambda s: None, m=1)
    def rel_overflow(pos, az, el, init, fmax):
        pos[0, 0], pos[2, 0] = -0.75 * fmax, 0.75 * fmax

    bad("position minus origin overflows (UAV 2)", st.ERR_OVERFLOW,
        lambda s: setattr(s, "tweak", rel_overflow))
    if wls:
        bad("P = 101", st.ERR_ITERATIONS, lambda s: None, k=101)
        bad("sigma_az = 0", st.ERR_SIGMA,
            lambda s: setattr(s, "extra", np.array([0.0, 0.01])))
        bad("NaN sigma_el", st.ERR_SIGMA,
            lambda s: setattr(s, "extra", np.array([0.01, np.nan])))

        def on_uav(s):  # two UAVs at one point: the LS point is that point
            s.pos[1] = s.pos[0]

        bad("M=2 at one point: the estimate is on a UAV", st.ERR_DEGENERATE,
            on_uav, m=2, k=1)
        _wls_covariance_cases(add, bad)
    if cis:
        bad("K = 1001", st.ERR_ITERATIONS, lambda s: None, k=1001)
        bad("NaN in init", st.ERR_NONFINITE,
            lambda s: s.extra.__setitem__(1, np.nan), with_init=True)
        def huge_init(pos, az, el, init, fmax):
            init[:] = [0.75 * fmax, -0.75 * fmax, 0.25 * fmax]

        bad("huge start point: the radius overflows", st.ERR_OVERFLOW,
            lambda s: setattr(s, "tweak", huge_init), k=0, with_init=True)


def _faulty(rng, m, sigma, n_faulty, size=0.3):
    """The paper's cube with the first n_faulty bearings off by +-size."""
    (pos, az, el), src = _cube(rng, m, sigma)
    sign = rng.choice([-1.0, 1.0], (2, n_faulty))
    az[:n_faulty] += sign[0] * size
    el[:n_faulty] = np.clip(el[:n_faulty] + sign[1] * size, -np.pi / 2, np.pi / 2)
    return pos, az, el


def _form_specs(rng, name):
    """The cases of a golden form (per-UAV MSD-WLS, FDE): extra = sigma_az,
    sigma_el, position sigma (0: none) [, pfa, max_exclusions]."""
    fde = name == "fde"
    specs = []

    def add(desc, geom, extra, k=1, expect=None):
        specs.append(Spec(desc, *geom, iterations=k, extra=extra,
                          expect=expect))

    def noise(s, ps, pfa=1e-3, e=2):
        return [s, 1.5 * s, ps] + ([pfa, e] if fde else [])

    for m, s, ps, k in [(3, 0.01, 0.0, 1), (5, 0.01, 0.5, 2), (8, 0.03, 0.0, 1),
                        (12, 0.0316, 1.0, 1), (20, 0.0316, 0.5, 1),
                        (32, 0.01, 0.0, 3), (20, 0.1, 0.0, 2)]:
        g, _ = _cube(rng, m, s)
        add(f"paper cube, M={m}, sigma {s:g}, position sigma {ps:g}, P={k}",
            g, noise(s, ps, e=min(2, m - 2)), k)
    if fde:
        for m, nf, e in [(6, 1, 1), (10, 2, 2), (20, 2, 3), (20, 4, 4),
                         (32, 8, 8), (20, 1, 0)]:
            add(f"M={m}, {nf} bearing(s) off by 0.3 rad, max_exclusions {e}",
                _faulty(rng, m, 0.01, nf), noise(0.01, 0.0, 1e-3, e),
                expect=st.ERR_UNTRUSTED if nf > e else None)
        g, _ = _cube(rng, 20, 0.0316)
        add("pfa 0.5 (the test fails often), M=20", g,
            noise(0.0316, 0.0, 0.5, 8))
        g, _ = _cube(rng, 20, 0.0316)
        add("pfa 1e-30 (the far tail of the threshold), M=20", g,
            noise(0.0316, 0.0, 1e-30, 2))
        g, _ = _cube(rng, 4, 0.01)
        add("M=4, max_exclusions 3 > M - 2", g, noise(0.01, 0.0, 1e-3, 3),
            expect=st.ERR_EXCLUSIONS)
        for pfa in (0.0, 1.0, np.nan):
            g, _ = _cube(rng, 5, 0.01)
            add(f"pfa {pfa:g}", g, noise(0.01, 0.0, pfa, 1), expect=st.ERR_PFA)
        g, _ = _cube(rng, 5, 0.01)
        add("P = 0", g, noise(0.01, 0.0), k=0, expect=st.ERR_ITERATIONS)
    else:
        g, _ = _cube(rng, 6, 0.01)
        add("no sigma (unknown, estimated), P=1", g, None)
        g, _ = _cube(rng, 6, 0.01)
        add("P = 0 (MSD-LS with its sandwich covariance)", g, noise(0.01, 0.3), 0)
    g, _ = _cube(rng, 5, 0.01)
    add("NaN sigma_el", g, [0.01, np.nan, 0.0] + ([1e-3, 1] if fde else []),
        expect=st.ERR_SIGMA)
    g, _ = _cube(rng, 5, 0.01)
    add("negative position sigma", g, [0.01, 0.01, -0.5] + ([1e-3, 1] if fde else []),
        expect=st.ERR_SIGMA)
    g, _ = _cube(rng, 4, 0.01)
    pos, az, el = g
    az = az.copy()
    az[2] = np.nan
    add("NaN azimuth (UAV 2)", (pos, az, el), noise(0.01, 0.0),
        expect=st.ERR_NONFINITE)
    return specs


def _wls_covariance_cases(add, bad):
    """MSD-WLS covariances that are not safely positive definite (added
    last: the cases before them keep their IDs and bits)."""
    # nearly collinear with the source (tests/python/test_wls_covariance.py
    # found it): at P = 0 the sandwich covariance is indefinite in rounding
    # in float64 (float32: the normal matrix is already too ill-conditioned)
    pos = [[-201.58808605600908, 247.02808529376884, -166.54452288530885],
           [248.61679142072603, -302.87877803624264, 205.5157485472008],
           [-542.2160099358788, 663.0242335473514, -447.99226669789584],
           [-256.2469003572829, 313.78400926609254, -211.7169973840954]]
    az = [2.256847406818578, -0.8847733506541166, 2.2568871758128215,
          2.2568559572022826]
    el = [-0.482300637513374, 0.48227260221989654, -0.4822650035857544,
          -0.4823054256527197]
    add("nearly collinear with the source, P = 0: indefinite sandwich "
        "covariance", (pos, az, el), k=0, expect=st.ERR_ILL_CONDITIONED)

    def tiny(pos, az, el, init, fmax):  # coordinates ~1e-18 / ~1e-156
        t = pos.dtype.type  # fmax ** t(-0.51), correctly rounded to t
        pos *= t(_cr(mpmath.power, fmax, t(-0.51), t=t))

    bad("tiny scene: the covariance underflows", st.ERR_DEGENERATE,
        lambda s: setattr(s, "tweak", tiny), m=5, k=1)


def _unit(az, el):
    """The direction vector of angles (float64; cast later)."""
    ce = _cos(el)
    return np.stack([ce * _cos(az), ce * _sin(az), _sin(el)], axis=-1)


def _dir_specs(rng, base):
    """A direction twin's cases: its base's (bearings as vectors of varied
    length, either sense; the angle-range errors left out: a vector has no
    range), then the vector's own edge and error cases."""
    specs = []
    form = base in gf.FORMS
    for sp in _form_specs(rng, base) if form else _specs(rng, base):
        if sp.expect == st.ERR_RANGE:
            continue
        scale = rng.choice([1.0, 0.25, 3.0, 40.0, 1e3], len(sp.az))
        with np.errstate(invalid="ignore"):
            sp.dirs = _unit(sp.az, sp.el) * scale[:, None]
        specs.append(sp)
    k = 3 if base == "cis" else 1 if base == "msd_wls" or form else 0
    # a form's vector cases need its noise line (FDE: with pfa and E = 1)
    extra = ([0.01, 0.015, 0.5] + ([1e-3, 1] if base == "fde" else [])
             if form else None)

    def vec(desc, mutate, m=5, expect=None):
        (pos, az, el), src = _cube(rng, m, 0.01)
        sp = Spec(desc, pos, az, el, iterations=k, extra=extra,
                  expect=expect)
        sp.dirs = _unit(az, el) * rng.uniform(0.5, 2.0, (m, 1))
        mutate(sp, src)
        specs.append(sp)

    def toward(sp, src):  # from the UAV to the source, unnormalised
        sp.dirs = src - sp.pos

    def vertical(sp, src):
        sp.pos[0, :2] = src[:2]
        sp.dirs[0] = [0.0, 0.0, 7.0]
        sp.dirs[1] = [0.0, -0.0, -1e-3]

    def setd(i, value):
        def f(sp, src):
            sp.dirs[i] = value
        return f

    vec("directions from the UAVs to the source, lengths = ranges", toward)
    vec("vertical vectors (h = 0): UAV 0 straight above the source",
        vertical)
    vec("unit axis vectors and signed zeros",
        lambda sp, src: (setd(1, [1.0, -0.0, 0.0])(sp, src),
                         setd(2, [-0.0, 1.0, -0.0])(sp, src)))
    vec("zero vector (UAV 2)", setd(2, [0.0, -0.0, 0.0]),
        expect=st.ERR_DIRECTION)
    vec("NaN in a vector (UAV 1)", setd(1, [1.0, np.nan, 0.0]),
        expect=st.ERR_NONFINITE)
    vec("infinite vector component (UAV 3)", setd(3, [0.0, 0.0, -np.inf]),
        expect=st.ERR_NONFINITE)
    def length(i, rel):  # |v| = rel * sqrt(the precision's limit)
        def f(sp, src):
            # the forms' vectors are made unit first (the older twins' are
            # 0.5-2 long, which their files keep: their draws happened to
            # give the meant status)
            unit = (lambda v, t: v / _norm3(v).astype(t)) if form \
                else (lambda v, t: v)
            sp.dir_tweak = lambda dv, t: dv.__setitem__(
                i, unit(dv[i], t) * t(rel) * np.sqrt(
                    np.finfo(t).tiny if rel < 1 else np.finfo(t).max, dtype=t))
        return f

    vec("squared length underflows: |v| = 0.5 sqrt(smallest normal)",
        length(0, 0.5), expect=st.ERR_DIRECTION)
    vec("squared length overflows: |v| = 1.5 sqrt(largest finite)",
        length(4, 1.5), expect=st.ERR_DIRECTION)
    vec("squared length just normal: |v| = 1.5 sqrt(smallest normal)",
        length(2, 1.5))
    vec("first failing UAV decides: DIRECTION at UAV 1 before NaN at UAV 2",
        lambda sp, src: (setd(1, [0.0, 0.0, 0.0])(sp, src),
                         setd(2, [np.nan, 0.0, 1.0])(sp, src)),
        expect=st.ERR_DIRECTION)
    return specs


def _subnormal_specs(estimator, template):
    """Subnormal inputs, appended after an estimator's other cases (their
    own generator, so that no earlier case changes): a UAV plane z = 0
    with elevations (or vector z components) of 2^-3 and 2^-5 times the
    precision's smallest normal, whose products with the positions keep
    the estimate's z subnormal (flush-to-zero gives other bits); and
    subnormal position coordinates.  template: the estimator's first case
    (its iterations and its extra line, rescaled to this geometry where
    it is a start point)."""
    # seeded by the estimator's name, not its place in the table, so that a
    # new table entry changes no other estimator's cases
    rng = np.random.default_rng([SEED, 7919, zlib.crc32(estimator.encode())])
    dirs = gf.ESTIMATORS[estimator].input == "directions"
    specs = []

    def plane(m):
        src = np.array([*rng.uniform(-20, 20, 2), 0.0])
        pos = src + np.column_stack([rng.uniform(-25, 25, (m, 2)), np.zeros(m)])
        d = src - pos
        az = _atan2(d[:, 1], d[:, 0])
        return pos, np.pi - np.mod(np.pi - az, 2 * np.pi), np.zeros(m), src

    def add(desc, m, fix):
        pos, az, el, src = plane(m)
        extra = template.extra
        if estimator == "cis" and extra is not None:
            extra = src + np.array([3.0, -2.0, 1.0])
        sp = Spec(desc, pos, az, el, iterations=template.iterations,
                  extra=extra)
        if dirs:
            sp.dirs = _unit(az, el) * rng.uniform(0.5, 2.0, (m, 1))
        fix(sp)
        specs.append(sp)

    def tiny_el(sp):
        sign = np.where(np.arange(len(sp.az)) % 2 == 0, 1.0, -1.0)
        scale = np.where(np.arange(len(sp.az)) % 3 == 0, 0.03125, 0.125)

        def angles(pos, az, el, extra, fmax):
            t = el.dtype.type
            el[:] = (sign * scale).astype(t) * np.finfo(t).tiny

        def vectors(dv, t):
            dv[:, 2] = (sign * scale).astype(t) * np.finfo(t).tiny
        if dirs:
            sp.dir_tweak = vectors
        else:
            sp.tweak = angles

    def tiny_pos(sp):
        def coords(pos, az, el, extra, fmax):
            t = pos.dtype.type
            pos[0, 2] = t(0.0625) * np.finfo(t).tiny
            pos[1, 0] = -t(0.25) * np.finfo(t).tiny
            pos[2, 2] = -t(0.015625) * np.finfo(t).tiny
        sp.tweak = coords

    add("subnormal elevations (|el| = 2^-3, 2^-5 smallest normal), UAVs and "
        "source in z = 0: subnormal estimate z", 5, tiny_el)
    add("subnormal elevations, M=8", 8, tiny_el)
    add("subnormal position coordinates (UAVs 0-2), z = 0 plane", 6, tiny_pos)
    return specs


# ----------------------------------------------------------------------
# the frames helper (issue 24): one conversion per case


def _axis_quat(angle, axis):
    """(cos a/2, sin a/2 axis) for a coordinate axis 0, 1, 2 (x, y, z)."""
    q = [_cos1(angle / 2), 0.0, 0.0, 0.0]
    q[1 + axis] = _sin1(angle / 2)
    return q


def _qmul(a, b):
    """Hamilton product in float64 (IEEE operations: machine-independent)."""
    return [a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]]


def _rand_quat(rng):
    """A random unit quaternion, normalised in a fixed order."""
    q = rng.normal(size=4)
    n = math.sqrt(((q[0] * q[0] + q[1] * q[1]) + q[2] * q[2]) + q[3] * q[3])
    return [float(x / n) for x in q]


def _frames_specs(rng, name):
    """The cases of one frames form: known rotations, random attitudes and
    mounts, quaternions off unit length within the tolerance, signed
    zeros, and every status.  (No case with a bad quaternion and a bad
    bearing: the runner's incremental pass adds the bearing first, and
    aoa_add would report the bearing's fault before the quaternion's.)"""
    dirs = name == "body_to_enu"
    specs = []
    ident = [1.0, 0.0, 0.0, 0.0]

    def add(desc, q, bearing, mount=None, expect=None, tweak=None):
        extra = list(q) + (list(mount) if mount is not None else [0.0] * 4) \
            + [1.0 if mount is not None else 0.0]
        if dirs:
            sp = Spec(desc, [0.0, 0.0, 0.0], [0.0], [0.0], extra=extra,
                      expect=expect)
            sp.dirs = np.asarray(bearing, np.float64).reshape(1, 3)
            sp.dir_tweak = tweak
        else:
            sp = Spec(desc, [0.0, 0.0, 0.0], [bearing[0]], [bearing[1]],
                      extra=extra, expect=expect)
            sp.tweak = tweak
        specs.append(sp)

    half = math.pi / 2
    yaw90, pitch30 = _axis_quat(half, 2), _axis_quat(math.pi / 6, 1)
    roll45 = _axis_quat(-math.pi / 4, 0)
    look_right, look_down = _axis_quat(half, 2), _axis_quat(-half, 1)
    ypr = _qmul(_qmul(_axis_quat(2.0, 2), _axis_quat(0.3, 1)),
                _axis_quat(-0.2, 0))

    def b(v, az, el):  # the bearing of the form: a vector or angles
        return v if dirs else (az, el)

    add("identity, forward", ident, b([1.0, 0.0, 0.0], 0.0, 0.0))
    add("identity, right", ident, b([0.0, 2.0, 0.0], half, 0.0))
    add("identity, down / up", ident, b([0.0, 0.0, 0.5], 0.0, half))
    add("yaw 90 deg, forward", yaw90, b([1.0, 0.0, 0.0], 0.0, 0.0))
    add("pitch 30 deg, forward", pitch30, b([3.0, 0.0, 0.0], 0.0, -0.1))
    add("roll -45 deg, right", roll45, b([0.0, 1.0, 0.0], half, 0.2))
    add("yaw 2, pitch 0.3, roll -0.2, a general bearing", ypr,
        b([0.3, -0.7, 0.2], -2.5, 0.6))
    add("antenna mounted looking right", ident, b([1.0, 0.0, 0.0], 0.0, 0.0),
        mount=look_right)
    add("antenna looking down, yaw 90 deg", yaw90,
        b([1.0, 0.5, 0.0], 0.4, 0.3), mount=look_down)
    for i in range(8):
        q = _rand_quat(rng)
        m = _rand_quat(rng) if i % 2 else None
        v = rng.normal(size=3) * (1e-3, 0.1, 1.0, 30.0, 1e3)[i % 5]
        az, el = rng.uniform(-2 * math.pi, 2 * math.pi, 2)
        add(f"random attitude {i}" + (" with a random mount" if m else ""),
            q, b(v, az, el), mount=m)
    for k in (3e-3, -3e-3):
        q = [x * math.sqrt(1 + k) for x in ypr]
        add(f"|q|^2 = 1 {k:+g}: accepted, scales the result", q,
            b([1.0, 1.0, 1.0], 1.0, -0.5), mount=ypr)
    add("|q|^2 = 1 + 2^-8 exactly: the tolerance, accepted",
        [1.0, 0.0625, 0.0, 0.0], b([0.0, 0.0, 1.0], 0.0, -half))
    add("q = -identity, signed zeros", [-1.0, -0.0, 0.0, -0.0],
        b([-0.0, 0.0, -1.0], -0.0, -0.0))
    add("zero quaternion", [0.0] * 4, b([1.0, 0.0, 0.0], 0.0, 0.0),
        expect=st.ERR_ATTITUDE)
    add("|q|^2 just past 1 + 2^-8", [1.0, 0.0625, 0.0, 0.001],
        b([1.0, 0.0, 0.0], 0.0, 0.0), expect=st.ERR_ATTITUDE)
    add("zero mount", ident, b([1.0, 0.0, 0.0], 0.0, 0.0), mount=[0.0] * 4,
        expect=st.ERR_ATTITUDE)
    add("NaN in q", [1.0, float("nan"), 0.0, 0.0], b([1.0, 0.0, 0.0], 0.0, 0.0),
        expect=st.ERR_NONFINITE)
    add("inf in the mount", ident, b([1.0, 0.0, 0.0], 0.0, 0.0),
        mount=[1.0, 0.0, float("inf"), 0.0], expect=st.ERR_NONFINITE)
    if dirs:
        add("NaN in the vector", ypr, [0.0, float("nan"), 1.0],
            expect=st.ERR_NONFINITE)
        add("zero vector", ypr, [0.0, -0.0, 0.0], expect=st.ERR_DIRECTION)

        def big(dv, t):  # |v|^2 overflows the precision
            dv[0] = [np.sqrt(np.finfo(t).max, dtype=t) * t(2), t(0), t(0)]

        add("squared length overflows", ident, [1.0, 0.0, 0.0],
            expect=st.ERR_DIRECTION, tweak=big)
    else:
        add("NaN elevation", ypr, (0.5, float("nan")), expect=st.ERR_NONFINITE)
        add("azimuth 7 (beyond 2 pi)", ypr, (7.0, 0.1), expect=st.ERR_RANGE)

        def at_limit(pos, az, el, extra, fmax):  # AOA_ANGLE_LIMIT of the type
            t = az.dtype.type
            az[0] = t(6.28318548) if t is np.float32 else t(6.283185307179586)
            el[0] = -az[0]

        add("azimuth and elevation at +-AOA_ANGLE_LIMIT: accepted", ypr,
            (0.0, 0.0), tweak=at_limit)
    return specs


# ----------------------------------------------------------------------
# computing and writing (the format itself: golden_format.py)


def _bits(values, prec):
    """IEEE bit patterns (Python ints) of values cast to a precision."""
    a = np.ascontiguousarray(np.asarray(values, PRECISIONS[prec]).reshape(-1))
    return [int(b) for b in a.view(UINT[prec])]


def _golden_values(f, value, prec):
    """One output field of one case as its golden line's bit patterns."""
    if f.shape == (3, 3):
        value = [value[i, j] for i, j in gf.UPPER]
    return _bits(value, prec)


def _case(case_id, estimator, prec, spec):
    """The golden case of one spec at one precision, computed by the reference."""
    est = gf.ESTIMATORS[estimator]
    t = PRECISIONS[prec]
    dirs = est.input == "directions"
    with np.errstate(all="ignore"):  # casting 3e38 etc. to float32
        pos = spec.pos.astype(t)
        az = spec.az.astype(t)
        el = spec.el.astype(t)
        dv = spec.dirs.astype(t) if dirs else None
        extra = None if spec.extra is None else spec.extra.astype(t)
    if spec.tweak is not None:
        spec.tweak(pos, az, el, extra, np.finfo(t).max)
    if spec.dir_tweak is not None:
        with np.errstate(all="ignore"):
            spec.dir_tweak(dv, t)
    bearings = (dv,) if dirs else (az, el)
    res = golden_forms.call(reference, est, pos, bearings, spec.iterations,
                             extra)
    status = int(res.status[0])
    if spec.expect is not None and status != spec.expect:
        raise AssertionError(f"{case_id} ({spec.desc}): status {status}, "
                             f"meant {spec.expect}")
    case = gf.Case(case_id, estimator, prec, len(az), spec.iterations,
                   0 if extra is None else 1, status=status,
                   extra=None if extra is None else _bits(extra, prec))
    case.uav = [_bits([*pos[i], *bearings[0][i]] if dirs
                      else [*pos[i], az[i], el[i]], prec)
                for i in range(len(az))]
    case.outputs = {f.name: _golden_values(f, getattr(res, f.name)[0], prec)
                    for f in est.fields}
    case.comment = spec.desc + (f" ({st.status_name(status)})" if status else "")
    return case


def generate():
    """{file name: text} for the six files."""
    files = {}
    for e_idx, estimator in enumerate(gf.ESTIMATORS):  # seed per table entry
        e = gf.ESTIMATORS[estimator]
        rng = np.random.default_rng(SEED + e_idx)
        specs = (_frames_specs(rng, estimator) if estimator in gf.FRAMES
                 else _dir_specs(rng, e.base) if e.input == "directions"
                 else _form_specs(rng, estimator) if estimator in gf.FORMS
                 else _specs(rng, estimator))
        specs += _subnormal_specs(estimator, specs[0])
        for prec in PRECISIONS:
            files[f"{estimator}_{prec}.txt"] = gf.file_text(
                _case(f"{estimator}_{prec}_{i:03d}", estimator, prec, spec)
                for i, spec in enumerate(specs))
    # the tracker's sequences (their own format: golden_track.py)
    files.update(golden_track.files(
        reference, {"sin": _sin, "cos": _cos, "atan2": _atan2,
                    "hypot": _hypot}, SEED + 100))
    return files


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true",
                    help="do not write; exit 1 if a file differs")
    ap.add_argument("--out", type=Path, default=HERE,
                    help="output directory (default: tests/golden)")
    args = ap.parse_args(argv)
    changed = []
    for name, text in generate().items():
        path = args.out / name
        old = path.read_text() if path.exists() else None
        if old != text:
            changed.append(name)
            if not args.check:
                path.write_text(text)
        n_cases = text.count("\ncase ") + text.count("\ntrack ")
        n_err = sum(1 for ln in text.splitlines()
                    if ln.startswith("status ") and ln != "status 0")
        print(f"{name}: {n_cases} cases ({n_err} error cases)"
              + (" [changed]" if name in changed else ""))
    if args.check and changed:
        print("golden files out of date: " + ", ".join(changed))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
