"""Status codes of the C core (``aoa_status`` in ``include/aoa3d.h``) and the
exception that carries them.  Pure Python: the reference uses it too."""

from __future__ import annotations

from typing import Any, Dict, Optional, Tuple, Union

import numpy as np

# OK, ERR_*, Status, STATUS_NAMES: generated from include/aoa3d.h
# (csrc/gen_status.py)
from ._status_table import *  # noqa: F401,F403
from ._status_table import (OK, STATUS_MEANINGS as _MEANING, STATUS_NAMES,
                            Status)

Status.__doc__ = """Status codes of the C core (``aoa_status``) as an :class:`enum.IntEnum`.

Members compare equal to the C codes and to the plain ints ``pyaoa.OK``,
``pyaoa.ERR_*`` (``Status.ERR_RANGE == pyaoa.ERR_RANGE == -5``).
``AOAError.status`` is a member.  A result's ``status`` field stays
an int32 array (a NumPy scalar for a single case): convert one code with
``Status(int(r.status))``, or compare the array with the members.

Examples
--------
>>> import pyaoa
>>> pyaoa.Status.ERR_RANGE == pyaoa.ERR_RANGE == -5
True
>>> pyaoa.Status(-6).name, pyaoa.status_name(pyaoa.Status(-6))
('ERR_ILL_CONDITIONED', 'AOA_ERR_ILL_CONDITIONED')
"""


def status_name(code: int) -> str:
    """Name of a status code, as spelt in the C enum ``aoa_status``.

    Parameters
    ----------
    code : int
        A status code (a :class:`Status` member or a plain int).

    Returns
    -------
    str
        ``'AOA_OK'``, ``'AOA_ERR_NULL'``, ...; ``'AOA_ERR_UNKNOWN'`` for
        any other integer (the C ``aoa_status_name`` does the same).

    Examples
    --------
    >>> import pyaoa
    >>> pyaoa.status_name(-6)
    'AOA_ERR_ILL_CONDITIONED'
    >>> pyaoa.status_name(pyaoa.Status.OK), pyaoa.status_name(99)
    ('AOA_OK', 'AOA_ERR_UNKNOWN')
    """
    return STATUS_NAMES.get(int(code), "AOA_ERR_UNKNOWN")


class AOAError(ValueError):
    """An estimate failed: a C status other than ``AOA_OK``.

    Parameters
    ----------
    status : int
        The C status code (negative).
    index : tuple of int, optional
        Batch index of the first failing case (``None``, the default, for
        a single case).
    detail : str, default ""
        Extra text appended to the message.

    Attributes
    ----------
    status : Status
        The C status code (negative), a :class:`Status` member (an int;
        the plain int for a code outside the table).
    name : str
        Its name, e.g. ``'AOA_ERR_ILL_CONDITIONED'``.
    index : tuple of int or None
        Batch index of the first failing case (``None`` for a single case).
    detail : str
        Extra text appended to the message (may be empty).

    Notes
    -----
    It pickles and copies with its attributes (so a failing case in a
    process pool reaches the parent as the ``AOAError`` it is).  It is a
    ``ValueError``.

    Examples
    --------
    >>> import numpy as np, pyaoa
    >>> pos = np.array([[0., 0, 0], [10, 0, 0], [20, 0, 0]])   # on one line
    >>> try:
    ...     pyaoa.msd_ls(pos, np.zeros(3), np.zeros(3))     # ... looking along it
    ... except pyaoa.AOAError as e:
    ...     print(e.name, e.status == pyaoa.Status.ERR_ILL_CONDITIONED, e.index)
    AOA_ERR_ILL_CONDITIONED True None
    """

    def __init__(self, status: int, index: Optional[Tuple[int, ...]] = None,
                 detail: str = ""):
        # a code this version does not know stays a plain int (it must not
        # turn into another error)
        c = int(status)
        self.status: Union[Status, int] = Status(c) if c in STATUS_NAMES else c
        self.name = status_name(status)
        self.index = index
        self.detail = detail
        where = "" if index is None or index == () else f" at batch index {index}"
        msg = f"{self.name}{where}: {_MEANING.get(self.status, 'unknown error')}"
        if detail:
            msg += f" ({detail})"
        super().__init__(msg)

    def __reduce__(self) -> Tuple[Any, Tuple[Any, ...], Dict[str, Any]]:
        # BaseException pickles as cls(*self.args), i.e. cls(message), which
        # is not this __init__'s signature: rebuild from the attributes.
        return (type(self), (self.status, self.index, self.detail),
                self.__dict__)


def _unravel(flat: int, shape: Tuple[int, ...]) -> Tuple[int, ...]:
    """np.unravel_index for one index, without its 32-dimension limit."""
    index = []
    for d in reversed(shape):
        flat, i = divmod(flat, d)
        index.append(i)
    return tuple(reversed(index))


def raise_on_error(status: np.ndarray) -> None:
    """Raise :class:`AOAError` for the first non-zero entry of ``status``."""
    status = np.asarray(status)
    if not status.any():  # the common case, cheaply
        return
    flat = int(np.flatnonzero(status.reshape(-1) != OK)[0])
    code = int(status.reshape(-1)[flat])
    raise AOAError(code, _unravel(flat, status.shape) if status.ndim else None)
