"""The paper's specular lobes and joins as vectorised float64 functions of ``c = N·H``."""

from typing import Literal

import numpy as np
import numpy.typing as npt

_Join = Literal["exact", "chebyshev", "pow2"]

def f416(c: npt.ArrayLike, n: npt.ArrayLike, join: _Join = "exact") -> npt.NDArray[np.float64]:
    """``f_416(c, n)``: ``f_4`` up to ``merge(n)``, ``f_16`` beyond, zero past ``lim(n)``.

    ``c = N·H`` and ``n > 0`` broadcast; unnormalised (peak 1), no cosine factor.
    ``join``: ``"exact"``, ``"chebyshev"`` (the paper's approximation) or ``"pow2"``.
    """

def f_a(c: npt.ArrayLike, n: npt.ArrayLike, a: int) -> npt.NDArray[np.float64]:
    """``max(0, 1 − (n/a)(1 − c))^a`` for ``a`` in 2, 4, 8, 16, 32, 64 (Lyon 1993)."""

def merge_angle(n: npt.ArrayLike, join: _Join = "exact") -> npt.NDArray[np.float64]:
    """The join angle ``merge(n)`` of ``f_416``, radians between the normal and the half vector."""

def lim(n: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """``lim(n) = acos((n − 16)/n)``, radians; NaN for ``n ≤ 8`` (the lobe never ends)."""
