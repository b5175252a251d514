"""The parts of the paper study the benchmark uses: the paper's scenario,
the CRLB and the Gauss-Newton MLE.

They live in the study package ``pyaoa_study`` (``study/`` of the checkout,
put on ``sys.path`` by ``python -m pyaoa bench``); trees from before the
study moved out of the library still have them in ``pyaoa`` itself.  This
is the one place that knows where they are.
"""

try:
    from pyaoa_study.baselines import mle
    from pyaoa_study.crlb import crlb_trace
    from pyaoa_study.scenario import paper_scenario
except ModuleNotFoundError as e:  # the study not yet split from the library
    if e.name != "pyaoa_study":
        raise
    from pyaoa.baselines import mle
    from pyaoa.crlb import crlb_trace
    from pyaoa.scenario import paper_scenario

__all__ = ["mle", "crlb_trace", "paper_scenario"]
