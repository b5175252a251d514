"""``python -m pyaoa_study [options]``: the same as ``python -m pyaoa reproduce``."""

import sys

from .cli import main

sys.exit(main())
