"""The one spelling of angle-noise arguments in the study: ``sigma``.

As in the library (``pyaoa.msd_wls``), ``sigma`` is a standard deviation in
radians (not a variance): a scalar (azimuth and elevation equal) or an array
whose last axis is ``(sigma_az, sigma_el)``.  The study's functions also take
per-UAV values, and tell the two layouts apart by the number of dimensions:

* fewer dimensions than the batch plus two (``(..., 2)`` against
  ``positions`` ``(..., M, 3)``): one pair per case, broadcasting with the
  batch, as in the library;
* as many (``(..., M, 2)``): one pair per UAV.

So a per-UAV pair shared by every case of a batch ``(N, M, 3)`` is given as
``(1, M, 2)``: ``(M, 2)`` would be read as a batch of M cases.

``sigma_az=`` / ``sigma_el=`` (the study's old spelling, each broadcastable
to ``(..., M)``) are accepted for one release with a ``DeprecationWarning``.
"""

from __future__ import annotations

import warnings
from typing import Optional, Sequence, Tuple

import numpy as np

__all__ = ["angle_sigmas"]


def _legacy(sigma, legacy: Sequence, sigma_az, sigma_el, where: str):
    """Turn the old spellings (positional ``sigma_az, sigma_el`` or the
    keywords) into ``(sigma_az, sigma_el)``, warning once per call."""
    if len(legacy) > 1:
        raise TypeError(f"{where}: too many positional arguments")
    if legacy:  # old positional form f(..., sigma_az, sigma_el)
        if sigma_az is not None or sigma_el is not None:
            raise TypeError(f"{where}: sigma given both positionally and by keyword")
        sigma_az, sigma_el = sigma, legacy[0]
    elif sigma is not None:
        raise TypeError(f"{where}: give sigma, or (deprecated) sigma_az and "
                        "sigma_el, not both")
    if sigma_az is None or sigma_el is None:
        raise TypeError(f"{where}: give both sigma_az and sigma_el (deprecated; "
                        "use sigma=(sigma_az, sigma_el))")
    warnings.warn(f"{where}: sigma_az/sigma_el are deprecated; pass "
                  "sigma=(sigma_az, sigma_el) (standard deviations, radians)",
                  DeprecationWarning, stacklevel=4)
    return (np.asarray(sigma_az, dtype=np.float64),
            np.asarray(sigma_el, dtype=np.float64))


def angle_sigmas(sigma, positions_ndim: int, *, legacy: Sequence = (),
                 sigma_az=None, sigma_el=None, where: str = "sigma",
                 required: bool = False) -> Optional[Tuple[np.ndarray, np.ndarray]]:
    """``(sigma_az, sigma_el)`` as float64 arrays broadcastable to ``(..., M)``.

    Parameters
    ----------
    sigma : None, float or array_like, shape (..., 2) or (..., M, 2)
        Standard deviations in radians (see the module docstring for the
        two layouts).
    positions_ndim : int
        Number of batch dimensions of the call plus two (``positions.ndim``
        once broadcast against the batch): decides the layout.
    legacy, sigma_az, sigma_el :
        The deprecated spellings (``legacy``: extra positional arguments).
    where : str
        The calling function's name, for messages.
    required : bool
        Raise ``TypeError`` when no noise is given (else return None).

    Returns
    -------
    None or (ndarray, ndarray)
    """
    if legacy or sigma_az is not None or sigma_el is not None:
        return _legacy(sigma, legacy, sigma_az, sigma_el, where)
    if sigma is None:
        if required:
            raise TypeError(f"{where}: sigma (standard deviation, radians) is required")
        return None
    s = np.asarray(sigma, dtype=np.float64)
    if s.ndim == 0:
        return s, s
    if s.shape[-1] != 2:
        raise ValueError(f"{where}: sigma must be a scalar or have shape "
                         f"(..., 2) = (sigma_az, sigma_el), got {s.shape}")
    s_az, s_el = s[..., 0], s[..., 1]
    if s.ndim < positions_ndim:  # one pair per case: add the UAV axis
        s_az, s_el = s_az[..., None], s_el[..., None]
    return s_az, s_el
