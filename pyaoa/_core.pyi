# Type stub of the compiled extension pyaoa/_core.pyx (a type checker cannot
# read Cython).  tests/python/test_typing.py checks that the names and
# parameters here match the built module's.
from typing import Any, Optional, Tuple

import numpy as np

MAX_UAVS: int
MAX_ITERATIONS: int
MAX_PASSES: int
MIN_UAVS: int
CORE_VERSION: str

def status_name(code: int) -> str: ...
def record_dtype(name: str, dtype: Any) -> np.dtype: ...
def plan_threads(name: str, n: int, m: int, count: int, workers: int) -> int: ...
def solve(name: str, pos: np.ndarray, az: np.ndarray, el: np.ndarray,
          count: int = ..., extra: Optional[np.ndarray] = ...,
          workers: int = ...) -> Tuple[np.ndarray, np.ndarray]: ...
def estimate(name: str, pos: Any, az: Any, el: Any, count: int = ...,
             extra: Optional[np.ndarray] = ..., workers: int = ...,
             batch: Optional[Tuple[int, ...]] = ..., on_error: str = ...
             ) -> Any: ...
def sincos(x: Any) -> Tuple[Any, Any]: ...
