"""brdfx from Python: every reflectance model, the paper's lobes, the renderers, Disney
``.brdf`` files, MERL measured data and fitting.

The same models and the same numbers as the ``brdfx`` command line (both call the Rust
libraries ``brdfx-core``, ``brdfx-render``, ``brdfx-gpu`` and ``brdfx-fit``), over NumPy
arrays at native speed:

    import numpy as np, brdfx
    m = brdfx.Model("f416", n=120, diffuse=(0.1, 0.1, 0.1))
    f = m.eval(l, v)            # l, v: (..., 3) arrays, broadcasting; float32 (..., 3) out
    brdfx.lobes.f416(np.linspace(0.9, 1, 5), 120)
    img = brdfx.render()        # the paper's teapot, (512, 512, 3) float32 radiance
    rho, err = m.albedo(np.radians([0, 45, 80]))  # directional albedo, Monte Carlo
    gold = brdfx.read_merl("gold-metallic-paint.binary")  # measured data as a Model
    best = brdfx.fit("ggx", gold)["model"]  # Levenberg–Marquardt, as `brdfx fit`
    disney = brdfx.read_brdf("d_blinnphong.brdf")  # a .brdf file, evaluated on the GPU

Conventions: local frame with the normal +Z, tangent +X, bitangent +Y; ``l`` towards the light,
``v`` towards the viewer, both pointing away from the surface; angles in radians; ``f`` is
linear RGB in sr⁻¹ without the cosine factor, zero at or below the horizon.
"""

import os
from typing import Union

from . import _native, lobes
from ._native import (
    PARALLEL_MIN,
    BrdfFile,
    Model,
    fit,
    models,
    read_merl,
    render,
    tabulate,
)


def read_brdf(
    path: Union[str, "os.PathLike[str]"], *, interpolation: str = "trilinear"
) -> Union[BrdfFile, Model]:
    """Reads a BRDF file by its extension, as the CLI reads a model argument.

    A MERL ``.binary`` table gives a :class:`Model` of measured data (:func:`read_merl`, with
    ``interpolation`` ``"trilinear"`` or ``"nearest"``); any other file is read as a Disney BRDF
    Explorer ``.brdf`` file and gives a :class:`BrdfFile`, evaluated on the GPU. Raises
    ``OSError`` when the file cannot be read and ``ValueError`` when it is malformed.
    """
    if os.fspath(path).endswith(".binary"):
        return read_merl(path, interpolation=interpolation)
    return _native.read_brdf(path)


__all__ = [
    "Model",
    "models",
    "render",
    "lobes",
    "read_brdf",
    "BrdfFile",
    "read_merl",
    "tabulate",
    "fit",
    "PARALLEL_MIN",
]
