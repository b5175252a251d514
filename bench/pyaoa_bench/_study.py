"""The parts of the paper study the benchmark uses: the paper's scenario,
the CRLB and the Gauss-Newton MLE.

They live in the study package ``pyaoa_study`` (``study/`` of the checkout,
put on ``sys.path`` by ``python -m pyaoa bench``).  This is the one place
that knows where they are.
"""

from pyaoa_study.baselines import mle
from pyaoa_study.crlb import crlb_trace
from pyaoa_study.scenario import paper_scenario

__all__ = ["mle", "crlb_trace", "paper_scenario"]
