"""The measurements: one :class:`Record` per method, M and batch size, and
the :class:`Results` of a run (what the JSON output holds)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Dict, List, Optional, Tuple

import numpy as np


@dataclass
class Record:
    """One timing: ``best_ns`` per solve, and the accuracy on the big batch."""

    m: int
    key: str
    label: str
    group: str
    dtype: str
    twin: str
    batch: int
    timed_cases: int              # cases per call timed (or loop length)
    best_ns: float                # per solve
    median_ns: float
    reps: int
    extrapolated: bool = False    # per-case loop or partial big batch
    mse: Optional[float] = None
    mse_vs_mle: Optional[float] = None
    same_bits: Optional[bool] = None
    nfail: int = 0
    note: str = ""
    cpu_ns: Optional[float] = None  # best pass in process CPU time

    @property
    def contended(self) -> bool:
        """Wall time > 1.1 x CPU time: other processes took the CPU."""
        return self.cpu_ns is not None and self.best_ns > 1.1 * self.cpu_ns

    @property
    def rate(self) -> float:
        """Solves per second."""
        return 1e9 / self.best_ns if self.best_ns > 0 else float("inf")


@dataclass
class Results:
    """Everything one run measured."""

    env: dict
    config: dict
    command: str
    date: str
    records: List[Record] = field(default_factory=list)
    crb: Dict[int, float] = field(default_factory=dict)
    notes: List[str] = field(default_factory=list)
    scaling: List[dict] = field(default_factory=list)
    targets: List[dict] = field(default_factory=list)
    workers: List[dict] = field(default_factory=list)  # threads.py
    paired: dict = field(default_factory=dict)  # measure._paired_numpy
    simd: List[dict] = field(default_factory=list)  # simd.measure_simd
    fpunits: dict = field(default_factory=dict)  # fpunits.profile_all
    engine: List[dict] = field(default_factory=list)  # engine_scaling.py
    seconds: float = 0.0

    def find(self, m, key, batch) -> Optional[Record]:
        """The record of ``key`` at M = ``m`` and ``batch``, or None."""
        for r in self.records:
            if r.m == m and r.key == key and r.batch == batch:
                return r
        return None

    def to_json(self) -> dict:
        d = asdict(self)
        d["records"] = [dict(asdict(r), solves_per_s=r.rate,
                             contended=r.contended) for r in self.records]
        return d


def mse(u, src) -> Tuple[float, int]:
    """(mean squared error over the finite estimates, how many were not)."""
    err = np.sum((np.asarray(u, dtype=np.float64) - src) ** 2, axis=-1)
    ok = np.isfinite(err)
    return (float(np.mean(err[ok])) if ok.any() else float("nan"),
            int((~ok).sum()))
