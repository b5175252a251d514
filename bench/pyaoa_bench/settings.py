"""What the benchmark measures and for how long: constants and run sizes."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, Tuple

SIGMA2_DB = -20.0       # angle-noise variance of the inputs, dB re 1 rad^2
K_CIS = 3               # CIS iterations timed
P_WLS = 1               # MSD-WLS passes timed
SEED = 20240611         # the inputs of M UAVs use SEED + M
PASS_TARGET = 0.01      # seconds: a pass of small calls lasts at least this
SLOW_PASS = 1.0         # seconds: passes slower than this: best of 2


@dataclass
class Config:
    """Run sizes and time budgets (see the package docstring)."""

    ms: Tuple[int, ...]
    big: Dict[int, int]            # M -> largest batch
    small: Tuple[int, ...] = (1, 100)
    min_time: float = 0.25         # s of timed passes per measurement
    big_min_time: float = 1.0      # the same, big batch of pyaoa / C core
    max_reps: int = 15
    budget: float = 1.5            # s per pass for slow vectorised methods
    headline_m: int = 20           # M whose slow methods get headline_budget
    headline_budget: float = 8.0
    loop_time: float = 0.4         # s per pass for per-case loops
    loop_min_cases: int = 10
    c_min_time: float = 0.2
    quick: bool = False


def default_config() -> Config:
    """The full run (about 4 minutes on 2 cores)."""
    ms = (4, 8, 20, 64, 256)
    return Config(ms=ms, big={m: (100_000 if m <= 64 else 10_000) for m in ms})


def quick_config() -> Config:
    """A smoke run of a few seconds: for tests, not for figures."""
    ms = (4, 20, 64)
    return Config(ms=ms, big={m: 1000 for m in ms}, min_time=0.01,
                  big_min_time=0.01, max_reps=3, budget=0.05,
                  headline_budget=0.05, loop_time=0.01, loop_min_cases=3,
                  c_min_time=0.005, quick=True)
