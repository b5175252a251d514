"""Smoke tests of the benchmark, ``python -m pyaoa bench --quick``: it runs,
prints its tables and returns 0.  No timing is asserted (figures depend on
the machine and its load); only that the measurements exist and that the
outputs compared bit for bit (C core, NumPy reference) are pyaoa's."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import pyaoa
import pyaoa.cli_bench  # noqa: F401  (registers the subcommand)
from pyaoa import bench, cli
from pyaoa_study.scenario import paper_scenario

REPO = Path(__file__).resolve().parents[2]


def _have_cc():
    return shutil.which(os.environ.get("CC") or "cc") is not None


def test_bench_quick_runs(tmp_path, capsys):
    js, md = tmp_path / "bench.json", tmp_path / "bench.md"
    code = cli.main(["bench", "--quick", "--quiet", "--src", str(REPO),
                     "--json", str(js), "--markdown", str(md)])
    out, err = capsys.readouterr()
    assert code == 0, err
    for text in ("# pyaoa benchmark", "## M = 4", "## M = 20", "## M = 64",
                 "| pyaoa.msd_ls ", "| pyaoa.cis K=3 ", "| pyaoa.msd_wls P=1 ",
                 "| reference.msd_ls ", "| NumPy einsum+solve MSD-LS ",
                 "| NumPy lstsq loop MSD-LS ", "| baselines.mle ",
                 "## Scaling with M", "## Targets", "solves/s"):
        assert text in out, text
    assert md.read_text(encoding="utf-8").strip() == out.strip()

    data = json.loads(js.read_text(encoding="utf-8"))
    recs = data["records"]
    assert {r["m"] for r in recs} == {4, 20, 64}
    assert all(r["best_ns"] > 0 and r["solves_per_s"] > 0 for r in recs)
    keys = {r["key"] for r in recs}
    for k in ("pyaoa.msd_ls.f32", "pyaoa.msd_ls.f64", "pyaoa.cis.f64",
              "pyaoa.msd_wls.f32", "reference.cis.f64", "numpy.msd_ls",
              "numpy.lstsq", "mle.gn"):
        assert k in keys, k
    ref = [r for r in recs if r["group"] == "reference"
           and r["same_bits"] is not None]
    assert ref and all(r["same_bits"] for r in ref)
    if data["env"]["scipy"]:
        assert "scipy.least_squares" in keys
    else:
        assert "SciPy not installed" in out

    core = [r for r in recs if r["group"] == "core"]
    if _have_cc():
        assert core, out
        # Same bits as pyaoa (if not: the installed pyaoa was built from
        # other C sources than this checkout's -- reinstall it).
        assert all(r["same_bits"] for r in core), [
            (r["key"], r["m"], r["batch"]) for r in core if not r["same_bits"]]
    else:
        assert not core and "C core: skipped" in out


def test_find_source_and_skip(tmp_path, monkeypatch):
    monkeypatch.delenv("AOA3D_SOURCE_DIR", raising=False)
    assert bench.find_source(str(REPO)) == REPO.resolve()
    assert bench.find_source(str(tmp_path)) is None
    exe, why = bench.build_core_bench(REPO, tmp_path, pyaoa.MAX_UAVS,
                                      cc="no-such-compiler-xyz")
    assert exe is None and "no C compiler" in why


def test_user_baselines_agree_with_pyaoa():
    sc = paper_scenario(50, m=8, rng=3)
    p, a, e = sc.positions, sc.azimuth, sc.elevation
    ref = pyaoa.msd_ls(p, a, e).position
    np.testing.assert_allclose(bench.numpy_msd_ls(p, a, e), ref,
                               rtol=0, atol=1e-9)
    np.testing.assert_allclose(bench.numpy_msd_ls(p[0], a[0], e[0]), ref[0],
                               rtol=0, atol=1e-9)
    loop = np.array([bench.lstsq_msd_ls(p[i], a[i], e[i]) for i in range(50)])
    np.testing.assert_allclose(loop, ref, rtol=0, atol=1e-9)


def test_scipy_mle_agrees_with_gauss_newton():
    pytest.importorskip("scipy")
    from pyaoa_study.baselines import mle

    sc = paper_scenario(5, m=8, rng=4)
    p, a, e = sc.positions, sc.azimuth, sc.elevation
    u = np.array([bench.scipy_mle(p[i], a[i], e[i]) for i in range(5)])
    np.testing.assert_allclose(u, mle(p, a, e).position, rtol=0, atol=1e-4)


def test_linear_fit_and_checksum():
    a, b = bench.linear_fit([4, 20, 64], [10 + 3 * m for m in (4, 20, 64)])
    assert a == pytest.approx(10) and b == pytest.approx(3)
    x = np.array([[1.0, -2.0, 0.5]])
    assert bench.bit_checksum(x) == int(
        sum(int(v) for v in x.view(np.uint64).ravel()) % 2**64)


def test_bench_is_a_subcommand(tmp_path):
    """``python -m pyaoa --help`` lists ``bench`` (the module cli_bench must
    be found by pyaoa.cli's subcommand discovery and installed)."""
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    r = subprocess.run([sys.executable, "-m", "pyaoa", "--help"],
                       capture_output=True, text=True, cwd=tmp_path, env=env,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    assert "bench" in r.stdout
