"""The study's chunked Monte Carlo engine (``pyaoa_study.engine``, issue 26):
results that do not depend on where, or in how many pieces, they ran; the
``--scheduler`` option of ``pyaoa reproduce``; the rare-event experiment
(``pyaoa_study.rare``) and its Clopper-Pearson interval.

The byte-identity test runs ``python -m pyaoa reproduce --trials 200``
(every experiment; the integrity and rare sections run 2 chunks per
point) serially, on a local process pool of 2 and on a Dask LocalCluster
of 3 workers (skipped without dask[distributed]); measured about 35 s in
all on the 2-core development machine.
"""

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import pyaoa
from pyaoa_study import engine, rare
from pyaoa_study import experiments as E
from pyaoa_study import integrity as I

try:
    import distributed  # noqa: F401
    HAVE_DASK = True
except ImportError:
    HAVE_DASK = False


def _reproduce(out: Path, *extra, timeout=300):
    return subprocess.run(
        [sys.executable, "-m", "pyaoa", "reproduce", "--trials", "100",
         "--out", str(out), *extra], capture_output=True, text=True,
        cwd=out.parent, timeout=timeout, env=dict(os.environ))


def _csvs(out: Path):
    return {f.name: f.read_bytes() for f in sorted((out / "data").glob("*.csv"))
            if f.name != "timings.csv"}


@pytest.fixture(scope="module")
def serial_run(tmp_path_factory):
    a = tmp_path_factory.mktemp("serial") / "out"
    p = _reproduce(a)
    assert p.returncode == 0, p.stderr
    return a


@pytest.mark.slow
@pytest.mark.parametrize("scheduler", [
    ["--scheduler", "processes", "--workers", "2"],
    pytest.param(["--scheduler", "local-dask:3"], marks=pytest.mark.skipif(
        not HAVE_DASK, reason="dask[distributed] not installed"))],
    ids=["processes-2", "local-dask-3"])
def test_reproduce_csvs_byte_identical_whatever_the_scheduler(
        serial_run, tmp_path, scheduler):
    """Serial, a process pool and a Dask LocalCluster write the same bytes
    in every CSV but timings.csv (same seed and trials)."""
    a, b = serial_run, tmp_path / "other"
    pb = _reproduce(b, *scheduler)
    assert pb.returncode == 0, pb.stderr
    assert "scheduler " + scheduler[1] in pb.stderr
    assert "chunks" in pb.stderr            # progress while it runs
    ca, cb = _csvs(a), _csvs(b)
    assert len(ca) >= 13 and "rare.csv" in ca
    assert sorted(ca) == sorted(cb)
    for name in ca:
        assert ca[name] == cb[name], name


class _Reversed(engine.SerialRunner):
    """Runs the chunks last to first (as a pool may finish them)."""

    def map(self, tasks, progress, label):
        out = [engine.run_chunk(t) for t in reversed(tasks)]
        return out[::-1]


def test_points_merge_in_chunk_order_and_match_one_long_batch():
    """A point of several chunks: the per-trial arrays are those of the
    chunks concatenated in chunk order (each chunk from its own generator),
    whatever the order the chunks ran in."""
    pts = [(E._noise_chunk, (10, -20.0, 50.0, 3, 1)),
           (E._noise_chunk, (20, -30.0, 50.0, 3, 1))]
    a = engine.run_points(pts, 250, 7, 6, chunk=100)
    with engine.using(_Reversed()):
        b = engine.run_points(pts, 250, 7, 6, chunk=100)
    assert engine.chunk_sizes(250, 100) == [100, 100, 50]
    for pa, pb, (fn, args), i in zip(a, b, pts, range(2)):
        for k in pa:
            assert pa[k].shape == (250,)
            np.testing.assert_array_equal(pa[k], pb[k])
            # the chunks, drawn one by one from their own generators
            manual = np.concatenate([fn(engine.chunk_rng(7, (6, i, c)), n,
                                        *args)[k]
                                     for c, n in enumerate([100, 100, 50])])
            np.testing.assert_array_equal(pa[k], manual)
    # another seed, another point index: other trials
    c = engine.run_points(pts[:1], 250, 8, 6, chunk=100)[0]
    assert not np.array_equal(c["CIS sigma2"], a[0]["CIS sigma2"])


def test_merge_rules():
    m = engine.merge([{"x": np.arange(2), "n": 3, "s": "a", "t": (np.ones(1),)},
                      {"x": np.arange(3), "n": 4, "s": "a", "t": (np.zeros(2),)}])
    np.testing.assert_array_equal(m["x"], [0, 1, 0, 1, 2])
    assert m["n"] == 7 and m["s"] == "a" and m["t"][0].tolist() == [1, 0, 0]
    with pytest.raises(ValueError):
        engine.merge(["a", "b"])


@pytest.mark.slow
def test_unknown_scheduler_and_unreachable_address_are_exit_2(tmp_path):
    """One line, exit 2, within the connect timeout (nothing listens on
    port 9 of this host: connection refused, retried until the timeout)."""
    base = [sys.executable, "-m", "pyaoa", "reproduce", "--figure", "fig5",
            "--quick", "--out", str(tmp_path / "o")]
    p = subprocess.run(base + ["--scheduler", "nowhere"], capture_output=True,
                       text=True, timeout=60, env=dict(os.environ))
    assert p.returncode == 2 and p.stderr.count("\n") == 1, p.stderr
    assert p.stderr.startswith("pyaoa: error: --scheduler: 'nowhere'")
    if HAVE_DASK:
        p = subprocess.run(base + ["--scheduler", "tcp://127.0.0.1:9",
                                   "--connect-timeout", "1"],
                           capture_output=True, text=True, timeout=60,
                           env=dict(os.environ))
        assert p.returncode == 2 and p.stderr.count("\n") == 1, p.stderr
        assert "unreachable within 1 s" in p.stderr
    assert not list((tmp_path / "o").glob("**/*.*"))   # nothing written


@pytest.mark.slow
def test_default_run_imports_nothing_of_dask(tmp_path):
    code = ("import sys; from pyaoa_study import cli; "
            f"rc = cli.main(['--figure', 'fig5', '--quick', '--out', "
            f"{str(tmp_path / 'o')!r}]); "
            "print(rc, sorted(m for m in sys.modules if m.split('.')[0] in "
            "('dask', 'distributed')))")
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        [str(Path(engine.__file__).parents[1])]
        + [p for p in [env.get("PYTHONPATH")] if p])
    p = subprocess.run([sys.executable, "-c", code], capture_output=True,
                       text=True, timeout=120, env=env)
    assert p.stdout.strip().splitlines()[-1] == "0 []", (p.stdout, p.stderr)


# --------------------------------------------------------------------------
# rare events

def test_rare_nested_pfas_count_as_every_pfa_on_every_trial():
    """The shortcut of rare.py (FDE at a smaller pfa only on the trials
    flagged at the larger) counts what FDE at every pfa on every trial
    counts; at pfa 1e-1..1e-3 so that there are alarms to compare."""
    pfas = (1e-1, 1e-2, 1e-3)
    sigma = math.sqrt(1e-3)
    for m in (5, 20):
        got = rare._rare_chunk(engine.chunk_rng(5, (10, m, 0)), 4000, m,
                               sigma, pfas)
        pos, _s, az, el = I._draw(engine.chunk_rng(5, (10, m, 0)), 4000, m,
                                  np.full((4000, m, 2), sigma), 50.0)
        az, el = I._finish(az, el)
        for p in pfas:
            flag, excl, untr, other = rare.fde_alarms(pos, az, el, sigma, m, p)
            c = got[repr(p)]
            assert c["alarms"] == int(flag.sum()) > 0, (m, p)
            assert c["excluded"] == int(excl.sum())
            assert c["untrusted"] == int(untr.sum())
        assert got["0.1"]["alarms"] > got["0.01"]["alarms"] > got["0.001"]["alarms"]


def test_rare_rows_and_interval():
    r = rare.rare(trials=3000, m_values=(5,), pfas=(1e-2, 1e-3), chunk=1000)
    assert [row["pfa"] for row in r["rows"]] == [1e-2, 1e-3]
    for row in r["rows"]:
        assert row["trials"] == 3000 and row["other_fail"] == 0
        assert row["ci_lo"] <= row["rate"] <= row["ci_hi"]
        assert row["rate"] == row["alarms"] / 3000
    # 1e-2 at 3000 trials: about 30 alarms, the interval holds 1e-2
    assert r["rows"][0]["ci_lo"] < 1e-2 < r["rows"][0]["ci_hi"]


@pytest.mark.parametrize("k,n,lo,hi", [
    # exact values (scipy.stats.beta.ppf, cross-checked by hand for k = 0, n)
    (1, 10, 0.0025285785444617848, 0.4450161170281954),
    (0, 10, 0.0, 0.3084971078187607),
    (10, 10, 0.6915028921812392, 1.0),
    (5, 1000000, 1.6234883192411703e-06, 1.1668293175208817e-05),
    (50000, 10**9, 4.956269746289153e-05, 5.044020093310015e-05)])
def test_clopper_pearson(k, n, lo, hi):
    a, b = rare.clopper_pearson(k, n)
    assert a == pytest.approx(lo, rel=1e-8, abs=0)
    assert b == pytest.approx(hi, rel=1e-8, abs=0)


def test_clopper_pearson_against_the_binomial_tails():
    """At the bounds the tails are 2.5 % (mpmath's exact sums)."""
    mpmath = pytest.importorskip("mpmath")
    mpmath.mp.dps = 40
    for k, n in ((3, 10**7), (1000, 10**9)):
        lo, hi = rare.clopper_pearson(k, n)

        def cdf(kk, p):
            p = mpmath.mpf(p)
            return mpmath.fsum(mpmath.binomial(n, j) * p**j * (1 - p)**(n - j)
                               for j in range(kk + 1))
        assert float(cdf(k, hi)) == pytest.approx(0.025, rel=1e-6)
        assert float(1 - cdf(k - 1, lo)) == pytest.approx(0.025, rel=1e-6)


def _sleepy(_rng, _n, order):
    """Chunk 0 finishes last (so a runner that returned the results in the
    order they finished would put it last)."""
    import time
    time.sleep(0.5 if order == 0 else 0.0)
    return order


@pytest.mark.slow
@pytest.mark.parametrize("spec", ["processes", pytest.param(
    "local-dask", marks=pytest.mark.skipif(not HAVE_DASK,
                                           reason="dask not installed"))])
def test_runners_return_results_in_task_order(spec):
    runner = engine.make_runner(spec, 2)
    try:
        tasks = [(_sleepy, (i,), 1, (0, 0, i), 1) for i in range(5)]
        seen = []
        assert runner.map(tasks, seen.append, "t") == [0, 1, 2, 3, 4]
        assert seen and seen[-1] == "t: 5/5 chunks"   # the last progress line
    finally:
        runner.close()
