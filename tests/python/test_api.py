"""Tests of the public API of the compiled package: shapes, broadcasting,
dtypes, layouts, errors, and noiseless recovery."""

import threading
import time

import numpy as np
import pytest

import pyaoa
from pyaoa import AOAError, CISResult, MSDResult, cis, msd_ls
from pyaoa import _core

SOURCE = np.array([12.0, -7.0, 3.0])


def bearings(pos, src=SOURCE):
    """Exact bearings from the source to each UAV (float64)."""
    d = np.asarray(pos, dtype=np.float64) - np.asarray(src, dtype=np.float64)[..., None, :]
    az = np.arctan2(d[..., 1], d[..., 0])
    el = np.arctan2(d[..., 2], np.hypot(d[..., 0], d[..., 1]))
    return az, el


def scene(rng, batch=(), m=8, src=SOURCE, clamp=True):
    """UAVs on a shell of radius 100..300 around the source, above it.
    ``m`` is capped at the build's MAX_UAVS (meson option max_uavs) unless
    ``clamp`` is false."""
    if clamp:
        m = min(m, pyaoa.MAX_UAVS)
    u = rng.normal(size=batch + (m, 3))
    u[..., 2] = np.abs(u[..., 2]) + 0.3
    u /= np.linalg.norm(u, axis=-1, keepdims=True)
    pos = np.asarray(src) + u * rng.uniform(100, 300, size=batch + (m, 1))
    az, el = bearings(pos, src)
    return pos, az, el


def same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def cis_same_bits(r1, r2):
    return all(same_bits(getattr(r1, f), getattr(r2, f))
               for f in ("position", "status", "radius", "sigma2_paper", "sigma2"))


# ---------------------------------------------------------------- package

def test_versions_agree():
    """One version everywhere: meson.build (the source), the installed
    package, the C header, CMake, CITATION.cff, the firmware example, and
    the CHANGELOG's first section (no 'Unreleased' above it)."""
    import re
    from pathlib import Path

    repo = Path(__file__).resolve().parents[2]

    def grab(path, pattern):
        m = re.search(pattern, (repo / path).read_text(encoding="utf-8"), re.M)
        assert m, f"{path}: no version matching {pattern!r}"
        return m.group(1)

    version = grab("meson.build", r"^\s*version:\s*'([^']+)'")
    header = [grab("include/aoa3d.h", rf"^#define AOA3D_VERSION_{part} (\d+)$")
              for part in ("MAJOR", "MINOR", "PATCH")]
    found = {
        "pyaoa.__version__": pyaoa.__version__,
        "pyaoa._core.CORE_VERSION": _core.CORE_VERSION,
        "AOA3D_VERSION_STRING": grab("include/aoa3d.h",
                                     r'^#define AOA3D_VERSION_STRING "([^"]+)"'),
        "AOA3D_VERSION_MAJOR.MINOR.PATCH": ".".join(header),
        "CMakeLists.txt": grab("CMakeLists.txt", r"project\(aoa3d VERSION ([0-9.]+)"),
        "CITATION.cff": grab("CITATION.cff", r"^version: (\S+)$"),
        "firmware_example/meson.build": grab("firmware_example/meson.build",
                                             r"^\s*version:\s*'([^']+)'"),
        "CHANGELOG.md first section": grab("CHANGELOG.md", r"^## (\S+)"),
    }
    assert {k: v for k, v in found.items() if v != version} == {}, version


def test_paper_cited_in_full():
    """Every tracked file that names the paper cites it whole: journal,
    volume, article number and DOI, not authors and title alone (and
    CITATION.cff gives it as the preferred citation)."""
    import subprocess
    from pathlib import Path

    repo = Path(__file__).resolve().parents[2]
    try:
        files = subprocess.run(["git", "ls-files"], cwd=repo, check=True,
                               capture_output=True, text=True).stdout.split()
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    title = "Geometric Center"
    naming = [f for f in files if (repo / f).is_file()
              and title in (repo / f).read_text(encoding="utf-8", errors="replace")]
    assert "README.md" in naming and "include/aoa3d.h" in naming, naming
    doi = "10.3390/drones7050318"
    bad = [f for f in naming
           if doi not in (repo / f).read_text(encoding="utf-8", errors="replace")]
    assert bad == [], f"name the paper without its DOI: {bad}"
    cff = (repo / "CITATION.cff").read_text(encoding="utf-8")
    assert "preferred-citation:" in cff and "journal: Drones" in cff


def test_package_exports():
    assert pyaoa.MAX_UAVS == _core.MAX_UAVS >= 2
    assert pyaoa.MAX_ITERATIONS == 1000
    assert pyaoa.MIN_UAVS == 2
    assert issubclass(AOAError, ValueError)
    for name in ("OK", "ERR_TOO_FEW", "ERR_TOO_MANY", "ERR_ITERATIONS",
                 "ERR_ILL_CONDITIONED", "ERR_RANGE", "ERR_NONFINITE"):
        assert isinstance(getattr(pyaoa, name), int)
    assert pyaoa.ERR_TOO_FEW == -2


def test_status_name_matches_python_table():
    for code, name in pyaoa.STATUS_NAMES.items():
        assert pyaoa.status_name(code) == name
        assert _core.status_name(np.int32(code)) == name
    assert pyaoa.status_name(5) == "AOA_ERR_UNKNOWN"
    assert pyaoa.status_name(2 ** 40) == "AOA_ERR_UNKNOWN"


def test_lazy_submodules():
    import pyaoa.reference  # noqa: F401  (must import, pure NumPy)

    assert pyaoa.reference.__name__ == "pyaoa.reference"
    with pytest.raises(AttributeError):
        pyaoa.no_such_thing


# ---------------------------------------------------------------- shapes

def test_single_case(rng):
    pos, az, el = scene(rng)
    r = msd_ls(pos, az, el)
    assert isinstance(r, MSDResult)
    assert r.position.shape == (3,) and r.status.shape == ()
    assert r.status.dtype == np.int32 and r.status == 0 and r.ok
    c = cis(pos, az, el)
    assert isinstance(c, CISResult)
    assert c.position.shape == (3,)
    for f in ("status", "radius", "sigma2_paper", "sigma2"):
        assert getattr(c, f).shape == ()


@pytest.mark.parametrize("batch", [(5,), (2, 3), (1,), (2, 1, 3)])
def test_batch_shapes_and_values(rng, batch):
    pos, az, el = scene(rng, batch)
    r = msd_ls(pos, az, el)
    c = cis(pos, az, el, iterations=4)
    assert r.position.shape == batch + (3,) and r.status.shape == batch
    assert c.position.shape == batch + (3,)
    for f in ("status", "radius", "sigma2_paper", "sigma2"):
        assert getattr(c, f).shape == batch
    # each case equals the same case computed alone
    for idx in np.ndindex(*batch):
        one = msd_ls(pos[idx], az[idx], el[idx])
        assert same_bits(one.position, r.position[idx])
        onec = cis(pos[idx], az[idx], el[idx], iterations=4)
        assert same_bits(onec.position, c.position[idx])
        assert same_bits(onec.sigma2, c.sigma2[idx])


def test_positions_shared_across_batch_of_angles(rng):
    pos, az, el = scene(rng, m=6)
    noisy_az = az + rng.normal(0, 1e-3, (4,) + az.shape)
    noisy_el = el + rng.normal(0, 1e-3, (4,) + el.shape)
    r = msd_ls(pos, noisy_az, noisy_el)
    c = cis(pos, noisy_az, noisy_el)
    assert r.position.shape == (4, 3) and c.sigma2.shape == (4,)
    for i in range(4):
        assert same_bits(msd_ls(pos, noisy_az[i], noisy_el[i]).position, r.position[i])
        assert same_bits(cis(pos, noisy_az[i], noisy_el[i]).position, c.position[i])
    # explicit broadcast gives the same bits
    full = np.broadcast_to(pos, (4,) + pos.shape)
    assert same_bits(msd_ls(full, noisy_az, noisy_el).position, r.position)


def test_init_broadcasts(rng):
    pos, az, el = scene(rng, (3,))
    c1 = cis(pos, az, el, iterations=2, init=SOURCE)
    c2 = cis(pos, az, el, iterations=2, init=np.tile(SOURCE, (3, 1)))
    assert cis_same_bits(c1, c2)
    np.testing.assert_allclose(c1.position, np.broadcast_to(SOURCE, (3, 3)),
                               atol=1e-8)


def test_init_differs_from_default(rng):
    pos, az, el = scene(rng)
    az = az + rng.normal(0, 1e-2, az.shape)
    a = cis(pos, az, el, iterations=1)
    b = cis(pos, az, el, iterations=1, init=SOURCE + 5.0)
    assert not np.array_equal(a.position, b.position)
    # K = 0 returns the start point
    c = cis(pos, az, el, iterations=0, init=SOURCE + 5.0)
    assert np.array_equal(c.position, SOURCE + 5.0)


def test_shape_errors(rng):
    pos, az, el = scene(rng, m=5)
    with pytest.raises(ValueError):
        msd_ls(pos, az[:4], el[:4])
    with pytest.raises(ValueError):
        msd_ls(pos[:, :2], az, el)
    with pytest.raises(ValueError):
        msd_ls(np.zeros((3, 5, 3)), np.zeros((2, 5)), np.zeros((2, 5)))
    with pytest.raises(ValueError):
        cis(pos, az, el, init=[1.0, 2.0])


@pytest.mark.parametrize("batch", [(0,), (2, 0), (0, 4)])
def test_empty_batch(batch):
    pos = np.zeros(batch + (5, 3))
    az = np.zeros(batch + (5,))
    r = msd_ls(pos, az, az)
    assert r.position.shape == batch + (3,) and r.status.shape == batch
    assert r.status.dtype == np.int32
    c = cis(pos, az, az)
    assert c.position.shape == batch + (3,) and c.sigma2.shape == batch
    c32 = cis(pos.astype(np.float32), az.astype(np.float32), az.astype(np.float32))
    assert c32.position.dtype == np.float32


# ---------------------------------------------------------------- dtypes

def test_float32_in_float32_out(rng):
    pos, az, el = scene(rng, (3,))
    p32, a32, e32 = (x.astype(np.float32) for x in (pos, az, el))
    r = msd_ls(p32, a32, e32)
    c = cis(p32, a32, e32)
    assert r.position.dtype == np.float32
    for f in ("position", "radius", "sigma2_paper", "sigma2"):
        assert getattr(c, f).dtype == np.float32
    assert c.status.dtype == np.int32
    # really the float32 core: the same as calling it directly
    rec_c, st_c = _core.solve("msd_ls", p32, a32, e32)
    assert same_bits(rec_c["position"].copy(), r.position)


def test_float64(rng):
    pos, az, el = scene(rng, (3,))
    r = msd_ls(pos, az, el)
    assert r.position.dtype == np.float64
    assert cis(pos, az, el).sigma2.dtype == np.float64


def test_mixed_precision_uses_float64(rng):
    pos, az, el = scene(rng)
    r = msd_ls(pos.astype(np.float32), az, el.astype(np.float32))
    assert r.position.dtype == np.float64


def test_int_inputs_become_float64():
    pos = np.array([[100, 0, 50], [0, 100, 50], [-100, 0, 80], [0, -100, 40]])
    az, el = bearings(pos, (0, 0, 0))
    r = msd_ls(pos, az.astype(np.float32), el.astype(np.float32))
    assert r.position.dtype == np.float64
    assert same_bits(r.position, msd_ls(pos.astype(np.float64), az.astype(np.float32),
                                        el.astype(np.float32)).position)
    # all-integer input (angles 0: a valid, if odd, geometry)
    r2 = msd_ls(pos, np.zeros(4, int), np.zeros(4, int), on_error="nan")
    assert r2.position.dtype == np.float64


def test_float16_becomes_float32(rng):
    pos, az, el = scene(rng)
    r = msd_ls(pos.astype(np.float16), az.astype(np.float16), el.astype(np.float16))
    assert r.position.dtype == np.float32
    c = cis(pos.astype(np.float16), az.astype(np.float32), el.astype(np.float16))
    assert c.position.dtype == np.float32


@pytest.mark.parametrize("bad", [np.complex128, np.complex64, object, "U3"])
def test_unsupported_dtypes(rng, bad):
    pos, az, el = scene(rng)
    if bad == "U3":
        az_bad = az.astype(str).astype("U3")
    else:
        az_bad = az.astype(bad)
    with pytest.raises(TypeError):
        msd_ls(pos, az_bad, el)
    with pytest.raises(TypeError):
        cis(pos.astype(bad) if bad != "U3" else pos.astype("U3"), az, el)


# ---------------------------------------------------------------- layouts

@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_non_contiguous_and_read_only_same_bits(rng, dtype):
    pos, az, el = scene(rng, (6,), m=7)
    pos, az, el = (x.astype(dtype) for x in (pos, az, el))
    ref_m = msd_ls(pos, az, el)
    ref_c = cis(pos, az, el, iterations=3)

    # non-contiguous views of bigger arrays
    big_pos = np.zeros((12, 7, 6), dtype)
    big_pos[::2, :, ::2] = pos
    big_az = np.zeros((12, 14), dtype)
    big_az[::2, ::2] = az
    el_f = np.asfortranarray(el)
    v_pos, v_az = big_pos[::2, :, ::2], big_az[::2, ::2]
    assert not v_pos.flags.c_contiguous and not v_az.flags.c_contiguous
    assert not el_f.flags.c_contiguous
    assert cis_same_bits(cis(v_pos, v_az, el_f, iterations=3), ref_c)
    assert same_bits(msd_ls(v_pos, v_az, el_f).position, ref_m.position)

    # read-only inputs (the extension takes const memoryviews)
    ro = [x.copy() for x in (pos, az, el)]
    for x in ro:
        x.flags.writeable = False
    assert same_bits(msd_ls(*ro).position, ref_m.position)
    assert cis_same_bits(cis(*ro, iterations=3), ref_c)
    # and straight into the extension, without _args copying
    assert same_bits(_core.solve("msd_ls", *ro)[0]["position"].copy(),
                     ref_m.position)
    init = np.tile(SOURCE.astype(dtype), (6, 1))
    init.flags.writeable = False
    out = _core.solve("cis", *ro, 3, init)
    assert same_bits(out[0]["position"].copy(),
                     cis(pos, az, el, 3, init=init).position)

    # inputs are never modified
    assert same_bits(pos, ro[0]) and same_bits(az, ro[1])


# ---------------------------------------------------------------- errors

def test_aoaerror_names_status_and_first_index(rng):
    pos, az, el = scene(rng, (5,))
    az = az.copy()
    az[3, 1] = np.nan
    az[4, 0] = np.nan
    with pytest.raises(AOAError) as ei:
        msd_ls(pos, az, el)
    e = ei.value
    assert isinstance(e, ValueError)
    assert e.status == pyaoa.ERR_NONFINITE and e.name == "AOA_ERR_NONFINITE"
    assert e.index == (3,)
    assert "AOA_ERR_NONFINITE" in str(e) and "(3,)" in str(e)
    with pytest.raises(AOAError, match=r"AOA_ERR_NONFINITE.*\(3,\)"):
        cis(pos, az, el)


def test_aoaerror_multi_dim_index(rng):
    pos, az, el = scene(rng, (2, 3))
    el = el.copy()
    el[1, 2, 0] = 7.0  # > 2 pi: degrees passed as radians, say
    with pytest.raises(AOAError) as ei:
        msd_ls(pos, az, el)
    assert ei.value.index == (1, 2) and ei.value.status == pyaoa.ERR_RANGE
    assert "AOA_ERR_RANGE" in str(ei.value)


def test_single_case_error_has_no_index(rng):
    # UAVs on one line through the source, all looking along it
    t = np.array([50.0, 120.0, 200.0, 310.0])
    pos = SOURCE + t[:, None] * np.array([0.6, 0.0, 0.8])
    az, el = bearings(pos)
    with pytest.raises(AOAError) as ei:
        msd_ls(pos, az, el)
    assert ei.value.status == pyaoa.ERR_ILL_CONDITIONED
    assert ei.value.index is None


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_on_error_nan(rng, dtype):
    pos, az, el = scene(rng, (5,))
    pos, az, el = (x.astype(dtype) for x in (pos, az, el))
    az[2, 0] = np.inf
    el[4, 1] = -7.0
    r = msd_ls(pos, az, el, on_error="nan")
    assert list(r.status) == [0, 0, pyaoa.ERR_NONFINITE, 0, pyaoa.ERR_RANGE]
    assert list(r.ok) == [True, True, False, True, False]
    assert np.isnan(r.position[[2, 4]]).all()
    assert np.isfinite(r.position[[0, 1, 3]]).all()
    c = cis(pos, az, el, on_error="nan")
    assert np.array_equal(c.status, r.status)
    for f in ("radius", "sigma2_paper", "sigma2"):
        v = getattr(c, f)
        assert np.isnan(v[[2, 4]]).all() and np.isfinite(v[[0, 1, 3]]).all()
    assert np.isnan(c.position[[2, 4]]).all()


def test_on_error_invalid(rng):
    pos, az, el = scene(rng)
    with pytest.raises(ValueError):
        msd_ls(pos, az, el, on_error="ignore")
    with pytest.raises(ValueError):
        cis(pos, az, el, on_error=None)
    with pytest.raises(TypeError):
        msd_ls(pos, az, el, "nan")  # keyword-only


@pytest.mark.parametrize("m", [0, 1])
def test_too_few_uavs(rng, m):
    pos, az, el = scene(rng, (3,), m=2)
    pos, az, el = pos[:, :m], az[:, :m], el[:, :m]
    r = msd_ls(pos, az, el, on_error="nan")
    assert (r.status == pyaoa.ERR_TOO_FEW).all() and np.isnan(r.position).all()
    c = cis(pos, az, el, on_error="nan")
    assert (c.status == pyaoa.ERR_TOO_FEW).all() and np.isnan(c.sigma2).all()
    with pytest.raises(AOAError, match="AOA_ERR_TOO_FEW"):
        msd_ls(pos, az, el)


def test_too_many_uavs(rng):
    mx = pyaoa.MAX_UAVS
    pos, az, el = scene(rng, (2,), m=mx + 1, clamp=False)
    r = msd_ls(pos, az, el, on_error="nan")
    assert (r.status == pyaoa.ERR_TOO_MANY).all() and np.isnan(r.position).all()
    c = cis(pos, az, el, on_error="nan")
    assert (c.status == pyaoa.ERR_TOO_MANY).all()
    with pytest.raises(AOAError, match="AOA_ERR_TOO_MANY"):
        cis(pos, az, el)
    # exactly at capacity works
    ok = cis(pos[:, :mx], az[:, :mx], el[:, :mx])
    assert (ok.status == 0).all()
    np.testing.assert_allclose(ok.position, np.broadcast_to(SOURCE, (2, 3)), atol=1e-7)


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_iterations_range(rng, dtype):
    pos, az, el = (x.astype(dtype) for x in scene(rng, (2,)))
    mx = pyaoa.MAX_ITERATIONS
    assert (cis(pos, az, el, iterations=mx).status == 0).all()
    # above the limit: per-case AOA_ERR_ITERATIONS, including counts that
    # would wrap around a C unsigned
    for k in (mx + 1, 2 ** 32, 2 ** 32 + 3, 2 ** 64 + 1, np.int64(10 ** 12)):
        c = cis(pos, az, el, iterations=k, on_error="nan")
        assert (c.status == pyaoa.ERR_ITERATIONS).all(), k
        assert np.isnan(c.position).all() and np.isnan(c.radius).all()
        with pytest.raises(AOAError, match="AOA_ERR_ITERATIONS"):
            cis(pos, az, el, iterations=k)
    with pytest.raises(ValueError):
        cis(pos, az, el, iterations=-1)
    for bad in (1.5, 3.0, "3", True, None):
        with pytest.raises(TypeError):
            cis(pos, az, el, iterations=bad)
    assert (cis(pos, az, el, iterations=np.uint8(2)).status == 0).all()


def test_core_rejects_negative_iterations_directly(rng):
    pos, az, el = scene(rng, (1,))
    with pytest.raises(ValueError):
        _core.solve("cis", pos, az, el, -1)
    with pytest.raises(ValueError):
        _core.solve("cis", pos, az, el, 2, np.zeros((2, 3)))  # init of wrong N


# ---------------------------------------------------------------- accuracy

@pytest.mark.parametrize("dtype,tol", [(np.float64, 1e-8), (np.float32, 2e-2)])
def test_noiseless_recovery(rng, dtype, tol):
    pos, az, el = scene(rng, (50,), m=10)
    pos, az, el = (x.astype(dtype) for x in (pos, az, el))
    r = msd_ls(pos, az, el)
    c = cis(pos, az, el, iterations=5)
    want = np.broadcast_to(SOURCE, (50, 3))
    np.testing.assert_allclose(r.position, want, atol=tol)
    np.testing.assert_allclose(c.position, want, atol=tol)
    assert (c.radius < 10 * tol).all()
    assert (c.sigma2 < 1e-6).all() and (c.sigma2 >= 0).all()


def test_recovery_with_reversed_bearings(rng):
    """UAV-to-source bearings (az + pi, -el) give the same planes."""
    pos, az, el = scene(rng, (4,))
    az2 = np.where(az > 0, az - np.pi, az + np.pi)
    r = msd_ls(pos, az2, -el)
    np.testing.assert_allclose(r.position, np.broadcast_to(SOURCE, (4, 3)), atol=1e-8)


def test_noise_estimate_is_sensible(rng):
    sigma = np.deg2rad(0.5)
    pos, az, el = scene(rng, (400,), m=20)
    az = az + rng.normal(0, sigma, az.shape)
    el = np.clip(el + rng.normal(0, sigma, el.shape), -np.pi / 2, np.pi / 2)
    c = cis(pos, az, el, iterations=3)
    ratio = np.sqrt(np.median(c.sigma2)) / sigma
    assert 0.8 < ratio < 1.25
    assert np.median(c.sigma2_paper) > np.median(c.sigma2)


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_cis_zero_iterations_equals_msd_ls(rng, dtype):
    pos, az, el = scene(rng, (20,), m=9)
    az = az + rng.normal(0, 1e-2, az.shape)
    pos, az, el = (x.astype(dtype) for x in (pos, az, el))
    r = msd_ls(pos, az, el)
    c = cis(pos, az, el, iterations=0)
    assert same_bits(r.position, c.position)
    assert same_bits(r.status, c.status)


def test_deterministic(rng):
    pos, az, el = scene(rng, (10,))
    az = az + rng.normal(0, 1e-2, az.shape)
    assert cis_same_bits(cis(pos, az, el, 7), cis(pos, az, el, 7))


# ---------------------------------------------------------------- sincos

@pytest.mark.parametrize("dtype,ulps", [(np.float32, 2), (np.float64, 3)])
def test_sincos(dtype, ulps):
    x = np.linspace(-2 * np.pi, 2 * np.pi, 10001).astype(dtype)
    s, c = _core.sincos(x)
    assert s.dtype == dtype and c.dtype == dtype and s.shape == x.shape
    xd = x.astype(np.float64)
    eps = np.finfo(dtype).eps
    assert np.max(np.abs(s - np.sin(xd))) <= ulps * eps
    assert np.max(np.abs(c - np.cos(xd))) <= ulps * eps
    # shape kept, scalar in -> scalar out
    s2, c2 = _core.sincos(x[:12].reshape(3, 4))
    assert s2.shape == (3, 4) and same_bits(s2.reshape(-1), s[:12])
    s0, c0 = _core.sincos(dtype(0.5))
    s1, c1 = _core.sincos(np.array([0.5], dtype))
    assert np.ndim(s0) == 0 and same_bits(s0, s1[0]) and same_bits(c0, c1[0])
    assert _core.sincos(0.0) == (0.0, 1.0)
    with pytest.raises(TypeError):
        _core.sincos(np.array([1j]))


# ---------------------------------------------------------------- GIL

@pytest.mark.slow
def test_gil_released():
    """A Python thread keeps running while a big batch is in the core."""
    rng = np.random.default_rng(7)
    pos, az, el = scene(rng, (100_000,), m=20)
    t0 = time.perf_counter()
    cis(pos[:10_000], az[:10_000], el[:10_000], iterations=20)
    if time.perf_counter() - t0 < 0.005:
        pytest.skip("machine too fast for a meaningful measurement")

    done = threading.Event()
    result = {}

    def work():
        result["r"] = cis(pos, az, el, iterations=20)
        done.set()

    th = threading.Thread(target=work)
    ticks = 0
    th.start()
    time.sleep(0.01)  # let the worker enter the core
    while not done.is_set():
        ticks += 1
    th.join()
    # With the GIL held for the whole batch this loop could barely run.
    assert ticks > 1000
    assert (result["r"].status == 0).all()


def test_two_threads_give_same_results():
    rng = np.random.default_rng(8)
    pos, az, el = scene(rng, (20_000,), m=12)
    az = az + rng.normal(0, 1e-3, az.shape)
    want = cis(pos, az, el, iterations=5)
    want32 = msd_ls(*(x.astype(np.float32) for x in (pos, az, el)))
    out = {}

    def run(key):
        if key == "a":
            out[key] = cis(pos, az, el, iterations=5)
        else:
            out[key] = msd_ls(*(x.astype(np.float32) for x in (pos, az, el)))

    ths = [threading.Thread(target=run, args=(k,)) for k in "ab"]
    for t in ths:
        t.start()
    for t in ths:
        t.join(timeout=60)
    assert cis_same_bits(out["a"], want)
    assert same_bits(out["b"].position, want32.position)


# ---------------------------------------------------------------- MSD-WLS core loop
# (the batch loop in the extension; the public wrapper is not part of _api yet)

@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_core_msd_wls_loop(rng, dtype):
    pos, az, el = scene(rng, (6,), m=8)
    az = az + rng.normal(0, 1e-3, az.shape)
    pos, az, el = (np.ascontiguousarray(x.astype(dtype)) for x in (pos, az, el))
    def fn(*args):
        rec, st = _core.solve("msd_wls", *args)
        return (rec["position"].copy(), st, rec["covariance"].copy(),
                rec["sigma2"].copy())

    p0, st0, cov0, s20 = fn(pos, az, el, 0)
    assert (st0 == 0).all() and p0.dtype == dtype and cov0.shape == (6, 6)
    # P = 0 is MSD-LS, bit for bit
    assert same_bits(p0, msd_ls(pos, az, el).position)
    p2, st2, cov2, s22 = fn(pos, az, el, 2)
    assert (st2 == 0).all() and (cov2[:, [0, 3, 5]] > 0).all()
    # each case equals the same case alone
    one = fn(pos[3:4], az[3:4], el[3:4], 2)
    assert same_bits(one[0][0], p2[3]) and same_bits(one[2][0], cov2[3])
    # given sigmas, and the range checks
    sig = np.full((6, 2), 1e-3, dtype)
    assert (fn(pos, az, el, 1, sig)[1] == 0).all()
    sig[2, 1] = 0.0
    st = fn(pos, az, el, 1, sig)[1]
    assert st[2] == pyaoa.ERR_SIGMA and (np.delete(st, 2) == 0).all()
    for k in (_core.MAX_PASSES + 1, 2 ** 32, 2 ** 70):
        out = fn(pos, az, el, k)
        assert (out[1] == pyaoa.ERR_ITERATIONS).all() and np.isnan(out[0]).all()
    with pytest.raises(ValueError):
        fn(pos, az, el, -1)
    with pytest.raises(ValueError):
        fn(pos, az, el, 1, np.ones((5, 2), dtype))


# ---------------------------------------------------------------- public msd_wls

@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_msd_wls_shapes_and_p0(rng, dtype):
    pos, az, el = scene(rng, (2, 3), m=7)
    az = az + rng.normal(0, 1e-3, az.shape)
    pos, az, el = (x.astype(dtype) for x in (pos, az, el))
    r = pyaoa.msd_wls(pos, az, el)
    assert isinstance(r, pyaoa.WLSResult)
    assert r.position.shape == (2, 3, 3) and r.position.dtype == dtype
    assert r.covariance.shape == (2, 3, 3, 3) and r.sigma2.shape == (2, 3)
    assert r.status.shape == (2, 3) and r.status.dtype == np.int32
    assert np.array_equal(r.covariance, np.swapaxes(r.covariance, -1, -2))
    assert (np.linalg.eigvalsh(r.covariance.astype(np.float64)) > 0).all()
    p0 = pyaoa.msd_wls(pos, az, el, passes=0)
    assert same_bits(p0.position, msd_ls(pos, az, el).position)
    single = pyaoa.msd_wls(pos[1, 2], az[1, 2], el[1, 2])
    assert single.position.shape == (3,) and single.covariance.shape == (3, 3)
    assert same_bits(single.position, r.position[1, 2])


def test_msd_wls_noiseless_and_sigma_forms(rng):
    pos, az, el = scene(rng, (5,), m=9)
    r = pyaoa.msd_wls(pos, az, el, passes=2)
    np.testing.assert_allclose(r.position, np.broadcast_to(SOURCE, (5, 3)), atol=1e-8)
    a = pyaoa.msd_wls(pos, az, el, sigma=1e-3)
    b = pyaoa.msd_wls(pos, az, el, sigma=[1e-3, 1e-3])
    c = pyaoa.msd_wls(pos, az, el, sigma=np.full((5, 2), 1e-3))
    for f in ("position", "covariance", "sigma2", "status"):
        assert same_bits(getattr(a, f), getattr(b, f))
        assert same_bits(getattr(a, f), getattr(c, f))
    # sigma adding a batch dimension: one geometry, three noise hypotheses
    d = pyaoa.msd_wls(pos[0], az[0], el[0], sigma=[[1e-3, 1e-3], [1e-3, 2e-3], [2e-3, 1e-3]])
    assert d.position.shape == (3, 3) and d.covariance.shape == (3, 3, 3)
    # float32 data with a Python-float sigma stays float32
    assert pyaoa.msd_wls(*(x.astype(np.float32) for x in (pos, az, el)),
                         sigma=1e-3).position.dtype == np.float32


def test_msd_wls_errors(rng):
    pos, az, el = scene(rng, (4,))
    with pytest.raises(AOAError, match="AOA_ERR_SIGMA"):
        pyaoa.msd_wls(pos, az, el, sigma=0.0)
    s = np.full((4, 2), 1e-3)
    s[2, 0] = np.nan
    r = pyaoa.msd_wls(pos, az, el, sigma=s, on_error="nan")
    assert list(r.status) == [0, 0, pyaoa.ERR_SIGMA, 0]
    assert np.isnan(r.covariance[2]).all() and np.isfinite(r.covariance[[0, 1, 3]]).all()
    for k in (pyaoa.MAX_PASSES + 1, 2 ** 32):
        r = pyaoa.msd_wls(pos, az, el, passes=k, on_error="nan")
        assert (r.status == pyaoa.ERR_ITERATIONS).all()
    with pytest.raises(ValueError):
        pyaoa.msd_wls(pos, az, el, passes=-1)
    for bad in (1.0, True, "1"):
        with pytest.raises(TypeError):
            pyaoa.msd_wls(pos, az, el, passes=bad)
    with pytest.raises(ValueError):
        pyaoa.msd_wls(pos, az, el, sigma=[1e-3, 1e-3, 1e-3])
    with pytest.raises(ValueError):
        pyaoa.msd_wls(pos, az, el, sigma=np.ones((3, 2)))
    with pytest.raises(TypeError):
        pyaoa.msd_wls(pos, az, el, sigma=1j)


def test_msd_wls_covariance_matches_scatter():
    """At low noise the predicted covariance matches the Monte Carlo scatter."""
    rng = np.random.default_rng(99)
    pos, az, el = scene(rng, m=10)
    sigma = 1e-3
    t = 4000
    az_n = az + rng.normal(0, sigma, (t,) + az.shape)
    el_n = el + rng.normal(0, sigma, (t,) + el.shape)
    r = pyaoa.msd_wls(pos, az_n, el_n, passes=2, sigma=sigma)
    emp = np.cov((r.position - SOURCE).T)
    pred = np.mean(r.covariance, axis=0)
    np.testing.assert_allclose(np.trace(emp), np.trace(pred), rtol=0.15)
