"""Type stubs of the native module; import ``brdfx`` instead."""

import os
from types import ModuleType
from typing import Any, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

PARALLEL_MIN: int
"""Element count from which calls run in parallel with the GIL released."""

lobes: ModuleType

_F32 = npt.NDArray[np.float32]
_ParamValue = Union[float, bool, str, Tuple[float, float, float]]

class Model:
    """A reflectance model with validated parameters.

    ``Model(id, **params)``: keywords are checked exactly as ``brdfx eval --set NAME=VALUE``
    and a refused one raises ``ValueError`` with the CLI's message. Local frame: normal +Z,
    tangent +X; ``l`` towards the light, ``v`` towards the viewer; ``f`` in sr⁻¹, linear RGB,
    no cosine factor, zero at or below the horizon.
    """

    def __init__(self, id: str, **params: Any) -> None: ...
    def with_(self, **params: Any) -> "Model":
        """A copy with the given parameters changed (validated as in the constructor)."""
    @property
    def id(self) -> str:
        """The model's id, e.g. ``"f416"``."""
    @property
    def name(self) -> str:
        """The model's display name."""
    @property
    def source(self) -> str:
        """The formula in one line and where it comes from."""
    @property
    def params(self) -> dict[str, _ParamValue]:
        """Every parameter's current value, in declaration order."""
    def eval(self, l: npt.ArrayLike, v: npt.ArrayLike) -> _F32:
        """``f(l, v)`` over ``(..., 3)`` arrays that broadcast; float32 ``(..., 3)`` out.

        Parallel with the GIL released for large arrays; ``ValueError`` for a wrong shape or
        a non-finite component, ``TypeError`` for a non-numeric array.
        """
    def eval_angles(
        self,
        theta_l: npt.ArrayLike,
        phi_l: npt.ArrayLike,
        theta_v: npt.ArrayLike,
        phi_v: npt.ArrayLike,
        *,
        degrees: bool = False,
    ) -> _F32:
        """``f`` for directions given by polar angle and azimuth (radians, or degrees as the CLI)."""
    def sample(self, v: npt.ArrayLike, u: npt.ArrayLike) -> Tuple[_F32, _F32, _F32]:
        """``(l, pdf, weight)`` drawn for ``v`` ``(..., 3)`` with random numbers ``u`` ``(..., 2)``.

        ``pdf`` per unit solid angle (sr⁻¹), ``weight = f · cos θ_l / pdf``; all zero where no
        direction is drawn.
        """
    def pdf(self, v: npt.ArrayLike, l: npt.ArrayLike) -> _F32:
        """The density (sr⁻¹) with which :meth:`sample` draws ``l`` for ``v``; shape ``(...)``."""

def models() -> list[dict[str, Any]]:
    """Every built-in model: id, name, source, flags and parameters (kind, range, default)."""

def render(scene: Union[None, str, os.PathLike[str], dict[str, Any]] = None) -> _F32:
    """Renders a scene on the CPU: ``(height, width, 3)`` float32 linear radiance.

    ``scene``: ``None`` (the paper's teapot), a TOML path, TOML text or a dict of that schema.
    """
