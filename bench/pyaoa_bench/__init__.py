"""Speed benchmark of pyaoa against what a user would write instead.

Run from a source checkout as ``python -m pyaoa bench [--quick] [--json FILE]
[--markdown FILE]`` (which loads :func:`pyaoa_bench.cli.main`); it is not
part of the wheel.  Everything runs in ONE process, on the SAME inputs (the
paper's Section V geometry, ``paper_scenario``, sigma^2 = -20 dB, one fixed
seed per UAV count M), and reports solves per second with the ratio to
pyaoa measured in the same run:

* ``pyaoa.msd_ls``, ``pyaoa.cis`` (K = 3), ``pyaoa.msd_wls`` (P = 1), float32
  and float64 (batch calls, the C core under the Cython wrapper);
* the C core called directly by ``bench/bench_core.c`` (no Python), built
  with the system C compiler from the checkout (``--src DIR``,
  ``$AOA3D_SOURCE_DIR``, this package's checkout, or the current directory
  or one of its parents), or a prebuilt binary (``--core-bench PATH``, e.g.
  the meson target ``bench/bench_core``);
* ``pyaoa.reference`` (the bit-exact NumPy reference) on the same batch;
* what a user would write instead: a vectorised NumPy MSD-LS and a
  per-case ``np.linalg.lstsq`` loop (:mod:`pyaoa_bench.methods`);
* the Gauss-Newton MLE (``baselines.mle``, vectorised) and
  ``scipy.optimize.least_squares`` on the angle residuals, per case
  (skipped with a note without SciPy).

Batch sizes 1, 100 and 100,000 (10,000 at M = 256), M = 4, 8, 20, 64, 256;
at M = 20 also pyaoa's three estimators (float64) with ``workers=1`` and
``workers=2`` on the big batch, passes alternated, with the load average.

Modules, by what they hold: :mod:`.settings` (constants, run sizes),
:mod:`.methods` (what is timed), :mod:`.timing` (how a figure is taken),
:mod:`.core` (the C program), :mod:`.environment` (the machine),
:mod:`.records` (the measurements), :mod:`.measure` (the run),
:mod:`.threads` (``workers=`` 1 against 2 on the big batch),
:mod:`.analysis` (scaling and targets), :mod:`.render` (the report, through
``docs/templates/BENCHMARKS.md.in``), :mod:`.cli` (the command line).

How the figures are taken
-------------------------
* Best of several timed passes (``time.perf_counter``); a pass lasts at
  least ~10 ms (many calls for small batches) and passes are repeated until
  ``min_time`` seconds (0.25 s; 1 s for the big batch of pyaoa, 1.5 s for
  that of the C core, whose figures the targets use) or ``max_reps``
  passes (at least 3; 2 when one pass takes over a second).  A warm-up
  call precedes the timing.  Best-of filters out most of the time stolen
  by other processes; on a loaded machine, compare rows of one run only.
* Small batches rotate through the input: each call gets the next 1 or 100
  cases, never the same case twice in a row, so that neither the caches nor
  the branch predictor flatter the figure (``bench_core`` does the same).
  Batch 1 passes one unbatched case, ``positions`` of shape (M, 3).
* Per-case loops (lstsq, least_squares) are timed on the first few cases
  and the time per solve is extrapolated: it does not depend on the batch,
  so the one figure is shown in every batch column, marked.  Slow
  vectorised methods (reference, NumPy, MLE) whose full big batch would
  take more than ``budget`` seconds per pass are timed on the first part of
  it; the table says on how many cases.
* Accuracy: the MSE ``mean ||u - u_0||^2`` of each method on the cases it
  was timed on (big batch), its ratio to the MLE's MSE on the same cases,
  and the mean trace of the CRB.  ``same bits``: the outputs equal pyaoa's
  bit for bit (C core: the 64-bit sum of the output bit patterns, computed
  by both sides; reference: array comparison).
"""

from .analysis import linear_fit
from .core import bit_checksum, build_core_bench, find_source
from .measure import run_benchmark
from .methods import lstsq_msd_ls, numpy_msd_ls, scipy_mle
from .render import render_markdown, write_json
from .settings import Config, default_config, quick_config

__all__ = ["Config", "default_config", "quick_config", "run_benchmark",
           "render_markdown", "write_json", "find_source", "build_core_bench",
           "bit_checksum", "numpy_msd_ls", "lstsq_msd_ls", "scipy_mle",
           "linear_fit"]
