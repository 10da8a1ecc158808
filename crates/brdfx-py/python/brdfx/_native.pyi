"""Type stubs of the native module; import ``brdfx`` instead."""

import os
from types import ModuleType
from typing import Any, Optional, Sequence, Tuple, Union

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
    def eval(
        self,
        l: npt.ArrayLike,
        v: npt.ArrayLike,
        *,
        out: Optional[_F32] = None,
        gpu: bool = False,
    ) -> _F32:
        """``f(l, v)`` over ``(..., 3)`` arrays that broadcast; float32 ``(..., 3)`` out.

        float32 and float64 arrays are read in place, any strides. With ``out=`` (float32, the
        result's shape) the result is written into it and ``out`` is returned. Parallel with
        the GIL released for large arrays; ``ValueError`` for a wrong shape or a non-finite
        component, ``TypeError`` for a non-numeric array. ``gpu=True`` runs the model's WGSL
        on the GPU (``RuntimeError`` without an adapter; built-in models only; no ``out=``).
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
    def albedo(
        self,
        theta_v: npt.ArrayLike,
        phi_v: Optional[npt.ArrayLike] = None,
        *,
        samples: int = 65536,
        strategy: str = "mis",
        seed: int = 0,
        degrees: bool = False,
    ) -> Tuple[_F32, _F32]:
        """``(albedo, stderr)``, float32 ``(..., 3)`` each: ``∫ f cos θ_l dω_l`` for each view.

        A Monte Carlo estimate with ``samples`` directions drawn by ``strategy`` (``uniform``,
        ``cosine``, ``brdf`` or ``mis``) from ``seed``: the numbers of ``brdfx albedo``.
        """

class BrdfFile:
    """A Disney BRDF Explorer ``.brdf`` file (parameters and GLSL), evaluated on the GPU."""

    def with_(self, **params: Any) -> "BrdfFile":
        """A copy with the given parameters changed (checked against the file's ranges)."""
    @property
    def path(self) -> str:
        """The path the file was read from."""
    @property
    def shader(self) -> str:
        """The GLSL of the file's shader block."""
    @property
    def warnings(self) -> list[str]:
        """Warnings from reading the file."""
    @property
    def params(self) -> dict[str, _ParamValue]:
        """Every parameter's current value, in file order."""
    def eval(self, l: npt.ArrayLike, v: npt.ArrayLike) -> _F32:
        """``f(l, v)`` on the GPU over ``(..., 3)`` arrays that broadcast; float32 out.

        ``RuntimeError`` without a GPU adapter or when the shader fails.
        """

def read_brdf(path: Union[str, os.PathLike[str]]) -> BrdfFile:
    """Reads a ``.brdf`` file (``brdfx.read_brdf`` also takes ``.binary``); ``OSError`` if
    unreadable, ``ValueError`` (with the line) if invalid."""

def gpu_required() -> bool:
    """Whether ``BRDFX_REQUIRE_GPU`` demands a GPU adapter (set, non-empty and not ``0``), as the
    Rust tests read it."""

def read_merl(path: Union[str, os.PathLike[str]], *, interpolation: str = "trilinear") -> Model:
    """A MERL ``.binary`` table as a :class:`Model` (no parameters; ``id == "merl"``)."""

def tabulate(model: Model, path: Union[str, os.PathLike[str]]) -> int:
    """Writes ``model`` into the MERL grid at ``path`` (``.binary``); returns the unmeasured bins."""

def fit(
    model: Union[str, Model],
    data: Model,
    *,
    metric: str = "ngan",
    fixed: Sequence[str] = (),
    tie: Sequence[str] = (),
    grey: Sequence[str] = (),
    starts: int = 4,
    grid: Tuple[int, int] = (30, 60),
    cutoff: float = 80.0,
    report: bool = False,
) -> dict[str, Any]:
    """Fits a built-in model to ``data`` (Levenberg–Marquardt, as ``brdfx fit``).

    ``tie``: ``"A=B"`` pairs of float parameters fitted as one (``["nu=nv"]``); ``grey``: colour
    parameters fitted as one grey value (``["specular"]``). Returns ``model`` (the fitted
    :class:`Model`), ``metric``, ``error``, ``set`` (the CLI's ``--set`` arguments),
    ``iterations``, ``evaluations``, ``starts``, ``best_start``, ``termination``, ``seconds``,
    ``at_bounds`` (dicts ``name``, ``value``, ``side`` — ``"lower"``/``"upper"`` — and
    ``bound`` for each fitted value at a bound of its admissible range) and, with
    ``report=True``, ``errors`` for every metric on the 90 × 90 × 180 report grid.
    """

def models() -> list[dict[str, Any]]:
    """Every built-in model: id, name, source, flags and parameters (kind, range, default)."""

def render(
    scene: Union[None, str, os.PathLike[str], dict[str, Any]] = None,
    *,
    material: Union[None, Model, BrdfFile] = None,
    gpu: bool = False,
    sampling: str = "mis",
    seed: int = 0,
) -> _F32:
    """Renders a scene: ``(height, width, 3)`` float32 linear radiance, as ``brdfx render``.

    ``scene``: ``None`` (the paper's teapot), a TOML path, TOML text or a dict of that schema.
    ``material``: a :class:`Model` (built-in or measured) in place of the scene's, or a
    :class:`BrdfFile` (rendered on the GPU). ``gpu=True``: the GPU renderer. ``sampling`` and
    ``seed``: how an environment light is sampled.
    """
