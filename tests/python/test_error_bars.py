"""The study's error bars on dB figures (pyaoa_study.stats.batch_se),
validated against what they claim to be: the spread of the figure over
independent seeds.

Conventional LS's squared errors are heavy-tailed (Hill tail index about
1.3: infinite variance), so one run's sample variance misses the rare
huge errors that make independent runs disagree; the delta method's SE
(10/ln 10 * std / mean / sqrt(n)) was several times too narrow, e.g. C1 at
-20 dB reported 7.1 +- 0.1 dB while the gain's standard deviation over
independent seeds is about 1 dB.
"""

import math

import numpy as np
import pytest

from pyaoa_study import experiments as E
from pyaoa_study import stats as S

_DB = 10.0 / math.log(10.0)


def _delta_paired_se(a, b):
    """The old formula (delta method on the paired trials)."""
    ma, mb = np.mean(a), np.mean(b)
    return _DB * float(np.std(a / ma - b / mb, ddof=1)) / math.sqrt(a.size)


@pytest.mark.slow
def test_db_error_bars_match_the_spread_over_independent_seeds():
    """C1's comparison (conventional LS vs MSD-LS gain, M = 20, -20 dB, the
    Fig. 3 generators) for seeds 1..256 at 4000 trials (about 11 s): the
    SE a run reports (the median over the seeds: a typical run's) is
    within 0.45x-2x of the standard deviation of the gain over the seeds;
    the delta method's is below 0.45x; and on every group of 64 seeds the
    batch SE is at least 1.3x the delta method's.

    Measured with the chunked seeds of pyaoa_study.engine (seeds 1..256 at
    4000 trials, in 4 disjoint groups of 64): the group's std 0.59, 1.06,
    0.86, 1.31 dB, batch SE 0.91, 0.62, 0.62, 0.44 x it, delta method
    0.59, 0.34, 0.35, 0.26 x, batch / delta 1.54, 1.85, 1.77, 1.67; pooled
    std 1.00 dB, batch 0.57x, delta 0.34x.  The spread of a heavy-tailed
    figure over 64 seeds is itself too noisy for these bounds (one group
    drew no huge LS error: std 0.59), so the spread is taken over all 256.
    The lower bound is below the brief's 0.5 because no one-run SE reaches
    the spread: a typical run has not drawn the rare huge LS errors that
    make runs disagree (tail index about 1.3); the report says so."""
    gain, se_new, se_old = [], [], []
    for seed in range(1, 257):
        r = E.fig3(trials=4000, sigma2_db=(-20.0,), methods=("LS", "MSD-LS"),
                   seed=seed)
        a, b = r["errors"][(-20.0, "LS")], r["errors"][(-20.0, "MSD-LS")]
        assert np.isfinite(a).all() and np.isfinite(b).all()
        g, se = S.paired_db_diff(a, b)
        gain.append(g)
        se_new.append(se)
        se_old.append(_delta_paired_se(a, b))
    spread = float(np.std(gain, ddof=1))
    ratio_new = float(np.median(se_new)) / spread
    ratio_old = float(np.median(se_old)) / spread
    assert 0.45 <= ratio_new <= 2.0, (spread, ratio_new)
    assert ratio_old < 0.45, (spread, ratio_old)
    for k in range(4):
        grp = slice(64 * k, 64 * (k + 1))
        wider = np.median(se_new[grp]) / np.median(se_old[grp])
        assert wider >= 1.3, (k, wider)


def test_batch_se_is_the_ordinary_se_for_light_tails():
    """Finite-variance errors (chi-square(3), 8000 trials, 100 runs): the
    batch SE's rate is 1/2 and its SE the ordinary one; measured median
    0.040 dB against a spread over runs of 0.038 dB (delta method 0.040)."""
    g = np.random.default_rng(0)
    figs, ses, taus = [], [], []
    for _ in range(100):
        x = g.chisquare(3, 8000)
        st = S.error_stats(x)
        figs.append(st["mse_db"])
        ses.append(st["mse_se_db"])
        taus.append(S.batch_se((x,), lambda m: 10 * np.log10(m))[1])
    assert np.median(taus) == pytest.approx(0.5, abs=0.05)
    assert np.median(ses) / np.std(figs, ddof=1) == pytest.approx(1.0, abs=0.25)


def test_batch_se_is_deterministic_and_handles_small_runs():
    """No random numbers: the same trials give the same SE; a constant
    ratio has zero spread; fewer than 4 trials give NaN; a short run falls
    back to plain batch means."""
    x = np.random.default_rng(1).chisquare(3, 3000)
    assert S.batch_se((x,), np.log10) == S.batch_se((x.copy(),), np.log10)
    d, se = S.paired_db_diff(2.0 * x, x)
    assert se == pytest.approx(0.0, abs=1e-12)
    assert math.isnan(S.error_stats(x[:3])["mse_se_db"])
    se, tau = S.batch_se((x[:40],), np.log10)
    assert math.isfinite(se) and tau == 0.5
