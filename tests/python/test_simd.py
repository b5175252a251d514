"""The lane-parallel batch path (pyaoa/simd/, issue 27) gives the scalar
core's bits: every output bit and every status of MSD-LS, CIS and MSD-WLS
from angles and from directions, float32 (8 lanes) and float64 (4 lanes),
compared with
the forced-scalar path (``pyaoa.simd_path("scalar")``) on random cases
with injected defects (NaN, inf, zero and subnormal direction vectors,
angles at and past the limit, overflow-sized coordinates, collinear and
coincident bearings), M = 2 .. 256, odd batch sizes (every tail length)
and leading batch shapes; the golden MSD-LS vectors through the batch path
(test_golden.py calls one case at a time: the scalar tail); the path's
choice (CPU detection, AOA3D_SIMD, the setter); and the object code of
the extension (no fused multiply-add anywhere in it).

Default tier: 100,000 cases per MSD-LS form and precision, 20,000 per
CIS and per MSD-WLS form and precision (iterations 0 .. 100 with and
without starting points; passes 0 .. 100 with and without sigmas, some
invalid: ~15 s in all); the `slow` tier runs 1,000,000 more MSD-LS cases
and 100,000 more CIS and MSD-WLS cases per form and precision.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

core = pytest.importorskip("pyaoa._core", exc_type=ModuleNotFoundError)

import pyaoa  # noqa: E402

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "golden"))
import golden_format as gf  # noqa: E402

DTYPES = [np.float32, np.float64]
UINT = {np.dtype(np.float32): np.uint32, np.dtype(np.float64): np.uint64}
LIMIT = {np.float32: np.float32(6.28318548), np.float64: 6.283185307179586}
LANES = {np.float32: 8, np.float64: 4}


def _has_avx2():
    try:
        flags = Path("/proc/cpuinfo").read_text()
    except OSError:
        return False
    return " avx2" in flags


@pytest.fixture
def simd():
    """The best path the CPU offers (skip where that is the scalar core:
    the comparison would compare the scalar core with itself); restores
    the path afterwards."""
    old = pyaoa.simd_path()
    path = pyaoa.simd_path("auto")
    if path == "scalar":
        pyaoa.simd_path(old)
        pytest.skip("no SIMD path on this CPU or build")
    yield path
    pyaoa.simd_path(old)


def _run(path, f, *args, **kw):
    """f(pos, az, el) or, given four arguments, f(pos, directions=...)."""
    pyaoa.simd_path(path)
    if len(args) == 4:
        return f(args[0], directions=args[3], on_error="nan", **kw)
    return f(*args, on_error="nan", **kw)


def _scene(rng, n, m, dt):
    """n random cases of m UAVs: a third consistent with a source (noisy
    bearings), the rest random bearings, some far and huge geometries."""
    pos = rng.normal(size=(n, m, 3)) * rng.choice([1.0, 100.0, 1e4], (n, 1, 1))
    src = rng.normal(size=(n, 1, 3)) * 300.0
    r = src - pos
    az = np.arctan2(r[..., 1], r[..., 0])
    el = np.arctan2(r[..., 2], np.hypot(r[..., 0], r[..., 1]))
    az += rng.normal(size=az.shape) * rng.choice([0.0, 1e-3, 0.1], (n, 1))
    rnd = rng.random(n) < 0.6
    az[rnd] = rng.uniform(-LIMIT[dt], LIMIT[dt], size=(rnd.sum(), m))
    el[rnd] = rng.uniform(-LIMIT[dt], LIMIT[dt], size=(rnd.sum(), m))
    dirs = r / np.linalg.norm(r, axis=-1, keepdims=True)
    dirs[rnd] = rng.normal(size=(rnd.sum(), m, 3)) * rng.choice(
        [1.0, 1e-30, 1e30], (rnd.sum(), 1, 1))
    return pos, az, el, dirs


def _inject(rng, pos, az, el, dirs, dt):
    """Defects in about a quarter of the cases, one kind per case (at a
    random UAV)."""
    n, m = az.shape
    big = np.finfo(dt).max
    tiny = np.finfo(dt).smallest_subnormal
    lim = LIMIT[dt]
    kinds = rng.integers(0, 64, n)
    for c in np.flatnonzero(kinds < 16):
        i = rng.integers(m)
        k = kinds[c]
        if k == 0:
            pos[c, i, rng.integers(3)] = np.nan
        elif k == 1:
            az[c, i] = np.nan
            dirs[c, i, rng.integers(3)] = np.nan
        elif k == 2:
            el[c, i] = rng.choice([np.inf, -np.inf])
            dirs[c, i, 0] = np.inf
        elif k == 3:  # angles at and just past the limit
            az[c, i] = rng.choice([lim, -lim, np.nextafter(dt(lim), dt(np.inf)),
                                   7.0, -1e30])
            el[c, i] = rng.choice([lim, -lim, 0.0, -0.0, tiny])
        elif k == 4:  # zero, subnormal and huge direction vectors
            dirs[c, i] = rng.choice([0.0, tiny, 1e-20, 1e20, big / 2])
        elif k == 5:  # positions whose offsets overflow
            pos[c, 0] = -big
            pos[c, i] = big
        elif k == 6:  # huge coordinates: the fix may overflow
            pos[c] = pos[c] * 1e30 + big * rng.choice([0.5, 0.9, 0.99])
        elif k == 7:  # collinear: one bearing for every UAV on its line
            pos[c] = pos[c, :1] + np.outer(rng.normal(size=m), [1.0, 2.0, 3.0])
            az[c] = np.arctan2(2.0, 1.0)
            el[c] = np.arctan2(3.0, np.hypot(1.0, 2.0))
            dirs[c] = [1.0, 2.0, 3.0]
        elif k == 8:  # coincident: every bearing the same
            az[c] = az[c, 0]
            el[c] = el[c, 0]
            dirs[c] = dirs[c, 0]
        elif k == 9:  # vertical bearings (the pole)
            el[c, i] = rng.choice([np.pi / 2, -np.pi / 2])
            dirs[c, i] = [0.0, 0.0, rng.choice([1.0, -1.0])]
        elif k == 10:  # nearly vertical
            dirs[c, i] = [tiny, -tiny, 1.0]
        elif k == 11:  # subnormal inputs
            pos[c, i] = tiny
            az[c, i] = tiny
        elif k == 12:  # negative zeros
            pos[c, i] = -0.0
            az[c, i] = -0.0
            el[c, i] = -0.0
        elif k == 13:  # every angle large (many quadrants)
            az[c] = rng.uniform(-lim, lim, m)
        elif k == 14:
            pos[c, i, 2] = -np.inf
        else:  # two UAVs at one point with one bearing
            j = (i + 1) % m
            pos[c, j], az[c, j], el[c, j], dirs[c, j] = (
                pos[c, i], az[c, i], el[c, i], dirs[c, i])
    return pos, az, el, dirs


def _plan(total, rng):
    """(M, cases) blocks: every M in 2..12, more up to 256, adding up to
    about ``total`` cases; case counts not multiples of 8 (every tail)."""
    ms = list(range(2, 13)) + [13, 16, 17, 20, 31, 33, 64, 100, 129, 200, 255, 256]
    weights = np.array([1.0 / m for m in ms])
    counts = np.maximum(9, (total * weights / weights.sum()).astype(int))
    return [(m, int(c) + int(rng.integers(8))) for m, c in zip(ms, counts)]


def _bits(x):
    x = np.ascontiguousarray(x)
    return x.view(UINT[x.dtype])


def _compare(path, dt, total, seed):
    rng = np.random.default_rng(seed)
    checked = {"angles": 0, "directions": 0}
    solved = 0
    for m, n in _plan(total, rng):
        pos, az, el, dirs = _inject(rng, *_scene(rng, n, m, dt), dt)
        with np.errstate(over="ignore"):  # huge values: +-inf in float32
            pos, az, el, dirs = (np.ascontiguousarray(a, dtype=dt)
                                 for a in (pos, az, el, dirs))
        for form, args in (("angles", (pos, az, el)),
                           ("directions", (pos, None, None, dirs))):
            want = _run("scalar", pyaoa.msd_ls, *args)
            before = core._simd_solved()
            got = _run(path, pyaoa.msd_ls, *args)
            solved += core._simd_solved() - before
            np.testing.assert_array_equal(got.status, want.status,
                                          err_msg=f"{form} m={m}")
            bad = np.flatnonzero((_bits(got.position) != _bits(want.position))
                                 .any(axis=-1))
            assert bad.size == 0, (
                f"{form} {np.dtype(dt).name} m={m}: {bad.size} of {n} cases "
                f"differ, first {bad[0]}: {got.position[bad[0]]} vs "
                f"{want.position[bad[0]]}")
            checked[form] += n
    return checked, solved


@pytest.mark.parametrize("dt", DTYPES, ids=["f32", "f64"])
def test_simd_matches_scalar_core(simd, dt):
    checked, solved = _compare(simd, dt, 100_000, 27)
    assert min(checked.values()) >= 100_000, checked
    # the kernels really ran: at least half the cases (the rest: defects
    # the scalar core decides, tails), or the test would compare the
    # scalar core with itself
    assert solved >= sum(checked.values()) // 2, (solved, checked)


@pytest.mark.slow
@pytest.mark.parametrize("dt", DTYPES, ids=["f32", "f64"])
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_simd_matches_scalar_core_long(simd, dt, seed):
    checked, _ = _compare(simd, dt, 330_000, 1000 + seed)
    assert min(checked.values()) >= 330_000, checked


CIS_FIELDS = ("position", "radius", "sigma2_paper", "sigma2")
WLS_FIELDS = ("position", "covariance", "sigma2")


def _compare_cis(path, dt, total, seed, wls=False):
    """CIS (or MSD-WLS) through both paths: every field's bits and the
    status."""
    rng = np.random.default_rng(seed)
    checked = solved = 0
    fn, fields = (pyaoa.msd_wls, WLS_FIELDS) if wls else (pyaoa.cis,
                                                          CIS_FIELDS)
    for m, n in _plan(total, rng):
        n = max(9, n // 3) if m > 64 else n
        pos, az, el, dirs = _inject(rng, *_scene(rng, n, m, dt), dt)
        init = pos[:, 0] + rng.normal(size=(n, 3)) * 10.0
        init[rng.random(n) < 0.01] = np.nan
        sigma = rng.uniform(1e-3, 2e-3, size=(n, 2))
        bad = rng.random(n) < 0.01
        sigma[bad] = rng.choice([0.0, -1e-3, np.nan, 1e-200, 1e200],
                                size=(bad.sum(), 2))
        with np.errstate(over="ignore"):  # huge values: +-inf in float32
            pos, az, el, dirs, init, sigma = (
                np.ascontiguousarray(a, dtype=dt)
                for a in (pos, az, el, dirs, init, sigma))
        k = int(rng.choice([0, 1, 2, 3, 10, 100]))
        ini = init if rng.random() < 0.5 else None
        if wls:
            kw = dict(passes=min(k, 100), sigma=sigma if ini is not None
                      else None)
        else:
            kw = dict(iterations=k, init=ini)
        for form, args in (("angles", (pos, az, el)),
                           ("directions", (pos, None, None, dirs))):
            want = _run("scalar", fn, *args, **kw)
            before = core._simd_solved()
            got = _run(path, fn, *args, **kw)
            solved += core._simd_solved() - before
            np.testing.assert_array_equal(got.status, want.status,
                                          err_msg=f"cis {form} m={m} k={k}")
            for f in fields:
                g, w = _bits(getattr(got, f)), _bits(getattr(want, f))
                bad = np.flatnonzero((g != w).reshape(n, -1).any(axis=-1))
                assert bad.size == 0, (
                    f"{fn.__name__} {form} {np.dtype(dt).name} m={m} k={k} "
                    f"init/sigma={ini is not None}: {f} differs in "
                    f"{bad.size} of {n} cases, first {bad[0]}")
            checked += n
    return checked, solved


@pytest.mark.parametrize("dt", DTYPES, ids=["f32", "f64"])
def test_simd_cis_matches_scalar_core(simd, dt):
    checked, solved = _compare_cis(simd, dt, 20_000, 270)
    assert checked >= 20_000, checked
    assert solved >= checked // 2, (solved, checked)  # of 2 x checked


@pytest.mark.slow
@pytest.mark.parametrize("dt", DTYPES, ids=["f32", "f64"])
def test_simd_cis_matches_scalar_core_long(simd, dt):
    checked, _ = _compare_cis(simd, dt, 100_000, 2700)
    assert checked >= 100_000, checked


@pytest.mark.parametrize("dt", DTYPES, ids=["f32", "f64"])
def test_simd_msd_wls_matches_scalar_core(simd, dt):
    checked, solved = _compare_cis(simd, dt, 20_000, 2701, wls=True)
    assert checked >= 20_000, checked
    assert solved >= checked // 2, (solved, checked)  # of 2 x checked


@pytest.mark.slow
@pytest.mark.parametrize("dt", DTYPES, ids=["f32", "f64"])
def test_simd_msd_wls_matches_scalar_core_long(simd, dt):
    checked, _ = _compare_cis(simd, dt, 100_000, 27000, wls=True)
    assert checked >= 100_000, checked


@pytest.mark.parametrize("dt", DTYPES, ids=["f32", "f64"])
def test_simd_leading_shapes_and_workers(simd, dt):
    rng = np.random.default_rng(5)
    pos, az, el, dirs = _inject(rng, *_scene(rng, 3 * 7 * 11, 9, dt), dt)
    with np.errstate(over="ignore"):
        shaped = [a.reshape((3, 7, 11) + a.shape[1:]).astype(dt)
                  for a in (pos, az, el, dirs)]
    for args in ((shaped[0], shaped[1], shaped[2]),
                 (shaped[0], None, None, shaped[3])):
        want = _run("scalar", pyaoa.msd_ls, *args)
        for workers in (1, 3):
            got = _run(simd, pyaoa.msd_ls, *args, workers=workers)
            assert got.position.shape == (3, 7, 11, 3)
            np.testing.assert_array_equal(got.status, want.status)
            np.testing.assert_array_equal(_bits(got.position),
                                          _bits(want.position))


def _golden_cases():
    out = []
    for prec in ("f32", "f64"):
        for est in ("msd_ls", "msd_ls_dir", "cis", "cis_dir", "msd_wls",
                    "msd_wls_dir"):
            out += [c for c in gf.read(HERE.parent / "golden" /
                                       f"{est}_{prec}.txt")
                    if c.known and c.m <= core.MAX_UAVS]
    return out


def test_golden_through_simd(simd):
    """Every golden MSD-LS, CIS and MSD-WLS case, grouped by estimator,
    precision, M, count and whether it has its extra input (CIS's starting
    point, MSD-WLS's sigmas), in one batch per group,
    each case repeated in every lane position (so no case is only a
    tail)."""
    groups = {}
    for c in _golden_cases():
        key = (c.estimator, c.precision, c.m, c.count, c.extra is None)
        groups.setdefault(key, []).append(c)
    n = 0
    for (est, prec, m, count, no_init), cases in groups.items():
        dt = np.float32 if prec == "f32" else np.float64
        ut = UINT[np.dtype(dt)]
        u = np.stack([np.array(c.uav, dtype=ut).view(dt).reshape(m, -1)
                      for c in cases])
        reps = 9  # every case in every lane of 8, and one more
        idx = np.concatenate([np.roll(np.repeat(np.arange(len(cases)), reps), s)
                              for s in range(2)])
        u = u[idx]
        pos = np.ascontiguousarray(u[..., :3])
        if est.endswith("_dir"):
            args = (pos, None, None, np.ascontiguousarray(u[..., 3:]))
        else:
            args = (pos, np.ascontiguousarray(u[..., 3]),
                    np.ascontiguousarray(u[..., 4]))
        kw = {}
        extra = None if no_init else np.stack(
            [np.array(cases[i].extra, dtype=ut).view(dt) for i in idx])
        if est.startswith("cis"):
            fn, fields = pyaoa.cis, CIS_FIELDS
            kw = dict(iterations=count, init=extra)
        elif est.startswith("msd_wls"):
            fn, fields = pyaoa.msd_wls, WLS_FIELDS
            kw = dict(passes=count, sigma=extra)
        else:
            fn, fields = pyaoa.msd_ls, ("position",)
        r = _run(simd, fn, *args, **kw)
        for row, ci in enumerate(idx):
            c = cases[ci]
            assert int(r.status[row]) == c.status, c.id
            for f in fields:
                v = np.asarray(getattr(r, f))[row]
                if f == "covariance":  # the golden line: its upper triangle
                    v = v[np.triu_indices(3)]
                got = [int(b) for b in _bits(v).reshape(-1)]
                assert got == c.outputs[f], (c.id, f)
            n += 1
    assert n > 200, n


def test_path_choice():
    old = pyaoa.simd_path()
    try:
        assert pyaoa.simd_path("scalar") == "scalar"
        best = pyaoa.simd_path("auto")
        if _has_avx2() and os.uname().machine == "x86_64":
            assert best == "avx2"
        # a path the CPU lacks gives the scalar core
        other = "neon" if best != "neon" else "avx2"
        assert pyaoa.simd_path(other) == "scalar"
        with pytest.raises(ValueError):
            pyaoa.simd_path("sse9")
    finally:
        pyaoa.simd_path(old)


@pytest.mark.parametrize("value, want", [("0", "scalar"), ("scalar", "scalar"),
                                         ("off", "scalar"), ("", None)])
def test_environment_variable(value, want):
    env = dict(os.environ, AOA3D_SIMD=value)
    out = subprocess.run(
        [sys.executable, "-c", "import pyaoa; print(pyaoa.simd_path())"],
        env=env, capture_output=True, text=True, check=True).stdout.strip()
    if want is None:  # not a forcing value: the best path
        want = pyaoa._core.simd_path("auto")
        pyaoa.simd_path("auto")
    assert out == want


def test_no_fused_multiply_add_in_extension():
    """The kernels (and the core) must not fuse: -ffp-contract=off and no
    -mfma.  Checks the installed extension's x86-64 object code."""
    if os.uname().machine != "x86_64":
        pytest.skip("x86-64 object code check")
    objdump = shutil.which("objdump")
    if objdump is None:
        pytest.skip("no objdump")
    so = core.__file__
    text = subprocess.run([objdump, "-d", "--no-show-raw-insn", so],
                          capture_output=True, text=True, check=True).stdout
    assert "aoa_simdk_avx2_msd_ls_f64" in text  # the kernels are in it
    fused = [ln for ln in text.splitlines() if "vfmadd" in ln or "vfmsub" in ln
             or "vfnmadd" in ln or "vfnmsub" in ln]
    assert not fused, fused[:5]
