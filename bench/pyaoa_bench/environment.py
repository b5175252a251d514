"""The machine a run was taken on: CPU, load, versions, compiler."""

from __future__ import annotations

import os
import platform
import subprocess
from typing import Optional, Tuple

import numpy as np


def _cpu_model() -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as f:
            for line in f:
                if line.lower().startswith(("model name", "hardware",
                                            "cpu model")):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown"


def loadavg() -> Optional[Tuple[float, float, float]]:
    """The 1, 5 and 15 minute load averages, or None where unknown."""
    try:
        return tuple(round(x, 2) for x in os.getloadavg())
    except (OSError, AttributeError):
        return None


def _compiler(cc: str) -> str:
    try:
        out = subprocess.run([cc, "--version"], capture_output=True,
                             text=True, timeout=30).stdout
        return out.splitlines()[0].strip() if out else cc
    except (OSError, subprocess.SubprocessError):
        return cc


def environment(cc: Optional[str] = None) -> dict:
    """CPU, cores, OS, Python / NumPy / SciPy / pyaoa versions, compiler."""
    import pyaoa

    try:
        import scipy
        scipy_v = scipy.__version__
    except ImportError:
        scipy_v = None
    try:
        ncpu = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        ncpu = os.cpu_count()
    env = {
        "cpu": _cpu_model(),
        "cores": os.cpu_count(),
        "cores_usable": ncpu,
        "machine": platform.machine(),
        "os": platform.platform(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "scipy": scipy_v,
        "pyaoa": getattr(pyaoa, "__version__", "unknown"),
        "max_uavs": int(pyaoa.MAX_UAVS),
    }
    if cc:
        env["cc"] = _compiler(cc)
    return env
