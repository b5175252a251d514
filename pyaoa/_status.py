"""Status codes of the C core (``aoa_status`` in ``include/aoa3d.h``) and the
exception that carries them.  Pure Python: the reference uses it too."""

from __future__ import annotations

import numpy as np

# OK, ERR_*, STATUS_NAMES: generated from include/aoa3d.h (csrc/gen_status.py)
from ._status_table import *  # noqa: F401,F403
from ._status_table import STATUS_MEANINGS as _MEANING, STATUS_NAMES


def status_name(code: int) -> str:
    """Name of a status code, e.g. ``status_name(-6) == 'AOA_ERR_ILL_CONDITIONED'``."""
    return STATUS_NAMES.get(int(code), "AOA_ERR_UNKNOWN")


class AOAError(ValueError):
    """An estimate failed.

    Attributes
    ----------
    status : int
        The C status code (negative).
    name : str
        Its name, e.g. ``'AOA_ERR_ILL_CONDITIONED'``.
    index : tuple of int or None
        Batch index of the first failing case (``None`` for a single case).
    """

    def __init__(self, status: int, index=None, detail: str = ""):
        self.status = int(status)
        self.name = status_name(status)
        self.index = index
        where = "" if index is None or index == () else f" at batch index {index}"
        msg = f"{self.name}{where}: {_MEANING.get(self.status, 'unknown error')}"
        if detail:
            msg += f" ({detail})"
        super().__init__(msg)


def raise_on_error(status: np.ndarray) -> None:
    """Raise :class:`AOAError` for the first non-zero entry of ``status``."""
    status = np.asarray(status)
    if not status.any():  # the common case, cheaply
        return
    bad = np.flatnonzero(status.reshape(-1) != OK)
    if bad.size:
        flat = int(bad[0])
        index = np.unravel_index(flat, status.shape) if status.ndim else ()
        index = tuple(int(i) for i in index)
        raise AOAError(int(status.reshape(-1)[flat]), index if status.ndim else None)
